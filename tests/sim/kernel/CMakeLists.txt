smartobj_test(sim_kernel_tests
  SOURCES simulator_test.cpp ladder_queue_test.cpp simulator_differential_test.cpp cost_meter_test.cpp
  LIBS smartobj::sim_kernel)
