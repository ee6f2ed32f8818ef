smartobj_test(sim_scenario_tests
  SOURCES malformed_scenarios_test.cpp load_scenario_test.cpp did_you_mean_test.cpp write_scenario_test.cpp
  LIBS smartobj::sim_scenario)
