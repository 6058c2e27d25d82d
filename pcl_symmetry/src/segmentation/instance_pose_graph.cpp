/** \file instance_pose_graph.cpp  Linearised pose graph over an instance set's transforms
  * (instance_pose_graph.h). */

#include <pcl_symmetry/segmentation/instance_pose_graph.h>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <cmath>

namespace pcl_symmetry {

namespace {

using Matrix6d = Eigen::Matrix<double, 6, 6>;

Eigen::Matrix3d
skew (const Eigen::Vector3d& a)
{
  Eigen::Matrix3d m;
  m << 0.0, -a.z (), a.y (), a.z (), 0.0, -a.x (), -a.y (), a.x (), 0.0;
  return m;
}

/** Re-expresses a twist about \a from as a twist about \a to: v' = v + omega x (to - from). */
Matrix6d
moveTwist (const Eigen::Vector3d& from, const Eigen::Vector3d& to)
{
  Matrix6d m = Matrix6d::Identity ();
  m.bottomLeftCorner<3, 3> () = -skew (to - from);
  return m;
}

/** The twist of map o exp (delta) o map^-1 for delta about \a centre, as a twist about
  * map (centre): (s R omega, R v), s = det R (a rotation vector is a pseudovector, so a
  * mirroring map turns it the other way). */
Matrix6d
conjugate (const Eigen::Affine3d& map)
{
  Eigen::Matrix3d r = map.linear ();
  const double det = r.determinant ();
  // A similarity's scale does not belong to the adjoint of its motion.
  r /= std::cbrt (std::abs (det));
  Matrix6d m = Matrix6d::Zero ();
  m.topLeftCorner<3, 3> () = (det < 0.0 ? -1.0 : 1.0) * r;
  m.bottomRightCorner<3, 3> () = r;
  return m;
}

} // namespace

Eigen::Affine3d
twistMotion (const Twist& twist, const Eigen::Vector3d& centre)
{
  const Eigen::Vector3d omega = twist.head<3> ();
  Eigen::Affine3d motion = Eigen::Affine3d::Identity ();
  const double angle = omega.norm ();
  if (angle > 0.0)
    motion.linear () = Eigen::AngleAxisd (angle, omega / angle).toRotationMatrix ();
  motion.translation () = centre + twist.tail<3> () - motion.linear () * centre;
  return motion;
}

Twist
motionTwist (const Eigen::Affine3d& motion, const Eigen::Vector3d& centre)
{
  const Eigen::AngleAxisd rotation (motion.linear ());
  Twist twist;
  twist.head<3> () = rotation.angle () * rotation.axis ();
  twist.tail<3> () = motion * centre - centre;
  return twist;
}

std::vector<Twist>
solveInstancePoseGraph (const std::vector<Eigen::Vector3d>& centres, int fixed,
                        const std::vector<PairAlignment>& pairs, double damping)
{
  const int n = static_cast<int> (centres.size ());
  std::vector<Twist> deltas (centres.size (), Twist::Zero ());
  // Unknowns: every instance but the fixed one that some usable pair names.
  std::vector<int> block (centres.size (), -1);
  int blocks = 0;
  auto usable = [n] (const PairAlignment& pair) {
    return pair.from >= 0 && pair.from < n && pair.to >= 0 && pair.to < n && pair.from != pair.to &&
           pair.information.allFinite () && pair.correction.allFinite () && pair.map.matrix ().allFinite ();
  };
  for (const PairAlignment& pair : pairs)
    if (usable (pair))
      for (const int k : {pair.from, pair.to})
        if (k != fixed && block[static_cast<std::size_t> (k)] < 0)
          block[static_cast<std::size_t> (k)] = blocks++;
  if (blocks == 0)
    return deltas;

  // Normal equations, 6 x 6 blocks: for r = A_to delta_to + A_from delta_from - correction,
  // N += A_p^T W A_q and b += A_p^T W correction over p, q in {to, from}.
  std::vector<Matrix6d> dense (static_cast<std::size_t> (blocks) * blocks, Matrix6d::Zero ());
  std::vector<char> touched (dense.size (), 0);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero (6 * blocks);
  for (const PairAlignment& pair : pairs) {
    if (!usable (pair))
      continue;
    const Eigen::Matrix<double, 6, 6> w = 0.5 * (pair.information + pair.information.transpose ());
    const Matrix6d a_to = moveTwist (centres[static_cast<std::size_t> (pair.to)], pair.centre);
    const Matrix6d a_from =
        -moveTwist (pair.map * centres[static_cast<std::size_t> (pair.from)], pair.centre) * conjugate (pair.map);
    const int ids[2] = {block[static_cast<std::size_t> (pair.to)], block[static_cast<std::size_t> (pair.from)]};
    const Matrix6d* jac[2] = {&a_to, &a_from};
    for (int p = 0; p < 2; ++p) {
      if (ids[p] < 0)
        continue;
      rhs.segment<6> (6 * ids[p]) += jac[p]->transpose () * w * pair.correction;
      for (int q = 0; q < 2; ++q) {
        if (ids[q] < 0)
          continue;
        const std::size_t at = static_cast<std::size_t> (ids[p]) * blocks + ids[q];
        dense[at] += jac[p]->transpose () * w * *jac[q];
        touched[at] = 1;
      }
    }
  }

  double largest = 0.0;
  for (int b = 0; b < blocks; ++b)
    largest = std::max (largest, dense[static_cast<std::size_t> (b) * blocks + b].diagonal ().maxCoeff ());
  const double floor = 1e-12 * std::max (largest, 1e-300);
  std::vector<Eigen::Triplet<double>> entries;
  for (int p = 0; p < blocks; ++p)
    for (int q = 0; q < blocks; ++q) {
      const std::size_t at = static_cast<std::size_t> (p) * blocks + q;
      if (!touched[at] && p != q)
        continue;
      Matrix6d m = dense[at];
      if (p == q)
        for (int d = 0; d < 6; ++d)
          m (d, d) += std::max (0.0, damping) * m (d, d) + floor;
      for (int r = 0; r < 6; ++r)
        for (int c = 0; c < 6; ++c)
          if (m (r, c) != 0.0)
            entries.emplace_back (6 * p + r, 6 * q + c, m (r, c));
    }
  Eigen::SparseMatrix<double> normal (6 * blocks, 6 * blocks);
  normal.setFromTriplets (entries.begin (), entries.end ());
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver (normal);
  if (solver.info () != Eigen::Success)
    return deltas;
  const Eigen::VectorXd x = solver.solve (rhs);
  if (solver.info () != Eigen::Success || !x.allFinite ())
    return deltas;
  for (int k = 0; k < n; ++k)
    if (block[static_cast<std::size_t> (k)] >= 0)
      deltas[static_cast<std::size_t> (k)] = x.segment<6> (6 * block[static_cast<std::size_t> (k)]);
  return deltas;
}

} // namespace pcl_symmetry
