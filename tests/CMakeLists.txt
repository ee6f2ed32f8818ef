# Tests mirror the source tree.

# Builds the descriptor clouds of every smart object of the scenarios the tests run (office: 8 objects
# x 36 reference views, about 2.5 min on one core when the cache is cold, about 1 s when warm).
add_test(NAME descriptor_cache_warmup
         COMMAND smartobj run scenarios/office.yaml scenarios/mission_small.yaml --duration 0.01
                 --out ${PROJECT_BINARY_DIR}/descriptor-cache-warmup
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(descriptor_cache_warmup PROPERTIES FIXTURES_SETUP descriptor_cache
                     ENVIRONMENT "SMARTOBJ_CACHE_DIR=${PROJECT_BINARY_DIR}/descriptor-cache" TIMEOUT 1200)
add_subdirectory(core/common)
add_subdirectory(core/vision)
add_subdirectory(core/robot)
add_subdirectory(sim/kernel)
add_subdirectory(sim/scenario)
add_subdirectory(sim/generator)
add_subdirectory(sim/textures)
add_subdirectory(sim/camera)
add_subdirectory(core/protocol)
add_subdirectory(sim/world)
add_subdirectory(sim/radio)
add_subdirectory(core/mote)
add_subdirectory(core/io)
add_subdirectory(sim/output)
add_subdirectory(sim/cosim)
add_subdirectory(sim/faults)
add_subdirectory(sim/cli)
add_subdirectory(core/ranging)
add_subdirectory(core/slam)
add_subdirectory(sim/scoring)
add_subdirectory(sim/batch)
add_subdirectory(bench/batch)  # scripts: nothing to build
add_subdirectory(regression)
add_subdirectory(fuzz)
if(SMARTOBJ_BUILD_BENCH)
  add_subdirectory(bench/slam)  # the benchmarks' own helpers
endif()

# The installed package works for a project outside the tree (tests/package/consume_installed.cmake).
add_test(NAME package_consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${PROJECT_BINARY_DIR}/package-consumer "-DGENERATOR=${CMAKE_GENERATOR}"
                 -P ${PROJECT_SOURCE_DIR}/tests/package/consume_installed.cmake)
set_tests_properties(package_consumer PROPERTIES TIMEOUT 600)
