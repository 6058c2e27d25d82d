#include <pcl_symmetry/features/impl/ring_curvature_histogram.hpp>
#include <pcl_symmetry/features/ring_curvature_histogram.h>

#include <pcl/point_types.h>

// A short list of point types (a 2-core CI cannot afford PCL's full product); other types
// compile with PCL_SYMMETRY_NO_PRECOMPILE defined before the include.
PCL_SYMMETRY_INSTANTIATE_RingCurvatureHistogram (pcl::PointXYZ, pcl::Normal,
                                                 pcl_symmetry::RingCurvatureSignature32)
PCL_SYMMETRY_INSTANTIATE_RingCurvatureHistogram (pcl::PointXYZ, pcl::PointNormal,
                                                 pcl_symmetry::RingCurvatureSignature32)
PCL_SYMMETRY_INSTANTIATE_RingCurvatureHistogram (pcl::PointXYZRGB, pcl::Normal,
                                                 pcl_symmetry::RingCurvatureSignature32)
PCL_SYMMETRY_INSTANTIATE_RingCurvatureHistogram (pcl::PointXYZRGB, pcl::PointNormal,
                                                 pcl_symmetry::RingCurvatureSignature32)
PCL_SYMMETRY_INSTANTIATE_RingCurvatureHistogram (pcl::PointNormal, pcl::Normal,
                                                 pcl_symmetry::RingCurvatureSignature32)
PCL_SYMMETRY_INSTANTIATE_RingCurvatureHistogram (pcl::PointNormal, pcl::PointNormal,
                                                 pcl_symmetry::RingCurvatureSignature32)
PCL_SYMMETRY_INSTANTIATE_RingCurvatureHistogram (pcl::PointXYZRGBNormal, pcl::Normal,
                                                 pcl_symmetry::RingCurvatureSignature32)
PCL_SYMMETRY_INSTANTIATE_RingCurvatureHistogram (pcl::PointXYZRGBNormal, pcl::PointNormal,
                                                 pcl_symmetry::RingCurvatureSignature32)
