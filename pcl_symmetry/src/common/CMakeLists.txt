target_sources(pcl_symmetry PRIVATE
  symmetry_set.cpp)
