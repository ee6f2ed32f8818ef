# What `cmake --install` puts in place: the program, the core libraries with their headers, and a package
# configuration so another CMake project can `find_package(smartobj)` and link `smartobj::core_slam`.
# The core is exported in two sets so that a user of range-only SLAM needs Eigen only:
#   smartobjCoreTargets    core_common core_io core_ports core_protocol core_ranging core_slam core_mote (Eigen)
#   smartobjVisionTargets  core_vision core_robot (OpenCV too), loaded when OpenCV is found or asked for.
include(CMakePackageConfigHelpers)

set(SMARTOBJ_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/smartobj)

install(TARGETS smartobj RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

install(TARGETS core_common core_io core_ports core_protocol core_ranging core_slam core_mote
        EXPORT smartobjCoreTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS core_vision core_robot
        EXPORT smartobjVisionTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT smartobjCoreTargets NAMESPACE smartobj:: DESTINATION ${SMARTOBJ_INSTALL_CMAKEDIR})
install(EXPORT smartobjVisionTargets NAMESPACE smartobj:: DESTINATION ${SMARTOBJ_INSTALL_CMAKEDIR})

install(DIRECTORY ${PROJECT_SOURCE_DIR}/core/ DESTINATION ${SMARTOBJ_INSTALL_INCLUDEDIR}/core
        FILES_MATCHING PATTERN "*.hpp")

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/smartobjConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/smartobjConfig.cmake
                              INSTALL_DESTINATION ${SMARTOBJ_INSTALL_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/smartobjConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/smartobjConfig.cmake ${PROJECT_BINARY_DIR}/smartobjConfigVersion.cmake
        DESTINATION ${SMARTOBJ_INSTALL_CMAKEDIR})

# The scenario family and the licence, so an installed program has buildings to run.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios/ DESTINATION ${CMAKE_INSTALL_DATADIR}/smartobj/scenarios)
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE ${PROJECT_SOURCE_DIR}/CITATION.cff
        DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/smartobj)
