smartobj_test(sim_batch_tests SOURCES stats_test.cpp mean_interval_test.cpp variant_test.cpp summary_test.cpp
                                  python_interpreter_test.cpp plot_script_test.cpp merge_test.cpp LIBS smartobj::sim_batch Eigen3::Eigen)
# These drive the program itself (mc re-launches its own binary as workers).
smartobj_test(sim_batch_cli_tests SOURCES mc_cli_test.cpp LIBS)
add_dependencies(sim_batch_cli_tests smartobj)
