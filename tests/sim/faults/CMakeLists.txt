smartobj_test(sim_faults_tests
  SOURCES fault_schedule_test.cpp pose_recovery_test.cpp fault_runs_test.cpp
  LIBS smartobj::sim_scenario smartobj::sim_faults smartobj::sim_cosim smartobj::sim_output)
