cmake_minimum_required(VERSION 3.25)
project(smartobj VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Discrete-event co-simulator for smart-object discovery, localisation and recognition")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SMARTOBJ_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(SMARTOBJ_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SMARTOBJ_BUILD_BENCH "Build the benchmarks in bench/" ON)
# Each library's sources compiled in batches of 8 (CMake's unity build): the heavy headers (OpenCV, Eigen, JSON,
# the scenario) are parsed once a batch instead of once a file, which halves the build's CPU time. Tests and
# benchmarks are compiled file by file either way. Turn it off for quicker rebuilds of a single edited file.
option(SMARTOBJ_UNITY_BUILD "Compile the libraries and the program in batches (unity build)" ON)

# Every dependency is a Debian 12 package found by find_package; none is vendored.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4.6 REQUIRED COMPONENTS core imgproc imgcodecs features2d flann calib3d videoio)
find_package(box2d 2.4 REQUIRED)
find_package(yaml-cpp 0.7 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMesa REQUIRED IMPORTED_TARGET osmesa)

include(cmake/SmartobjTargets.cmake)

add_subdirectory(core)
add_subdirectory(sim)
include(cmake/SmartobjInstall.cmake)

if(SMARTOBJ_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(SMARTOBJ_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
