# Ports: the interfaces through which the core reaches the world (DESIGN.md). Shared by the robot's
# software and the motes' firmware, so they live beside both rather than inside core/robot.
add_library(core_ports INTERFACE)
add_library(smartobj::core_ports ALIAS core_ports)
# No OpenCV here, so range-only SLAM builds with Eigen alone: camera.hpp's users (core_vision, the
# simulated camera) link OpenCV's core themselves.
target_include_directories(core_ports INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                                $<INSTALL_INTERFACE:${SMARTOBJ_INSTALL_INCLUDEDIR}>)
target_link_libraries(core_ports INTERFACE smartobj::core_common)
target_compile_features(core_ports INTERFACE cxx_std_20)
