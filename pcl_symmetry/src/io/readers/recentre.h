#pragma once

#include <pcl_symmetry/io/scan_io.h>

#include <Eigen/Core>

#include <vector>

namespace pcl_symmetry {
namespace detail {

/** \brief Choose the local origin of a scan, as ReadOptions asks.
  *
  * \param[in] points coordinates in file units (non-finite points are ignored)
  * \param[in] options Recentring::never gives zero; Recentring::always the bounding-box centre
  *            of the finite points rounded to whole units (std::round per axis);
  *            Recentring::automatic the same, but only when some finite coordinate's magnitude
  *            exceeds options.recentre_above (else zero).
  * \return the offset (file = local + offset), zero when there are no finite points. */
Eigen::Vector3d
chooseOffset (const std::vector<Eigen::Vector3d>& points, const ReadOptions& options);

} // namespace detail
} // namespace pcl_symmetry
