smartobj_test(core_vision_tests SOURCES cloud_block_test.cpp recognition_test.cpp floor_compass_test.cpp input_check_test.cpp describe_test.cpp LIBS smartobj::core_vision)
