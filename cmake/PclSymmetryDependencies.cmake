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

# pcl_visualization (VTK rendering) is for the viewer app only: a separate, optional search so
# that the library and the other apps build without it. PCLConfig skips the components found
# above but resets PCL_INCLUDE_DIRS and the other result variables: keep those of the first call.
if(PCL_SYMMETRY_BUILD_APPS)
  set(_pcl_result_variables PCL_FOUND PCL_INCLUDE_DIRS PCL_LIBRARIES PCL_LIBRARY_DIRS
                            PCL_DEFINITIONS PCL_COMPONENTS)
  foreach(_variable ${_pcl_result_variables})
    set(_kept_${_variable} "${${_variable}}")
  endforeach()
  find_package(PCL 1.13 QUIET COMPONENTS visualization)
  foreach(_variable ${_pcl_result_variables})
    set(${_variable} "${_kept_${_variable}}")
    unset(_kept_${_variable})
  endforeach()
  unset(_pcl_result_variables)
  if(NOT TARGET pcl_visualization)
    message(STATUS "PCL visualization (VTK) not found: pcl_symmetry_viewer is not built")
  endif()
endif()
