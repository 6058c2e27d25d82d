target_sources(pcl_symmetry PRIVATE feature_graph.cpp)
