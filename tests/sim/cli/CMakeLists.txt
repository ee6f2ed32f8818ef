smartobj_test(sim_cli_tests SOURCES cli_test.cpp generate_cli_test.cpp scenario_family_run_test.cpp validate_cli_test.cpp
                            run_headline_test.cpp ${PROJECT_SOURCE_DIR}/sim/cli/run_headline.cpp
              LIBS nlohmann_json::nlohmann_json smartobj::sim_output)
# The tests run the program itself.
add_dependencies(sim_cli_tests smartobj)
