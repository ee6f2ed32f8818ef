smartobj_test(core_ranging_tests SOURCES path_loss_test.cpp calibration_table_test.cpp LIBS smartobj::core_ranging)
