# Tests of the simultaneous region growing (issue #5).
pcl_symmetry_add_test(test_symmetric_region_growing test_symmetric_region_growing.cpp)
pcl_symmetry_add_test(test_instance_pose_graph test_instance_pose_graph.cpp)
