# Every apps/<name>.cpp builds <build>/bin/pcl_symmetry_<name>: a thin shell over the library.
add_library(pcl_symmetry_app_common STATIC common/app_main.cpp common/symmetry_input.cpp
  common/file_frame_blob.cpp common/output_staging.cpp)
target_include_directories(pcl_symmetry_app_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pcl_symmetry_app_common PUBLIC pcl_symmetry::pcl_symmetry CLI11::CLI11)
pcl_symmetry_set_warnings(pcl_symmetry_app_common)

file(GLOB _app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(_source ${_app_sources})
  get_filename_component(_name ${_source} NAME_WE)
  pcl_symmetry_add_app(${_name} ${_source})
endforeach()

# The viewer renders with PCLVisualizer; without PCL's visualization component (see
# cmake/PclSymmetryDependencies.cmake) it is left out of the build.
if(TARGET pcl_symmetry_viewer)
  if(TARGET pcl_visualization)
    target_link_libraries(pcl_symmetry_viewer PRIVATE pcl_visualization)
  else()
    set_target_properties(pcl_symmetry_viewer PROPERTIES EXCLUDE_FROM_ALL TRUE)
  endif()
endif()

# The apps of the symmetry-based filters (issue #6) link pcl_symmetry_filters.
foreach(_app pcl_symmetry_compress pcl_symmetry_decompress pcl_symmetry_reconstruct)
  if(TARGET ${_app})
    target_link_libraries(${_app} PRIVATE pcl_symmetry::filters)
  endif()
endforeach()

# The viewer's parts (apps/viewer/: the scene's layers, the camera, the overlays, the
# session of picking and painting, the script commands) and the filters it paints with.
if(TARGET pcl_symmetry_viewer AND TARGET pcl_visualization)
  file(GLOB _viewer_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/viewer/*.cpp)
  target_sources(pcl_symmetry_viewer PRIVATE ${_viewer_sources})
  target_link_libraries(pcl_symmetry_viewer PRIVATE pcl_symmetry::filters)
endif()
