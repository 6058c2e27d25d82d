target_sources(pcl_symmetry PRIVATE
  triangle_mesh.cpp
  weld_vertices.cpp
  triangle_adjacency.cpp
  triangle_features.cpp
  planar_retriangulation.cpp
  face_locator.cpp
  mesh_symmetry_detector.cpp
  mesh_output.cpp)
