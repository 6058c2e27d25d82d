/** \file symmetry_compressor.cpp  Explicit instantiations of SymmetryCompressor. */

#include <pcl_symmetry/filters/impl/symmetry_compressor.hpp>
#include <pcl_symmetry/filters/symmetry_compressor.h>

#include <pcl/point_types.h>

PCL_SYMMETRY_INSTANTIATE_SymmetryCompressor (pcl::PointXYZ)
PCL_SYMMETRY_INSTANTIATE_SymmetryCompressor (pcl::PointXYZRGB)
PCL_SYMMETRY_INSTANTIATE_SymmetryCompressor (pcl::PointXYZL)
PCL_SYMMETRY_INSTANTIATE_SymmetryCompressor (pcl::PointXYZRGBL)
