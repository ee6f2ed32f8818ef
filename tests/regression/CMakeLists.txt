# Golden-metric regression suite (see regression_test.cpp and golden.json).
smartobj_test(regression_tests SOURCES regression_test.cpp LIBS smartobj::sim_batch Eigen3::Eigen)
add_dependencies(regression_tests smartobj)
