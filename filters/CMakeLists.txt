# Symmetry-based filters (thesis ch. 2.9): pcl_symmetry_filters, a library on top of
# pcl_symmetry: compression (ch. 2.9.3, SymmetryCompressor and the .psym format of
# docs/psym_format.md), reconstruction (ch. 2.9.2) and editing (ch. 2.9.1).
include(GNUInstallDirs)
include(GenerateExportHeader)

# Every filters/src/*.cpp is part of the library (one job per file).
file(GLOB _filters_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(pcl_symmetry_filters SHARED ${_filters_sources})
add_library(pcl_symmetry::filters ALIAS pcl_symmetry_filters)
set_target_properties(pcl_symmetry_filters PROPERTIES
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  CXX_VISIBILITY_PRESET default
  EXPORT_NAME filters)

generate_export_header(pcl_symmetry_filters
  BASE_NAME PCL_SYMMETRY_FILTERS
  EXPORT_FILE_NAME ${CMAKE_CURRENT_BINARY_DIR}/include/pcl_symmetry/filters/exports.h)

target_include_directories(pcl_symmetry_filters PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Boost.CRC (header only) is used in the sources; Boost::headers comes with pcl_symmetry.
target_link_libraries(pcl_symmetry_filters PUBLIC pcl_symmetry::pcl_symmetry)

# liblzma (xz) codes the section payloads of .psym 2.0 (psym_coding.cpp); private: nothing of
# it is in our headers. CMake's FindLibLZMA defines LibLZMA::LibLZMA.
find_package(LibLZMA 5.2)
if(NOT TARGET LibLZMA::LibLZMA)
  message(FATAL_ERROR "liblzma (>= 5.2, headers and library) not found: pcl_symmetry_filters "
                      "needs it for the .psym format. On Debian / Ubuntu: apt-get install "
                      "liblzma-dev (scripts/install_deps.sh installs every dependency).")
endif()
target_link_libraries(pcl_symmetry_filters PRIVATE LibLZMA::LibLZMA)
pcl_symmetry_set_warnings(pcl_symmetry_filters)

install(TARGETS pcl_symmetry_filters EXPORT pcl_symmetryTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/pcl_symmetry DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.h" PATTERN "*.hpp")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/pcl_symmetry/filters/exports.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/pcl_symmetry/filters)
