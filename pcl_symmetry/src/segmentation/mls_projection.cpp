#include "mls_projection.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace pcl_symmetry {
namespace growing_detail {

MlsProjector::MlsProjector (const PointKdTree& tree, float sigma, int max_neighbours,
                            int min_points)
: tree_ (tree)
, sigma_ (sigma)
, support_radius2_ (4.0f * sigma * sigma)
, max_neighbours_ (std::max (max_neighbours, 3))
, min_points_ (std::max (min_points, 3))
{}

SurfaceSample
MlsProjector::project (const Eigen::Vector3f& query,
                       std::vector<PointKdTree::Match>& scratch) const
{
  SurfaceSample out;
  tree_.nearestKSearch (query, static_cast<std::size_t> (max_neighbours_), scratch);
  const auto& points = tree_.points ();
  const double inv_sigma2 = 1.0 / (static_cast<double> (sigma_) * sigma_);

  // Weighted centroid and covariance (frame centred on the query for precision).
  double weight_sum = 0.0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero ();
  int support = 0;
  for (const auto& m : scratch) {
    if (m.second > support_radius2_)
      break;  // nearest first
    const double w = std::exp (-m.second * inv_sigma2);
    mean += w * (points[m.first] - query).cast<double> ();
    weight_sum += w;
    ++support;
  }
  if (support < min_points_ || weight_sum <= 0.0)
    return out;
  mean /= weight_sum;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero ();
  for (int k = 0; k < support; ++k) {
    const auto& m = scratch[static_cast<std::size_t> (k)];
    const double w = std::exp (-m.second * inv_sigma2);
    const Eigen::Vector3d d = (points[m.first] - query).cast<double> () - mean;
    covariance.noalias () += w * d * d.transpose ();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> pca (covariance);
  const Eigen::Vector3d n = pca.eigenvectors ().col (0);
  const Eigen::Vector3d e1 = pca.eigenvectors ().col (2);
  const Eigen::Vector3d e2 = n.cross (e1);

  // Height field h(u, v) = c0 + c1 u + c2 v + c3 u^2 + c4 uv + c5 v^2 over the tangent plane
  // through the weighted centroid; the plane alone when the support is small.
  const bool quadratic = support >= 10;
  const int terms = quadratic ? 6 : 3;
  Eigen::Matrix<double, 6, 6> normal_matrix = Eigen::Matrix<double, 6, 6>::Zero ();
  Eigen::Matrix<double, 6, 1> rhs = Eigen::Matrix<double, 6, 1>::Zero ();
  for (int k = 0; k < support; ++k) {
    const auto& m = scratch[static_cast<std::size_t> (k)];
    const double w = std::exp (-m.second * inv_sigma2);
    const Eigen::Vector3d d = (points[m.first] - query).cast<double> () - mean;
    const double u = d.dot (e1), v = d.dot (e2), h = d.dot (n);
    Eigen::Matrix<double, 6, 1> basis;
    basis << 1.0, u, v, u * u, u * v, v * v;
    normal_matrix.topLeftCorner (terms, terms).noalias () +=
        w * basis.head (terms) * basis.head (terms).transpose ();
    rhs.head (terms) += w * h * basis.head (terms);
  }
  Eigen::Matrix<double, 6, 1> c = Eigen::Matrix<double, 6, 1>::Zero ();
  if (quadratic) {
    const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> solver (normal_matrix);
    if (solver.info () == Eigen::Success)
      c = solver.solve (rhs);
  }
  else {
    const Eigen::LDLT<Eigen::Matrix3d> solver (normal_matrix.topLeftCorner<3, 3> ());
    if (solver.info () == Eigen::Success)
      c.head<3> () = solver.solve (rhs.head<3> ());
  }
  if (!c.allFinite ())
    c.setZero ();

  // The query in the frame: (u, v, w) relative to the centroid.
  const Eigen::Vector3d q = -mean;
  const double u = q.dot (e1), v = q.dot (e2);
  const double h = c[0] + c[1] * u + c[2] * v + c[3] * u * u + c[4] * u * v + c[5] * v * v;
  const double hu = c[1] + 2.0 * c[3] * u + c[4] * v;
  const double hv = c[2] + c[4] * u + 2.0 * c[5] * v;
  const Eigen::Vector3d on_surface = mean + u * e1 + v * e2 + h * n;
  out.valid = true;
  out.position = query + on_surface.cast<float> ();
  out.normal = (n - hu * e1 - hv * e2).normalized ().cast<float> ();
  return out;
}

} // namespace growing_detail
} // namespace pcl_symmetry
