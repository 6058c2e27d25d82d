# Tests of the feature graph (issue #4).
pcl_symmetry_add_test(test_feature_graph test_feature_graph.cpp)
