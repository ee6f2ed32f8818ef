# The smart object's firmware: HELLO replies, SLEEP, descriptor streaming, TMote Sky memory budget.
smartobj_module(core_mote SOURCES mote_config.cpp mote_firmware.cpp
  PUBLIC_LIBS smartobj::core_ports smartobj::core_protocol)
