# Files the robot's software writes: an output folder written atomically, trajectories in TUM form. The
# standard library only, so a host of the core alone (smartobj replay, a real robot) writes them too.
smartobj_module(core_io SOURCES run_directory.cpp trajectory.cpp trajectory_metrics.cpp PUBLIC_LIBS smartobj::core_common)
