/** \file region_alignment.cpp  Point-to-plane ICP between instances and the share of points a
  * map explains (region_alignment.h). */

#include "region_alignment.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl_symmetry {
namespace growing_detail {

namespace {

constexpr int kIterations = 20;

} // namespace

std::vector<int>
subsample (const std::vector<int>& region, std::size_t max_points)
{
  const std::size_t stride = std::max<std::size_t> (1, (region.size () + max_points - 1) / max_points);
  std::vector<int> out;
  for (std::size_t k = 0; k < region.size (); k += stride)
    out.push_back (region[k]);
  return out;
}

std::vector<int>
neighbourhood (const Context& context, const std::vector<int>& seeds, float radius)
{
  std::vector<int> out;
  std::vector<PointKdTree::Match> found;
  for (const int s : seeds) {
    context.tree ().radiusSearch ((*context.points)[static_cast<std::size_t> (s)], radius, found);
    for (const auto& match : found)
      out.push_back (static_cast<int> (match.first));
  }
  std::sort (out.begin (), out.end ());
  out.erase (std::unique (out.begin (), out.end ()), out.end ());
  return out;
}

Eigen::Affine3f
alignRegion (const Context& context, const std::vector<int>& source, const std::vector<int>& target,
             const Eigen::Affine3f& map, float max_distance, bool& ok,
             AlignmentInformation* information)
{
  const auto& points = *context.points;
  std::vector<Eigen::Vector3f> target_points;
  for (const int t : target)
    target_points.push_back (points[static_cast<std::size_t> (t)]);
  const PointKdTree tree (target_points);
  const float max_distance2 = max_distance * max_distance;

  Eigen::Vector3d centre = Eigen::Vector3d::Zero ();
  for (const int s : source)
    centre += (map * points[static_cast<std::size_t> (s)]).cast<double> ();
  centre /= static_cast<double> (source.size ());

  Eigen::Affine3d correction = Eigen::Affine3d::Identity ();
  const Eigen::Affine3d map_d = map.cast<double> ();
  std::vector<PointKdTree::Match> found;
  ok = false;
  for (int iteration = 0; iteration < kIterations; ++iteration) {
    Eigen::Matrix<double, 6, 6> ata = Eigen::Matrix<double, 6, 6>::Zero ();
    Eigen::Matrix<double, 6, 1> atb = Eigen::Matrix<double, 6, 1>::Zero ();
    std::size_t used = 0;
    for (const int s : source) {
      const Eigen::Vector3d y = correction * (map_d * points[static_cast<std::size_t> (s)].cast<double> ());
      tree.nearestKSearch (y.cast<float> (), 1, found);
      if (found.empty () || found.front ().second > max_distance2)
        continue;
      const auto q = static_cast<std::size_t> (target[found.front ().first]);
      const Eigen::Vector3d n = context.normals[q].cast<double> ();
      // Only pairs of like orientation: a wall point whose nearest point lies on a window's
      // reveal (normal along the wall) would otherwise pull the map sideways, and the reveals
      // each window shows differ with the scanner's view. From the true transforms of the
      // 100k-point facade, ICP drifted by a median 22 mm (grid growing) without this test,
      // 1.4 mm with it.
      const Eigen::Vector3d source_normal =
          correction.linear () * (map_d.linear () * context.normals[static_cast<std::size_t> (s)].cast<double> ());
      if (std::abs (source_normal.dot (n)) < static_cast<double> (context.tolerances.normal_cos))
        continue;
      const Eigen::Vector3d yc = y - centre;
      Eigen::Matrix<double, 6, 1> a;
      a << yc.cross (n), n;
      const double b = -n.dot (y - points[q].cast<double> ());
      ata.noalias () += a * a.transpose ();
      atb += b * a;
      ++used;
    }
    if (used < 10)
      return Eigen::Affine3f::Identity ();
    ok = true;
    if (information) {
      information->hessian = ata;
      information->centre = centre;
    }
    const double damping = 1e-3 * ata.trace () / 6.0 + 1e-12;
    ata.diagonal ().array () += damping;
    const Eigen::Matrix<double, 6, 1> x = ata.ldlt ().solve (atb);
    if (!x.allFinite ())
      return Eigen::Affine3f::Identity ();
    const Eigen::Vector3d omega = x.head<3> ();
    Eigen::Affine3d step = Eigen::Affine3d::Identity ();
    if (omega.norm () > 0.0)
      step.linear () = Eigen::AngleAxisd (omega.norm (), omega.normalized ()).toRotationMatrix ();
    step.translation () = centre - step.linear () * centre + x.tail<3> ();
    correction = step * correction;
    if (omega.norm () < 1e-7 && x.tail<3> ().norm () < 1e-7)
      break;
  }
  return correction.cast<float> ();
}

Eigen::Affine3f
alignCoarseToFine (const Context& context, const std::vector<int>& source, const std::vector<int>& target,
                   const Eigen::Affine3f& map, float scale, const Eigen::Vector3f& anchor)
{
  const float finest = 2.0f * context.tolerances.distance;
  Eigen::Affine3f aligned = map;
  for (float reach = std::max (0.5f * scale, finest);; reach = std::max (0.5f * reach, finest)) {
    bool ok = false;
    const Eigen::Affine3f correction = alignRegion (context, source, target, aligned, reach, ok);
    if (!ok)
      return map;
    aligned = correction * aligned;
    if (reach <= finest)
      break;
  }
  if ((aligned * anchor - map * anchor).norm () > 0.5f * scale)
    return map;
  return aligned;
}

double
inlierShare (const Context& context, const std::vector<int>& source, const std::vector<int>& target,
             const PointKdTree& tree, const Eigen::Affine3f& map)
{
  if (source.empty ())
    return 0.0;
  const auto& points = *context.points;
  const float max_distance2 = context.tolerances.distance * context.tolerances.distance;
  std::vector<PointKdTree::Match> found;
  std::size_t inliers = 0;
  for (const int s : source) {
    const Eigen::Vector3f y = map * points[static_cast<std::size_t> (s)];
    tree.nearestKSearch (y, 1, found);
    if (found.empty () || found.front ().second > max_distance2)
      continue;
    const Eigen::Vector3f n = map.linear () * context.normals[static_cast<std::size_t> (s)];
    const auto q = static_cast<std::size_t> (target[found.front ().first]);
    inliers += std::abs (n.dot (context.normals[q])) >= context.tolerances.normal_cos;
  }
  return static_cast<double> (inliers) / static_cast<double> (source.size ());
}

double
cappedResidual (const Context& context, const std::vector<int>& source, const std::vector<int>& target,
                const PointKdTree& tree, const Eigen::Affine3f& map)
{
  if (source.empty ())
    return 0.0;
  const auto& points = *context.points;
  const double cap = context.tolerances.distance;
  const float reach2 = 4.0f * context.tolerances.distance * context.tolerances.distance;
  std::vector<PointKdTree::Match> found;
  double sum = 0.0;
  for (const int s : source) {
    const Eigen::Vector3f y = map * points[static_cast<std::size_t> (s)];
    tree.nearestKSearch (y, 1, found);
    double d = cap;
    if (!found.empty () && found.front ().second <= reach2) {
      const auto q = static_cast<std::size_t> (target[found.front ().first]);
      d = std::min (cap, static_cast<double> (std::abs (context.normals[q].dot (y - points[q]))));
    }
    sum += d * d;
  }
  return sum / static_cast<double> (source.size ());
}

DataFit
fitToData (const Context& context, const std::vector<int>& source, const std::vector<int>& target,
           const PointKdTree& tree, const Eigen::Affine3f& map)
{
  DataFit fit;
  if (source.empty ())
    return fit;
  const auto& points = *context.points;
  const double cap = context.tolerances.distance;
  const float cap2 = context.tolerances.distance * context.tolerances.distance;
  const float reach2 = 4.0f * cap2;
  std::vector<PointKdTree::Match> found;
  std::size_t covered = 0, inliers = 0;
  double sum = 0.0;
  for (const int s : source) {
    const Eigen::Vector3f y = map * points[static_cast<std::size_t> (s)];
    tree.nearestKSearch (y, 1, found);
    if (found.empty () || found.front ().second > reach2)
      continue;
    ++covered;
    const auto q = static_cast<std::size_t> (target[found.front ().first]);
    const double d = std::min (cap, static_cast<double> (std::abs (context.normals[q].dot (y - points[q]))));
    sum += d * d;
    const Eigen::Vector3f n = map.linear () * context.normals[static_cast<std::size_t> (s)];
    inliers += found.front ().second <= cap2 && std::abs (n.dot (context.normals[q])) >= context.tolerances.normal_cos;
  }
  fit.covered = static_cast<double> (covered) / static_cast<double> (source.size ());
  if (covered > 0) {
    fit.share = static_cast<double> (inliers) / static_cast<double> (covered);
    fit.residual = sum / static_cast<double> (covered);
  }
  return fit;
}

double
shiftedResidual (const Context& context, const std::vector<int>& source, const std::vector<int>& target,
                 const PointKdTree& tree, const Eigen::Affine3f& map, const Eigen::Vector3f& normal, float shift)
{
  const Eigen::Vector3f up = normal.normalized ();
  const Eigen::Vector3f t1 = up.unitOrthogonal ();
  const Eigen::Vector3f t2 = up.cross (t1);
  double best = std::numeric_limits<double>::max ();
  for (const Eigen::Vector3f& step : {t1, Eigen::Vector3f (-t1), t2, Eigen::Vector3f (-t2)}) {
    const Eigen::Affine3f moved = Eigen::Translation3f (shift * step) * map;
    best = std::min (best, fitToData (context, source, target, tree, moved).residual);
  }
  return best;
}

std::vector<Eigen::Affine3f>
seedAmbiguities (const Context& context, const std::vector<int>& seeds, bool reflections, bool on_line_only)
{
  if (seeds.size () < 2)
    return {};
  const auto& points = *context.points;
  Eigen::Vector3f centre = Eigen::Vector3f::Zero ();
  for (const int s : seeds)
    centre += points[static_cast<std::size_t> (s)];
  centre /= static_cast<float> (seeds.size ());
  Eigen::Matrix3f scatter = Eigen::Matrix3f::Zero ();
  for (const int s : seeds) {
    const Eigen::Vector3f d = points[static_cast<std::size_t> (s)] - centre;
    scatter += d * d.transpose ();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3f> pca (scatter);
  const Eigen::Vector3f line = pca.eigenvectors ().col (2);
  for (const int s : seeds) {
    const Eigen::Vector3f d = points[static_cast<std::size_t> (s)] - centre;
    if (on_line_only && (d - d.dot (line) * line).norm () > context.tolerances.distance)
      return {};
  }
  // The normals' mean direction across the line (signs aligned with the first).
  const Eigen::Vector3f first = context.normals[static_cast<std::size_t> (seeds.front ())];
  Eigen::Vector3f mean = Eigen::Vector3f::Zero ();
  for (const int s : seeds) {
    const Eigen::Vector3f n = context.normals[static_cast<std::size_t> (s)];
    mean += n.dot (first) < 0.0f ? -n : n;
  }
  mean -= mean.dot (line) * line;
  if (mean.norm () < 1e-6f)
    return {};  // normals along the line: no plane through it holds them
  const Eigen::Vector3f up = mean.normalized ();
  const Eigen::Vector3f across = line.cross (up).normalized ();
  const auto about = [&centre] (const Eigen::Matrix3f& linear) {
    Eigen::Affine3f motion = Eigen::Affine3f::Identity ();
    motion.linear () = linear;
    motion.translation () = centre - linear * centre;
    return motion;
  };
  const Eigen::Matrix3f identity = Eigen::Matrix3f::Identity ();
  std::vector<Eigen::Affine3f> out{about (2.0f * up * up.transpose () - identity)};  // half turn
  if (reflections) {
    out.push_back (about (identity - 2.0f * across * across.transpose ()));
    out.push_back (about (identity - 2.0f * line * line.transpose ()));
  }
  return out;
}

} // namespace growing_detail
} // namespace pcl_symmetry
