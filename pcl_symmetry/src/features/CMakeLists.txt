target_sources(pcl_symmetry PRIVATE
  slippage_analysis.cpp)
