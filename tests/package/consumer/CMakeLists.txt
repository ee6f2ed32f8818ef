# A project outside the tree that uses an installed smartobj the way a user's would: find_package and the
# namespaced targets, nothing else (tests/package/consume_installed.cmake builds and runs it).
cmake_minimum_required(VERSION 3.25)
project(smartobj_consumer LANGUAGES CXX)
# No C++ standard is set here: the targets ask for the one their headers need.

# OFF: the core component only, which must configure and link with OpenCV hidden.
option(CONSUMER_WITH_VISION "Use the vision component too" ON)

if(CONSUMER_WITH_VISION)
  find_package(smartobj 0.1 REQUIRED COMPONENTS core vision)
else()
  find_package(smartobj 0.1 REQUIRED COMPONENTS core)
endif()

# Range-only SLAM alone: linked with Eigen and the core, and nothing of the simulator's or of OpenCV.
add_executable(slam_consumer slam_consumer.cpp)
target_link_libraries(slam_consumer PRIVATE smartobj::core_slam)

if(CONSUMER_WITH_VISION)
  add_executable(vision_consumer vision_consumer.cpp)
  target_link_libraries(vision_consumer PRIVATE smartobj::core_vision)
endif()
