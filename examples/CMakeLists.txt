# Every examples/<module>/example_<class>.cpp builds <build>/examples/example_<class>.
file(GLOB_RECURSE _example_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/example_*.cpp)
foreach(_source ${_example_sources})
  get_filename_component(_name ${_source} NAME_WE)
  add_executable(${_name} ${_source})
  target_link_libraries(${_name} PRIVATE pcl_symmetry::pcl_symmetry)
  pcl_symmetry_set_warnings(${_name})
  set_target_properties(${_name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/examples)
endforeach()

# Examples of the symmetry-based filters (issue #6) link pcl_symmetry_filters as well.
if(TARGET example_symmetry_compressor)
  target_link_libraries(example_symmetry_compressor PRIVATE pcl_symmetry::filters)
endif()
