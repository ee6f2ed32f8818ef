smartobj_test(core_robot_tests SOURCES waypoint_follower_test.cpp discovery_test.cpp grid_planner_test.cpp mission_parts_test.cpp
  viewpoints_test.cpp target_queue_test.cpp route_driver_test.cpp passage_probe_test.cpp explorer_test.cpp
  mission_event_test.cpp LIBS smartobj::core_robot)
