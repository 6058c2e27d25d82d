target_sources(pcl_symmetry PRIVATE
  point_types.cpp
  symmetry_set.cpp)
