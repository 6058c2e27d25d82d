/** \file point_residuals.cpp  The matching residual of every labelled point: the median,
  * over (up to 6) other instances of its set, of the point-to-plane distance from its image
  * there to the nearest data point. */

#include "growing_stages.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl_symmetry {
namespace growing_detail {

std::vector<float>
pointResiduals (const Context& context)
{
  constexpr std::size_t kMaxOthers = 6;
  const auto& points = *context.points;
  std::vector<float> residuals (points.size (), std::numeric_limits<float>::quiet_NaN ());
  const float reach2 = 4.0f * context.tolerances.distance * context.tolerances.distance +
                       context.tolerances.cell_size * context.tolerances.cell_size;
  const long n = static_cast<long> (points.size ());
#pragma omp parallel num_threads (context.threads)
  {
    std::vector<PointKdTree::Match> found;
    std::vector<float> values;
#pragma omp for schedule(static)
    for (long i = 0; i < n; ++i) {
      const int a = context.labels[static_cast<std::size_t> (i)];
      if (a == kUnlabelled)
        continue;
      const GrowSet& set = context.sets[static_cast<std::size_t> (context.instances[static_cast<std::size_t> (a)].set)];
      values.clear ();
      std::size_t used = 0;
      for (const int b : set.members) {
        if (b == a)
          continue;
        if (used++ == kMaxOthers)
          break;
        const Eigen::Vector3f y = context.relative (a, b) * points[static_cast<std::size_t> (i)];
        context.tree ().nearestKSearch (y, 1, found);
        if (found.empty () || found.front ().second > reach2)
          continue;
        const auto q = static_cast<std::size_t> (found.front ().first);
        values.push_back (std::abs (context.normals[q].dot (y - points[q])));
      }
      if (values.empty ())
        continue;
      auto middle = values.begin () + static_cast<long> (values.size () / 2);
      std::nth_element (values.begin (), middle, values.end ());
      residuals[static_cast<std::size_t> (i)] = *middle;
    }
  }
  return residuals;
}

} // namespace growing_detail
} // namespace pcl_symmetry
