# The smartobj command-line program.
add_executable(smartobj main.cpp cmd_run.cpp cmd_validate.cpp cmd_render.cpp cmd_replay.cpp cmd_cloud.cpp cmd_schema.cpp scenario_loading.cpp cmd_mc.cpp cmd_merge.cpp)
target_compile_definitions(smartobj PRIVATE SMARTOBJ_VERSION="${PROJECT_VERSION}")
target_link_libraries(smartobj PRIVATE smartobj::sim_cosim smartobj::sim_batch_run smartobj::sim_textures smartobj::core_vision CLI11::CLI11 smartobj_warnings)
