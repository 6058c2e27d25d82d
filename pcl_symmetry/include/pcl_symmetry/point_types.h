#pragma once

/** \file point_types.h  The point types pcl_symmetry adds to PCL, registered so that PCL's
  * containers, I/O, conversions and kd-trees work with them. */

#include <pcl_symmetry/exports.h>

#include <pcl/memory.h>
#include <pcl/pcl_macros.h>
#include <pcl/point_representation.h>
#include <pcl/point_types.h>
#include <pcl/register_point_struct.h>

#include <ostream>

namespace pcl_symmetry {

/** \brief Output of SlippageFeature: the slippage analysis of one point's neighbourhood
  * (Gelfand and Guibas 2004). All fields are NaN where the point had too few neighbours.
  */
struct EIGEN_ALIGN16 SlippageSignature
{
  /** lambda_min / lambda_max of the 6x6 slippage matrix, in [0, 1]: how well conditioned the
    * self-alignment of the neighbourhood is (1 = unique, 0 = slides along itself). */
  float uniqueness;
  /** Number of slippable rigid motions, 0..6 (plane 3, sphere 3, cylinder 2, screw 1,
    * generic corner 0), stored as float so that it can be NaN. */
  float num_slippable;
  /** Eigenvalues of the slippage matrix, ascending, divided by the largest (so the last is 1). */
  float eigenvalues[6];

  PCL_MAKE_ALIGNED_OPERATOR_NEW
};

/** \brief A keypoint with its own scale: position, normal, the scale eps(k) (metres, the
  * radius of its neighbourhood N(k)) and the keypoint measure at that scale. */
struct EIGEN_ALIGN16 PointKeypoint
{
  PCL_ADD_POINT4D;
  PCL_ADD_NORMAL4D;
  float scale;
  float measure;

  PCL_MAKE_ALIGNED_OPERATOR_NEW
};

/** Rings and curvature bins of RingCurvatureSignature32. */
constexpr int kRingCurvatureRings = 4;
constexpr int kRingCurvatureBins = 8;

/** \brief The ring curvature histogram of a keypoint (Bokeloh et al. 2008, as used in the
  * thesis ch. 2.3.1): for each of kRingCurvatureRings concentric rings inside N(k), a
  * normalised histogram of surface curvature in kRingCurvatureBins bins; ring r, bin b is
  * histogram[r * kRingCurvatureBins + b]. NaN where it could not be computed. */
struct RingCurvatureSignature32
{
  float histogram[kRingCurvatureRings * kRingCurvatureBins];
  static_assert (kRingCurvatureRings * kRingCurvatureBins == 32,
                 "the registration below spells out the size");

  static constexpr int
  descriptorSize ()
  {
    return kRingCurvatureRings * kRingCurvatureBins;
  }
};

PCL_SYMMETRY_EXPORT std::ostream&
operator<< (std::ostream& os, const SlippageSignature& p);
PCL_SYMMETRY_EXPORT std::ostream&
operator<< (std::ostream& os, const PointKeypoint& p);
PCL_SYMMETRY_EXPORT std::ostream&
operator<< (std::ostream& os, const RingCurvatureSignature32& p);

} // namespace pcl_symmetry

// clang-format off
POINT_CLOUD_REGISTER_POINT_STRUCT (pcl_symmetry::SlippageSignature,
  (float, uniqueness, uniqueness)
  (float, num_slippable, num_slippable)
  (float[6], eigenvalues, eigenvalues))

POINT_CLOUD_REGISTER_POINT_STRUCT (pcl_symmetry::PointKeypoint,
  (float, x, x) (float, y, y) (float, z, z)
  (float, normal_x, normal_x) (float, normal_y, normal_y) (float, normal_z, normal_z)
  (float, scale, scale)
  (float, measure, measure))

POINT_CLOUD_REGISTER_POINT_STRUCT (pcl_symmetry::RingCurvatureSignature32,
  (float[32], histogram, histogram))
// clang-format on

namespace pcl {
/** Descriptor kd-trees (pcl::KdTreeFLANN<RingCurvatureSignature32>) search all 32 bins. */
template <>
class DefaultPointRepresentation<pcl_symmetry::RingCurvatureSignature32>
: public DefaultFeatureRepresentation<pcl_symmetry::RingCurvatureSignature32>
{};
} // namespace pcl
