#pragma once

/** \file evaluate_symmetry.h  Scoring a symmetry detection result against ground truth.
  * The definitions of every number are in docs/evaluation.md and repeated, briefly, below. */

#include <pcl_symmetry/common/symmetry_set.h>
#include <pcl_symmetry/exports.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace pcl_symmetry {

/** \brief Thresholds of evaluateSymmetry(). */
struct PCL_SYMMETRY_EXPORT EvaluationOptions
{
  /** A predicted instance finds a true instance when it holds at least this fraction of the
    * true instance's points. In (0, 1]; the default 0.5 means "at least half". */
  double min_coverage = 0.5;

  /** Predicted instances with fewer points are left out of the precision denominator (they
    * may still find a true instance). 0 counts every predicted instance. */
  std::size_t min_predicted_points = 100;
};

/** \brief One true instance and the predicted instance that found it. */
struct PCL_SYMMETRY_EXPORT InstanceMatch
{
  /** Global id of the true instance. */
  int true_id = 0;
  /** Global id of the predicted instance assigned to it. */
  int predicted_id = 0;
  /** Id of the true instance's set. */
  int true_set_id = 0;
  /** Id of the predicted instance's set. */
  int predicted_set_id = 0;
  /** Number of points the two instances share. */
  std::size_t overlap = 0;
  /** overlap / number of points of the true instance, in [min_coverage, 1]. */
  double coverage = 0.0;
};

/** \brief The scores of one result against one ground truth (see docs/evaluation.md).
  *
  * Ratios are in [0, 1]; median_transform_error is in metres (local units) and is NaN when
  * has_transform_error is false.
  */
struct PCL_SYMMETRY_EXPORT EvaluationResult
{
  /** found / true_instances; 1 when the truth has no instance. */
  double instance_recall = 0.0;
  /** Matched counted predicted instances / predicted_instances_counted; when nothing is
    * counted: 1 if the truth has no instance, else 0. */
  double precision = 0.0;
  /** Over the true sets with a found instance: the share of found instances that lie in the
    * predicted set holding most of their set's found instances. When nothing is found: 1 if
    * the truth has no instance, else 0. */
  double set_purity = 0.0;
  /** Median over instance pairs of the mean distance between the true and the predicted
    * relative transform applied to the true points (metres); NaN without pairs. */
  double median_transform_error = std::numeric_limits<double>::quiet_NaN ();
  /** false when no pair of instances could be compared (median_transform_error is NaN). */
  bool has_transform_error = false;
  /** Number of ordered instance pairs the median is taken over. */
  std::size_t transform_pairs = 0;

  /** True instances with at least one point (the recall denominator). */
  std::size_t true_instances = 0;
  /** True instances without points: they cannot be found and are left out of every score. */
  std::size_t true_instances_ignored = 0;
  /** Number of true instance sets. */
  std::size_t true_sets = 0;
  /** All predicted instances. */
  std::size_t predicted_instances = 0;
  /** Predicted instances with at least min_predicted_points points (precision denominator). */
  std::size_t predicted_instances_counted = 0;
  /** Number of predicted instance sets. */
  std::size_t predicted_sets = 0;
  /** True instances found (= matches.size ()). */
  std::size_t found = 0;

  /** The assignment, one entry per found true instance, sorted by true id. */
  std::vector<InstanceMatch> matches;

  /** The thresholds used. */
  EvaluationOptions options;
};

/** \brief Score a detection result against ground truth over the same cloud.
  *
  * Matching: every (true t, predicted p) pair sharing at least min_coverage |t| points is a
  * candidate; candidates are taken greedily by overlap (most shared points first; ties: higher
  * coverage, then lower true id, then lower predicted id), skipping any whose t or p is
  * already assigned. So a predicted instance finds at most one true instance: merging two true
  * instances into one prediction costs recall. Ids play no other role: renumbering sets or
  * instances does not change any score (outside exact ties).
  *
  * \code
  * pcl_symmetry::EvaluationResult result =
  *     pcl_symmetry::evaluateSymmetry (truth, predicted, *cloud_local);
  * std::cout << pcl_symmetry::toJson (result) << std::endl;
  * if (result.instance_recall < 0.9)
  *   std::cerr << "missed " << result.true_instances - result.found << " instances\n";
  * \endcode
  *
  * \param[in] truth the ground truth, point_indices filled, transforms in the local frame
  * \param[in] predicted the result, point_indices filled over the same cloud, same offset
  * \param[in] points_local the cloud both index, in the local frame (file - offset); its
  *            points are the ones transform errors are measured on
  * \param[in] options thresholds
  * \throws std::invalid_argument (ParameterError for bad options) when the offsets differ, a
  *         recorded num_input_points is not the cloud's size, an index is outside the cloud, a
  *         point is in two instances of the same symmetry set, or an instance has num_points
  *         but no point_indices. */
PCL_SYMMETRY_EXPORT EvaluationResult
evaluateSymmetry (const SymmetrySet& truth, const SymmetrySet& predicted,
                  const pcl::PointCloud<pcl::PointXYZ>& points_local,
                  const EvaluationOptions& options = {});

/** \brief Read GT_DIR and RESULT_DIR (symmetry.json + labels.pcd each, see
  * readDetectionOutput()) and score the second against the first.
  *
  * The two labels.pcd must hold the same cloud: same number of points and the same x y z
  * within 1e-3 * max (1, |coordinate|). The result is re-expressed in the ground truth's
  * local frame (its offset) before scoring.
  * \throws InputError when a directory cannot be read or the two clouds differ (naming both
  *         files), ParameterError for bad options. */
PCL_SYMMETRY_EXPORT EvaluationResult
evaluateDirectories (const std::string& gt_dir, const std::string& result_dir,
                     const EvaluationOptions& options = {});

/** \brief The result as one line of JSON, no trailing newline. Fields: instance_recall,
  * precision, set_purity, median_transform_error (null when unavailable), transform_pairs,
  * true_instances, true_instances_ignored, true_sets, predicted_instances,
  * predicted_instances_counted, predicted_sets, found, min_coverage, min_predicted_points
  * and matches (an array of [true_id, predicted_id]). */
PCL_SYMMETRY_EXPORT std::string
toJson (const EvaluationResult& result);

} // namespace pcl_symmetry
