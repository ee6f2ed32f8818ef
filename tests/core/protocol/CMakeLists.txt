smartobj_test(core_protocol_tests SOURCES messages_test.cpp reassembler_test.cpp LIBS smartobj::core_protocol)
