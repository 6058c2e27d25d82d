# Every dependency comes from a Debian bookworm package; .ci/run lists them.
find_package(PCL 1.13 REQUIRED COMPONENTS common io kdtree search features keypoints filters registration)
# Boost.Graph (header only) holds the feature graph.
find_package(Boost 1.74 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(nanoflann 1.4 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(CLI11 2.1 CONFIG)
find_package(GTest)

# PCL 1.13's config defines imported targets without a namespace (pcl_common, pcl_io, ...).
foreach(_target pcl_common pcl_io pcl_kdtree pcl_search pcl_features pcl_keypoints pcl_filters
                pcl_registration)
  if(NOT TARGET ${_target})
    message(FATAL_ERROR "PCL was found but the imported target ${_target} is missing")
  endif()
endforeach()
