#pragma once

/** \file instantiation_types.h  The short list of point types the feature classes are
  * compiled for (a 2-core CI cannot afford PCL's full product; other types compile with
  * PCL_SYMMETRY_NO_PRECOMPILE defined before the include). Private to src/features. */

#include <pcl/point_types.h>

/** Calls INSTANTIATE (PointT, NormalT, OutT) for PointXYZ, PointXYZRGB, PointNormal and
  * PointXYZRGBNormal, each with pcl::Normal and pcl::PointNormal normals. */
#define PCL_SYMMETRY_FOR_EACH_POINT_AND_NORMAL_TYPE(INSTANTIATE, OutT)                        \
  INSTANTIATE (pcl::PointXYZ, pcl::Normal, OutT)                                             \
  INSTANTIATE (pcl::PointXYZ, pcl::PointNormal, OutT)                                        \
  INSTANTIATE (pcl::PointXYZRGB, pcl::Normal, OutT)                                          \
  INSTANTIATE (pcl::PointXYZRGB, pcl::PointNormal, OutT)                                     \
  INSTANTIATE (pcl::PointNormal, pcl::Normal, OutT)                                          \
  INSTANTIATE (pcl::PointNormal, pcl::PointNormal, OutT)                                     \
  INSTANTIATE (pcl::PointXYZRGBNormal, pcl::Normal, OutT)                                    \
  INSTANTIATE (pcl::PointXYZRGBNormal, pcl::PointNormal, OutT)
