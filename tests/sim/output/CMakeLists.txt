smartobj_test(sim_output_tests SOURCES run_directory_test.cpp LIBS smartobj::sim_output)
