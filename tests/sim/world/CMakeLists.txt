smartobj_test(sim_world_tests SOURCES static_geometry_test.cpp pose_history_test.cpp world_drive_test.cpp
              odometry_test.cpp office_scenario_test.cpp LIBS smartobj::sim_world smartobj::sim_scenario smartobj::core_slam)
