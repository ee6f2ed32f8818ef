# libFuzzer targets, built only with clang (libFuzzer is clang's). Sources under test are compiled into each
# fuzzer so they carry its coverage instrumentation. CI: a separate clang build dir, e.g.
#   CC=clang-14 CXX=clang++-14 cmake -S . -B build/fuzz -G Ninja -DSMARTOBJ_BUILD_BENCH=OFF
#   cmake --build build/fuzz --target protocol_fuzz && ctest --test-dir build/fuzz -L fuzz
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
