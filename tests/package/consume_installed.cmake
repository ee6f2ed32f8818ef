# Installs the build into a fresh prefix and builds tests/package/consumer against it, as another project
# would: first with the core component alone and OpenCV hidden (range-only SLAM needs Eigen only), then
# with vision. Each consumer program is run, and the SLAM one must not load a library of the simulator's
# (Box2D, OSMesa, yaml-cpp) or OpenCV.
# cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -DGENERATOR=... -P consume_installed.cmake
foreach(var BUILD_DIR SOURCE_DIR WORK_DIR GENERATOR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "consume_installed.cmake: -D${var}=... is required")
  endif()
endforeach()

function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "${what} failed (${result}):\n${out}\n${err}")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
run_step("cmake --install" ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}")

foreach(flavour core vision)
  set(build "${WORK_DIR}/consumer-${flavour}")
  if(flavour STREQUAL "core")
    set(options -DCONSUMER_WITH_VISION=OFF -DCMAKE_DISABLE_FIND_PACKAGE_OpenCV=ON)
  else()
    set(options -DCONSUMER_WITH_VISION=ON)
  endif()
  run_step("configuring the ${flavour} consumer" ${CMAKE_COMMAND} -S "${SOURCE_DIR}/tests/package/consumer"
           -B "${build}" -G "${GENERATOR}" -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${prefix}" ${options})
  run_step("building the ${flavour} consumer" ${CMAKE_COMMAND} --build "${build}")
  run_step("running slam_consumer (${flavour})" "${build}/slam_consumer")
  message(STATUS "${flavour}: ${step_output}")
  if(flavour STREQUAL "vision")
    run_step("running vision_consumer" "${build}/vision_consumer")
    message(STATUS "vision: ${step_output}")
  endif()
endforeach()

run_step("ldd slam_consumer" ldd "${WORK_DIR}/consumer-core/slam_consumer")
foreach(library box2d OSMesa yaml-cpp opencv)
  string(FIND "${step_output}" "lib${library}" found)
  if(NOT found EQUAL -1)
    message(FATAL_ERROR "slam_consumer loads lib${library}, which core_slam must not need:\n${step_output}")
  endif()
endforeach()
