/** \file nested_sets.cpp  After the first growing pass, a set that repeats a larger set's
  * symmetry where the larger set's pattern already lies is removed (ch. 2.4.5: noise "causes
  * the algorithm to detect multiple classes of the same geometry due to slight variations in
  * feature coverage").
  *
  * On a facade the keypoints the window set did not use (on the wall between four windows,
  * say) can match among themselves: a second set whose instances sit inside the window set's
  * bays and whose motions are the window set's (one bay right and one floor up). It adds no
  * symmetry, but it grows first in its places, and the window set then counts its own
  * instances there as disagreeing and stops. Set B is nested in set A when
  * - every instance of B lies in A's pattern: kInsideShare of its region, mapped into A's
  *   urshape frame by some instance of A, falls inside the box of A's regions there; and
  * - every motion of B, T_B(k) T_B(0)^-1, is a motion T_A(a) T_A(b)^-1 of A on B's first
  *   instance: the two move its region's points by at most kMotionTolerances distance
  *   tolerances apart on average, with the same handedness.
  * B's instances stop growing and free their points; the second pass lets A grow there. A
  * set whose motions A does not have (a mirror image, a symmetry inside one of A's instances)
  * stays. */

#include "growing_stages.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <numeric>
#include <vector>

namespace pcl_symmetry {
namespace growing_detail {

namespace {

/** Share of an instance's region that must lie inside the larger set's pattern. */
constexpr double kInsideShare = 0.75;
/** Mean distance, in distance tolerances, by which two motions may move a region apart. */
constexpr double kMotionTolerances = 3.0;
/** Region points sampled per instance for both tests. */
constexpr std::size_t kSamples = 64;

/** Up to kSamples points of \a region at a fixed stride. */
std::vector<Eigen::Vector3f>
sample (const Context& context, const std::vector<int>& region)
{
  std::vector<Eigen::Vector3f> points;
  const std::size_t stride = std::max<std::size_t> (1, region.size () / kSamples);
  for (std::size_t i = 0; i < region.size () && points.size () < kSamples; i += stride)
    points.push_back ((*context.points)[static_cast<std::size_t> (region[i])]);
  return points;
}

/** The box of a set's regions in its urshape frame (empty when it has no points). */
Eigen::AlignedBox3f
patternBox (const Context& context, const GrowSet& set, const std::vector<std::vector<int>>& regions)
{
  Eigen::AlignedBox3f box;
  for (const int m : set.members) {
    const Eigen::Affine3f& to_urshape = context.instances[static_cast<std::size_t> (m)].to_urshape;
    for (const int p : regions[static_cast<std::size_t> (m)])
      box.extend (to_urshape * (*context.points)[static_cast<std::size_t> (p)]);
  }
  return box;
}

bool
insidePattern (const Context& context, const GrowSet& set, const Eigen::AlignedBox3f& box,
               const std::vector<Eigen::Vector3f>& points)
{
  std::size_t inside = 0;
  for (const Eigen::Vector3f& x : points)
    for (const int m : set.members)
      if (box.contains (context.instances[static_cast<std::size_t> (m)].to_urshape * x)) {
        ++inside;
        break;
      }
  return static_cast<double> (inside) >= kInsideShare * static_cast<double> (points.size ());
}

bool
mirrors (const Eigen::Affine3f& motion)
{
  return motion.linear ().determinant () < 0.0f;
}

/** Whether some motion T_a T_b^-1 of \a set moves \a points as \a motion does. */
bool
hasMotion (const Context& context, const GrowSet& set, const Eigen::Affine3f& motion,
           const std::vector<Eigen::Vector3f>& points)
{
  const double tolerance = kMotionTolerances * context.tolerances.distance;
  for (const int a : set.members)
    for (const int b : set.members) {
      if (a == b)
        continue;
      const Eigen::Affine3f candidate = context.relative (b, a);
      if (mirrors (candidate) != mirrors (motion))
        continue;
      double sum = 0.0;
      for (const Eigen::Vector3f& x : points)
        sum += (candidate * x - motion * x).norm ();
      if (sum <= tolerance * static_cast<double> (points.size ()))
        return true;
    }
  return false;
}

bool
nestedIn (const Context& context, const GrowSet& nested, const GrowSet& larger,
          const Eigen::AlignedBox3f& box, const std::vector<std::vector<int>>& regions)
{
  const int first = nested.members.front ();
  const std::vector<Eigen::Vector3f> first_points = sample (context, regions[static_cast<std::size_t> (first)]);
  if (first_points.empty ())
    return false;
  for (const int k : nested.members) {
    const std::vector<Eigen::Vector3f> points = sample (context, regions[static_cast<std::size_t> (k)]);
    if (points.empty () || !insidePattern (context, larger, box, points))
      return false;
    if (k != first && !hasMotion (context, larger, context.relative (first, k), first_points))
      return false;
  }
  return true;
}

} // namespace

std::size_t
removeNestedSets (Context& context, const std::vector<std::vector<int>>& regions)
{
  std::vector<std::size_t> points_of (context.sets.size (), 0);
  std::vector<std::size_t> order;
  for (std::size_t s = 0; s < context.sets.size (); ++s) {
    for (const int m : context.sets[s].members)
      points_of[s] += regions[static_cast<std::size_t> (m)].size ();
    if (context.sets[s].members.size () >= 2 && points_of[s] > 0)
      order.push_back (s);
  }
  // Larger sets first: more instances, then more points.
  std::stable_sort (order.begin (), order.end (), [&] (std::size_t a, std::size_t b) {
    if (context.sets[a].members.size () != context.sets[b].members.size ())
      return context.sets[a].members.size () > context.sets[b].members.size ();
    return points_of[a] > points_of[b];
  });
  std::vector<Eigen::AlignedBox3f> boxes (context.sets.size ());
  for (const std::size_t s : order)
    boxes[s] = patternBox (context, context.sets[s], regions);

  std::vector<char> removed (context.sets.size (), 0);
  std::size_t count = 0;
  for (std::size_t r = 1; r < order.size (); ++r) {
    const std::size_t b = order[r];
    for (std::size_t q = 0; q < r; ++q) {
      const std::size_t a = order[q];
      if (removed[a] || !nestedIn (context, context.sets[b], context.sets[a], boxes[a], regions))
        continue;
      for (const int m : context.sets[b].members) {
        context.instances[static_cast<std::size_t> (m)].active = false;
        for (const int p : regions[static_cast<std::size_t> (m)])
          context.labels[static_cast<std::size_t> (p)] = kUnlabelled;
      }
      context.sets[b].members.clear ();
      removed[b] = 1;
      ++count;
      break;
    }
  }
  return count;
}

} // namespace growing_detail
} // namespace pcl_symmetry
