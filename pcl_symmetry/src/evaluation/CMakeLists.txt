# Scorer: a result against ground truth (docs/evaluation.md).
target_sources(pcl_symmetry PRIVATE
  evaluate_symmetry.cpp
  labelled_truth.cpp
  image_instance_evaluation.cpp)
