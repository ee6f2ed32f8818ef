smartobj_test(core_common_tests SOURCES rng_test.cpp time_pose_test.cpp normal_quantile_test.cpp LIBS smartobj::core_common)
