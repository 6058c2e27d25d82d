# Small helpers so that adding an app, a test or an example is one line.

# Warnings for our own targets (not for dependencies' headers, which come in as SYSTEM).
function(pcl_symmetry_set_warnings target)
  target_compile_options(${target} PRIVATE
    $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wno-unknown-pragmas>)
endfunction()

# pcl_symmetry_add_app(<name> <source>...): builds <build>/bin/pcl_symmetry_<name>.
function(pcl_symmetry_add_app name)
  set(target pcl_symmetry_${name})
  add_executable(${target} ${ARGN})
  target_link_libraries(${target} PRIVATE pcl_symmetry::pcl_symmetry pcl_symmetry_app_common)
  pcl_symmetry_set_warnings(${target})
  install(TARGETS ${target} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()

# pcl_symmetry_add_test(<name> <source>... [ARGS <arg>...]): a GoogleTest binary registered
# with CTest under the name <name>. ARGS are passed on the command line (data-driven tests).
function(pcl_symmetry_add_test name)
  cmake_parse_arguments(T "" "" "ARGS;LABELS" ${ARGN})
  add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE pcl_symmetry::pcl_symmetry GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/test)
  target_compile_definitions(${name} PRIVATE
    PCL_SYMMETRY_SHARED_DATA_DIR="${PCL_SYMMETRY_SHARED_DATA_DIR}"
    PCL_SYMMETRY_BINARY_DIR="${CMAKE_BINARY_DIR}")
  pcl_symmetry_set_warnings(${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/test)
  add_test(NAME ${name} COMMAND ${name} ${T_ARGS})
  if(T_LABELS)
    set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}")
  endif()
endfunction()
