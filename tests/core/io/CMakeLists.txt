smartobj_test(core_io_tests SOURCES run_directory_test.cpp trajectory_metrics_test.cpp LIBS smartobj::core_io)
