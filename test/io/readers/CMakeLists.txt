# Tests of pcl_symmetry::readScan () and its format readers. They write their small input files
# to a temporary directory; test_read_real_data reads ../shared/data and skips what is absent.
pcl_symmetry_add_test(test_read_text_formats test_read_text_formats.cpp)
pcl_symmetry_add_test(test_read_pcl_formats test_read_pcl_formats.cpp)
pcl_symmetry_add_test(test_read_scan_errors test_read_scan_errors.cpp)
pcl_symmetry_add_test(test_read_real_data test_read_real_data.cpp LABELS data)
