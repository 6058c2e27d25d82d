#include <pcl_symmetry/features/impl/slippage_feature.hpp>

#include "instantiation_types.h"

PCL_SYMMETRY_FOR_EACH_POINT_AND_NORMAL_TYPE (PCL_SYMMETRY_INSTANTIATE_SlippageFeature,
                                             pcl_symmetry::SlippageSignature)
