# libFuzzer targets, built only with clang (libFuzzer is clang's). Sources under test are compiled into each
# fuzzer so they carry its coverage instrumentation. CI: a separate clang build dir, e.g.
#   CC=clang-14 CXX=clang++-14 cmake -S . -B build/fuzz -G Ninja -DSMARTOBJ_BUILD_BENCH=OFF
#   cmake --build build/fuzz --target protocol_fuzz cloud_fuzz && ctest --test-dir build/fuzz -L fuzz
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
set(SMARTOBJ_VISION_DIR ${PROJECT_SOURCE_DIR}/core/vision)
add_executable(cloud_fuzz cloud_fuzz.cpp
  ${SMARTOBJ_VISION_DIR}/input_check.cpp
  ${SMARTOBJ_VISION_DIR}/opencv_extractors.cpp
  ${SMARTOBJ_VISION_DIR}/blur_psf.cpp
  ${SMARTOBJ_VISION_DIR}/mobif.cpp
  ${SMARTOBJ_VISION_DIR}/descriptor_cloud.cpp
  ${SMARTOBJ_VISION_DIR}/cloud_block.cpp
  ${SMARTOBJ_VISION_DIR}/matcher.cpp
  ${SMARTOBJ_VISION_DIR}/geometric_check.cpp
  ${SMARTOBJ_VISION_DIR}/recogniser.cpp)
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
