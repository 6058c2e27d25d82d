# Tests of the symmetry-based filters (issue #6): the .psym format and the compressor.
pcl_symmetry_add_test(test_psym_format test_psym_format.cpp)
target_link_libraries(test_psym_format PRIVATE pcl_symmetry::filters)
pcl_symmetry_add_test(test_symmetry_compressor test_symmetry_compressor.cpp)
target_link_libraries(test_symmetry_compressor PRIVATE pcl_symmetry::filters)
set_tests_properties(test_symmetry_compressor PROPERTIES TIMEOUT 300)
