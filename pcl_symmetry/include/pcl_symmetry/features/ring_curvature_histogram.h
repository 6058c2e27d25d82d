#pragma once

/** \file ring_curvature_histogram.h  The keypoint descriptor of the thesis, ch. 2.3.1
  * (after Bokeloh et al. 2008): histograms of surface curvature in concentric rings inside
  * each keypoint's neighbourhood N(k) of radius eps(k). */

#include <pcl_symmetry/exports.h>
#include <pcl_symmetry/features/ring_curvature_binning.h>
#include <pcl_symmetry/features/ring_curvature_distance.h>
#include <pcl_symmetry/point_types.h>

#include <pcl/features/feature.h>
#include <pcl/memory.h>
#include <pcl/point_cloud.h>

#include <vector>

namespace pcl_symmetry {

/** \brief RingCurvatureHistogram describes keypoints by the curvature of the surface around
  * them: for each of kRingCurvatureRings concentric rings, the joint histogram of the two
  * principal curvatures of the surface points in the ring (RingCurvatureSignature56). The
  * definition, in docs/ring_curvature_histogram.md:
  *
  *  - N(k): the surface points with a finite normal within eps(k) of the keypoint k
  *    (eps(k) from setScales(), else the radius of setRadiusSearch());
  *  - every p_j in N(k) contributes its principal curvatures kappa_max >= kappa_min, fitted
  *    from the normals of its getCurvatureNeighbors() nearest surface points
  *    (ShapeOperatorFit), made dimensionless as c = eps(k) * kappa. They depend neither on the
  *    keypoint nor on its normal; positive where the surface bends away from its normal
  *    (convex, for outward normals): a plane gives (0, 0), a sphere of radius R
  *    (eps / R, eps / R), a cylinder (eps / R, 0), a saddle opposite signs;
  *  - two equal-area rings by 3-D distance (edges eps sqrt (1/2) and eps), each sample split
  *    linearly between the two by its squared distance;
  *  - in each ring, a joint histogram over (t_max, t_min), t = (2 / pi) atan (c), 7 x 7 bins
  *    of which the 28 with bin(kappa_max) >= bin(kappa_min) are stored, each sample split
  *    bilinearly between the four nearest cells (RingCurvatureAccumulator);
  *  - every ring divided by its total weight and stored as square roots, so the sampling
  *    density does not matter and L2 between descriptors is a Hellinger distance
  *    (ringCurvatureDistance()); an empty ring is all zeros.
  *
  * Rigid motions and reflections preserve distances and principal curvatures, hence the
  * descriptor; it needs normals oriented consistently over each neighbourhood (all outward,
  * or all toward the scanner) and changes (curvature sign) when all of them are flipped. The
  * curvature field of PointNT is not used, so pcl::Normal from any estimator, or true normals,
  * will do.
  *
  * Output: one descriptor per query index, in index order. A query that is not finite, or
  * whose N(k) has fewer than getMinNeighbors() points with a curvature, gets an all-NaN
  * histogram and the output is_dense = false. Compare descriptors with
  * ringCurvatureDistance(); search them with pcl::KdTreeFLANN<RingCurvatureSignature56> (the
  * default representation ranks by exactly that distance).
  * Cost: per keypoint, one radius search plus one k-nearest search (k =
  * getCurvatureNeighbors()) and a 3x3 solve per point of N(k); parallel with OpenMP, the same
  * result bit for bit at any thread count.
  *
  * \code
  * pcl_symmetry::RingCurvatureHistogram<pcl::PointNormal, pcl::PointNormal> rch;
  * rch.setInputCloud (cloud);                  // the scan
  * rch.setInputNormals (cloud);                // its normals (here in the same cloud)
  * rch.setIndices (keypoint_indices);          // describe the keypoints only
  * rch.setScales (keypoint_scales);            // eps(k) per index, metres (or setRadiusSearch)
  * pcl::PointCloud<pcl_symmetry::RingCurvatureSignature56> descriptors;
  * rch.compute (descriptors);                  // descriptors[i] describes keypoint_indices[i]
  * float d = pcl_symmetry::ringCurvatureDistance (descriptors[0], descriptors[1]);
  * \endcode
  *
  * Errors (compute() logs PCL_ERROR and returns an empty cloud): no or empty input, no
  * normals, normals not matching the search surface in size, no scale (neither scales nor a
  * search radius), a k-nearest search set (setKSearch), as many scales as indices not given,
  * an index out of range.
  */
template <typename PointInT, typename PointNT, typename PointOutT = RingCurvatureSignature56>
class RingCurvatureHistogram : public pcl::FeatureFromNormals<PointInT, PointNT, PointOutT>
{
public:
  using Ptr = pcl::shared_ptr<RingCurvatureHistogram<PointInT, PointNT, PointOutT>>;
  using ConstPtr = pcl::shared_ptr<const RingCurvatureHistogram<PointInT, PointNT, PointOutT>>;
  using PointCloudOut = typename pcl::Feature<PointInT, PointOutT>::PointCloudOut;
  using PointCloudIn = typename pcl::Feature<PointInT, PointOutT>::PointCloudIn;

