target_sources(pcl_symmetry PRIVATE
  atomic_file.cpp
  detection_output.cpp
  symmetry_json.cpp)
# The point cloud and mesh readers, one file per format.
add_subdirectory(readers)
