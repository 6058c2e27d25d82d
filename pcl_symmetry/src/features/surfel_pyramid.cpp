#include <pcl_symmetry/features/surfel_pyramid.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

namespace pcl_symmetry {

namespace {

constexpr int kBits = 20;
constexpr std::uint64_t kMask = (std::uint64_t (1) << kBits) - 1;

std::uint64_t
parentKey (std::uint64_t key)
{
  const std::uint64_t x = (key & kMask) >> 1;
  const std::uint64_t y = ((key >> kBits) & kMask) >> 1;
  const std::uint64_t z = ((key >> (2 * kBits)) & kMask) >> 1;
  return x | (y << kBits) | (z << (2 * kBits));
}

/** Sums over the members of one cell. */
struct CellSum
{
  Eigen::Vector3d position = Eigen::Vector3d::Zero ();
  Eigen::Vector3d normal = Eigen::Vector3d::Zero ();
  int count = 0;

  void
  add (const Eigen::Vector3d& p, const Eigen::Vector3d& n, int c)
  {
    // Normals are unoriented: align each to the first one before summing.
    const double sign = (count > 0 && normal.dot (n) < 0.0) ? -1.0 : 1.0;
    position += p;
    normal += sign * n;
    count += c;
  }
};

void
emit (const CellSum& sum, SurfelLevel& level)
{
  level.positions.emplace_back ((sum.position / sum.count).cast<float> ());
  const double norm = sum.normal.norm ();
  level.normals.emplace_back (
      norm > 0.0 ? Eigen::Vector3f ((sum.normal / norm).cast<float> ()) : Eigen::Vector3f::UnitZ ());
  level.counts.push_back (sum.count);
}

} // namespace

std::vector<SurfelLevel>
buildSurfelPyramid (const std::vector<Eigen::Vector3f>& points,
                    const std::vector<Eigen::Vector3f>& normals, const Eigen::Vector3d& origin,
                    double cell_size, int num_levels)
{
  std::vector<SurfelLevel> levels;
  if (points.empty () || points.size () != normals.size () || !(cell_size > 0.0) ||
      num_levels < 1)
    return levels;

  // Level 0: sort the points by cell, ties by index.
  const std::size_t n = points.size ();
  std::vector<std::pair<std::uint64_t, int>> keyed (n);
  bool too_fine = false;
#pragma omp parallel for schedule(static) reduction(|| : too_fine)
  for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t> (n); ++i) {
    const Eigen::Vector3d cell =
        ((points[i].cast<double> () - origin) / cell_size).array ().floor ();
    if ((cell.array () < 0.0).any () || (cell.array () > double (kMask)).any ()) {
      too_fine = true;
      continue;
    }
    const auto x = static_cast<std::uint64_t> (cell.x ());
    const auto y = static_cast<std::uint64_t> (cell.y ());
    const auto z = static_cast<std::uint64_t> (cell.z ());
    keyed[i] = {x | (y << kBits) | (z << (2 * kBits)), static_cast<int> (i)};
  }
  if (too_fine)
    return levels;
  std::sort (keyed.begin (), keyed.end ());

  levels.resize (num_levels);
  std::vector<std::uint64_t> keys;
  {
    SurfelLevel& level = levels[0];
    level.cell_size = cell_size;
    level.members.resize (n);
    CellSum sum;
    for (std::size_t i = 0; i < n; ++i) {
      const int index = keyed[i].second;
      level.members[i] = index;
      if (i > 0 && keyed[i].first != keyed[i - 1].first) {
        emit (sum, level);
        sum = CellSum ();
      }
      if (sum.count == 0) {
        level.first.push_back (static_cast<int> (i));
        keys.push_back (keyed[i].first);
      }
      sum.add (points[index].cast<double> (), normals[index].cast<double> (), 1);
    }
    emit (sum, level);
    level.first.push_back (static_cast<int> (n));
  }

  // Coarser levels: merge the children of each parent cell (sums weighted by point count).
  for (int l = 1; l < num_levels; ++l) {
    const SurfelLevel& child = levels[l - 1];
    SurfelLevel& level = levels[l];
    level.cell_size = cell_size * std::ldexp (1.0, l);
    std::vector<std::pair<std::uint64_t, int>> parents (child.size ());
    for (std::size_t s = 0; s < child.size (); ++s)
      parents[s] = {parentKey (keys[s]), static_cast<int> (s)};
    std::sort (parents.begin (), parents.end ());
    std::vector<std::uint64_t> next_keys;
    CellSum sum;
    for (std::size_t i = 0; i < parents.size (); ++i) {
      if (i > 0 && parents[i].first != parents[i - 1].first) {
        emit (sum, level);
        sum = CellSum ();
      }
      if (sum.count == 0)
        next_keys.push_back (parents[i].first);
      const int s = parents[i].second;
      const double c = child.counts[s];
      sum.add (c * child.positions[s].cast<double> (), c * child.normals[s].cast<double> (),
               child.counts[s]);
    }
    emit (sum, level);
    keys.swap (next_keys);
  }
  return levels;
}

} // namespace pcl_symmetry
