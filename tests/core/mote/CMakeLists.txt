smartobj_test(core_mote_tests SOURCES mote_firmware_test.cpp LIBS smartobj::core_mote)
