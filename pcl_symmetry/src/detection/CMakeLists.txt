# The whole rigid pipeline (features -> graph -> matching -> segmentation) behind one call.
target_sources(pcl_symmetry PRIVATE
  detection_parameters.cpp
  symmetry_detector.cpp)
