# 1. Every installed public header (of pcl_symmetry and of pcl_symmetry_filters) compiles on
#    its own (include what you use): one generated translation unit per header, built with
#    the rest of the project.
file(GLOB_RECURSE _public_headers RELATIVE ${PROJECT_SOURCE_DIR}/pcl_symmetry/include
  CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/pcl_symmetry/include/pcl_symmetry/*.h)
set(_header_units)
foreach(_header ${_public_headers})
  string(MAKE_C_IDENTIFIER ${_header} _unit)
  set(_unit_file ${CMAKE_CURRENT_BINARY_DIR}/header_check/${_unit}.cpp)
  file(CONFIGURE OUTPUT ${_unit_file} CONTENT "#include <${_header}>\n")
  list(APPEND _header_units ${_unit_file})
endforeach()
file(GLOB_RECURSE _filters_headers RELATIVE ${PROJECT_SOURCE_DIR}/filters/include
  CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/filters/include/pcl_symmetry/*.h)
foreach(_header ${_filters_headers})
  string(MAKE_C_IDENTIFIER ${_header} _unit)
  set(_unit_file ${CMAKE_CURRENT_BINARY_DIR}/header_check/${_unit}.cpp)
  file(CONFIGURE OUTPUT ${_unit_file} CONTENT "#include <${_header}>\n")
  list(APPEND _header_units ${_unit_file})
endforeach()
add_library(pcl_symmetry_header_check OBJECT ${_header_units})
target_link_libraries(pcl_symmetry_header_check PRIVATE pcl_symmetry::pcl_symmetry pcl_symmetry::filters)
pcl_symmetry_set_warnings(pcl_symmetry_header_check)

# 2. A downstream project finds the installed package and links pcl_symmetry::pcl_symmetry.
add_test(NAME test_find_package
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${CMAKE_BINARY_DIR}
    -DDOWNSTREAM_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/downstream
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/find_package
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_find_package.cmake)
set_tests_properties(test_find_package PROPERTIES LABELS "package" TIMEOUT 600)
