#include <pcl_symmetry/features/impl/slippage_feature.hpp>

// Explicit instantiations: PointXYZ, PointXYZRGB, PointNormal, PointXYZRGBNormal x Normal,
// PointNormal, with SlippageSignature output.
PCL_SYMMETRY_INSTANTIATE_SlippageFeature (pcl::PointXYZ, pcl::Normal, pcl_symmetry::SlippageSignature)
PCL_SYMMETRY_INSTANTIATE_SlippageFeature (pcl::PointXYZ, pcl::PointNormal, pcl_symmetry::SlippageSignature)
PCL_SYMMETRY_INSTANTIATE_SlippageFeature (pcl::PointXYZRGB, pcl::Normal, pcl_symmetry::SlippageSignature)
PCL_SYMMETRY_INSTANTIATE_SlippageFeature (pcl::PointXYZRGB, pcl::PointNormal, pcl_symmetry::SlippageSignature)
PCL_SYMMETRY_INSTANTIATE_SlippageFeature (pcl::PointNormal, pcl::Normal, pcl_symmetry::SlippageSignature)
PCL_SYMMETRY_INSTANTIATE_SlippageFeature (pcl::PointNormal, pcl::PointNormal, pcl_symmetry::SlippageSignature)
PCL_SYMMETRY_INSTANTIATE_SlippageFeature (pcl::PointXYZRGBNormal, pcl::Normal, pcl_symmetry::SlippageSignature)
PCL_SYMMETRY_INSTANTIATE_SlippageFeature (pcl::PointXYZRGBNormal, pcl::PointNormal, pcl_symmetry::SlippageSignature)
