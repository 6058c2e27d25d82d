# Tests of the symmetry-based filters (issue #6): every test/filters/test_*.cpp is one test
# executable linked with pcl_symmetry_filters.
file(GLOB _filters_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(_source ${_filters_tests})
  get_filename_component(_name ${_source} NAME_WE)
  pcl_symmetry_add_test(${_name} ${_source})
  target_link_libraries(${_name} PRIVATE pcl_symmetry::filters)
  set_tests_properties(${_name} PROPERTIES TIMEOUT 300)
endforeach()
