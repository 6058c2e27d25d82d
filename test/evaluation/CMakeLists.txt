# Scorer tests.
pcl_symmetry_add_test(test_evaluate_symmetry test_evaluate_symmetry.cpp)
# The test parses toJson () output.
target_link_libraries(test_evaluate_symmetry PRIVATE nlohmann_json::nlohmann_json)
pcl_symmetry_add_test(test_labelled_truth test_labelled_truth.cpp)
pcl_symmetry_add_test(test_image_instance_evaluation test_image_instance_evaluation.cpp)
