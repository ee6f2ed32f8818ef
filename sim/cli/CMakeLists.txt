# The smartobj command-line program.
add_executable(smartobj main.cpp cmd_run.cpp cmd_validate.cpp cmd_render.cpp cmd_replay.cpp cmd_cloud.cpp cmd_schema.cpp cmd_generate.cpp scenario_loading.cpp option_checks.cpp cmd_mc.cpp cmd_merge.cpp)
# The commit the program was configured from, for --version and the resolved scenario's header; empty outside a
# git checkout or without git. Read at configure time: re-run cmake after committing to refresh it.
find_package(Git QUIET)
set(SMARTOBJ_GIT_COMMIT "")
if(GIT_FOUND)
  execute_process(COMMAND "${GIT_EXECUTABLE}" rev-parse --short HEAD
                  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
                  RESULT_VARIABLE smartobj_git_result
                  OUTPUT_VARIABLE smartobj_git_commit
                  OUTPUT_STRIP_TRAILING_WHITESPACE
                  ERROR_QUIET)
  if(smartobj_git_result EQUAL 0)
    set(SMARTOBJ_GIT_COMMIT "${smartobj_git_commit}")
  endif()
endif()
target_compile_definitions(smartobj PRIVATE SMARTOBJ_VERSION="${PROJECT_VERSION}" SMARTOBJ_GIT_COMMIT="${SMARTOBJ_GIT_COMMIT}")
target_link_libraries(smartobj PRIVATE smartobj::sim_cosim smartobj::sim_batch_run smartobj::sim_textures smartobj::core_vision CLI11::CLI11 smartobj_warnings)
set_target_properties(smartobj PROPERTIES UNITY_BUILD ${SMARTOBJ_UNITY_BUILD})
