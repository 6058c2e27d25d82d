# The library: one shared target, pcl_symmetry::pcl_symmetry. Each module adds its sources
# from src/<module>/CMakeLists.txt; the modules follow the pipeline:
#   common -> io -> features -> graph -> matching -> segmentation -> detection (the whole
#   pipeline), plus generation and evaluation.
include(GNUInstallDirs)
include(GenerateExportHeader)

add_library(pcl_symmetry SHARED)
add_library(pcl_symmetry::pcl_symmetry ALIAS pcl_symmetry)
set_target_properties(pcl_symmetry PROPERTIES
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  CXX_VISIBILITY_PRESET default)

generate_export_header(pcl_symmetry
  BASE_NAME PCL_SYMMETRY
  EXPORT_FILE_NAME ${CMAKE_CURRENT_BINARY_DIR}/include/pcl_symmetry/exports.h)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/include/pcl_symmetry/version.h.in
  ${CMAKE_CURRENT_BINARY_DIR}/include/pcl_symmetry/version.h @ONLY)

target_include_directories(pcl_symmetry PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# PCL's config exports its include directories as a variable; they are public because our
# headers include PCL's.
target_include_directories(pcl_symmetry SYSTEM PUBLIC ${PCL_INCLUDE_DIRS})
target_link_libraries(pcl_symmetry
  PUBLIC pcl_common pcl_io pcl_kdtree pcl_search pcl_features pcl_keypoints pcl_filters
    pcl_registration FLANN::FLANN Eigen3::Eigen Boost::headers OpenMP::OpenMP_CXX
  PRIVATE nlohmann_json::nlohmann_json nanoflann::nanoflann)
pcl_symmetry_set_warnings(pcl_symmetry)

add_subdirectory(src/common)
add_subdirectory(src/io)
add_subdirectory(src/features)
add_subdirectory(src/graph)
add_subdirectory(src/matching)
add_subdirectory(src/segmentation)
add_subdirectory(src/detection)
add_subdirectory(src/generation)
add_subdirectory(src/evaluation)
add_subdirectory(src/mesh)
add_subdirectory(src/image)

install(TARGETS pcl_symmetry EXPORT pcl_symmetryTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/pcl_symmetry DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.h" PATTERN "*.hpp")
install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/include/pcl_symmetry/exports.h
  ${CMAKE_CURRENT_BINARY_DIR}/include/pcl_symmetry/version.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/pcl_symmetry)
