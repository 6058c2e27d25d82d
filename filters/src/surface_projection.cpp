/** \file surface_projection.cpp  projectOntoSurface () and estimateSurfaceNoise (). */

#include <pcl_symmetry/filters/surface_projection.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

namespace pcl_symmetry {

namespace {

/** Weighted plane fit: centroid \a c and unit normal \a n (smallest eigenvector). */
bool
fitPlane (const std::vector<Eigen::Vector3f>& points, const std::vector<PointKdTree::Match>& found,
          const std::vector<double>& weights, Eigen::Vector3d& c, Eigen::Vector3d& n)
{
  double total = 0.0;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero ();
  for (std::size_t i = 0; i < found.size (); ++i) {
    total += weights[i];
    sum += weights[i] * points[found[i].first].cast<double> ();
  }
  if (!(total > 0.0))
    return false;
  c = sum / total;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero ();
  for (std::size_t i = 0; i < found.size (); ++i) {
    const Eigen::Vector3d d = points[found[i].first].cast<double> () - c;
    covariance.noalias () += weights[i] * d * d.transpose ();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver (covariance);
  if (solver.info () != Eigen::Success || !(solver.eigenvalues ()[1] > 0.0))
    return false;
  n = solver.eigenvectors ().col (0).normalized ();
  return n.allFinite ();
}

SurfaceSample
projectOne (const PointKdTree& tree, const Eigen::Vector3f& query,
            const SurfaceProjectionOptions& options, std::vector<PointKdTree::Match>& found,
            std::vector<PointKdTree::Match>& initial, std::vector<double>& w0,
            std::vector<double>& w)
{
  SurfaceSample sample;
  sample.point = query;
  const std::vector<Eigen::Vector3f>& points = tree.points ();
  double h = options.radius;
  tree.radiusSearch (query, static_cast<float> (h), found);
  if (found.size () < static_cast<std::size_t> (options.min_neighbours)) {
    tree.nearestKSearch (query, static_cast<std::size_t> (options.min_neighbours), found);
    if (!found.empty ())
      h = std::max (h, 1.01 * std::sqrt (static_cast<double> (found.back ().second)));
  }
  if (found.size () < 3)
    return sample;
  const double h2 = h * h;
  w0.resize (found.size ());
  for (std::size_t i = 0; i < found.size (); ++i) {
    const double t = std::max (0.0, 1.0 - static_cast<double> (found[i].second) / h2);
    w0[i] = t * t + 1e-6;
  }
  // Reweighted plane fits from one start: exp (-(r / sigma_r)^2) times the MLS weight.
  const double inv_sigma2 =
      options.iterations > 0 ? 1.0 / (options.residual_scale * options.residual_scale) : 0.0;
  const auto refine = [&] (Eigen::Vector3d& c, Eigen::Vector3d& n, std::vector<double>& weights) {
    weights = w0;
    for (int iteration = 0; iteration < options.iterations; ++iteration) {
      double total = 0.0;
      for (std::size_t i = 0; i < found.size (); ++i) {
        const double r = n.dot (points[found[i].first].cast<double> () - c);
        weights[i] = w0[i] * std::exp (-r * r * inv_sigma2);
        total += weights[i];
      }
      if (!(total > 1e-9)) {
        weights = w0;
        return 0.0;
      }
      Eigen::Vector3d c_next, n_next;
      if (!fitPlane (points, found, weights, c_next, n_next))
        break;
      c = c_next;
      n = n_next;
    }
    // The score of this plane: the weight it keeps (its inliers).
    double kept = 0.0;
    for (std::size_t i = 0; i < found.size (); ++i) {
      const double r = n.dot (points[found[i].first].cast<double> () - c);
      kept += w0[i] * std::exp (-r * r * inv_sigma2);
    }
    return kept;
  };
  // Two starts: the plain MLS plane of the whole neighbourhood, and the plane of a small patch
  // around the query (on the query's own face near an edge); the plane keeping more weight wins.
  Eigen::Vector3d c, n;
  if (!fitPlane (points, found, w0, c, n))
    return sample;
  if (options.iterations > 0) {
    const double score = refine (c, n, w);
    tree.nearestKSearch (query, static_cast<std::size_t> (options.initial_neighbours), initial);
    std::vector<double> ones (initial.size (), 1.0);
    Eigen::Vector3d c_patch, n_patch;
    if (initial.size () >= 3 && fitPlane (points, initial, ones, c_patch, n_patch)) {
      std::vector<double> w_patch;
      const double patch_score = refine (c_patch, n_patch, w_patch);
      if (patch_score > score) {
        c = c_patch;
        n = n_patch;
        w.swap (w_patch);
      }
    }
  }
  else
    w = w0;

  // The local frame (u, v, n) at c, and the height field over it.
  Eigen::Vector3d u = n.unitOrthogonal ();
  Eigen::Vector3d v = n.cross (u);
  const Eigen::Vector3d q = query.cast<double> ();
  const double xq = u.dot (q - c) / h;
  const double yq = v.dot (q - c) / h;
  Eigen::Matrix<double, 6, 1> coefficients = Eigen::Matrix<double, 6, 1>::Zero ();
  double max_weight = 0.0;
  for (double weight : w)
    max_weight = std::max (max_weight, weight);
  int support = 0;
  for (double weight : w)
    support += weight > 0.1 * max_weight ? 1 : 0;
  bool quadratic = options.polynomial_order >= 2 && support >= 10;
  if (quadratic) {
    Eigen::Matrix<double, 6, 6> normal_matrix = Eigen::Matrix<double, 6, 6>::Zero ();
    Eigen::Matrix<double, 6, 1> rhs = Eigen::Matrix<double, 6, 1>::Zero ();
    for (std::size_t i = 0; i < found.size (); ++i) {
      const Eigen::Vector3d d = points[found[i].first].cast<double> () - c;
      const double x = u.dot (d) / h, y = v.dot (d) / h, z = n.dot (d);
      Eigen::Matrix<double, 6, 1> basis;
      basis << 1.0, x, y, x * x, x * y, y * y;
      normal_matrix.noalias () += w[i] * basis * basis.transpose ();
      rhs.noalias () += w[i] * z * basis;
    }
    const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt (normal_matrix);
    const double largest = ldlt.vectorD ().cwiseAbs ().maxCoeff ();
    const double smallest = ldlt.vectorD ().cwiseAbs ().minCoeff ();
    if (ldlt.info () == Eigen::Success && smallest > 1e-8 * largest) {
      coefficients = ldlt.solve (rhs);
      quadratic = coefficients.allFinite ();
    }
    else
      quadratic = false;
    if (!quadratic)
      coefficients.setZero ();
  }
  const auto height = [&] (double x, double y) {
    return coefficients[0] + coefficients[1] * x + coefficients[2] * y +
           coefficients[3] * x * x + coefficients[4] * x * y + coefficients[5] * y * y;
  };
  double residual2 = 0.0, total = 0.0;
  for (std::size_t i = 0; i < found.size (); ++i) {
    const Eigen::Vector3d d = points[found[i].first].cast<double> () - c;
    const double r = n.dot (d) - height (u.dot (d) / h, v.dot (d) / h);
    residual2 += w[i] * r * r;
    total += w[i];
  }
  const double hx = (coefficients[1] + 2.0 * coefficients[3] * xq + coefficients[4] * yq) / h;
  const double hy = (coefficients[2] + coefficients[4] * xq + 2.0 * coefficients[5] * yq) / h;
  const Eigen::Vector3d projected = c + xq * h * u + yq * h * v + height (xq, yq) * n;
  const Eigen::Vector3d normal = (n - hx * u - hy * v).normalized ();
  if (!projected.allFinite () || !normal.allFinite ())
    return sample;
  sample.point = projected.cast<float> ();
  sample.normal = normal.cast<float> ();
  sample.residual = static_cast<float> (std::sqrt (residual2 / std::max (total, 1e-300)));
  sample.support = support;
  sample.valid = true;
  return sample;
}

} // namespace

std::vector<SurfaceSample>
projectOntoSurface (const PointKdTree& tree, const std::vector<Eigen::Vector3f>& queries,
                    const SurfaceProjectionOptions& options)
{
  if (!(std::isfinite (options.radius) && options.radius > 0.0))
    throw std::invalid_argument ("projectOntoSurface: radius must be > 0, got " +
                                 std::to_string (options.radius));
  if (options.iterations > 0 &&
      !(std::isfinite (options.residual_scale) && options.residual_scale > 0.0))
    throw std::invalid_argument ("projectOntoSurface: residual_scale must be > 0, got " +
                                 std::to_string (options.residual_scale));
  if (options.min_neighbours < 6 || options.initial_neighbours < 3 || options.iterations < 0 ||
      options.polynomial_order < 1 || options.polynomial_order > 2)
    throw std::invalid_argument ("projectOntoSurface: min_neighbours >= 6, initial_neighbours "
                                 ">= 3, iterations >= 0 and polynomial_order 1 or 2 needed");
  std::vector<SurfaceSample> samples (queries.size ());
  if (tree.size () < 3)
    return samples;
  const long n = static_cast<long> (queries.size ());
#pragma omp parallel
  {
    std::vector<PointKdTree::Match> found, initial;
    std::vector<double> w0, w;
#pragma omp for schedule(dynamic, 256)
    for (long i = 0; i < n; ++i)
      samples[static_cast<std::size_t> (i)] =
          projectOne (tree, queries[static_cast<std::size_t> (i)], options, found, initial, w0, w);
  }
  return samples;
}

double
estimateSurfaceNoise (const PointKdTree& tree, int k, std::size_t max_queries)
{
  const std::size_t size = tree.size ();
  if (k < 4 || size < static_cast<std::size_t> (k) || max_queries == 0)
    return 0.0;
  const std::size_t stride = std::max<std::size_t> (1, size / max_queries);
  std::vector<double> distances;
  std::vector<PointKdTree::Match> found;
  for (std::size_t i = 0; i < size; i += stride) {
    const Eigen::Vector3f& p = tree.points ()[i];
    tree.nearestKSearch (p, static_cast<std::size_t> (k), found);
    std::vector<double> ones (found.size (), 1.0);
    Eigen::Vector3d c, n;
    if (!fitPlane (tree.points (), found, ones, c, n))
      continue;
    distances.push_back (std::abs (n.dot (p.cast<double> () - c)));
  }
  if (distances.empty ())
    return 0.0;
  const std::size_t middle = distances.size () / 2;
  std::nth_element (distances.begin (), distances.begin () + static_cast<long> (middle),
                    distances.end ());
  // 1.4826 x median: sigma of a Gaussian; the plane through k points absorbs 3 of k degrees.
  const double correction = std::sqrt (static_cast<double> (k) / static_cast<double> (k - 3));
  return 1.4826 * distances[middle] * correction;
}

} // namespace pcl_symmetry
