# Shared build conventions: warnings, include root, and helpers that give every module
# the same shape (one folder, one target, one namespaced alias).
include(GNUInstallDirs)
# Where installed headers go; "core/..." below it, as in the source tree.
set(SMARTOBJ_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/smartobj)

add_library(smartobj_warnings INTERFACE)
target_compile_options(smartobj_warnings INTERFACE -Wall -Wextra -Wpedantic
                       $<$<BOOL:${SMARTOBJ_WERROR}>:-Werror>
                       # gcc 12 reports false -Wrestrict errors inside std::string's operator+ at -O2/-O3
                       # (GCC bug 105651); the warning is noise there, so it is off for gcc 12 only.
                       $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict>
                       # In a unity build every .cpp is #included, so gcc takes a class a .cpp defines with an
                       # anonymous-namespace member for one defined in a header and warns; it is not one.
                       $<$<AND:$<CXX_COMPILER_ID:GNU>,$<BOOL:${SMARTOBJ_UNITY_BUILD}>>:-Wno-subobject-linkage>)

# smartobj_module(<name> SOURCES ... [PUBLIC_LIBS ...] [PRIVATE_LIBS ...])
# Creates library target <name> with alias smartobj::<name>; sources are listed explicitly.
# Headers are included as "core/slam/ekf_slam.hpp": from the project root in the build tree, from
# <prefix>/include/smartobj once installed (cmake/SmartobjInstall.cmake). The warning flags are the
# build's own, so they are not part of what an installed target passes on.
function(smartobj_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  add_library(smartobj::${name} ALIAS ${name})
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                            $<INSTALL_INTERFACE:${SMARTOBJ_INSTALL_INCLUDEDIR}>)
  # The headers use C++20 (concepts, <span>): a project that links a module compiles as C++20 too.
  target_compile_features(${name} PUBLIC cxx_std_20)
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC_LIBS}
                        PRIVATE $<BUILD_INTERFACE:smartobj_warnings> ${ARG_PRIVATE_LIBS})
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON UNITY_BUILD ${SMARTOBJ_UNITY_BUILD})
endfunction()

# smartobj_test(<name> SOURCES ... LIBS ...): one GoogleTest executable, tests discovered by ctest.
# Tests run from the project root so they can read tests/data files by relative path.
function(smartobj_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES} ${PROJECT_SOURCE_DIR}/tests/support/test_environment.cpp)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main GTest::gmock smartobj_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})  # for tests/support, whatever the test links
  # Every test shares one descriptor cache in the build folder (tests/support/test_environment.cpp), filled
  # once by descriptor_cache_warmup (tests/CMakeLists.txt) before anything that may run a mission: a cold
  # cache costs minutes per scenario.
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "SMARTOBJ_BUILD_DIR=${PROJECT_BINARY_DIR}"
                                  FIXTURES_REQUIRED descriptor_cache)
endfunction()
