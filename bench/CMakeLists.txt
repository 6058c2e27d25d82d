# Benchmarks of the feature stage (issue #3): timings with Google Benchmark (bench_features) and
# a quality app (bench_feature_quality: repeatability, descriptor precision, peak memory).
# Built only when Google Benchmark is installed (Debian: libbenchmark-dev); see bench/README.md.
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "pcl_symmetry: Google Benchmark not found, bench/ is skipped")
  return()
endif()

set(PCL_SYMMETRY_BENCH_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH
  "Default --data directory of bench_feature_quality (the real scans)")

# The helpers both binaries share: clouds, perturbation, normals, PCL baselines, metrics, memory.
add_library(pcl_symmetry_bench_common STATIC bench_common.cpp labelled_symmetry.cpp)
target_include_directories(pcl_symmetry_bench_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pcl_symmetry_bench_common PUBLIC
  pcl_symmetry::pcl_symmetry pcl_features pcl_keypoints pcl_filters pcl_search pcl_kdtree
  pcl_registration)
target_compile_definitions(pcl_symmetry_bench_common PUBLIC
  PCL_SYMMETRY_BENCH_DATA_DIR="${PCL_SYMMETRY_BENCH_DATA_DIR}")
pcl_symmetry_set_warnings(pcl_symmetry_bench_common)

add_executable(bench_features bench_features.cpp)
target_link_libraries(bench_features PRIVATE pcl_symmetry_bench_common benchmark::benchmark)
pcl_symmetry_set_warnings(bench_features)

add_executable(bench_feature_quality bench_feature_quality.cpp)
target_link_libraries(bench_feature_quality PRIVATE pcl_symmetry_bench_common)
pcl_symmetry_set_warnings(bench_feature_quality)

# Issue #4: feature graph construction and RANSAC subgraph matching on 10k / 100k keypoints.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench_matching.cpp)
  add_executable(bench_matching bench_matching.cpp)
  target_link_libraries(bench_matching PRIVATE pcl_symmetry_bench_common)
  pcl_symmetry_set_warnings(bench_matching)
endif()

# Issue #5: the whole detector (SymmetryDetector), speed and memory against one normal estimation
# pass on generated facades of 250k to 4M points.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench_detect.cpp)
  add_executable(bench_detect bench_detect.cpp)
  target_link_libraries(bench_detect PRIVATE pcl_symmetry_bench_common)
  pcl_symmetry_set_warnings(bench_detect)
endif()

# Issue #5: detection quality with default parameters on generated scenes and the real scans
# (NUIST labels through truthFromLabels, the CGAL arched windows of data/*.json).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench_detect_quality.cpp)
  add_executable(bench_detect_quality bench_detect_quality.cpp)
  target_link_libraries(bench_detect_quality PRIVATE pcl_symmetry_bench_common
    nlohmann_json::nlohmann_json)
  target_compile_definitions(bench_detect_quality PRIVATE
    PCL_SYMMETRY_BENCH_ANNOTATION="${CMAKE_CURRENT_SOURCE_DIR}/data/cgal_building_arched_windows.json")
  pcl_symmetry_set_warnings(bench_detect_quality)
endif()

# Issues #3 and #5: keypoints and descriptors across the true instances of generated scenes
# (what the matcher can find at best).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench_instance_features.cpp)
  add_executable(bench_instance_features bench_instance_features.cpp)
  target_link_libraries(bench_instance_features PRIVATE pcl_symmetry_bench_common)
  pcl_symmetry_set_warnings(bench_instance_features)
endif()

# Issue #6: symmetry-based reconstruction (SymmetricReconstruction) against ground truth on
# generated facades (denoising, hole filling, super-resolution; pcl::MovingLeastSquares as a
# baseline, header-only) and density / coverage on the real scans, with times.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench_reconstruction.cpp AND TARGET pcl_symmetry_filters)
  add_executable(bench_reconstruction bench_reconstruction.cpp)
  target_link_libraries(bench_reconstruction PRIVATE pcl_symmetry_bench_common
    pcl_symmetry::filters)
  pcl_symmetry_set_warnings(bench_reconstruction)
endif()

# Issue #6: symmetry-based compression (SymmetryCompressor, .psym) against binary PCD, with the
# reconstruction error against the generator's true surface, for the true and the detected
# symmetry of generated facades, and on the real scans.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench_compression.cpp AND TARGET pcl_symmetry_filters)
  add_executable(bench_compression bench_compression.cpp)
  target_link_libraries(bench_compression PRIVATE pcl_symmetry_bench_common
    pcl_symmetry::filters)
  pcl_symmetry_set_warnings(bench_compression)
endif()
