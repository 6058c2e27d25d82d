#pragma once

/** \file instance_pose_graph.h  Joint refinement of an instance set's transforms from pairwise
  * alignments (a linearised pose graph, as in multi-view registration: Pulli 1999,
  * "Multiview registration for large data sets").
  *
  * Aligning every instance onto one reference alone leaves directions the two regions do not
  * constrain where the discrete match put them: on a facade scanned from the street, a window
  * far to the right of the reference shows the other jamb, so the pair has nothing that fixes
  * the slide along the wall. Its neighbours, seen from a similar angle, do. Each pairwise ICP
  * gives a correction with its information matrix (the Gauss-Newton Hessian A^T A of the
  * point-to-plane residuals, whose null space is the slide); solving all pairs of a set
  * together carries the constraints along the chain of neighbours. */

#include <pcl_symmetry/exports.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

namespace pcl_symmetry {

/** \brief A twist (small rigid motion): rotation vector omega (radians) first, then the
  * translation v (metres) of the point it is taken about: x -> x + omega x (x - c) + v. */
using Twist = Eigen::Matrix<double, 6, 1>;

/** \brief One pairwise alignment of instance \a from onto instance \a to. */
struct PCL_SYMMETRY_EXPORT PairAlignment
{
  /** Instances, indices into the \a centres of solveInstancePoseGraph (). */
  int from = 0;
  int to = 0;
  /** The map of instance \a from onto \a to at the time of the alignment: T_to T_from^-1 (a
    * rigid motion, possibly mirroring). */
  Eigen::Affine3d map = Eigen::Affine3d::Identity ();
  /** The point the correction is taken about (metres; where the aligned points lie, e.g. the
    * centroid of the mapped source). */
  Eigen::Vector3d centre = Eigen::Vector3d::Zero ();
  /** The correction the alignment found, applied after \a map, as a twist about \a centre. */
  Twist correction = Twist::Zero ();
  /** Its information (6 x 6, symmetric positive semi-definite, same order as the twist): e.g.
    * A^T A of point-to-plane ICP, sum over pairs of a a^T with a = [(y - centre) x n ; n]. */
  Eigen::Matrix<double, 6, 6> information = Eigen::Matrix<double, 6, 6>::Zero ();
};

/** \brief Corrections delta_k of every instance's transform (T_k <- exp (delta_k) T_k, each a
  * twist about its \a centres[k]) that agree best with all \a pairs: the least-squares solution,
  * linearised at the current transforms, of
  *   sum over pairs (from i, to j) of r^T W r,  r = delta_j - Ad_map (delta_i) - correction,
  * all twists about the pair's centre, W its information; plus \a damping x the diagonal of each
  * instance's accumulated information as a prior towards zero (Levenberg), so that directions
  * no pair constrains stay put.
  * \param[in] centres per instance, the point its correction is taken about (metres)
  * \param[in] fixed the instance that keeps its transform (the urshape's reference): the
  *   gauge; its correction is zero
  * \param[in] pairs the alignments; pairs naming an instance out of range are ignored
  * \param[in] damping relative prior, e.g. 1e-3 (>= 0)
  * \return one twist per entry of \a centres; zero for \a fixed and for instances no pair
  *   reaches. */
PCL_SYMMETRY_EXPORT std::vector<Twist>
solveInstancePoseGraph (const std::vector<Eigen::Vector3d>& centres, int fixed,
                        const std::vector<PairAlignment>& pairs, double damping = 1e-3);

/** \brief The rigid motion of \a twist taken about \a centre: x -> R (x - centre) + centre + v,
  * R the rotation by the rotation vector. */
PCL_SYMMETRY_EXPORT Eigen::Affine3d
twistMotion (const Twist& twist, const Eigen::Vector3d& centre);

/** \brief The twist about \a centre of a rigid motion (rotation vector of its rotation, and the
  * displacement of \a centre): the inverse of twistMotion (). */
PCL_SYMMETRY_EXPORT Twist
motionTwist (const Eigen::Affine3d& motion, const Eigen::Vector3d& centre);

} // namespace pcl_symmetry
