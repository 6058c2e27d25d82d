/** \file symmetric_reconstruction.cpp  Explicit instantiations of SymmetricReconstruction. */

#include <pcl_symmetry/filters/impl/symmetric_reconstruction.hpp>
#include <pcl_symmetry/filters/symmetric_reconstruction.h>

#include <pcl/point_types.h>

namespace pcl_symmetry {

std::string
toString (ReconstructionMode mode)
{
  switch (mode) {
  case ReconstructionMode::denoise:
    return "denoise";
  case ReconstructionMode::superres:
    return "superres";
  case ReconstructionMode::fill:
    return "fill";
  }
  return "unknown";
}

} // namespace pcl_symmetry

PCL_SYMMETRY_INSTANTIATE_SymmetricReconstruction (pcl::PointXYZ)
PCL_SYMMETRY_INSTANTIATE_SymmetricReconstruction (pcl::PointXYZRGB)
PCL_SYMMETRY_INSTANTIATE_SymmetricReconstruction (pcl::PointNormal)
PCL_SYMMETRY_INSTANTIATE_SymmetricReconstruction (pcl::PointXYZRGBNormal)
