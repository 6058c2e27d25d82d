#pragma once

/** \file co_occurrence.h  The co-occurrence test of symmetry-based reconstruction (thesis
  * ch. 2.9.2, Figure 2.15): how many instances of a set confirm a point, once all instances'
  * points are mapped into the urshape frame. */

#include <pcl_symmetry/filters/exports.h>

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace pcl_symmetry {

/** \brief For every point, the number of instances (its own included) that have a point
  * within \a radius of it.
  *
  * \param[in] points N points in the urshape frame (metres, local units; all finite)
  * \param[in] instance_of_point N instance numbers in [0, num_instances): which instance each
  *            point came from
  * \param[in] num_instances M, the number of instances of the set (>= 1)
  * \param[in] radius the support sphere radius (metres, > 0), e.g. twice the scanner's sample
  *            spacing
  * \return N counts in [1, M]; deterministic (independent of the thread count).
  * \throws std::invalid_argument when the sizes differ, an instance number is out of range or
  *         \a radius is not positive. */
PCL_SYMMETRY_FILTERS_EXPORT std::vector<int>
countCoOccurrence (const std::vector<Eigen::Vector3f>& points,
                   const std::vector<int>& instance_of_point, int num_instances, double radius);

} // namespace pcl_symmetry
