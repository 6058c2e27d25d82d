#pragma once

/** \file point_spacing.h  The typical distance between neighbouring points of a cloud. */

#include <pcl_symmetry/exports.h>
#include <pcl_symmetry/features/point_kdtree.h>

#include <cstddef>

namespace pcl_symmetry {

/** \brief The median distance (metres) from a point to its nearest distinct neighbour,
  * estimated on at most \a max_queries points taken at a fixed stride (deterministic).
  *
  * \param[in] tree kd-tree over the (finite) points of the cloud
  * \param[in] max_queries number of query points (>= 1); 4096 gives the median to ~2%
  * \return the spacing, or 0 when the tree has fewer than 2 distinct points. */
PCL_SYMMETRY_EXPORT double
medianPointSpacing (const PointKdTree& tree, std::size_t max_queries = 4096);

} // namespace pcl_symmetry
