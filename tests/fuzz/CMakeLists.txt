# libFuzzer targets, built only with clang (libFuzzer is clang's). Sources under test are compiled into each
# fuzzer so they carry its coverage instrumentation. CI: a separate clang build dir (`bash .ci/setup.sh fuzz`):
#   CC=clang-14 CXX=clang++-14 cmake -S . -B build/fuzz -G Ninja -DSMARTOBJ_BUILD_BENCH=OFF
#   cmake --build build/fuzz --target fuzzers && ctest --test-dir build/fuzz -L fuzz
# Long runs: bench/fuzz/run.sh.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  return()
endif()

set(SMARTOBJ_FUZZ_RUNS 20000 CACHE STRING "Iterations each fuzzer runs under ctest")
set(SMARTOBJ_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)

add_executable(protocol_fuzz protocol_fuzz.cpp
  ${PROJECT_SOURCE_DIR}/core/protocol/messages.cpp
  ${PROJECT_SOURCE_DIR}/core/protocol/fragmenter.cpp
  ${PROJECT_SOURCE_DIR}/core/protocol/reassembler.cpp
  ${PROJECT_SOURCE_DIR}/core/mote/mote_config.cpp
  ${PROJECT_SOURCE_DIR}/core/mote/mote_firmware.cpp
  ${PROJECT_SOURCE_DIR}/core/robot/discovery.cpp
  ${PROJECT_SOURCE_DIR}/core/common/rng.cpp)
