#include "recentre.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl_symmetry {
namespace detail {

Eigen::Vector3d
chooseOffset (const std::vector<Eigen::Vector3d>& points, const ReadOptions& options)
{
  if (options.recentring == Recentring::never)
    return (Eigen::Vector3d::Zero ());

  Eigen::Vector3d min_pt = Eigen::Vector3d::Constant (std::numeric_limits<double>::infinity ());
  Eigen::Vector3d max_pt = -min_pt;
  bool any_finite = false;
  for (const Eigen::Vector3d& p : points)
  {
    if (!p.allFinite ())
      continue;
    min_pt = min_pt.cwiseMin (p);
    max_pt = max_pt.cwiseMax (p);
    any_finite = true;
  }
  if (!any_finite)
    return (Eigen::Vector3d::Zero ());

  if (options.recentring == Recentring::automatic)
  {
    const double magnitude = std::max (min_pt.cwiseAbs ().maxCoeff (), max_pt.cwiseAbs ().maxCoeff ());
    if (!(magnitude > options.recentre_above))
      return (Eigen::Vector3d::Zero ());
  }

  Eigen::Vector3d offset;
  for (int axis = 0; axis < 3; ++axis)
    offset[axis] = std::round (0.5 * min_pt[axis] + 0.5 * max_pt[axis]);
  return (offset);
}

} // namespace detail
} // namespace pcl_symmetry
