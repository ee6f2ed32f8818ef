smartobj_test(core_robot_tests SOURCES waypoint_follower_test.cpp discovery_test.cpp grid_planner_test.cpp mission_parts_test.cpp
  viewpoints_test.cpp target_queue_test.cpp route_driver_test.cpp passage_probe_test.cpp explorer_reports_test.cpp
  mission_event_test.cpp LIBS smartobj::core_robot)
# Explorer, Mission and stall escapes on fake ports (fake_robot_ports.hpp): their logic without the simulator.
smartobj_test(core_robot_mission_tests SOURCES explorer_test.cpp mission_test.cpp mission_labelling_test.cpp stall_recovery_test.cpp LIBS smartobj::core_robot)
