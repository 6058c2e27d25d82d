# Tests of the subgraph matcher (issue #4).
pcl_symmetry_add_test(test_rigid_fit test_rigid_fit.cpp)
pcl_symmetry_add_test(test_feature_graph_matcher test_feature_graph_matcher.cpp)
pcl_symmetry_add_test(test_icp_candidate_verifier test_icp_candidate_verifier.cpp)
# The matcher's private kd-tree (not installed): tested through its header in src/.
pcl_symmetry_add_test(test_vector_kdtree test_vector_kdtree.cpp)
target_include_directories(test_vector_kdtree PRIVATE ${PROJECT_SOURCE_DIR}/pcl_symmetry/src/matching)
