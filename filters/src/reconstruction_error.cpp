/** \file reconstruction_error.cpp  measureReconstructionError (): per instance, kd-tree
  * nearest-point distances in both directions. */

#include <pcl_symmetry/features/point_kdtree.h>
#include <pcl_symmetry/filters/reconstruction_error.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace pcl_symmetry {

namespace {

std::vector<Eigen::Vector3f>
instancePoints (const std::vector<Eigen::Vector3f>& cloud, const Instance& instance)
{
  std::vector<Eigen::Vector3f> points;
  points.reserve (instance.point_indices.size ());
  for (const int index : instance.point_indices) {
    if (index < 0 || static_cast<std::size_t> (index) >= cloud.size ())
      throw std::out_of_range ("instance " + std::to_string (instance.id) + ": point index " +
                               std::to_string (index) + " outside a cloud of " +
                               std::to_string (cloud.size ()) + " points");
    if (cloud[static_cast<std::size_t> (index)].allFinite ())
      points.push_back (cloud[static_cast<std::size_t> (index)]);
  }
  return points;
}

/** Adds the distances from every point of \a from to the nearest of \a to. */
void
accumulate (const std::vector<Eigen::Vector3f>& from, const std::vector<Eigen::Vector3f>& to,
            DistanceStatistics& statistics, double& sum_of_squares)
{
  if (from.empty () || to.empty ())
    return;
  const PointKdTree tree (to);
  std::vector<PointKdTree::Match> found;
  for (const Eigen::Vector3f& p : from) {
    if (tree.nearestKSearch (p, 1, found) == 0)
      continue;
    const double squared = static_cast<double> (found.front ().second);
    sum_of_squares += squared;
    statistics.max = std::max (statistics.max, std::sqrt (squared));
    ++statistics.num_points;
  }
}

} // namespace

ReconstructionError
measureReconstructionError (const std::vector<Eigen::Vector3f>& input,
                            const SymmetrySet& input_symmetry,
                            const std::vector<Eigen::Vector3f>& output,
                            const SymmetrySet& output_symmetry)
{
  ReconstructionError error;
  double forward = 0.0, backward = 0.0;
  for (const InstanceSet& set : input_symmetry.instance_sets)
    for (const Instance& instance : set.instances) {
      const Instance* counterpart = output_symmetry.findInstance (instance.id);
      if (!counterpart)
        continue;
      const std::vector<Eigen::Vector3f> original = instancePoints (input, instance);
      const std::vector<Eigen::Vector3f> rebuilt = instancePoints (output, *counterpart);
      accumulate (original, rebuilt, error.input_to_output, forward);
      accumulate (rebuilt, original, error.output_to_input, backward);
    }
  if (error.input_to_output.num_points > 0)
    error.input_to_output.rms =
        std::sqrt (forward / static_cast<double> (error.input_to_output.num_points));
  if (error.output_to_input.num_points > 0)
    error.output_to_input.rms =
        std::sqrt (backward / static_cast<double> (error.output_to_input.num_points));
  return error;
}

} // namespace pcl_symmetry
