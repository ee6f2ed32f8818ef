# Physics real-time factor over a 10-minute office route (see README.md).
add_executable(bench_world_rtf bench_world_rtf.cpp allocation_counter.cpp)
target_link_libraries(bench_world_rtf PRIVATE smartobj::sim_world smartobj::sim_kernel smartobj_warnings)
