/** \file transform_refinement.cpp  Ch. 2.5, "Improving the accuracy": once the regions have
  * grown, the transforms of the discrete matches are re-estimated by ICP. For every instance i
  * other than its set's reference (member 0), the reference region is mapped by the current
  * T_i T_ref^-1 and aligned onto the region of instance i by point-to-plane ICP; the
  * correction is composed onto T_i. Reflections survive: the correction is a proper rigid
  * motion applied after the (possibly mirroring) transform.
  *
  * The linearised point-to-plane step is damped (Levenberg), so directions the geometry does
  * not constrain (a planar region slides in its plane) stay where the discrete match put them
  * instead of making the system singular. */

#include "growing_stages.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>

namespace pcl_symmetry {
namespace growing_detail {

namespace {

constexpr std::size_t kMaxSourcePoints = 4000;
constexpr std::size_t kMaxTargetPoints = 20000;
constexpr int kIterations = 20;

/** Each instance's points (indices into context.points), ascending. */
std::vector<std::vector<int>>
regions (const Context& context)
{
  std::vector<std::vector<int>> out (context.instances.size ());
  for (std::size_t p = 0; p < context.labels.size (); ++p)
    if (context.labels[p] != kUnlabelled)
      out[static_cast<std::size_t> (context.labels[p])].push_back (static_cast<int> (p));
  return out;
}

std::vector<int>
subsample (const std::vector<int>& region, std::size_t max_points)
{
  const std::size_t stride = std::max<std::size_t> (1, (region.size () + max_points - 1) / max_points);
  std::vector<int> out;
  for (std::size_t k = 0; k < region.size (); k += stride)
    out.push_back (region[k]);
  return out;
}

/** Point-to-plane ICP of \a source (mapped by \a map) onto \a target.
  * \return the correction (identity when there were too few correspondences). */
Eigen::Affine3f
alignRegion (const Context& context, const std::vector<int>& source, const std::vector<int>& target,
             const Eigen::Affine3f& map, bool& ok)
{
  const auto& points = *context.points;
  std::vector<Eigen::Vector3f> target_points;
  for (const int t : target)
    target_points.push_back (points[static_cast<std::size_t> (t)]);
  const PointKdTree tree (target_points);
  const float max_distance = 2.0f * context.tolerances.distance;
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

} // namespace

void
refineTransforms (Context& context)
{
  const std::vector<std::vector<int>> region = regions (context);
  const std::size_t min_points = std::max<std::size_t> (context.parameters.refine_min_points, 10);
  std::vector<std::pair<int, int>> jobs;  // (reference, instance)
  for (const GrowSet& set : context.sets) {
    if (set.members.size () < 2)
      continue;
    const int reference = set.members.front ();
    if (region[static_cast<std::size_t> (reference)].size () < min_points)
      continue;
    for (std::size_t m = 1; m < set.members.size (); ++m)
      if (region[static_cast<std::size_t> (set.members[m])].size () >= min_points)
        jobs.emplace_back (reference, set.members[m]);
  }
  std::vector<Eigen::Affine3f> refined (jobs.size (), Eigen::Affine3f::Identity ());
  std::vector<char> improved (jobs.size (), 0);
#pragma omp parallel for schedule(dynamic, 1) num_threads (context.threads)
  for (long j = 0; j < static_cast<long> (jobs.size ()); ++j) {
    const int reference = jobs[static_cast<std::size_t> (j)].first;
    const int instance = jobs[static_cast<std::size_t> (j)].second;
    bool ok = false;
    const Eigen::Affine3f map = context.relative (reference, instance);
    const Eigen::Affine3f correction =
        alignRegion (context, subsample (region[static_cast<std::size_t> (reference)], kMaxSourcePoints),
                     subsample (region[static_cast<std::size_t> (instance)], kMaxTargetPoints), map, ok);
    // A correction that moves the region by more than the tolerance would mean ICP slid onto
    // other geometry: measured as the displacement of the region's centre plus the rotation's
    // sweep over the region's radius, so that it does not depend on where the origin is.
    const std::vector<int>& source = region[static_cast<std::size_t> (reference)];
    if (!ok)
      continue;
    Eigen::Vector3f centre = Eigen::Vector3f::Zero ();
    for (const int p : source)
      centre += map * (*context.points)[static_cast<std::size_t> (p)];
    centre /= static_cast<float> (source.size ());
    float radius = 0.0f;
    for (const int p : source)
      radius = std::max (radius, (map * (*context.points)[static_cast<std::size_t> (p)] - centre).norm ());
    const Eigen::AngleAxisf angle (correction.linear ());
    const float sweep = (correction * centre - centre).norm () + std::abs (angle.angle ()) * radius;
    if (sweep > 2.0f * context.tolerances.distance)
      continue;
    refined[static_cast<std::size_t> (j)] = correction * context.instances[static_cast<std::size_t> (instance)].from_urshape;
    improved[static_cast<std::size_t> (j)] = 1;
  }
  for (std::size_t j = 0; j < jobs.size (); ++j)
    if (improved[j]) {
      GrowInstance& instance = context.instances[static_cast<std::size_t> (jobs[j].second)];
      instance.from_urshape = refined[j];
      instance.refined = true;
      updateInverse (instance);
    }
}

} // namespace growing_detail
} // namespace pcl_symmetry
