/** \file point_wise_growing.cpp  Ch. 2.5: simultaneous point-wise region growing. Every
  * instance grows from its own seed points over the kNN graph of the data, nearest to its seed
  * first. A point joins instance a when its MLS projection, mapped by T_b T_a^-1 into every
  * other instance b of the set, lies on the MLS surface there with a matching normal (the
  * acceptance rule of growing_context.h allows outliers and holes).
  *
  * For speed and determinism the queue is processed in batches: the tests of a batch (which
  * depend only on the geometry and the transforms) run in parallel, then the batch is applied
  * in queue order (which depends on the labels). The result does not depend on the thread
  * count. */

#include "growing_stages.h"
#include "mls_projection.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <queue>
#include <tuple>

namespace pcl_symmetry {
namespace growing_detail {

namespace {

constexpr std::size_t kBatch = 512;

struct Entry
{
  float key;
  int instance;
  int point;
  int seed;
};

struct Later
{
  bool
  operator() (const Entry& a, const Entry& b) const
  {
    return std::tie (a.key, a.instance, a.point) > std::tie (b.key, b.instance, b.point);
  }
};

/** kNN graph of the data: k neighbours per point (excluding itself), -1 padded. */
std::vector<int>
neighbourGraph (const PointKdTree& tree, int k, int threads)
{
  const auto& points = tree.points ();
  std::vector<int> graph (points.size () * static_cast<std::size_t> (k), -1);
  const long n = static_cast<long> (points.size ());
#pragma omp parallel num_threads (threads)
  {
    std::vector<PointKdTree::Match> found;
#pragma omp for schedule(static)
    for (long i = 0; i < n; ++i) {
      tree.nearestKSearch (points[static_cast<std::size_t> (i)], static_cast<std::size_t> (k + 1), found);
      std::size_t slot = 0;
      for (const auto& m : found)
        if (static_cast<long> (m.first) != i && slot < static_cast<std::size_t> (k))
          graph[static_cast<std::size_t> (i) * static_cast<std::size_t> (k) + slot++] = static_cast<int> (m.first);
    }
  }
  return graph;
}

/** The test of one point for one instance. */
bool
testPoint (const Context& context, const MlsProjector& mls, int point, int instance,
           std::vector<PointKdTree::Match>& scratch, GrowingStatistics& counts)
{
  const Eigen::Vector3f& p = (*context.points)[static_cast<std::size_t> (point)];
  const SurfaceSample here = mls.project (p, scratch);
  if (!here.valid) {
    ++counts.rejected;
    return false;
  }
  const GrowSet& set = context.sets[static_cast<std::size_t> (context.instances[static_cast<std::size_t> (instance)].set)];
  const int others = static_cast<int> (set.members.size ()) - 1;
  const int max_mismatches = static_cast<int> (std::floor (context.parameters.outlier_share * others + 1e-9));
  int matches = 0, mismatches = 0, holes = 0;
  for (const int other : set.members) {
    if (other == instance)
      continue;
    const Eigen::Affine3f map = context.relative (instance, other);
    const Eigen::Vector3f y = map * here.position;
    const Eigen::Vector3f ny = (map.linear () * here.normal).normalized ();
    const SurfaceSample there = mls.project (y, scratch);
    if (!there.valid)
      ++holes;
    else if ((there.position - y).norm () <= context.tolerances.distance &&
             std::abs (there.normal.dot (ny)) >= context.tolerances.point_normal_cos)
      ++matches;
    else if (++mismatches > max_mismatches)
      break;
  }
  const bool ok = accept (matches, mismatches, holes, context.parameters);
  if (ok)
    ++counts.accepted;
  else
    ++counts.rejected;
  if (holes > 0 && ok)
    ++counts.holes;
  return ok;
}

} // namespace

bool
growPointWise (Context& context, const GrowingProgress& progress)
{
  const auto& points = *context.points;
  const int k = context.parameters.neighbours;
  const std::vector<int> graph = neighbourGraph (context.tree (), k, context.threads);
  const MlsProjector mls (context.tree (), context.tolerances.mls_sigma,
                          std::max (24, context.parameters.min_hole_points),
                          context.parameters.min_hole_points);

  std::priority_queue<Entry, std::vector<Entry>, Later> queue;
  for (std::size_t a = 0; a < context.instances.size (); ++a)
    if (context.instances[a].active)
      for (const int s : context.instances[a].seeds)
        queue.push (Entry{0.0f, static_cast<int> (a), s, s});

  // Per point: the last instance that tested it, so that the copies of a point queued by one
  // instance's front are tested once (a point reached by A, then B, then A is tested again).
  std::vector<int> tested (points.size (), kUnlabelled);
  std::vector<Entry> batch;
  std::vector<char> verdict;
  std::size_t covered = 0;
  bool cancelled = false;
  while (!queue.empty () && !cancelled) {
    batch.clear ();
    while (!queue.empty () && batch.size () < kBatch) {
      const Entry e = queue.top ();
      queue.pop ();
      const auto pi = static_cast<std::size_t> (e.point);
      if (context.labels[pi] != kUnlabelled || tested[pi] == e.instance)
        continue;
      tested[pi] = e.instance;
      batch.push_back (e);
    }
    verdict.assign (batch.size (), 0);
    std::vector<GrowingStatistics> counts;
#pragma omp parallel num_threads (context.threads)
    {
      std::vector<PointKdTree::Match> scratch;
      GrowingStatistics local;
#pragma omp for schedule(dynamic, 16)
      for (long b = 0; b < static_cast<long> (batch.size ()); ++b) {
        const Entry& e = batch[static_cast<std::size_t> (b)];
        verdict[static_cast<std::size_t> (b)] = testPoint (context, mls, e.point, e.instance, scratch, local) ? 1 : 0;
      }
#pragma omp critical
      counts.push_back (local);
    }
    for (const auto& c : counts) {
      context.statistics.accepted += c.accepted;
      context.statistics.rejected += c.rejected;
      context.statistics.holes += c.holes;
    }
    for (std::size_t b = 0; b < batch.size (); ++b) {
      const Entry& e = batch[b];
      const auto pi = static_cast<std::size_t> (e.point);
      if (!verdict[b] || context.labels[pi] != kUnlabelled)
        continue;
      context.labels[pi] = e.instance;
      ++covered;
      const Eigen::Vector3f& seed = points[static_cast<std::size_t> (e.seed)];
      for (int j = 0; j < k; ++j) {
        const int q = graph[pi * static_cast<std::size_t> (k) + static_cast<std::size_t> (j)];
        if (q < 0 || context.labels[static_cast<std::size_t> (q)] != kUnlabelled ||
            tested[static_cast<std::size_t> (q)] == e.instance)
          continue;
        queue.push (Entry{(points[static_cast<std::size_t> (q)] - seed).norm (), e.instance, q, e.seed});
      }
    }
    if (progress && !progress (std::min (1.0, static_cast<double> (covered) / static_cast<double> (points.size ()))))
      cancelled = true;
  }
  return !cancelled;
}

} // namespace growing_detail
} // namespace pcl_symmetry
