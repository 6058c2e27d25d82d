#include <pcl_symmetry/features/impl/ring_curvature_histogram.hpp>
#include <pcl_symmetry/features/ring_curvature_histogram.h>

#include "instantiation_types.h"

PCL_SYMMETRY_FOR_EACH_POINT_AND_NORMAL_TYPE (PCL_SYMMETRY_INSTANTIATE_RingCurvatureHistogram,
                                             pcl_symmetry::RingCurvatureSignature56)
