target_sources(pcl_symmetry PRIVATE
  rigid_fit.cpp
  vector_kdtree.cpp
  edge_index.cpp
  edge_matching.cpp
  importance_sampler.cpp
  instance_set_growth.cpp
  feature_graph_matcher.cpp)
target_sources(pcl_symmetry PRIVATE icp_candidate_verifier.cpp)
