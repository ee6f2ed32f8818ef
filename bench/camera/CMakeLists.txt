# Camera frame cost: ms per 640x480 frame, sharp and with 8/16 motion-blur sub-frames.
add_executable(bench_camera bench_camera.cpp)
target_link_libraries(bench_camera PRIVATE smartobj::sim_camera smartobj::sim_textures smartobj_warnings)
