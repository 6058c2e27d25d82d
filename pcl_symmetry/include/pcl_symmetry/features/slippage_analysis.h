#pragma once

#include <pcl_symmetry/exports.h>

#include <Eigen/Core>

namespace pcl_symmetry {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector6d = Eigen::Matrix<double, 6, 1>;

/** \brief Running sums from which the slippage matrix of a neighbourhood follows for any
  * centre (Gelfand and Guibas 2004, "Shape segmentation using local slippage analysis").
  *
  * The slippage matrix of points p_j with unit normals n_j, centred on c and scaled by r, is
  *   C = 1/m sum_j v_j v_j^T,  v_j = [ ((p_j - c) / r) x n_j ; n_j ]   (6 x 1).
  * Since v_j = M [p_j x n_j ; n_j] with M = [ I/r, -[c]x / r ; 0, I ], it suffices to sum the
  * raw outer products S = sum_j [p_j x n_j; n_j][p_j x n_j; n_j]^T together with sum_j p_j and m;
  * C = M S M^T / m then holds for the mean c and any r. This lets one neighbourhood query,
  * sorted by distance, serve every scale of a multi-scale analysis (prefix sums).
  *
  * Add points relative to a nearby origin (the query point) so that the sums stay well
  * conditioned; the result does not depend on that origin.
  */
struct PCL_SYMMETRY_EXPORT SlippageMoments
{
  Matrix6d outer = Matrix6d::Zero ();
  Eigen::Vector3d sum_points = Eigen::Vector3d::Zero ();
  int count = 0;

  /** Add a point \a p (metres, relative to the common origin) with unit normal \a n. */
  void
  add (const Eigen::Vector3d& p, const Eigen::Vector3d& n);

  /** \return the centroid of the points added (relative to the common origin). */
  Eigen::Vector3d
  centroid () const;
};

/** \brief The slippage matrix C (6x6, symmetric, rotations first) of the points in
  * \a moments, centred on their centroid and scaled by \a scale (metres, > 0; usually the
  * neighbourhood radius), averaged over the points. Zero when \a moments is empty. */
PCL_SYMMETRY_EXPORT Matrix6d
slippageMatrix (const SlippageMoments& moments, double scale);

/** The eigen-analysis of a slippage matrix. */
struct PCL_SYMMETRY_EXPORT SlippageAnalysis
{
  /** Eigenvalues of C, ascending. */
  Vector6d eigenvalues = Vector6d::Zero ();
  /** Matching eigenvectors (columns): the rigid motions [rotation; translation]; the first
    * num_slippable columns are the slippable motions. */
  Matrix6d eigenvectors = Matrix6d::Identity ();
  /** Number of eigenvalues below slippable_ratio * lambda_max (0..6). */
  int num_slippable = 6;
  /** lambda_min / lambda_max in [0, 1]: 1 = self-alignment perfectly conditioned, 0 = the
    * patch slides along itself. NaN for a zero matrix. */
  double uniqueness = 0.0;
};

/** \brief Eigen-decompose the slippage matrix \a c.
  * \param[in] slippable_ratio an eigenvalue lambda_i < slippable_ratio * lambda_max counts as
  *            a slippable motion (default 0.01: the patch is 10x less constrained along it,
  *            in the sense of the square root, than along its stiffest motion). */
PCL_SYMMETRY_EXPORT SlippageAnalysis
analyseSlippage (const Matrix6d& c, double slippable_ratio = 0.01);

/** \brief Only the uniqueness lambda_min / lambda_max of the slippage matrix \a c (6x6,
  * symmetric), as analyseSlippage () gives it, without the eigenvectors (about 3x faster: the
  * multi-scale keypoint detector evaluates it at every sample). NaN for a zero matrix. */
PCL_SYMMETRY_EXPORT double
slippageUniqueness (const Matrix6d& c);

} // namespace pcl_symmetry
