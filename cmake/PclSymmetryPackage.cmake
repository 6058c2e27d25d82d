# Install a CMake package so that a downstream project can write
#   find_package(pcl_symmetry REQUIRED)
#   target_link_libraries(app PRIVATE pcl_symmetry::pcl_symmetry)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(PCL_SYMMETRY_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/pcl_symmetry)
install(EXPORT pcl_symmetryTargets
  NAMESPACE pcl_symmetry::
  DESTINATION ${PCL_SYMMETRY_CMAKE_DIR})
configure_package_config_file(
  ${CMAKE_CURRENT_LIST_DIR}/pcl_symmetryConfig.cmake.in
  ${CMAKE_BINARY_DIR}/pcl_symmetryConfig.cmake
  INSTALL_DESTINATION ${PCL_SYMMETRY_CMAKE_DIR})
write_basic_package_version_file(
  ${CMAKE_BINARY_DIR}/pcl_symmetryConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES
  ${CMAKE_BINARY_DIR}/pcl_symmetryConfig.cmake
  ${CMAKE_BINARY_DIR}/pcl_symmetryConfigVersion.cmake
  DESTINATION ${PCL_SYMMETRY_CMAKE_DIR})
