# Run outputs: the atomic run directory, TUM trajectories, the JSON Lines event log, the map picture.
smartobj_module(sim_output
  SOURCES run_directory.cpp trajectory.cpp event_log.cpp map_picture.cpp write_run.cpp
  PUBLIC_LIBS smartobj::sim_scenario nlohmann_json::nlohmann_json opencv_core opencv_imgproc opencv_imgcodecs)
