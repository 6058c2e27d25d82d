# End-to-end tests of the rigid pipeline (issue #5).
pcl_symmetry_add_test(test_symmetry_detector test_symmetry_detector.cpp)
