smartobj_test(sim_kernel_tests SOURCES simulator_test.cpp LIBS smartobj::sim_kernel)
