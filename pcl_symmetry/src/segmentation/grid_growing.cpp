/** \file grid_growing.cpp  Ch. 2.6: grid-based simultaneous region growing. A regular grid is
  * imposed on each set's urshape; one decision is made per cell. For a cell with centre c, a
  * sphere of radius r_comp = 2 x the cell diagonal around T_i c is cut out of every instance
  * i, a plane is fitted to its points, and the planes (mapped back to the urshape) are
  * compared: the distance from c to the plane and the normal angle. Spheres with too few
  * points are holes. For speed, the plane of a sphere is fitted to its 32 points nearest to
  * the centre (all of them when it has fewer), so the cost per cell does not grow with the
  * density. The cell is accepted when the instances agree (growing_context.h,
  * accept ()); then the points of the cell in every agreeing instance join it, and the growing
  * continues to the neighbouring cells, nearest to the seed first.
  *
  * The geometric part of a decision (planes, cell points) runs in parallel over a batch of
  * cells; applying decisions (which reads and writes labels) runs in queue order, so the
  * result does not depend on the thread count. */

#include "growing_stages.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <queue>
#include <tuple>
#include <unordered_map>

namespace pcl_symmetry {
namespace growing_detail {

namespace {

constexpr std::size_t kBatch = 1024;

/** Points of a comparison sphere that support its plane: the nearest to its centre. */
constexpr std::size_t kFitPoints = 32;

using CellKey = std::uint64_t;

/** Pack integer cell coordinates (each within +-2^20) into one key. */
CellKey
packCell (const Eigen::Vector3i& c)
{
  constexpr std::int64_t bias = 1 << 20;
  const auto field = [] (int v) { return static_cast<CellKey> (static_cast<std::int64_t> (v) + bias) & 0x1FFFFF; };
  return field (c.x ()) | (field (c.y ()) << 21) | (field (c.z ()) << 42);
}

Eigen::Vector3i
cellOf (const Eigen::Vector3f& u, float h)
{
  return Eigen::Vector3i (static_cast<int> (std::floor (u.x () / h)),
                          static_cast<int> (std::floor (u.y () / h)),
                          static_cast<int> (std::floor (u.z () / h)));
}

struct Entry
{
  float key;
  int set;
  CellKey cell;
  Eigen::Vector3i coordinates;
  /** The seed the growing front started from (urshape frame). */
  Eigen::Vector3f seed;
};

struct Later
{
  bool
  operator() (const Entry& a, const Entry& b) const
  {
    return std::tie (a.key, a.set, a.cell) > std::tie (b.key, b.set, b.cell);
  }
};

/** One instance's view of one cell. */
struct CellView
{
  bool hole = true;
  /** Plane in the urshape frame: a point on it and its unit normal. */
  Eigen::Vector3f centroid = Eigen::Vector3f::Zero ();
  Eigen::Vector3f normal = Eigen::Vector3f::Zero ();
  /** Data points inside the cell (urshape-mapped position within the cell box). */
  std::vector<int> cell_points;
};

/** The geometric part of a decision: each member's plane and cell points. */
void
viewCell (const Context& context, const GrowSet& set, const Eigen::Vector3i& cell,
          std::vector<CellView>& views, std::vector<PointKdTree::Match>& scratch)
{
  const float h = context.tolerances.cell_size;
  const Eigen::Vector3f lo = cell.cast<float> () * h;
  const Eigen::Vector3f centre = lo + Eigen::Vector3f::Constant (0.5f * h);
  const auto& points = *context.points;
  views.assign (set.members.size (), CellView ());
  const float cell_radius = 0.5f * std::sqrt (3.0f) * h;
  const float fit_radius2 = context.tolerances.comparison_radius * context.tolerances.comparison_radius;
  bool any_points = false;
  for (std::size_t m = 0; m < set.members.size (); ++m) {
    const GrowInstance& instance = context.instances[static_cast<std::size_t> (set.members[m])];
    CellView& view = views[m];
    // The cell's own points: those whose urshape position falls in the cell box.
    context.tree ().radiusSearch (instance.from_urshape * centre, cell_radius * 1.001f, scratch);
    for (const auto& match : scratch) {
      const Eigen::Vector3f u = instance.to_urshape * points[match.first];
      if ((u - lo).minCoeff () >= 0.0f && (u - lo).maxCoeff () < h)
        view.cell_points.push_back (static_cast<int> (match.first));
    }
    std::sort (view.cell_points.begin (), view.cell_points.end ());
    any_points = any_points || !view.cell_points.empty ();
  }
  if (!any_points)
    return;  // empty in every instance: nothing to decide, all holes
  for (std::size_t m = 0; m < set.members.size (); ++m) {
    const GrowInstance& instance = context.instances[static_cast<std::size_t> (set.members[m])];
    CellView& view = views[m];
    const Eigen::Vector3f image = instance.from_urshape * centre;
    // The comparison sphere S_comp: its kFitPoints points nearest the centre support the plane.
    context.tree ().nearestKSearch (image, std::max<std::size_t> (kFitPoints, static_cast<std::size_t> (context.parameters.min_hole_points)), scratch);
    std::size_t inside = 0;
    while (inside < scratch.size () && scratch[inside].second <= fit_radius2)
      ++inside;
    if (static_cast<int> (inside) < context.parameters.min_hole_points)
      continue;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero ();
    for (std::size_t k = 0; k < inside; ++k)
      sum += (points[scratch[k].first] - image).cast<double> ();
    const Eigen::Vector3d mean = sum / static_cast<double> (inside);
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero ();
    for (std::size_t k = 0; k < inside; ++k) {
      const Eigen::Vector3d d = (points[scratch[k].first] - image).cast<double> () - mean;
      covariance.noalias () += d * d.transpose ();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> pca (covariance);
    // The plane, mapped back to the urshape frame.
    view.hole = false;
    view.centroid = instance.to_urshape * (image + mean.cast<float> ());
    view.normal = (instance.to_urshape.linear () * pca.eigenvectors ().col (0).cast<float> ()).normalized ();
  }
}

/** Whether two instances' planes agree at the cell centre. */
bool
agree (const CellView& a, const CellView& b, const Eigen::Vector3f& centre, const Tolerances& t)
{
  const float cos_angle = a.normal.dot (b.normal);
  if (std::abs (cos_angle) < t.normal_cos)
    return false;
  const float da = a.normal.dot (centre - a.centroid);
  const float db = (cos_angle < 0.0f ? -1.0f : 1.0f) * b.normal.dot (centre - b.centroid);
  return std::abs (da - db) <= t.distance;
}

} // namespace

bool
growOnGrid (Context& context, const GrowingProgress& progress)
{
  const float h = context.tolerances.cell_size;
  const auto& points = *context.points;
  std::priority_queue<Entry, std::vector<Entry>, Later> queue;
  std::vector<std::unordered_map<CellKey, char>> decided (context.sets.size ());
  for (std::size_t a = 0; a < context.instances.size (); ++a) {
    const GrowInstance& instance = context.instances[a];
    if (!instance.active)
      continue;
    for (const int s : instance.seeds) {
      const Eigen::Vector3f u = instance.to_urshape * points[static_cast<std::size_t> (s)];
      const Eigen::Vector3i c = cellOf (u, h);
      queue.push (Entry{0.0f, instance.set, packCell (c), c, u});
    }
  }

  std::vector<Entry> batch;
  std::vector<std::vector<CellView>> views;
  std::size_t covered = 0;
  bool cancelled = false;
  while (!queue.empty () && !cancelled) {
    batch.clear ();
    while (!queue.empty () && batch.size () < kBatch) {
      const Entry e = queue.top ();
      queue.pop ();
      char& state = decided[static_cast<std::size_t> (e.set)][e.cell];
      if (state)
        continue;
      state = 1;
      batch.push_back (e);
    }
    views.resize (batch.size ());
#pragma omp parallel num_threads (context.threads)
    {
      std::vector<PointKdTree::Match> scratch;
#pragma omp for schedule(dynamic, 4)
      for (long b = 0; b < static_cast<long> (batch.size ()); ++b) {
        const Entry& e = batch[static_cast<std::size_t> (b)];
        viewCell (context, context.sets[static_cast<std::size_t> (e.set)], e.coordinates,
                  views[static_cast<std::size_t> (b)], scratch);
      }
    }

    for (std::size_t b = 0; b < batch.size (); ++b) {
      const Entry& e = batch[b];
      const GrowSet& set = context.sets[static_cast<std::size_t> (e.set)];
      std::vector<CellView>& view = views[b];
      const std::size_t m = set.members.size ();
      const Eigen::Vector3f centre = (e.coordinates.cast<float> () + Eigen::Vector3f::Constant (0.5f)) * h;

      // Members whose cell is mostly taken by another instance count as mismatches.
      std::vector<char> usable (m, 0);
      int holes = 0, occupied = 0;
      bool any_points = false;
      for (std::size_t i = 0; i < m; ++i) {
        std::size_t taken = 0;
        for (const int p : view[i].cell_points) {
          const int label = context.labels[static_cast<std::size_t> (p)];
          if (label != kUnlabelled && label != set.members[i])
            ++taken;
        }
        any_points = any_points || taken < view[i].cell_points.size ();
        if (view[i].hole)
          ++holes;
        else if (!view[i].cell_points.empty () && 2 * taken > view[i].cell_points.size ())
          ++occupied;
        else
          usable[i] = 1;
      }
      // The consensus: the usable member agreeing with most others, and those agreeing with it.
      std::size_t best = m;
      int best_support = -1;
      for (std::size_t i = 0; i < m; ++i) {
        if (!usable[i])
          continue;
        int support = 0;
        for (std::size_t j = 0; j < m; ++j)
          if (j != i && usable[j] && agree (view[i], view[j], centre, context.tolerances))
            ++support;
        if (support > best_support) {
          best_support = support;
          best = i;
        }
      }
      int usable_count = 0;
      for (const char u : usable)
        usable_count += u;
      const bool ok = best < m && any_points &&
                      accept (best_support, usable_count - 1 - best_support + occupied, holes, context.parameters);
      if (!ok) {
        ++context.statistics.rejected;
        continue;
      }
      ++context.statistics.accepted;
      if (holes > 0)
        ++context.statistics.holes;
      bool grew = false;
      for (std::size_t i = 0; i < m; ++i) {
        const bool member_agrees = view[i].hole || (usable[i] && (i == best || agree (view[best], view[i], centre, context.tolerances)));
        if (!member_agrees)
          continue;
        for (const int p : view[i].cell_points) {
          int& label = context.labels[static_cast<std::size_t> (p)];
          if (label == kUnlabelled) {
            label = set.members[i];
            ++covered;
            grew = true;
          }
        }
      }
      if (!grew)
        continue;  // nothing new here: do not spread into empty space
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            if (!dx && !dy && !dz)
              continue;
            const Eigen::Vector3i c = e.coordinates + Eigen::Vector3i (dx, dy, dz);
            const CellKey key = packCell (c);
            const auto& done = decided[static_cast<std::size_t> (e.set)];
            const auto it = done.find (key);
            if (it != done.end () && it->second)
              continue;
            const Eigen::Vector3f cc = (c.cast<float> () + Eigen::Vector3f::Constant (0.5f)) * h;
            queue.push (Entry{(cc - e.seed).norm (), e.set, key, c, e.seed});
          }
    }
    if (progress && !progress (std::min (1.0, static_cast<double> (covered) / static_cast<double> (points.size ()))))
      cancelled = true;
  }
  return !cancelled;
}

} // namespace growing_detail
} // namespace pcl_symmetry
