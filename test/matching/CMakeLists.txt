# Tests of the subgraph matcher (issue #4).
pcl_symmetry_add_test(test_rigid_fit test_rigid_fit.cpp)
pcl_symmetry_add_test(test_feature_graph_matcher test_feature_graph_matcher.cpp)
pcl_symmetry_add_test(test_icp_candidate_verifier test_icp_candidate_verifier.cpp)
