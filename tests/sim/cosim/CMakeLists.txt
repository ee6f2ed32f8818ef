smartobj_test(sim_cosim_tests SOURCES co_simulation_test.cpp descriptor_store_test.cpp mission_run_test.cpp object_scoring_test.cpp LIBS smartobj::sim_cosim)
