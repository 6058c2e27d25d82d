#pragma once

/** \file ring_curvature_binning.h  The per-neighbour part of the ring curvature descriptor:
  * the principal curvatures of one surface point, fitted from its normal and its neighbours'
  * normals, and their soft binning into rings and joint histogram cells. See
  * docs/ring_curvature_histogram.md for the definition. */

#include <pcl_symmetry/exports.h>
#include <pcl_symmetry/point_types.h>

#include <Eigen/Core>

#include <array>

namespace pcl_symmetry {

/** ShapeOperatorFit flips a neighbour normal n_i when n_i . n < kRingCurvatureFlipCosine (more
  * than 120 degrees from n): an orientation flip of the normal estimator, not geometry. Not 0:
  * at a sharp edge the two sides' normals are orthogonal, and the sign of their dot product
  * would be decided by rounding. */
constexpr float kRingCurvatureFlipCosine = -0.5f;

/** \brief Least-squares fit of the shape operator (Weingarten map) of a surface point from
  * the normals of its neighbours: the symmetric 2x2 matrix S that best maps tangential
  * offsets to tangential normal changes, (n_i - n) = S (p_i - p) in the tangent plane of n,
  * each neighbour weighted by 1 / |tangential offset|^2 (so every direction counts once,
  * whatever its distance). The eigenvalues of S are the principal curvatures.
  *
  * Sign: positive where the surface bends away from its normal (a sphere with outward normals
  * has kappa = +1/R in every direction, with inward normals -1/R); a plane gives 0, a cylinder
  * of radius R (outward) 1/R and 0. Exact for spheres, cylinders and planes with exact normals.
  * Invariant under rotations, translations and reflections applied to points and normals
  * alike (the eigenvalues do not depend on the tangent frame's handedness). */
class PCL_SYMMETRY_EXPORT ShapeOperatorFit
{
public:
  /** \param[in] normal the unit normal n of the point whose curvatures are fitted. */
  explicit ShapeOperatorFit (const Eigen::Vector3f& normal);

  /** Add one neighbour.
    * \param[in] offset p_i - p (metres)
    * \param[in] neighbour_normal n_i, unit, oriented consistently with n; flipped first when
    *            n_i . n < kRingCurvatureFlipCosine
    * \return false, and nothing added, when the offset has no tangential part or a value is
    *         not finite. */
  bool
  add (const Eigen::Vector3f& offset, const Eigen::Vector3f& neighbour_normal);

  /** Number of neighbours added. */
  int
  count () const
  {
    return count_;
  }

  /** \brief Solve for the principal curvatures (1/metres), kappa_max >= kappa_min.
    * \return false when the fit is degenerate (fewer than 2 neighbours, or all of them on one
    *         line through p): then the outputs are left unchanged. */
  bool
  solve (float& kappa_max, float& kappa_min) const;

private:
  Eigen::Vector3f normal_;
  Eigen::Vector3f e1_, e2_;
  /** Normal equations for (S_11, S_12, S_22). */
  Eigen::Matrix3f lhs_ = Eigen::Matrix3f::Zero ();
  Eigen::Vector3f rhs_ = Eigen::Vector3f::Zero ();
  int count_ = 0;
};

/** \brief The histogram coordinate of a dimensionless curvature c = kappa * eps:
  * t = (2 / pi) atan (c), in (-1, 1). Flat is 0; c = +-1 (a sphere of radius eps) is +-0.5;
  * the map compresses large curvatures (sharp edges, corners) smoothly instead of clipping. */
PCL_SYMMETRY_EXPORT float
ringCurvatureCoordinate (float c);

/** \brief Index of ring \a ring, cell (kappa_max bin \a i, kappa_min bin \a j), i >= j, in
  * RingCurvatureSignature56::histogram: ring * kRingCurvatureCells + i (i + 1) / 2 + j. */
constexpr int
ringCurvatureCellIndex (int ring, int i, int j)
{
  return ring * kRingCurvatureCells + i * (i + 1) / 2 + j;
}

/** \brief Accumulates the samples of one keypoint neighbourhood and turns them into a
  * RingCurvatureSignature56.
  *
  * A sample is a neighbour at relative squared distance u = |p_j - p_k|^2 / eps^2 with
  * dimensionless principal curvatures c_max = kappa_max * eps >= c_min = kappa_min * eps.
  * Ring coordinate: s = R u - 1/2 (ring r has its centre at s = r, so ring r's core is the
  * equal-area annulus eps sqrt(r / R) <= |p_j - p_k| < eps sqrt((r + 1) / R)); the weight 1 is
  * split linearly between the two rings around s, and goes whole to the first or last ring
  * beyond their centres. Within a ring it is split bilinearly between the four cells around
  * (t_max, t_min) = (ringCurvatureCoordinate (c_max), ringCurvatureCoordinate (c_min)), bin b
  * of an axis having its centre at -1 + (2 b + 1) / B (beyond the outer centres the end bin
  * takes it whole); a share landing in a cell with i < j (possible only next to the diagonal,
  * kappa_max ~ kappa_min) goes to its mirror cell (j, i). finish() divides every ring by its
  * total weight and stores square roots, so each non-empty ring has unit L2 norm whatever the
  * sampling density; an empty ring is all zeros. */
class PCL_SYMMETRY_EXPORT RingCurvatureAccumulator
{
public:
  /** Add one sample; \a u in [0, 1] (slightly above 1 is accepted into the outer ring),
    * \a c_max >= \a c_min any finite values (swapped when not ordered).
    * \return false, and nothing added, when u < 0, u > 1.01 or a value is not finite. */
  bool
  add (float u, float c_max, float c_min);

  /** Number of samples added since construction or reset(). */
  int
  count () const
  {
    return count_;
  }

  /** Forget every sample. */
  void
  reset ();

  /** Write the normalised histograms into \a out (every value finite, in [0, 1]; the squares
    * of each non-empty ring sum to 1). */
  void
  finish (RingCurvatureSignature56& out) const;

private:
  std::array<float, kRingCurvatureRings * kRingCurvatureCells> weights_{};
  std::array<float, kRingCurvatureRings> ring_weights_{};
  int count_ = 0;
};

} // namespace pcl_symmetry
