#pragma once

#include <pcl_symmetry/common/symmetry_set.h>
#include <pcl_symmetry/detection/detection_parameters.h>
#include <pcl_symmetry/exports.h>
#include <pcl_symmetry/io/scan.h>
#include <pcl_symmetry/matching/match_result.h>
#include <pcl_symmetry/point_types.h>
#include <pcl_symmetry/segmentation/region_growing_parameters.h>

#include <pcl/point_cloud.h>

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace pcl_symmetry {

class FeatureGraph;

/** \brief What the data-derived ("0") parameters became on one input. */
struct PCL_SYMMETRY_EXPORT ResolvedParameters
{
  /** Median nearest-neighbour spacing of the finite points (metres). */
  double spacing = 0.0;
  /** The keypoint scales eps_1 .. eps_k (metres). */
  std::vector<double> keypoint_scales;
  /** Whether the input's normals were used (else estimated). */
  bool input_normals = false;
  /** The growing's derived values (spacing, noise, tolerances, method). */
  GrowingStatistics growing;
};

/** \brief The result of SymmetryDetector::detect (). */
struct PCL_SYMMETRY_EXPORT DetectionResult
{
  /** The detected instance sets: transforms, point indices (into the scan's cloud), feature
    * indices (into keypoints), residuals; offset, producer, parameters and timings filled. */
  SymmetrySet symmetry;
  /** Per point of the scan: matching residual (metres) of covered points, NaN elsewhere. */
  std::vector<float> point_residuals;
  /** The keypoints (index into the scan's cloud in keypoint_indices). */
  pcl::PointCloud<PointKeypoint> keypoints;
  std::vector<int> keypoint_indices;
  /** The feature graph and the matcher's discrete result (before growing). */
  std::shared_ptr<const FeatureGraph> graph;
  MatchResult matching;
  ResolvedParameters resolved;
  /** Stage timings in pipeline order: "normals", "keypoints", "descriptors", "graph",
    * "matching", "growing" (milliseconds). */
  std::vector<std::pair<std::string, double>> timings_ms;
  /** Points of the scan with a finite position (the rest never belong to an instance). */
  std::size_t finite_points = 0;
  /** Points labelled with an instance. */
  std::size_t points_covered = 0;
  /** true when the cancel callback stopped the run: the result is then empty (no instance
    * sets) and must not be written as a detection result. */
  bool cancelled = false;
};

/** \brief The whole rigid pipeline of thesis ch. 2 on one scan: normals (when the scan has
  * none), SlippageKeypoint, RingCurvatureHistogram, FeatureGraph, FeatureGraphMatcher and
  * SymmetricRegionGrowing, with the parameters of DetectionParameters.
  *
  * \code
  * pcl_symmetry::Scan scan = pcl_symmetry::readScan ("facade.pcd");
  * pcl_symmetry::SymmetryDetector detector;
  * detector.setParameters (parameters);             // or the defaults
  * const pcl_symmetry::DetectionResult result = detector.detect (scan);
  * pcl_symmetry::writeDetectionOutput ("out", scan, result.symmetry);
  * \endcode
  *
  * detect () keeps every input point (NaN points are never labelled), is deterministic for a
  * seed at any thread count, and returns an empty symmetry set (no error) when the scan has no
  * repetition or too few points for features.
  */
class PCL_SYMMETRY_EXPORT SymmetryDetector
{
public:
  /** Progress of a stage: its name and the fraction done in [0, 1]. */
  using ProgressCallback = std::function<void (const std::string& stage, double fraction)>;

  SymmetryDetector () = default;

  /** \throws ParameterError naming the field (dotted name) when a value is impossible. */
  void
  setParameters (const DetectionParameters& parameters);
  const DetectionParameters&
  getParameters () const
  {
    return parameters_;
  }

  void
  setProgressCallback (ProgressCallback progress)
  {
    progress_ = std::move (progress);
  }

  /** Asked between the stages and during region growing: when it returns true the run stops
    * as soon as it can (normal estimation, keypoints, descriptors and matching finish the
    * stage they are in) and detect () returns an empty result with cancelled = true. Called
    * from the thread that called detect (); it must be cheap (e.g. read a flag). */
  using CancelCallback = std::function<bool ()>;

  void
  setCancelCallback (CancelCallback cancel)
  {
    cancel_ = std::move (cancel);
  }

  /** \brief Run the pipeline on \a scan (its cloud, local frame; normals used when
    * scan.has_normals and normals.use_input).
    * \throws InputError when the scan has fewer than 3 finite points, or when its points span
    *   more than 1e15 (coordinates around 1e30 that recentring cannot bring into float
    *   range; the message names the scan). */
  DetectionResult
  detect (const Scan& scan) const;

private:
  DetectionParameters parameters_;
  ProgressCallback progress_;
  CancelCallback cancel_;
};

} // namespace pcl_symmetry
