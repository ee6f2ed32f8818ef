smartobj_test(core_common_tests SOURCES rng_test.cpp time_pose_test.cpp normal_quantile_test.cpp did_you_mean_test.cpp config_text_test.cpp utf8_test.cpp LIBS smartobj::core_common)
