smartobj_test(sim_scenario_tests
  SOURCES malformed_scenarios_test.cpp load_scenario_test.cpp write_scenario_test.cpp schema_doc_test.cpp
          generator_section_test.cpp scenario_family_test.cpp event_selection_test.cpp
          check_wall_shape_test.cpp size_limits_test.cpp unknown_keys_test.cpp check_geometry_test.cpp
          error_messages_test.cpp
  LIBS smartobj::sim_scenario)
