# Event-kernel throughput: schedule + dispatch with 10^3 and 10^6 pending events.
add_executable(bench_kernel bench_kernel.cpp)
target_link_libraries(bench_kernel PRIVATE smartobj::sim_kernel smartobj::core_common benchmark::benchmark smartobj_warnings)
