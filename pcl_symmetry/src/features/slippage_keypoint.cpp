#include <pcl_symmetry/features/impl/slippage_keypoint.hpp>

// Explicit instantiations: PointXYZ, PointXYZRGB, PointNormal, PointXYZRGBNormal x Normal,
// PointNormal, with PointKeypoint output.
PCL_SYMMETRY_INSTANTIATE_SlippageKeypoint (pcl::PointXYZ, pcl::Normal, pcl_symmetry::PointKeypoint)
PCL_SYMMETRY_INSTANTIATE_SlippageKeypoint (pcl::PointXYZ, pcl::PointNormal, pcl_symmetry::PointKeypoint)
PCL_SYMMETRY_INSTANTIATE_SlippageKeypoint (pcl::PointXYZRGB, pcl::Normal, pcl_symmetry::PointKeypoint)
PCL_SYMMETRY_INSTANTIATE_SlippageKeypoint (pcl::PointXYZRGB, pcl::PointNormal, pcl_symmetry::PointKeypoint)
PCL_SYMMETRY_INSTANTIATE_SlippageKeypoint (pcl::PointNormal, pcl::Normal, pcl_symmetry::PointKeypoint)
PCL_SYMMETRY_INSTANTIATE_SlippageKeypoint (pcl::PointNormal, pcl::PointNormal, pcl_symmetry::PointKeypoint)
PCL_SYMMETRY_INSTANTIATE_SlippageKeypoint (pcl::PointXYZRGBNormal, pcl::Normal, pcl_symmetry::PointKeypoint)
PCL_SYMMETRY_INSTANTIATE_SlippageKeypoint (pcl::PointXYZRGBNormal, pcl::PointNormal, pcl_symmetry::PointKeypoint)
