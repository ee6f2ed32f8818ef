# The robot's software: dead reckoning, route following, stall recovery, discovery, exploration with
# range-only SLAM, and the mission.
smartobj_module(core_robot
  SOURCES waypoint_follower.cpp route_driver.cpp stall_recovery.cpp discovery.cpp explorer.cpp
    grid_planner.cpp learned_clutter.cpp coverage_route.cpp viewpoints.cpp target_queue.cpp passage_probe.cpp mission.cpp
    mission_travel.cpp mission_camera.cpp mission_event.cpp mission_targets.cpp mission_transfer.cpp
    mission_localisation.cpp
  PUBLIC_LIBS smartobj::core_ports smartobj::core_protocol smartobj::core_slam smartobj::core_vision)
