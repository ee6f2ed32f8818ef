# Protocol: byte-exact wire formats (HELLO, SLEEP, DESCRIPTOR_REQUEST/FRAGMENT), fragmenter, reassembler.
smartobj_module(core_protocol SOURCES messages.cpp fragmenter.cpp reassembler.cpp PUBLIC_LIBS smartobj::core_common)
