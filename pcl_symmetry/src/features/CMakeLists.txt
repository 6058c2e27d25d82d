target_sources(pcl_symmetry PRIVATE
  slippage_analysis.cpp
  slippage_feature.cpp
  slippage_keypoint.cpp
  point_kdtree.cpp
  point_spacing.cpp
  surfel_pyramid.cpp
  surfel_slippage.cpp
  scale_space_mean_shift.cpp
  slippage_keypoint_detection.cpp
  ring_curvature_binning.cpp
  ring_curvature_distance.cpp
  ring_curvature_histogram.cpp)
