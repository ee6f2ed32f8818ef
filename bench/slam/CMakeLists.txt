# SLAM benchmarks: Monte Carlo accuracy against the Cramer-Rao bound, and the filters' cost.
add_library(bench_slam_sources STATIC synthetic_source.cpp cosim_source.cpp run_export_source.cpp log_cache.cpp
            parallel_runs.cpp)
target_include_directories(bench_slam_sources PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)  # parallel_runs: seeds on threads
target_link_libraries(bench_slam_sources PUBLIC smartobj::core_slam smartobj::sim_scoring Threads::Threads PRIVATE smartobj::sim_cosim smartobj_warnings)

add_executable(bench_slam_accuracy bench_slam_accuracy.cpp)
target_link_libraries(bench_slam_accuracy PRIVATE bench_slam_sources smartobj::sim_scoring smartobj_warnings)

add_executable(bench_slam_cost bench_slam_cost.cpp)
target_link_libraries(bench_slam_cost PRIVATE smartobj::core_slam benchmark::benchmark smartobj_warnings)
add_executable(bench_far_motes bench_far_motes.cpp)
target_link_libraries(bench_far_motes PRIVATE bench_slam_sources smartobj_warnings)
add_executable(bench_range_sensors bench_range_sensors.cpp)
target_link_libraries(bench_range_sensors PRIVATE bench_slam_sources smartobj_warnings)

# The peer comparison needs Debian's MRPT (apt-get install libmrpt-dev): optional, bench only, never in the suite.
find_package(mrpt-slam QUIET)
if(mrpt-slam_FOUND)
  add_executable(bench_slam_peer bench_slam_peer.cpp mrpt_rbpf.cpp)
  target_link_libraries(bench_slam_peer PRIVATE bench_slam_sources smartobj::sim_scenario mrpt::slam smartobj_warnings)
else()
  message(STATUS "MRPT (mrpt-slam) not found: bench_slam_peer, the MRPT range-only SLAM comparison, is not built "
                 "(apt-get install libmrpt-dev)")
endif()
