# Simultaneous ICP-based region growing (thesis ch. 2.5, 2.6): one file per stage.
target_sources(pcl_symmetry PRIVATE
  region_growing_parameters.cpp
  growing_context.cpp
  mls_projection.cpp
  point_wise_growing.cpp
  grid_growing.cpp
  region_alignment.cpp
  seed_alignment.cpp
  weak_instance_check.cpp
  nested_sets.cpp
  set_completion.cpp
  instance_pose_graph.cpp
  transform_refinement.cpp
  point_residuals.cpp
  grow_symmetric_regions.cpp
  symmetric_region_growing.cpp)
