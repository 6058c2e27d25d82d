/** \file surface_projection.cpp  projectOntoSurface () and estimateSurfaceNoise (). */

#include <pcl_symmetry/filters/surface_projection.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <map>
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

/** A refined plane start: centroid, unit normal, final reweighting weights (per neighbour),
  * the weight it keeps. */
struct Candidate
{
  Eigen::Vector3d c = Eigen::Vector3d::Zero ();
  Eigen::Vector3d n = Eigen::Vector3d::UnitZ ();
  std::vector<double> weights;
  double kept = 0.0;
};

/** Reusable buffers of one thread. */
struct Workspace
{
  std::vector<PointKdTree::Match> found, initial, patch;
  std::vector<double> w0, w, ones, seed_distance;
  std::vector<Candidate> candidates;
};

/** A neighbourhood of one sheet keeps about 1 / sqrt (1 + 2 (sigma / sigma_r)^2) of its MLS
  * weight under the residual weight: 0.87 with Gaussian noise sigma and sigma_r = 2.5 sigma.
  * A best plane keeping less than this share, or one the query is not an inlier of, means the
  * neighbourhood holds more than one sheet (an edge, a step) or an off-sheet query. */
constexpr double kOneSheetShare = 0.75;
/** The extra starts in such a neighbourhood, at points spread by farthest point sampling. */
constexpr int kSheetStarts = 4;
/** Their reweighting runs to convergence, at most this many iterations. */
constexpr int kSheetIterations = 20;
/** A point is an inlier of a plane when its residual weight is at least e^-1: |r| <= sigma_r. */
const double kInlier = std::exp (-1.0);

/** true for the match of the query itself (the query is one of the tree's points): it
  * confirms no plane and, near an edge, stays out of its own height field. */
inline bool
isQuery (const PointKdTree::Match& match)
{
  return match.second == 0.0f;
}

/** How far plane \a b is from plane \a a within the radius \a h of a's centroid: the
  * normals' difference (sign ignored) times h plus the offset of b's centroid (metres). */
inline double
planeDistance (const Candidate& a, const Candidate& b, double h)
{
  return (b.n - (b.n.dot (a.n) < 0.0 ? -a.n : a.n)).norm () * h + std::abs (a.n.dot (b.c - a.c));
}

/** \brief Reweighted plane fit from the start (c, n): up to \a max_iterations fits with the
  * weights w0_i exp (-(r_i / sigma_r)^2), stopping once the plane moves by less than 1 % of
  * sigma_r anywhere within the radius \a h.
  * \param[in] points, found, w0 the neighbourhood (tree points, matches, MLS weights)
  * \param[in] sigma_r the residual scale (metres, > 0); \param[in] h the radius (metres)
  * \param[in,out] candidate the start (c, n) in, the refined plane, weights and kept out:
  *                kept = sum of w0_i exp (-(r_i / sigma_r)^2) over the points but the query. */
void
refinePlane (const std::vector<Eigen::Vector3f>& points, const std::vector<PointKdTree::Match>& found,
             const std::vector<double>& w0, double sigma_r, double h, int max_iterations,
             Candidate& candidate)
{
  const double inv_sigma2 = 1.0 / (sigma_r * sigma_r);
  Eigen::Vector3d& c = candidate.c;
  Eigen::Vector3d& n = candidate.n;
  std::vector<double>& weights = candidate.weights;
  weights = w0;
  for (int iteration = 0; iteration < max_iterations; ++iteration) {
    double total = 0.0;
    for (std::size_t i = 0; i < found.size (); ++i) {
      const double r = n.dot (points[found[i].first].cast<double> () - c);
      weights[i] = w0[i] * std::exp (-r * r * inv_sigma2);
      total += weights[i];
    }
    if (!(total > 1e-9)) {
      weights = w0;
      candidate.kept = 0.0;
      return;
    }
    Candidate next;
    if (!fitPlane (points, found, weights, next.c, next.n))
      break;
    const double change = planeDistance (candidate, next, h);
    c = next.c;
    n = next.n;
    if (change < 0.01 * sigma_r)
      break;
  }
  candidate.kept = 0.0;
  for (std::size_t i = 0; i < found.size (); ++i)
    if (!isQuery (found[i])) {
      const double r = n.dot (points[found[i].first].cast<double> () - c);
      candidate.kept += w0[i] * std::exp (-r * r * inv_sigma2);
    }
}

/** \brief The sheet of the query in a neighbourhood of several (an edge, a step), and the
  * weights of its height field.
  *
  * The dominant sheet is the candidate keeping the most weight. When the query is not an
  * inlier of it, every other candidate keeping the query is checked for being a sheet of its
  * own: the candidates keeping more weight (the dominant one among them) explain a share of
  * each neighbour, 1 - prod (1 - their residual weights), and the candidate owns the rest of
  * its residual weight; it is a sheet when it owns at least half of each of 3 neighbours besides
  * the query. A bevel across an edge, or a plane tilted through an off-sheet query, owns little:
  * the faces explain its points. The query goes to the sheet owning the most MLS weight, or,
  * when there is none, is an outlier of the dominant sheet and goes onto it. The height field
  * weights are the sheet's reweighting weights without the query itself: near an edge the
  * quadratic would bend to the query's own offset.
  *
  * \param[in] points, found, w0 the neighbourhood (tree points, matches, MLS weights)
  * \param[in] q the query (metres)
  * \param[in] sigma_r the residual scale (metres, > 0)
  * \param[in] candidates, num_candidates the refined starts (num_candidates >= 1)
  * \param[out] weights the height field weights, per match of \a found
  * \return the index of the query's sheet in \a candidates. */
