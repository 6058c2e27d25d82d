#include <pcl_symmetry/features/point_spacing.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace pcl_symmetry {

double
medianPointSpacing (const PointKdTree& tree, std::size_t max_queries)
{
  const std::size_t n = tree.size ();
  if (n < 2 || max_queries == 0)
    return 0.0;
  const std::size_t stride = std::max<std::size_t> (1, n / max_queries);
  const std::size_t num_queries = (n + stride - 1) / stride;
  std::vector<float> spacing (num_queries, -1.0f);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t q = 0; q < static_cast<std::ptrdiff_t> (num_queries); ++q) {
    std::vector<PointKdTree::Match> found;
    const Eigen::Vector3f& p = tree.points ()[static_cast<std::size_t> (q) * stride];
    // Duplicates (distance 0) are skipped; 8 neighbours cover the usual double points.
    tree.nearestKSearch (p, 8, found);
    for (const auto& match : found)
      if (match.second > 0.0f) {
        spacing[q] = std::sqrt (match.second);
        break;
      }
  }
  spacing.erase (std::remove (spacing.begin (), spacing.end (), -1.0f), spacing.end ());
  if (spacing.empty ())
    return 0.0;
  auto middle = spacing.begin () + spacing.size () / 2;
  std::nth_element (spacing.begin (), middle, spacing.end ());
  return *middle;
}

} // namespace pcl_symmetry
