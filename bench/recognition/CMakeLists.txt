# bench_recognition: MoBIF vs OpenCV baselines on synthetic frames (see README.md for commands/figures).
add_executable(bench_recognition bench_recognition.cpp synthetic_source.cpp rendered_source.cpp photo_source.cpp)
target_link_libraries(bench_recognition PRIVATE smartobj::core_vision smartobj::sim_camera smartobj::sim_textures opencv_imgcodecs CLI11::CLI11
                      smartobj_warnings)

# bench_office_views: recognition on mission-like views of scenarios/office.yaml with the mission's clouds.
add_executable(bench_office_views bench_office_views.cpp office_views_source.cpp)
target_link_libraries(bench_office_views PRIVATE smartobj::core_vision smartobj::core_robot smartobj::sim_cosim smartobj::sim_scenario
                      smartobj::sim_camera opencv_imgcodecs CLI11::CLI11 smartobj_warnings)