  /** Defaults: no per-query scales (the search radius is used), min neighbours 10, curvature
    * neighbours 20, threads 0 (OpenMP's default). */
  RingCurvatureHistogram ();

  /** \brief Per-query scales eps(k_i) in metres, one per index in indices_ order (or per input
    * point when no indices are set); empty: every query uses the search radius
    * (setRadiusSearch).
    * \throws ParameterError when a scale is not finite or not positive. */
  void
  setScales (const std::vector<float>& scales);

  /** \brief The scales of \a keypoints (PointKeypoint::scale), in order: describe the
    * keypoints of a SlippageKeypoint with setIndices (its keypoint indices) and this.
    * \throws ParameterError when a scale is not finite or not positive. */
  void
  setScalesFromKeypoints (const pcl::PointCloud<PointKeypoint>& keypoints);

  /** The per-query scales (metres); empty when the search radius is used. */
  const std::vector<float>&
  getScales () const
  {
    return scales_;
  }

  /** \brief Minimum number of samples (points of N(k) with a curvature) for a valid descriptor;
    * fewer give a NaN descriptor. Default 10.
    * \throws ParameterError when \a n < 3. */
  void
  setMinNeighbors (int n);

  /** Minimum number of samples for a valid descriptor. */
  int
  getMinNeighbors () const
  {
    return min_neighbors_;
  }

  /** \brief Number of nearest surface points each point's principal curvatures are fitted
    * from (ShapeOperatorFit). Default 20, the k of a usual normal estimation: the curvature
    * is then measured at the scale the normals were. Larger: smoother, slower.
    * \throws ParameterError when \a k < 3. */
  void
  setCurvatureNeighbors (int k);

  /** Number of nearest surface points of each curvature fit. */
  int
  getCurvatureNeighbors () const
  {
    return curvature_neighbors_;
  }

  /** \brief Number of OpenMP threads; 0 (default) uses OpenMP's default
    * (OMP_NUM_THREADS, else the cores). The output does not depend on it. */
  void
  setNumberOfThreads (unsigned int threads)
  {
    threads_ = threads;
  }

  /** Number of OpenMP threads, 0 = OpenMP's default. */
  unsigned int
  getNumberOfThreads () const
  {
    return threads_;
  }

protected:
  using pcl::Feature<PointInT, PointOutT>::feature_name_;
  using pcl::Feature<PointInT, PointOutT>::fake_surface_;
  using pcl::Feature<PointInT, PointOutT>::indices_;
  using pcl::Feature<PointInT, PointOutT>::input_;
  using pcl::Feature<PointInT, PointOutT>::k_;
  using pcl::Feature<PointInT, PointOutT>::search_radius_;
  using pcl::Feature<PointInT, PointOutT>::surface_;
  using pcl::Feature<PointInT, PointOutT>::tree_;
  using pcl::FeatureFromNormals<PointInT, PointNT, PointOutT>::normals_;

  /** Checks the preconditions (see the class doc) with our own messages, then sets up the
    * surface and the search like pcl::Feature, minus its radius-or-k rule: per-query scales
    * need neither. */
  bool
  initCompute () override;

  void
  computeFeature (PointCloudOut& output) override;

private:
  std::vector<float> scales_;
  int min_neighbors_ = 10;
  int curvature_neighbors_ = 20;
  unsigned int threads_ = 0;

public:
  PCL_MAKE_ALIGNED_OPERATOR_NEW
};

} // namespace pcl_symmetry

#if defined(PCL_NO_PRECOMPILE) || defined(PCL_SYMMETRY_NO_PRECOMPILE)
#include <pcl_symmetry/features/impl/ring_curvature_histogram.hpp>
#endif
