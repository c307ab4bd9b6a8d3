# Installs the library with a CMake package: find_package(rigidbatch) + rigidbatch::rigidbatch.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(TARGETS rigidbatch EXPORT rigidbatchTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/rigidbatch DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT rigidbatchTargets NAMESPACE rigidbatch::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rigidbatch)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/rigidbatchConfig.cmake.in
  ${PROJECT_BINARY_DIR}/rigidbatchConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rigidbatch)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/rigidbatchConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/rigidbatchConfig.cmake ${PROJECT_BINARY_DIR}/rigidbatchConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rigidbatch)
