smartobj_test(sim_camera_tests SOURCES projection_test.cpp motion_blur_test.cpp sensor_test.cpp views_and_output_test.cpp glass_wall_test.cpp
  frame_output_test.cpp LIBS smartobj::sim_camera opencv_imgproc)
