#include <pcl_symmetry/features/slippage_analysis.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <limits>

namespace pcl_symmetry {

void
SlippageMoments::add (const Eigen::Vector3d& p, const Eigen::Vector3d& n)
{
  Vector6d v;
  v.head<3> () = p.cross (n);
  v.tail<3> () = n;
  outer.selfadjointView<Eigen::Lower> ().rankUpdate (v);
  sum_points += p;
  ++count;
}

Eigen::Vector3d
SlippageMoments::centroid () const
{
  return count > 0 ? Eigen::Vector3d (sum_points / count) : Eigen::Vector3d::Zero ();
}

Matrix6d
slippageMatrix (const SlippageMoments& moments, double scale)
{
  if (moments.count == 0)
    return Matrix6d::Zero ();
  const Eigen::Vector3d c = moments.centroid ();
  Eigen::Matrix3d c_cross;
  c_cross << 0.0, -c.z (), c.y (), c.z (), 0.0, -c.x (), -c.y (), c.x (), 0.0;
  // v' = M v with v = [p x n; n]: (p - c) x n = p x n - c x n.
  Matrix6d m = Matrix6d::Identity ();
  m.topLeftCorner<3, 3> () /= scale;
  m.topRightCorner<3, 3> () = -c_cross / scale;
  const Matrix6d outer = moments.outer.selfadjointView<Eigen::Lower> ();
  return m * outer * m.transpose () / static_cast<double> (moments.count);
}

SlippageAnalysis
analyseSlippage (const Matrix6d& c, double slippable_ratio)
{
  SlippageAnalysis analysis;
  const Eigen::SelfAdjointEigenSolver<Matrix6d> solver (c);
  if (solver.info () != Eigen::Success) {
    analysis.uniqueness = std::numeric_limits<double>::quiet_NaN ();
    return analysis;
  }
  // Round-off can make a zero eigenvalue slightly negative.
  analysis.eigenvalues = solver.eigenvalues ().cwiseMax (0.0);
  analysis.eigenvectors = solver.eigenvectors ();
  const double lambda_max = analysis.eigenvalues[5];
  if (!(lambda_max > 0.0)) {
    analysis.uniqueness = std::numeric_limits<double>::quiet_NaN ();
    return analysis;
  }
  analysis.uniqueness = analysis.eigenvalues[0] / lambda_max;
  analysis.num_slippable = 0;
  for (int i = 0; i < 6; ++i)
    if (analysis.eigenvalues[i] < slippable_ratio * lambda_max)
      ++analysis.num_slippable;
  return analysis;
}

double
slippageUniqueness (const Matrix6d& c)
{
  const Eigen::SelfAdjointEigenSolver<Matrix6d> solver (c, Eigen::EigenvaluesOnly);
  if (solver.info () != Eigen::Success)
    return std::numeric_limits<double>::quiet_NaN ();
  const double lambda_max = solver.eigenvalues ()[5];
  if (!(lambda_max > 0.0))
    return std::numeric_limits<double>::quiet_NaN ();
  return std::max (solver.eigenvalues ()[0], 0.0) / lambda_max;
}

} // namespace pcl_symmetry
