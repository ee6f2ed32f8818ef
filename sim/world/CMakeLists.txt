# Box2D world: static geometry from the scenario, the differential-drive robot, encoders, pose history.
# Box2D stays private: the public headers speak in core::common types only.
smartobj_module(sim_world SOURCES static_geometry.cpp pose_history.cpp wheel_encoders.cpp world.cpp
                PUBLIC_LIBS smartobj::sim_scenario smartobj::core_common smartobj::core_ports PRIVATE_LIBS box2d::box2d)
