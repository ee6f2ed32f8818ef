# Physics real-time factor over a 10-minute office route (see README.md).
add_executable(bench_world_rtf bench_world_rtf.cpp allocation_counter.cpp)
target_link_libraries(bench_world_rtf PRIVATE smartobj::sim_world smartobj::sim_kernel smartobj_warnings)

# Real-time factor of an exploration-only co-simulation (radio, discovery, SLAM; no camera).
add_executable(bench_exploration_rtf bench_exploration_rtf.cpp)
target_link_libraries(bench_exploration_rtf PRIVATE smartobj::sim_cosim smartobj::sim_scenario smartobj_warnings)
