/** \file co_occurrence.cpp  countCoOccurrence (): one kd-tree per instance, one nearest-point
  * query per point and instance. */

#include <pcl_symmetry/features/point_kdtree.h>
#include <pcl_symmetry/filters/co_occurrence.h>

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

namespace pcl_symmetry {

std::vector<int>
countCoOccurrence (const std::vector<Eigen::Vector3f>& points,
                   const std::vector<int>& instance_of_point, int num_instances, double radius)
{
  if (points.size () != instance_of_point.size ())
    throw std::invalid_argument ("countCoOccurrence: " + std::to_string (points.size ()) +
                                 " points but " + std::to_string (instance_of_point.size ()) +
                                 " instance numbers");
  if (num_instances < 1)
    throw std::invalid_argument ("countCoOccurrence: num_instances must be >= 1, got " +
                                 std::to_string (num_instances));
  if (!(std::isfinite (radius) && radius > 0.0))
    throw std::invalid_argument ("countCoOccurrence: radius must be > 0, got " +
                                 std::to_string (radius));
  std::vector<std::vector<Eigen::Vector3f>> by_instance (static_cast<std::size_t> (num_instances));
  for (std::size_t i = 0; i < points.size (); ++i) {
    const int k = instance_of_point[i];
    if (k < 0 || k >= num_instances)
      throw std::invalid_argument ("countCoOccurrence: point " + std::to_string (i) +
                                   " names instance " + std::to_string (k) + ", not in [0, " +
                                   std::to_string (num_instances) + ")");
    by_instance[static_cast<std::size_t> (k)].push_back (points[i]);
  }
  std::vector<PointKdTree> trees;
  trees.reserve (by_instance.size ());
  for (auto& instance_points : by_instance)
    trees.emplace_back (std::move (instance_points));

  const float squared_radius = static_cast<float> (radius * radius);
  std::vector<int> counts (points.size (), 0);
  const long n = static_cast<long> (points.size ());
#pragma omp parallel for schedule(dynamic, 1024)
  for (long i = 0; i < n; ++i) {
    std::vector<PointKdTree::Match> found;
    int count = 1; // the point itself
    const int own = instance_of_point[static_cast<std::size_t> (i)];
    for (int k = 0; k < num_instances; ++k) {
      if (k == own || trees[static_cast<std::size_t> (k)].size () == 0)
        continue;
      if (trees[static_cast<std::size_t> (k)].nearestKSearch (points[static_cast<std::size_t> (i)],
                                                              1, found) == 1 &&
          found[0].second <= squared_radius)
        ++count;
    }
    counts[static_cast<std::size_t> (i)] = count;
  }
  return counts;
}

} // namespace pcl_symmetry
