#include <pcl_symmetry/segmentation/impl/symmetric_region_growing.hpp>

#include <pcl/point_types.h>

PCL_SYMMETRY_INSTANTIATE_SymmetricRegionGrowing (pcl::PointXYZ, pcl::Normal)
PCL_SYMMETRY_INSTANTIATE_SymmetricRegionGrowing (pcl::PointXYZ, pcl::PointNormal)
PCL_SYMMETRY_INSTANTIATE_SymmetricRegionGrowing (pcl::PointXYZRGB, pcl::Normal)
PCL_SYMMETRY_INSTANTIATE_SymmetricRegionGrowing (pcl::PointNormal, pcl::PointNormal)
PCL_SYMMETRY_INSTANTIATE_SymmetricRegionGrowing (pcl::PointXYZRGBNormal, pcl::PointXYZRGBNormal)
