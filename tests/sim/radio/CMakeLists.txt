smartobj_test(sim_radio_tests SOURCES phy_test.cpp channel_test.cpp medium_test.cpp discovery_exchange_test.cpp ranging_radio_test.cpp
  LIBS smartobj::sim_radio smartobj::core_mote smartobj::core_robot)