std::size_t
chooseSheet (const std::vector<Eigen::Vector3f>& points, const std::vector<PointKdTree::Match>& found,
             const std::vector<double>& w0, const Eigen::Vector3d& q, double sigma_r,
             const std::vector<Candidate>& candidates, std::size_t num_candidates,
             std::vector<double>& weights)
{
  const double inv_sigma2 = 1.0 / (sigma_r * sigma_r);
  const auto residual_weight = [&] (const Candidate& plane, const Eigen::Vector3d& x) {
    const double r = plane.n.dot (x - plane.c);
    return std::exp (-r * r * inv_sigma2);
  };
  // Candidate k ranks before l: it keeps more weight (ties: the earlier start).
  const auto larger = [&] (std::size_t k, std::size_t l) {
    return candidates[k].kept > candidates[l].kept ||
           (candidates[k].kept == candidates[l].kept && k < l);
  };
  std::size_t dominant = 0;
  for (std::size_t k = 1; k < num_candidates; ++k)
    if (larger (k, dominant))
      dominant = k;
  std::size_t chosen = dominant;
  if (residual_weight (candidates[dominant], q) < kInlier) {
    double best_own = 0.0;
    for (std::size_t k = 0; k < num_candidates; ++k) {
      if (k == dominant || residual_weight (candidates[k], q) < kInlier)
        continue;
      int own_count = 0;
      double own_weight = 0.0;
      for (std::size_t i = 0; i < found.size (); ++i) {
        if (isQuery (found[i]))
          continue;
        const Eigen::Vector3d x = points[found[i].first].cast<double> ();
        double own = residual_weight (candidates[k], x);
        for (std::size_t l = 0; l < num_candidates && own > 0.0; ++l)
          if (larger (l, k))
            own *= 1.0 - residual_weight (candidates[l], x);
        own_count += own >= 0.5 ? 1 : 0;
        own_weight += w0[i] * own;
      }
      if (own_count >= 3 && own_weight > best_own) {
        best_own = own_weight;
        chosen = k;
      }
    }
  }
  weights = candidates[chosen].weights;
  for (std::size_t i = 0; i < found.size (); ++i)
    if (isQuery (found[i]))
      weights[i] = 0.0;
  return chosen;
}

