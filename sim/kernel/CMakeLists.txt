# Discrete-event kernel: integer time, the event queue, periodic tasks, named random streams.
smartobj_module(sim_kernel SOURCES simulator.cpp PUBLIC_LIBS smartobj::core_common)
