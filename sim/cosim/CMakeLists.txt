# Co-simulation: implements every port on the simulator and wires the core to the world.
smartobj_module(sim_cosim
  SOURCES co_simulation.cpp
  PUBLIC_LIBS smartobj::sim_output smartobj::sim_world smartobj::sim_kernel smartobj::core_robot)
