#include <pcl_symmetry/features/point_kdtree.h>
#include <pcl_symmetry/features/point_spacing.h>
#include <pcl_symmetry/features/scale_space_mean_shift.h>
#include <pcl_symmetry/features/slippage_keypoint_detection.h>
#include <pcl_symmetry/features/surfel_pyramid.h>
#include <pcl_symmetry/features/surfel_slippage.h>

#include <pcl/console/print.h>
#include <pcl/common/time.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl_symmetry {

namespace {

/** The input point nearest to \a q among the members of the level-0 surfels nearest to it;
  * ties by index. -1 when there is none. */
int
snapToInput (const Eigen::Vector3f& q, const SurfelLevel& level0, const PointKdTree& tree0,
             const std::vector<Eigen::Vector3f>& points, std::vector<PointKdTree::Match>& found)
{
  tree0.nearestKSearch (q, 4, found);
  int best = -1;
  float best_d2 = std::numeric_limits<float>::infinity ();
  for (const auto& match : found)
    for (int m = level0.first[match.first]; m < level0.first[match.first + 1]; ++m) {
      const int i = level0.members[m];
      const float d2 = (points[i] - q).squaredNorm ();
      if (d2 < best_d2 || (d2 == best_d2 && i < best)) {
        best_d2 = d2;
        best = i;
      }
    }
  return best;
}

} // namespace

SlippageKeypointResult
detectSlippageKeypoints (const std::vector<Eigen::Vector3f>& points,
                         const std::vector<Eigen::Vector3f>& normals,
                         const SlippageKeypointParameters& parameters)
{
  SlippageKeypointResult result;
  if (points.empty ()) {
    result.error = "no valid points";
    return result;
  }
  if (points.size () != normals.size ()) {
    result.error = "points and normals differ in number";
    return result;
  }
  pcl::StopWatch watch;

  double eps1 = parameters.smallest_scale;
  if (!(eps1 > 0.0)) {
    const double spacing = medianPointSpacing (PointKdTree (points));
    if (!(spacing > 0.0)) {
      result.error = "cannot derive the smallest scale: fewer than 2 distinct points";
      return result;
    }
    eps1 = parameters.spacing_factor * spacing;
  }
  PCL_DEBUG ("[pcl_symmetry::detectSlippageKeypoints] eps_1 %g m: %.0f ms\n", eps1,
             watch.getTime ());

  Eigen::Vector3d origin = points[0].cast<double> ();
  for (const auto& p : points)
    origin = origin.cwiseMin (p.cast<double> ());
  const int k = parameters.num_scales;
  const std::vector<SurfelLevel> pyramid = buildSurfelPyramid (
      points, normals, origin, parameters.cell_fraction * eps1, k);
  if (pyramid.empty ()) {
    result.error = "the smallest scale is too small for the extent of the cloud (over 2^20 "
                   "cells along an axis)";
    return result;
  }
  PCL_DEBUG ("[pcl_symmetry::detectSlippageKeypoints] pyramid (%zu surfels at level 0): "
             "%.0f ms\n", pyramid[0].size (), watch.getTime ());

  std::vector<PointKdTree> trees;
  std::vector<std::vector<float>> measures (k);
  std::vector<ScaleSpaceLevel> levels (k);
  std::vector<ScaleSpaceSeed> seeds;
  trees.reserve (k);
  for (int i = 0; i < k; ++i) {
    const double eps = eps1 * std::ldexp (1.0, i);
    result.scales.push_back (eps);
    trees.emplace_back (pyramid[i].positions);
    measures[i] = surfelUniqueness (pyramid[i], trees[i], eps, parameters.min_neighbors,
                                    parameters.num_threads);
    for (const int s : measureMaxima (trees[i], measures[i], 0.5 * eps,
                                      parameters.min_measure, parameters.num_threads))
      seeds.push_back ({i, s});
    levels[i].tree = &trees[i];
    levels[i].measure = &measures[i];
    levels[i].scale = eps;
    levels[i].weight = 1.0;
  }
  PCL_DEBUG ("[pcl_symmetry::detectSlippageKeypoints] uniqueness at %d scales, %zu seeds: "
             "%.0f ms\n", k, seeds.size (), watch.getTime ());

  ScaleSpaceMeanShiftParameters shift;
  shift.num_threads = parameters.num_threads;
  const std::vector<ScaleSpaceMode> modes = scaleSpaceMeanShift (levels, seeds, shift);

  // Snap (densest mode first, so that it wins a shared input point), then sort by index.
  std::vector<std::pair<int, std::pair<float, float>>> keypoints;
  std::vector<char> taken (points.size (), 0);
  std::vector<PointKdTree::Match> found;
  for (const ScaleSpaceMode& mode : modes) {
    const int level = static_cast<int> (std::lround (mode.level));
    trees[level].nearestKSearch (mode.position, 1, found);
    const float measure = found.empty () ? 0.0f : measures[level][found[0].first];
    if (!(measure >= parameters.min_measure))
      continue;
    const int index = snapToInput (mode.position, pyramid[0], trees[0], points, found);
    if (index < 0 || taken[index])
      continue;
    taken[index] = 1;
    keypoints.push_back (
        {index, {static_cast<float> (eps1 * std::exp2 (mode.level)), measure}});
  }
  std::sort (keypoints.begin (), keypoints.end ());
  for (const auto& keypoint : keypoints) {
    result.indices.push_back (keypoint.first);
    result.keypoint_scales.push_back (keypoint.second.first);
    result.measures.push_back (keypoint.second.second);
  }
  PCL_DEBUG ("[pcl_symmetry::detectSlippageKeypoints] mean shift: %zu modes, %zu keypoints: "
             "%.0f ms\n", modes.size (), result.indices.size (), watch.getTime ());
  return result;
}

} // namespace pcl_symmetry
