# Scenario files: YAML -> validated, typed Scenario (errors name file:line:column).
smartobj_module(sim_scenario
  SOURCES map_reader.cpp node_origins.cpp field_yaml.cpp event_selection.cpp parse_helpers.cpp parse_world.cpp parse_objects.cpp
          parse_robot.cpp parse_run.cpp parse_radio.cpp parse_slam.cpp sigma_table_file.cpp parse_camera.cpp parse_mission.cpp parse_faults.cpp fault_schedule.cpp check_faults.cpp check_wall_shape.cpp
          check_consistency.cpp footprint.cpp check_geometry.cpp load_scenario.cpp yaml_document.cpp
          expand_generator.cpp expand_base.cpp
          write_scenario.cpp schema_doc.cpp
  PUBLIC_LIBS smartobj::core_common smartobj::sim_radio smartobj::core_slam smartobj::sim_camera smartobj::core_vision smartobj::sim_generator yaml-cpp)
