smartobj_test(sim_cli_tests SOURCES cli_test.cpp generate_cli_test.cpp scenario_family_run_test.cpp validate_cli_test.cpp
              LIBS nlohmann_json::nlohmann_json)
# The tests run the program itself.
add_dependencies(sim_cli_tests smartobj)
