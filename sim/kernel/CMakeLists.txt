# Discrete-event kernel: integer time, the event queue, periodic tasks, named random streams.
smartobj_module(sim_kernel SOURCES cost_meter.cpp ladder_queue.cpp simulator.cpp PUBLIC_LIBS smartobj::core_common smartobj::core_ports)
