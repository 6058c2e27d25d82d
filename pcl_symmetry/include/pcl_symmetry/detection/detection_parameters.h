#pragma once

/** \file detection_parameters.h  Every parameter of the rigid detection pipeline (features,
  * graph, matching, region growing), grouped by stage, with the defaults the apps use. A
  * length of 0 means "derive from the data" (point spacing, noise, keypoint scales); the
  * detector reports what it derived (DetectionResult::resolved). The JSON form (`--config`,
  * `--print-config`) uses the dotted names given with each field: "matching.epsilon". */

#include <pcl_symmetry/exports.h>
#include <pcl_symmetry/segmentation/region_growing_parameters.h>

#include <cstdint>

namespace pcl_symmetry {

struct PCL_SYMMETRY_EXPORT NormalParameters
{
  /** "normals.neighbours": k of pcl::NormalEstimationOMP when the input has no normals. */
  int neighbours = 20;
  /** "normals.use_input": use the input's normals when it has them. */
  bool use_input = true;
};

struct PCL_SYMMETRY_EXPORT KeypointParameters
{
  /** "keypoints.smallest_scale": eps_1 (metres); 0 = spacing_factor x the median point
    * spacing. */
  double smallest_scale = 0.0;
  /** "keypoints.spacing_factor": eps_1 in point spacings when smallest_scale is 0. 4 (rather
    * than SlippageKeypoint's own 8) gives the generated 250k-point facade 247 keypoints
    * instead of 149 (with min_measure 0.002), which the matcher needs to see each window. */
  double spacing_factor = 4.0;
  /** "keypoints.extent_factor": eps_1 is at least this fraction of the bounding-box diagonal
    * (when smallest_scale is 0; 0 turns it off). With eps_1 tied to the spacing alone the
    * keypoint scales shrink as the density grows: the generated facade gets 253 keypoints at
    * 250k points, 980 at 1M and 21,316 at 4M, and matching fails at 1M and takes 84 s at 4M.
    * 1/230 keeps eps_1 at the facade's 250k value (0.104 m) at every density; on sparser
    * scans the spacing rule decides. */
  double extent_factor = 1.0 / 230.0;
  /** "keypoints.number_of_scales": eps_1 .. eps_k, doubling. */
  int number_of_scales = 4;
  /** "keypoints.min_measure": smallest uniqueness of a keypoint. 0.002 (SlippageKeypoint's
    * default is 0.01) keeps the weaker but repeatable keypoints of shallow relief such as
    * window frames; 0 admits noise on flat walls (thousands of keypoints that all look alike). */
  double min_measure = 0.002;
};

struct PCL_SYMMETRY_EXPORT GraphParameters
{
  /** "graph.neighbours": k of the keypoint kNN graph. */
  int neighbours = 20;
};

struct PCL_SYMMETRY_EXPORT MatchingParameters
{
  /** "matching.epsilon": subgraph distance threshold (FeatureGraphMatcher::setEpsilon). */
  double epsilon = 1.0;
  /** "matching.position_tolerance": x the feature scale. */
  double position_tolerance = 0.5;
  /** "matching.normal_tolerance": degrees. */
  double normal_tolerance = 30.0;
  /** "matching.descriptor_tolerance": 0 = derived from the descriptor distribution. */
  double descriptor_tolerance = 0.0;
  /** "matching.scale_tolerance": octaves. */
  double scale_tolerance = 0.75;
  /** "matching.allow_reflections": find mirrored instances (det = -1). */
  bool allow_reflections = true;
  /** "matching.iterations": RANSAC restarts. */
  int iterations = 10;
  /** "matching.min_instances". */
  int min_instances = 2;
  /** "matching.min_features": features an instance needs. */
  int min_features = 4;
  /** "matching.weak_min_features": a second match over the features the first left free,
    * with this many features per instance (a relief glyph may carry two keypoints); the
    * growing checks such instances on the data (growing.verify_below_seeds). 0 = no second
    * match; else in [2, min_features). */
  int weak_min_features = 2;
  /** "matching.icp_verification": verify candidate instances with ICP against the cloud
    * during pattern expansion (ch. 2.4.5, second stage, for noisy data). */
  bool icp_verification = false;
};

struct PCL_SYMMETRY_EXPORT DetectionParameters
{
  NormalParameters normals;
  KeypointParameters keypoints;
  GraphParameters graph;
  MatchingParameters matching;
  /** "growing.*": see RegionGrowingParameters. */
  RegionGrowingParameters growing;
  /** "seed": every random choice (RANSAC). */
  std::uint32_t seed = 1;
  /** "threads": OpenMP threads; 0 = all cores. Results do not depend on it. */
  int threads = 0;
};

/** \throws ParameterError naming the first impossible field by its dotted name. */
PCL_SYMMETRY_EXPORT void
checkParameters (const DetectionParameters& parameters);

} // namespace pcl_symmetry
