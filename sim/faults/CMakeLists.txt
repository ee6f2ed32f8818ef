# Faults of a real building (the scenario's `faults:` list) as kernel events on the world, the radio and the camera.
smartobj_module(sim_faults
  SOURCES fault_injector.cpp pose_recovery.cpp
  PUBLIC_LIBS smartobj::sim_scenario smartobj::sim_world smartobj::sim_radio smartobj::sim_camera smartobj::sim_kernel
              smartobj::sim_output smartobj::core_mote nlohmann_json::nlohmann_json)
