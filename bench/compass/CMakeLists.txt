# bench_floor_compass: the floor compass's accuracy and cost on frames rendered from a scenario (README.md).
add_executable(bench_floor_compass bench_floor_compass.cpp)
target_link_libraries(bench_floor_compass PRIVATE smartobj::core_vision smartobj::sim_cosim smartobj::sim_scenario
                      smartobj::sim_camera CLI11::CLI11 smartobj_warnings)
