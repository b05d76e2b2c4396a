include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
# The public headers only: a module's detail/ folder holds its internals (docs/architecture.md).
install(DIRECTORY src/tensegrone DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.hpp" PATTERN "detail" EXCLUDE)
install(TARGETS ${TENSEGRONE_MODULES} tensegrone EXPORT tensegroneTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS tensegrone_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT tensegroneTargets NAMESPACE tensegrone:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tensegrone)
configure_package_config_file(cmake/tensegroneConfig.cmake.in
  ${CMAKE_BINARY_DIR}/tensegroneConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tensegrone)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/tensegroneConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES cmake/mujoco.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tensegrone RENAME tensegroneMujoco.cmake)
install(FILES ${CMAKE_BINARY_DIR}/tensegroneConfig.cmake ${CMAKE_BINARY_DIR}/tensegroneConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tensegrone)
