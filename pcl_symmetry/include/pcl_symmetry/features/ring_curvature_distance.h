#pragma once

/** \file ring_curvature_distance.h  Comparing ring curvature descriptors:
  * ringCurvatureDistance(), and how a kd-tree searches by it. */

#include <pcl_symmetry/exports.h>
#include <pcl_symmetry/point_types.h>

namespace pcl_symmetry {

/** \brief Distance between two ring curvature descriptors: the root mean square, over the
  * rings, of the Hellinger distance between the rings' joint curvature histograms,
  *   D(a, b) = sqrt (1 / (2 R) * sum_r sum_c (a_rc - b_rc)^2),
  * where a_rc = histogram[r * kRingCurvatureCells + c] is the square root of cell c's share of
  * ring r (R = kRingCurvatureRings).
  *
  * For one ring, 1/2 sum_c (sqrt p_c - sqrt q_c)^2 = 1 - sum_c sqrt (p_c q_c) is the squared
  * Hellinger distance between the cell distributions p and q: 0 when they are equal, 1 when
  * they share no cell. Soft binning spreads every sample over neighbouring cells, so a small
  * curvature shift moves D only a little. D is a metric, 0 for identical descriptors, at most
  * 1; an empty ring (all zeros) is at squared distance 1/2 from any non-empty ring.
  *
  * D is the L2 distance between the raw values divided by sqrt (2 R): the default point
  * representation of pcl::KdTreeFLANN<RingCurvatureSignature56> (all values, L2) ranks
  * neighbours exactly by D.
  * \code
  * pcl::KdTreeFLANN<pcl_symmetry::RingCurvatureSignature56> tree;
  * tree.setInputCloud (descriptors);   // NaN descriptors are left out of the tree
  * tree.nearestKSearch (query, 1, index, squared_l2);
  * // ringCurvatureDistance (query, (*descriptors)[index[0]]) == sqrt (squared_l2 / (2 R))
  * \endcode
  * \return D in [0, 1], or +infinity when either descriptor has a non-finite value (the NaN
  *         descriptor of an invalid keypoint), so that invalid keypoints sort last. */
PCL_SYMMETRY_EXPORT float
ringCurvatureDistance (const RingCurvatureSignature56& a, const RingCurvatureSignature56& b);

} // namespace pcl_symmetry