target_include_directories(protocol_fuzz PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(protocol_fuzz PRIVATE ${SMARTOBJ_FUZZ_FLAGS} -g -O1)
target_link_options(protocol_fuzz PRIVATE ${SMARTOBJ_FUZZ_FLAGS})
target_link_libraries(protocol_fuzz PRIVATE smartobj_warnings)
# A short, fixed, seeded run: deterministic, a few seconds.
add_test(NAME protocol_fuzz_smoke
         COMMAND protocol_fuzz -runs=${SMARTOBJ_FUZZ_RUNS} -seed=1 -max_len=1024
                 -dict=${CMAKE_CURRENT_SOURCE_DIR}/protocol.dict)
set_tests_properties(protocol_fuzz_smoke PROPERTIES LABELS fuzz TIMEOUT 300)

# The contents of a mote's descriptor blocks (valid header and CRC when the input asks), decoded into a
# cloud and recognised against a frame made from it: vision sources instrumented, OpenCV linked as is.
# (core_vision's own list, so a file added to the module is compiled here too.)
get_target_property(vision_dir core_vision SOURCE_DIR)
get_target_property(vision_sources core_vision SOURCES)
list(TRANSFORM vision_sources PREPEND ${vision_dir}/)
add_executable(cloud_fuzz cloud_fuzz.cpp ${vision_sources})
target_include_directories(cloud_fuzz PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(cloud_fuzz PRIVATE ${SMARTOBJ_FUZZ_FLAGS} -g -O1)
target_link_options(cloud_fuzz PRIVATE ${SMARTOBJ_FUZZ_FLAGS})
target_link_libraries(cloud_fuzz PRIVATE smartobj_warnings opencv_core opencv_imgproc opencv_features2d opencv_flann
                                         opencv_calib3d Eigen3::Eigen)
# -len_control=0: full-size inputs from the start; grown from short ones, a smoke run would hardly reach one
# valid 149-byte block, let alone a cloud worth recognising (with it, 123 of the 354 inputs a 300 000-input
# run kept end in a recognition).
add_test(NAME cloud_fuzz_smoke COMMAND cloud_fuzz -runs=${SMARTOBJ_FUZZ_RUNS} -seed=1 -max_len=4096 -len_control=0)
set_tests_properties(cloud_fuzz_smoke PROPERTIES LABELS fuzz TIMEOUT 300)

# The sources of module targets, as absolute paths, so a fuzzer compiles them with its instrumentation.
function(smartobj_fuzz_sources out)
  set(all)
  foreach(target ${ARGN})
    get_target_property(dir ${target} SOURCE_DIR)
    get_target_property(sources ${target} SOURCES)
    foreach(s ${sources})
      list(APPEND all ${dir}/${s})
    endforeach()
  endforeach()
  set(${out} ${all} PARENT_SCOPE)
endfunction()

# smartobj_fuzzer(<name> SOURCES ... LIBS ...): the fuzz flags, the project's warnings and includes.
function(smartobj_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_features(${name} PRIVATE cxx_std_20)
  target_compile_options(${name} PRIVATE ${SMARTOBJ_FUZZ_FLAGS} -g -O1)
  target_link_options(${name} PRIVATE ${SMARTOBJ_FUZZ_FLAGS})
  target_link_libraries(${name} PRIVATE smartobj_warnings ${ARG_LIBS})
endfunction()

# The readers of the files a user hands the program. Their seeds are the repository's own files: the scenarios
# and the test scenarios (valid and malformed), the replay logs of the tests, and cut-down clouds of the
# descriptor cache (corpus/).
set(scenario_seeds ${PROJECT_SOURCE_DIR}/scenarios ${PROJECT_SOURCE_DIR}/tests/sim/scenario/valid
                   ${PROJECT_SOURCE_DIR}/tests/sim/scenario/malformed)
set(replay_seeds ${PROJECT_SOURCE_DIR}/tests/core/slam/data ${CMAKE_CURRENT_SOURCE_DIR}/corpus/replay)
set(block_file_seeds ${CMAKE_CURRENT_SOURCE_DIR}/corpus/block_file)

# A scenario file: the loader's sources instrumented, the modules whose settings it reads linked as they are.
smartobj_fuzz_sources(scenario_sources sim_scenario sim_generator)
smartobj_fuzzer(scenario_fuzz SOURCES scenario_fuzz.cpp ${scenario_sources}
                LIBS smartobj::sim_radio smartobj::core_slam smartobj::sim_camera smartobj::core_vision
                     smartobj::sim_textures smartobj::core_common yaml-cpp)
# Named as if it sat in scenarios/faults/, so the seeds' `base: ../office.yaml` resolves.
target_compile_definitions(scenario_fuzz PRIVATE SMARTOBJ_FUZZ_SCENARIO_FILE="${PROJECT_SOURCE_DIR}/scenarios/faults/fuzz.yaml")
# A replay log: the whole SLAM module instrumented (the reader, the meta, the assumptions it infers).
smartobj_fuzz_sources(replay_sources core_slam)
smartobj_fuzzer(replay_fuzz SOURCES replay_fuzz.cpp ${replay_sources}
                LIBS smartobj::core_ranging smartobj::core_ports smartobj::core_common Eigen3::Eigen)
# A descriptor cache file: the block file reader and the block decoder behind its checks.
smartobj_fuzzer(block_file_fuzz SOURCES block_file_fuzz.cpp ${PROJECT_SOURCE_DIR}/sim/cosim/block_file.cpp ${vision_sources}
                LIBS opencv_core opencv_imgproc opencv_features2d opencv_flann opencv_calib3d Eigen3::Eigen)

# Seeded, fixed-count runs from the seeds. New inputs go to a scratch folder in the build tree (libFuzzer writes
# into the first folder it is given), never into the sources.
foreach(f scenario replay block_file)
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/new-${f})
  add_test(NAME ${f}_fuzz_smoke
           COMMAND ${f}_fuzz -runs=${SMARTOBJ_FUZZ_RUNS} -seed=1 -max_len=16384 -timeout=30
                   -dict=${CMAKE_CURRENT_SOURCE_DIR}/${f}.dict
                   ${CMAKE_CURRENT_BINARY_DIR}/new-${f} ${${f}_seeds})
  set_tests_properties(${f}_fuzz_smoke PROPERTIES LABELS fuzz TIMEOUT 300)
endforeach()

add_custom_target(fuzzers DEPENDS protocol_fuzz cloud_fuzz scenario_fuzz replay_fuzz block_file_fuzz)
