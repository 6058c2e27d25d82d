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

/** Rings of RingCurvatureSignature56 (equal-area rings inside N(k)). */
constexpr int kRingCurvatureRings = 2;
/** Bins per principal curvature axis of RingCurvatureSignature56. */
constexpr int kRingCurvatureBins = 7;
/** Cells of one ring's joint histogram over (kappa_max bin i, kappa_min bin j), i >= j. */
constexpr int kRingCurvatureCells = kRingCurvatureBins * (kRingCurvatureBins + 1) / 2;

/** \brief The ring curvature histogram of a keypoint (Bokeloh et al. 2008, as used in the
  * thesis ch. 2.3.1), the output of RingCurvatureHistogram: for each of kRingCurvatureRings
  * concentric rings inside N(k), the joint histogram of the two principal curvatures of the
  * surface points in the ring, over kRingCurvatureBins x kRingCurvatureBins bins of which the
  * kRingCurvatureCells with kappa_max bin i >= kappa_min bin j are stored, each as the square
  * root of its share of the ring (so that L2 between descriptors is a Hellinger distance).
  * Ring r, cell (i, j) is histogram[r * kRingCurvatureCells + i (i + 1) / 2 + j]
  * (ringCurvatureCellIndex()). NaN where it could not be computed. The definition:
  * docs/ring_curvature_histogram.md. */
struct RingCurvatureSignature56
{
  float histogram[kRingCurvatureRings * kRingCurvatureCells];
  static_assert (kRingCurvatureRings * kRingCurvatureCells == 56,
                 "the registration below spells out the size");

  static constexpr int
  descriptorSize ()
  {
    return kRingCurvatureRings * kRingCurvatureCells;
  }
};

PCL_SYMMETRY_EXPORT std::ostream&
operator<< (std::ostream& os, const SlippageSignature& p);
PCL_SYMMETRY_EXPORT std::ostream&
operator<< (std::ostream& os, const PointKeypoint& p);
PCL_SYMMETRY_EXPORT std::ostream&
operator<< (std::ostream& os, const RingCurvatureSignature56& p);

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

POINT_CLOUD_REGISTER_POINT_STRUCT (pcl_symmetry::RingCurvatureSignature56,
  (float[56], histogram, histogram))

// clang-format on

namespace pcl {
/** Descriptor kd-trees (pcl::KdTreeFLANN<RingCurvatureSignature56>) search all 56 values, by
  * L2: a monotone function of ringCurvatureDistance(). */
template <>
class DefaultPointRepresentation<pcl_symmetry::RingCurvatureSignature56>
: public DefaultFeatureRepresentation<pcl_symmetry::RingCurvatureSignature56>
{};
} // namespace pcl
