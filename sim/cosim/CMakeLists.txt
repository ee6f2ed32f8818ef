# Co-simulation: implements every port on the simulator and wires the core to the world.
smartobj_module(sim_cosim
  SOURCES co_simulation.cpp robot_setup.cpp radio_setup.cpp radio_report.cpp mote_scoring.cpp scene_setup.cpp
          mission_setup.cpp descriptor_store.cpp object_scoring.cpp object_outcome.cpp mission_frames.cpp
          run_rig.cpp cloud_prefetch.cpp cloud_progress.cpp run_recorder.cpp run_scoring.cpp map_snapshots.cpp map_animation.cpp
          staging_folder.cpp fault_setup.cpp
  PUBLIC_LIBS smartobj::sim_output smartobj::sim_world smartobj::sim_radio smartobj::sim_scoring smartobj::sim_kernel
              smartobj::core_robot smartobj::core_mote smartobj::sim_camera smartobj::sim_faults
  PRIVATE_LIBS smartobj::sim_textures Threads::Threads)
