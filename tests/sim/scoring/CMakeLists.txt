smartobj_test(sim_scoring_tests SOURCES crlb_test.cpp slam_crlb_test.cpp consistency_test.cpp LIBS smartobj::sim_scoring)
