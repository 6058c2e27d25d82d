cmake_minimum_required(VERSION 3.16)
# C is required as well: VTK 9.1 (pulled in by PCL) looks for MPI::MPI_C.
project(pcl_symmetry VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(PCL_SYMMETRY_BUILD_TESTS "Build the GoogleTest suite" ON)
option(PCL_SYMMETRY_BUILD_APPS "Build the pcl_symmetry_* command line apps" ON)
option(PCL_SYMMETRY_BUILD_EXAMPLES "Build the examples" ON)
option(PCL_SYMMETRY_BUILD_BENCHMARKS "Build the benchmarks in bench/ (needs Google Benchmark)" ON)
option(PCL_SYMMETRY_BUILD_FUZZERS
  "Build the libFuzzer harnesses and the sanitized parser tests in fuzz/ (needs Clang)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(PclSymmetryDependencies)
include(PclSymmetryHelpers)
# PCL_SYMMETRY_SANITIZE: AddressSanitizer + UndefinedBehaviorSanitizer on every target.
include(PclSymmetrySanitizers)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

add_subdirectory(pcl_symmetry)
add_subdirectory(filters)

if(PCL_SYMMETRY_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(PCL_SYMMETRY_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(PCL_SYMMETRY_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
if(PCL_SYMMETRY_BUILD_TESTS OR PCL_SYMMETRY_BUILD_FUZZERS)
  enable_testing()
endif()
if(PCL_SYMMETRY_BUILD_TESTS)
  add_subdirectory(test)
endif()
if(PCL_SYMMETRY_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

include(PclSymmetryPackage)
