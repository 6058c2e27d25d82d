# Tests of the simultaneous region growing (issue #5).
pcl_symmetry_add_test(test_symmetric_region_growing test_symmetric_region_growing.cpp)