SurfaceSample
projectOne (const PointKdTree& tree, const Eigen::Vector3f& query,
            const SurfaceProjectionOptions& options, Workspace& ws)
{
  SurfaceSample sample;
  sample.point = query;
  const std::vector<Eigen::Vector3f>& points = tree.points ();
  std::vector<PointKdTree::Match>& found = ws.found;
  std::vector<double>& w0 = ws.w0;
  std::vector<double>& w = ws.w;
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
  double total_w0 = 0.0; // the query's own weight left out
  for (std::size_t i = 0; i < found.size (); ++i) {
    const double t = std::max (0.0, 1.0 - static_cast<double> (found[i].second) / h2);
    w0[i] = t * t + 1e-6;
    total_w0 += isQuery (found[i]) ? 0.0 : w0[i];
  }
  const Eigen::Vector3d q = query.cast<double> ();
  Eigen::Vector3d c, n;
  bool several_sheets = false;
  if (options.iterations > 0) {
    const double sigma_r = options.residual_scale;
    std::vector<Candidate>& candidates = ws.candidates;
    std::size_t num_candidates = 0;
    ws.ones.assign (std::max (found.size (), static_cast<std::size_t> (options.initial_neighbours)), 1.0);
    // A start: the plane of \a patch (weights \a patch_weights), refined.
    const auto try_start = [&] (const std::vector<PointKdTree::Match>& patch,
                                const std::vector<double>& patch_weights, int max_iterations) {
      if (candidates.size () <= num_candidates)
        candidates.resize (num_candidates + 1);
      Candidate& candidate = candidates[num_candidates];
      if (patch.size () < 3 || !fitPlane (points, patch, patch_weights, candidate.c, candidate.n))
        return;
      // A start within sigma_r of a refined plane across the neighbourhood would end there.
      for (std::size_t k = 0; k < num_candidates; ++k)
        if (planeDistance (candidates[k], candidate, h) < sigma_r)
          return;
      refinePlane (points, found, w0, sigma_r, h, max_iterations, candidate);
      ++num_candidates;
    };
    // Two starts: the plain MLS plane of the whole neighbourhood, and the plane of a small
    // patch around the query (on the query's own face near an edge); the plane keeping more
    // weight wins.
    try_start (found, w0, options.iterations);
    tree.nearestKSearch (query, static_cast<std::size_t> (options.initial_neighbours), ws.initial);
    try_start (ws.initial, ws.ones, options.iterations);
    if (num_candidates == 0)
      return sample;
    std::size_t chosen = num_candidates == 2 && candidates[1].kept > candidates[0].kept ? 1 : 0;
    const double r_query = candidates[chosen].n.dot (q - candidates[chosen].c) / sigma_r;
    if (candidates[chosen].kept >= kOneSheetShare * total_w0 &&
        std::exp (-r_query * r_query) >= kInlier)
      w = candidates[chosen].weights;
    else {
      // Not one sheet (an edge, a step, or the query off the sheet): both planes above can be
      // a bevel across the edge (the query's nearest points lie on both faces), which the
      // reweighting does not leave. More starts, from small patches (a quarter of the
      // neighbourhood) around points spread by farthest point sampling from the query: each
      // patch on one face; refined to convergence; then the query's sheet (chooseSheet ()).
      const std::size_t patch_size = std::clamp<std::size_t> (
          found.size () / 4, 3, static_cast<std::size_t> (options.initial_neighbours));
      std::vector<double>& distance = ws.seed_distance;
      distance.resize (found.size ());
      for (std::size_t i = 0; i < found.size (); ++i)
        distance[i] = static_cast<double> (found[i].second);
      std::vector<PointKdTree::Match>& patch = ws.patch;
      for (int start = 0; start < kSheetStarts; ++start) {
        const std::size_t seed = static_cast<std::size_t> (
            std::max_element (distance.begin (), distance.end ()) - distance.begin ());
        if (!(distance[seed] > 0.0))
          break;
        const Eigen::Vector3f s = points[found[seed].first];
        patch.resize (found.size ());
        for (std::size_t i = 0; i < found.size (); ++i) {
          const float d2 = (points[found[i].first] - s).squaredNorm ();
          patch[i] = {found[i].first, d2};
          distance[i] = std::min (distance[i], static_cast<double> (d2));
        }
        std::nth_element (patch.begin (), patch.begin () + static_cast<long> (patch_size - 1),
                          patch.end (), [] (const PointKdTree::Match& x, const PointKdTree::Match& y) {
                            return x.second < y.second || (x.second == y.second && x.first < y.first);
                          });
        patch.resize (patch_size);
        try_start (patch, ws.ones, kSheetIterations);
      }
      chosen = chooseSheet (points, found, w0, q, sigma_r, candidates, num_candidates, w);
      several_sheets = true;
    }
    c = candidates[chosen].c;
    n = candidates[chosen].n;
  }
  else {
    if (!fitPlane (points, found, w0, c, n))
      return sample;
    w = w0;
  }

  // The local frame (u, v, n) at c, and the height field over it.
  Eigen::Vector3d u = n.unitOrthogonal ();
  Eigen::Vector3d v = n.cross (u);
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
  // Near an edge the quadratic can swing away from the sheet's plane where its support thins
  // out (the query at the border of its face): more than sigma_r off the plane at the query,
  // the plane is kept.
  if (several_sheets && std::abs (height (xq, yq)) > options.residual_scale)
    coefficients.setZero ();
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
    Workspace workspace;
#pragma omp for schedule(dynamic, 256)
    for (long i = 0; i < n; ++i)
      samples[static_cast<std::size_t> (i)] =
          projectOne (tree, queries[static_cast<std::size_t> (i)], options, workspace);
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

std::vector<SurfaceSample>
resampleSurface (const PointKdTree& tree, const std::vector<SurfaceSample>& projected,
                 double spacing, double max_residual, const SurfaceProjectionOptions& options)
{
  if (!(std::isfinite (spacing) && spacing > 0.0))
    throw std::invalid_argument ("resampleSurface: spacing must be > 0, got " +
                                 std::to_string (spacing));
  std::map<std::array<long, 3>, std::pair<Eigen::Vector3d, int>> cells;
  for (const SurfaceSample& sample : projected) {
    if (!sample.valid)
      continue;
    const Eigen::Vector3f& p = sample.point;
    auto& cell = cells[{static_cast<long> (std::floor (p.x () / spacing)),
                        static_cast<long> (std::floor (p.y () / spacing)),
                        static_cast<long> (std::floor (p.z () / spacing))}];
    if (cell.second == 0)
      cell.first.setZero ();
    cell.first += p.cast<double> ();
    ++cell.second;
  }
  std::vector<Eigen::Vector3f> centroids;
  centroids.reserve (cells.size ());
  for (const auto& entry : cells)
    centroids.push_back ((entry.second.first / entry.second.second).cast<float> ());
  const std::vector<SurfaceSample> samples = projectOntoSurface (tree, centroids, options);
  std::vector<SurfaceSample> kept;
  kept.reserve (samples.size ());
  for (std::size_t c = 0; c < samples.size (); ++c)
    if (samples[c].valid && samples[c].residual <= max_residual &&
        (samples[c].point - centroids[c]).norm () <= spacing)
      kept.push_back (samples[c]);
  return kept;
}

} // namespace pcl_symmetry
