# The building generator: seeded scenario files of walled rooms, furniture and objects (smartobj generate and
# the scenario's generator: section).
smartobj_module(sim_generator
  SOURCES floor_partition.cpp place_furniture.cpp place_objects.cpp building_checks.cpp emit_scenario.cpp
          generate_scenario.cpp
  PUBLIC_LIBS smartobj::core_common)
