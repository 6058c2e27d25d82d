#pragma once

/** \file ring_curvature_distance.h  Comparing ring curvature descriptors: the distance
  * ringCurvatureDistance() and a point representation under which a kd-tree with the L1
  * metric searches by exactly that distance. */

#include <pcl_symmetry/exports.h>
#include <pcl_symmetry/point_types.h>

#include <pcl/point_representation.h>

namespace pcl_symmetry {

/** \brief Distance between two ring curvature descriptors: the earth mover's distance between
  * the curvature histograms of each ring, averaged over the rings,
  *   D(a, b) = 1 / (R (B - 1)) * sum_r sum_b | A_r(b) - B_r(b) |,
  * where A_r(b) = sum_{b' <= b} a.histogram[r * B + b'] is ring r's cumulative histogram
  * (R = kRingCurvatureRings, B = kRingCurvatureBins).
  *
  * For two non-empty rings the inner sum is the 1-D earth mover's distance in bins, so moving
  * mass to the next bin costs little (tolerance to small curvature shifts) and to the far end
  * the most. D is 0 for identical descriptors, symmetric, obeys the triangle inequality, and is
  * at most 1 when no ring is empty. An empty ring (all zeros) counts as one whose mass lies
  * beyond the last bin: against a non-empty ring it costs between 1 / (B - 1) and
  * B / (B - 1), so D <= B / (B - 1) always.
  * \return D >= 0, or +infinity when either descriptor has a non-finite bin (the NaN
  *         descriptor of an invalid keypoint), so that invalid keypoints sort last. */
PCL_SYMMETRY_EXPORT float
ringCurvatureDistance (const RingCurvatureSignature32& a, const RingCurvatureSignature32& b);

/** \brief A point representation of RingCurvatureSignature32 as its scaled cumulative
  * histograms, A_r(b) / (R (B - 1)): with it, pcl::KdTreeFLANN<RingCurvatureSignature32,
  * flann::L1<float>> finds nearest neighbours by exactly ringCurvatureDistance().
  *
  * \code
  * pcl::KdTreeFLANN<pcl_symmetry::RingCurvatureSignature32, flann::L1<float>> tree;
  * tree.setPointRepresentation (pcl::make_shared<pcl_symmetry::RingCurvatureCdfRepresentation> ());
  * tree.setInputCloud (descriptors);   // NaN descriptors are left out of the tree
  * tree.nearestKSearch (query, 1, index, distance);   // distance == ringCurvatureDistance
  * \endcode
  * (The default representation, the raw bins under L2, works too; it measures the same
  * histograms without the bin-shift tolerance.) */
class PCL_SYMMETRY_EXPORT RingCurvatureCdfRepresentation
: public pcl::PointRepresentation<RingCurvatureSignature32>
{
public:
  using Ptr = pcl::shared_ptr<RingCurvatureCdfRepresentation>;
  using ConstPtr = pcl::shared_ptr<const RingCurvatureCdfRepresentation>;

  RingCurvatureCdfRepresentation ();

  void
  copyToFloatArray (const RingCurvatureSignature32& p, float* out) const override;
};

} // namespace pcl_symmetry
