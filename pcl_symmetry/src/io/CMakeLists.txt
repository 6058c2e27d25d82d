target_sources(pcl_symmetry PRIVATE
  atomic_file.cpp
  detection_config.cpp
  detection_output.cpp
  detection_visuals.cpp
  feature_graph_file.cpp
  output_commit.cpp
  symmetry_json.cpp
  text_document.cpp)
# The point cloud and mesh readers, one file per format.
add_subdirectory(readers)
