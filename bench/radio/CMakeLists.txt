# Radio benchmarks: calibration walk, descriptor transfer, channel-model throughput.
add_executable(bench_radio_calibration bench_radio_calibration.cpp)
target_link_libraries(bench_radio_calibration PRIVATE smartobj::sim_radio CLI11::CLI11 smartobj_warnings)
add_executable(bench_radio_transfer bench_radio_transfer.cpp)
target_link_libraries(bench_radio_transfer PRIVATE smartobj::sim_radio smartobj::core_mote smartobj::core_robot
                      CLI11::CLI11 smartobj_warnings)
add_executable(bench_radio_channel bench_radio_channel.cpp)
target_link_libraries(bench_radio_channel PRIVATE smartobj::sim_radio benchmark::benchmark smartobj_warnings)
