# Ports: the interfaces through which the core reaches the world (DESIGN.md). Shared by the robot's
# software and the motes' firmware, so they live beside both rather than inside core/robot.
add_library(core_ports INTERFACE)
add_library(smartobj::core_ports ALIAS core_ports)
target_include_directories(core_ports INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(core_ports INTERFACE smartobj::core_common opencv_core)
