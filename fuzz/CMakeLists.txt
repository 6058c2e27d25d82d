# libFuzzer harnesses for the parsers we write ourselves, and sanitized copies of the parser
# tests (issue #8). Built only with -DPCL_SYMMETRY_BUILD_FUZZERS=ON and Clang; fuzz/README.md
# has the commands, scripts/run_fuzzers.sh and scripts/run_sanitized_tests.sh run them.
#
# The harnesses and tests do not link the whole library: pcl_symmetry_parsers is the parser
# sources alone (a few minutes of a sanitized build, instead of the whole library),
# compiled with ASan + UBSan and libFuzzer's coverage instrumentation.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "PCL_SYMMETRY_BUILD_FUZZERS needs Clang (libFuzzer), not "
                      "${CMAKE_CXX_COMPILER_ID}: configure with CC=clang CXX=clang++")
endif()

set(_lib ${PROJECT_SOURCE_DIR}/pcl_symmetry/src)
add_library(pcl_symmetry_parsers STATIC
  ${_lib}/io/readers/scan.cpp
  ${_lib}/io/readers/scan_io.cpp
  ${_lib}/io/readers/file_bytes.cpp
  ${_lib}/io/readers/make_scan.cpp
  ${_lib}/io/readers/recentre.cpp
  ${_lib}/io/readers/text_parsing.cpp
  ${_lib}/io/readers/to_lower.cpp
  ${_lib}/io/readers/xyz_reader.cpp
  ${_lib}/io/readers/off_reader.cpp
  ${_lib}/io/readers/obj_reader.cpp
  ${_lib}/io/readers/stl_reader.cpp
  ${_lib}/io/readers/pcd_check.cpp
  ${_lib}/io/readers/ply_check.cpp
  ${_lib}/io/readers/cloud2_fields.cpp
  ${_lib}/io/readers/pcl_format_reader.cpp
  ${_lib}/io/atomic_file.cpp
  ${_lib}/io/text_document.cpp
  ${_lib}/io/symmetry_json.cpp
  ${_lib}/io/detection_config.cpp
  ${_lib}/common/symmetry_set.cpp
  ${_lib}/detection/detection_parameters.cpp
  ${_lib}/segmentation/region_growing_parameters.cpp
  ${_lib}/image/image_io.cpp
  ${_lib}/image/image_codec.cpp
  ${_lib}/image/png_header_check.cpp
  ${_lib}/image/png_reader.cpp
  ${_lib}/image/jpeg_reader.cpp
  ${_lib}/image/png_writer.cpp
  ${PROJECT_SOURCE_DIR}/filters/src/psym_format.cpp
  ${PROJECT_SOURCE_DIR}/filters/src/psym_coding.cpp)
target_include_directories(pcl_symmetry_parsers PUBLIC
  ${PROJECT_SOURCE_DIR}/pcl_symmetry/include
  ${PROJECT_BINARY_DIR}/pcl_symmetry/include
  ${PROJECT_SOURCE_DIR}/filters/include
  ${PROJECT_BINARY_DIR}/filters/include)
target_include_directories(pcl_symmetry_parsers SYSTEM PUBLIC ${PCL_INCLUDE_DIRS})
# The image readers and writer (image_io.cpp and the files beside it) work with libpng and
# libjpeg, linked uninstrumented (their code is not fuzzed, our callbacks and checks around
# them are).
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
# The .psym 2.0 payloads are xz streams (filters/src/psym_coding.cpp): liblzma, uninstrumented.
find_package(LibLZMA 5.2 REQUIRED)
target_link_libraries(pcl_symmetry_parsers
  PUBLIC pcl_common pcl_io Eigen3::Eigen Boost::headers
  PRIVATE nlohmann_json::nlohmann_json PNG::PNG JPEG::JPEG LibLZMA::LibLZMA)
target_compile_options(pcl_symmetry_parsers PRIVATE -fsanitize=fuzzer-no-link)
pcl_symmetry_sanitize(pcl_symmetry_parsers)
pcl_symmetry_set_warnings(pcl_symmetry_parsers)

add_custom_target(pcl_symmetry_fuzzers)

# fuzz_<name>: one harness, fuzz/fuzz_<name>.cpp, seeds in fuzz/corpus/<name>/.
foreach(_name xyz off obj stl ply pcd symmetry_json detection_config psym png jpeg)
  add_executable(fuzz_${_name} fuzz_${_name}.cpp)
  target_link_libraries(fuzz_${_name} PRIVATE pcl_symmetry_parsers)
  target_compile_options(fuzz_${_name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${_name} PRIVATE -fsanitize=fuzzer)
  pcl_symmetry_sanitize(fuzz_${_name})
  pcl_symmetry_set_warnings(fuzz_${_name})
  set_target_properties(fuzz_${_name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  add_dependencies(pcl_symmetry_fuzzers fuzz_${_name})
endforeach()

# The parser tests of test/, sanitized and linked with pcl_symmetry_parsers only; CTest label
# "sanitized" (ctest -L sanitized). Each also runs in the normal build, against the library.
if(TARGET GTest::gtest)
  if(NOT DEFINED PCL_SYMMETRY_SHARED_DATA_DIR)
    set(PCL_SYMMETRY_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data")
  endif()
  set(_tests
    io/readers/test_read_text_formats
    io/readers/test_read_pcl_formats
    io/readers/test_read_scan_errors
    io/test_symmetry_json
    io/test_detection_config
    io/test_fuzz_regressions
    filters/test_psym_format)
  foreach(_test ${_tests})
    get_filename_component(_name ${_test} NAME)
    set(_target sanitized_${_name})
    add_executable(${_target} ${PROJECT_SOURCE_DIR}/test/${_test}.cpp)
    target_link_libraries(${_target} PRIVATE
      pcl_symmetry_parsers nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
    target_include_directories(${_target} PRIVATE ${PROJECT_SOURCE_DIR}/test)
    target_compile_definitions(${_target} PRIVATE
      PCL_SYMMETRY_SHARED_DATA_DIR="${PCL_SYMMETRY_SHARED_DATA_DIR}"
      PCL_SYMMETRY_BINARY_DIR="${CMAKE_BINARY_DIR}"
      PCL_SYMMETRY_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
    # The parser library carries libFuzzer's coverage hooks; the fuzzer-no-link runtime
    # answers them in a program with its own main.
    target_link_options(${_target} PRIVATE -fsanitize=fuzzer-no-link)
    pcl_symmetry_sanitize(${_target})
    set_target_properties(${_target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
    add_test(NAME ${_target} COMMAND ${_target})
    set_tests_properties(${_target} PROPERTIES LABELS sanitized TIMEOUT 600)
    add_dependencies(pcl_symmetry_fuzzers ${_target})
  endforeach()
endif()
