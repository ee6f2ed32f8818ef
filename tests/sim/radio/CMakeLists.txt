smartobj_test(sim_radio_tests SOURCES phy_test.cpp channel_test.cpp medium_test.cpp LIBS smartobj::sim_radio)
