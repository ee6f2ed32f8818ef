smartobj_test(sim_generator_tests
  SOURCES generate_scenario_test.cpp building_checks_test.cpp many_seeds_test.cpp
  LIBS smartobj::sim_generator smartobj::sim_scenario smartobj::sim_textures)
