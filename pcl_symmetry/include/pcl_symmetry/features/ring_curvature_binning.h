#pragma once

/** \file ring_curvature_binning.h  The per-neighbour part of the ring curvature descriptor:
  * the curvature sample of one neighbour and its soft binning into rings and bins. See
  * docs/ring_curvature_histogram.md for the definition. */

#include <pcl_symmetry/exports.h>
#include <pcl_symmetry/point_types.h>

#include <Eigen/Core>

#include <array>

namespace pcl_symmetry {

/** Neighbours closer to the keypoint than kRingCurvatureInnerRadius * eps are ignored: their
  * curvature estimate divides by a tiny distance and is dominated by normal noise. */
constexpr float kRingCurvatureInnerRadius = 0.1f;

/** The keypoint normal n_k is the mean of the normals within kRingCurvatureNormalRadius * eps
  * of the keypoint (each flipped to agree with the nearest one): a single point's normal is
  * unstable at the corner-like points keypoints sit on, and under resampling. Measured with
  * bench_feature_quality (seed 1): matching precision 15% -> 36% on NUIST building 1, 42% -> 47%
  * on the 250k facade. */
constexpr float kRingCurvatureNormalRadius = 0.3f;

/** \brief Radial normal curvature between a keypoint and one neighbour (1/metres):
  *   kappa = (n_j - n_k) . (p_j - p_k) / |p_j - p_k|^2.
  * Exact for a sphere of radius R (kappa = 1/R with outward normals, -1/R inward), zero on a
  * plane whatever p_k is, cos^2(theta) / R on a cylinder (theta: angle between the chord and
  * the cross-section). Invariant under rotations, translations and reflections applied to
  * points and normals alike; changes sign when every normal is flipped.
  * \param[in] p_k keypoint position (metres)
  * \param[in] n_k keypoint unit normal
  * \param[in] p_j neighbour position (metres), p_j != p_k
  * \param[in] n_j neighbour unit normal, oriented consistently with n_k
  * \return kappa (1/metres); not finite when p_j == p_k. */
inline float
radialNormalCurvature (const Eigen::Vector3f& p_k, const Eigen::Vector3f& n_k,
                       const Eigen::Vector3f& p_j, const Eigen::Vector3f& n_j)
{
  const Eigen::Vector3f d = p_j - p_k;
  return (n_j - n_k).dot (d) / d.squaredNorm ();
}

/** \brief The histogram coordinate of a dimensionless curvature c = kappa * eps:
  * t = (2 / pi) atan (c), in (-1, 1). Flat is 0; c = +-1 (a sphere of radius eps) is +-0.5;
  * the map compresses large curvatures (sharp edges, corners) smoothly instead of clipping. */
PCL_SYMMETRY_EXPORT float
ringCurvatureCoordinate (float c);

/** \brief Accumulates the samples of one keypoint neighbourhood and turns them into a
  * RingCurvatureSignature32.
  *
  * A sample is a neighbour at relative squared distance u = |p_j - p_k|^2 / eps^2 with
  * dimensionless curvature c = kappa * eps. Its ring is floor(u * kRingCurvatureRings)
  * (equal-area rings: ring r holds eps * sqrt(r / R) <= |p_j - p_k| < eps * sqrt((r + 1) / R)).
  * Its weight 1 is split linearly between the two bins whose centres enclose its coordinate
  * t = ringCurvatureCoordinate (c) (bin b has centre -1 + (2 b + 1) / B); beyond the outer
  * centres it goes to the end bin whole. finish() divides every ring by its number of samples,
  * so each non-empty ring sums to 1 whatever the sampling density; an empty ring is all zeros.
  */
class PCL_SYMMETRY_EXPORT RingCurvatureAccumulator
{
public:
  /** Add one sample; \a u in [0, 1] (slightly above 1 is clamped into the outer ring), \a c
    * any finite value.
    * \return false, and nothing added, when u < kRingCurvatureInnerRadius^2, u > 1.01 or
    *         either value is not finite. */
  bool
  add (float u, float c);

  /** Number of samples added since construction or reset(). */
  int
  count () const
  {
    return count_;
  }

  /** Forget every sample. */
  void
  reset ();

  /** Write the normalised histograms into \a out (every bin is finite, in [0, 1]). */
  void
  finish (RingCurvatureSignature32& out) const;

private:
  std::array<float, kRingCurvatureRings * kRingCurvatureBins> weights_{};
  std::array<int, kRingCurvatureRings> ring_counts_{};
  int count_ = 0;
};

} // namespace pcl_symmetry
