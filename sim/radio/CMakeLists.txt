# Radio: log-normal shadowing channel with Box2D wall ray casts, IEEE 802.15.4 O-QPSK PHY, CSMA/CA MAC,
# CC2420 RSSI and energy, the shared medium and the nodes implementing core::ports::Radio.
smartobj_module(sim_radio
  SOURCES radio_config.cpp phy.cpp wall_map.cpp channel.cpp radio_events.cpp radio_node.cpp ranging_radio.cpp medium.cpp
  PUBLIC_LIBS smartobj::sim_kernel smartobj::core_ports smartobj::core_ranging
  PRIVATE_LIBS box2d::box2d)
