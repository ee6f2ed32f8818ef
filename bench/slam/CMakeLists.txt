# SLAM benchmarks: Monte Carlo accuracy against the Cramer-Rao bound, and the filters' cost.
add_library(bench_slam_sources STATIC synthetic_source.cpp cosim_source.cpp log_cache.cpp parallel_runs.cpp)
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
