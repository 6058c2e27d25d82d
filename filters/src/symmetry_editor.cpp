/** \file symmetry_editor.cpp  Explicit instantiations of SymmetryEditor. */

#include <pcl_symmetry/filters/impl/symmetry_editor.hpp>
#include <pcl_symmetry/filters/symmetry_editor.h>

#include <pcl/point_types.h>

PCL_SYMMETRY_INSTANTIATE_SymmetryEditor (pcl::PointXYZ)
PCL_SYMMETRY_INSTANTIATE_SymmetryEditor (pcl::PointXYZRGB)
PCL_SYMMETRY_INSTANTIATE_SymmetryEditor (pcl::PointXYZRGBNormal)
PCL_SYMMETRY_INSTANTIATE_SymmetryEditor (pcl::PointXYZRGBL)
PCL_SYMMETRY_INSTANTIATE_SymmetryEditor (pcl::PointXYZL)
