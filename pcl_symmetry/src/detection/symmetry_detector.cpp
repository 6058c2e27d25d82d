/** \file symmetry_detector.cpp  The rigid pipeline of thesis ch. 2 in one call: normals,
  * slippage keypoints, ring curvature descriptors, the feature graph, RANSAC subgraph matching
  * and simultaneous region growing. */

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/detection/symmetry_detector.h>
#include <pcl_symmetry/features/point_kdtree.h>
#include <pcl_symmetry/features/point_spacing.h>
#include <pcl_symmetry/features/ring_curvature_histogram.h>
#include <pcl_symmetry/features/slippage_keypoint.h>
#include <pcl_symmetry/graph/feature_graph.h>
#include <pcl_symmetry/matching/feature_graph_matcher.h>
#include <pcl_symmetry/matching/icp_candidate_verifier.h>
#include <pcl_symmetry/segmentation/symmetric_region_growing.h>
#include <pcl_symmetry/version.h>

#include <Eigen/Eigenvalues>
#include <pcl/common/centroid.h>
#include <pcl/common/common.h>
#include <pcl/features/normal_3d_omp.h>
#include <pcl/search/kdtree.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace pcl_symmetry {

namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using Normals = pcl::PointCloud<pcl::Normal>;
using Clock = std::chrono::steady_clock;

/** Largest extent (file units, local frame) of the finite points detect () accepts: float
  * squared distances overflow at 1.8e19. */
constexpr double kMaxExtent = 1e15;

double
millisecondsSince (Clock::time_point start)
{
  return std::chrono::duration<double, std::milli> (Clock::now () - start).count ();
}

unsigned
threadCount (int threads)
{
#ifdef _OPENMP
  return threads > 0 ? static_cast<unsigned> (threads) : static_cast<unsigned> (omp_get_max_threads ());
#else
  (void) threads;
  return 1;
#endif
}

/** The viewpoint normals are oriented towards when the scan has none: 2 bounding-box
  * diagonals from the centroid along the axis of least variance, on its +z side (+y, +x when
  * that axis is horizontal). A street scan of a facade gets outward normals this way. */
Eigen::Vector3f
viewpointOf (const Cloud& cloud)
{
  Eigen::Vector4f centroid = Eigen::Vector4f::Zero ();
  Eigen::Matrix3f covariance = Eigen::Matrix3f::Identity ();
  pcl::computeMeanAndCovarianceMatrix (cloud, covariance, centroid);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3f> pca (covariance);
  Eigen::Vector3f axis = pca.eigenvectors ().col (0);
  for (int c : {2, 1, 0})
    if (std::abs (axis[c]) > 1e-3f) {
      if (axis[c] < 0.0f)
        axis = -axis;
      break;
    }
  Eigen::Vector4f lo, hi;
  pcl::getMinMax3D (cloud, lo, hi);
  return centroid.head<3> () + 2.0f * (hi - lo).head<3> ().norm () * axis;
}

/** A kd-tree over the cloud's points, in order (shared by the spacing and the growing). */
std::shared_ptr<const PointKdTree>
treeOf (const Cloud& cloud)
{
  std::vector<Eigen::Vector3f> points;
  points.reserve (cloud.size ());
  for (const auto& q : cloud)
    points.emplace_back (q.x, q.y, q.z);
  return std::make_shared<const PointKdTree> (std::move (points));
}

/** The nodes a second, weaker match must leave alone: those the first match took, and those
  * inside the extent of a matched pattern (the box of its features in the urshape frame, grown
  * by their largest scale, carried into each instance). The keypoints of a window that its
  * match did not use are parts of that window, not a repetition of their own. */
std::vector<int>
nodesOfMatchedPatterns (const FeatureGraph& graph, const MatchResult& matching)
{
  std::vector<char> inside (graph.numNodes (), 0);
  for (const MatchedSet& set : matching.sets) {
    std::vector<Eigen::Affine3d> to_urshape;
    for (const MatchedInstance& instance : set.instances)
      to_urshape.emplace_back (Eigen::Affine3d (instance.transform).inverse ());
    Eigen::AlignedBox3d box;
    double margin = 0.0;
    for (std::size_t i = 0; i < set.instances.size (); ++i)
      for (const int node : set.instances[i].features)
        if (node >= 0) {
          const FeatureNode& f = graph.node (static_cast<std::size_t> (node));
          inside[static_cast<std::size_t> (node)] = 1;
          box.extend (to_urshape[i] * f.position.cast<double> ());
          margin = std::max (margin, static_cast<double> (f.scale));
        }
    if (box.isEmpty ())
      continue;
    box.min ().array () -= margin;
    box.max ().array () += margin;
    for (std::size_t n = 0; n < graph.numNodes (); ++n)
      for (std::size_t i = 0; i < to_urshape.size () && !inside[n]; ++i)
        inside[n] = box.contains (to_urshape[i] * graph.node (n).position.cast<double> ());
  }
  std::vector<int> nodes;
  for (std::size_t n = 0; n < inside.size (); ++n)
    if (inside[n])
      nodes.push_back (static_cast<int> (n));
  return nodes;
}

} // namespace

void
SymmetryDetector::setParameters (const DetectionParameters& parameters)
{
  checkParameters (parameters);
  parameters_ = parameters;
}

DetectionResult
SymmetryDetector::detect (const Scan& scan) const
{
  const DetectionParameters& p = parameters_;
  const unsigned threads = threadCount (p.threads);
  DetectionResult result;
  const auto report = [this] (const std::string& stage, double fraction) {
    if (progress_)
      progress_ (stage, fraction);
  };
  // Cancelled: an empty result that says so.
  const auto stop = [this, &result] () {
    if (!(cancel_ && cancel_ ()))
      return false;
    result.cancelled = true;
    result.symmetry.instance_sets.clear ();
    return true;
  };

  // Finite points, and their normals when the scan has usable ones.
  Cloud::Ptr cloud (new Cloud);
  Normals::Ptr normals (new Normals);
  std::vector<int> to_scan;
  bool input_normals = scan.has_normals && p.normals.use_input;
  for (std::size_t i = 0; i < scan.cloud->size (); ++i) {
    const auto& q = (*scan.cloud)[i];
    if (!std::isfinite (q.x) || !std::isfinite (q.y) || !std::isfinite (q.z))
      continue;
    cloud->push_back (pcl::PointXYZ (q.x, q.y, q.z));
    normals->push_back (pcl::Normal (q.normal_x, q.normal_y, q.normal_z));
    to_scan.push_back (static_cast<int> (i));
    if (input_normals && !(std::isfinite (q.normal_x) && std::isfinite (q.normal_y) && std::isfinite (q.normal_z)))
      input_normals = false;
  }
  result.finite_points = cloud->size ();
  if (cloud->size () < 3)
    throw InputError ((scan.path.empty () ? std::string ("input") : scan.path) + ": " +
                      std::to_string (cloud->size ()) +
                      " finite points; symmetry detection needs at least 3");
  result.resolved.input_normals = input_normals;

  // Float arithmetic (kd-trees, squared distances) overflows on coordinates that recentring
  // could not bring down (around 1e30): refuse them instead of failing somewhere inside.
  Eigen::Vector4f lo, hi;
  pcl::getMinMax3D (*cloud, lo, hi);
  const double extent = (hi.head<3> ().cast<double> () - lo.head<3> ().cast<double> ()).norm ();
  if (!(extent <= kMaxExtent)) {
    char text[160];
    std::snprintf (text, sizeof (text),
                   ": coordinates too large: the points span %.3g (file units), more than the "
                   "%.0e that float arithmetic handles",
                   extent, kMaxExtent);
    throw InputError ((scan.path.empty () ? std::string ("input") : scan.path) + text);
  }

  SymmetrySet& symmetry = result.symmetry;
  symmetry.offset = scan.offset;
  symmetry.num_input_points = scan.cloud->size ();
  symmetry.producer = std::string ("pcl_symmetry_detect ") + PCL_SYMMETRY_VERSION_STRING;

  auto start = Clock::now ();
  report ("normals", 0.0);
  if (!input_normals) {
    pcl::NormalEstimationOMP<pcl::PointXYZ, pcl::Normal> estimator (threads);
    estimator.setInputCloud (cloud);
    estimator.setSearchMethod (pcl::search::KdTree<pcl::PointXYZ>::Ptr (new pcl::search::KdTree<pcl::PointXYZ>));
    estimator.setKSearch (p.normals.neighbours);
    const Eigen::Vector3f viewpoint = viewpointOf (*cloud);
    estimator.setViewPoint (viewpoint.x (), viewpoint.y (), viewpoint.z ());
    estimator.compute (*normals);
  }
  result.timings_ms.emplace_back ("normals", millisecondsSince (start));

  // Keypoints and descriptors (ch. 2.3.1).
  start = Clock::now ();
  report ("keypoints", 0.0);
  if (stop ())
    return result;
  SlippageKeypoint<pcl::PointXYZ, pcl::Normal> detector;
  detector.setInputCloud (cloud);
  detector.setNormals (normals);
  const std::shared_ptr<const PointKdTree> tree = treeOf (*cloud);
  result.resolved.spacing = medianPointSpacing (*tree);
  if (p.keypoints.smallest_scale > 0.0)
    detector.setSmallestScale (p.keypoints.smallest_scale);
  else {
    const double eps1 = std::max (p.keypoints.spacing_factor * result.resolved.spacing,
                                  p.keypoints.extent_factor * extent);
    if (eps1 > 0.0)
      detector.setSmallestScale (eps1);
  }
  detector.setNumberOfScales (p.keypoints.number_of_scales);
  detector.setMinMeasure (static_cast<float> (p.keypoints.min_measure));
  detector.setNumberOfThreads (threads);
  // All points in one place, or no point with a normal (duplicates, a line): no feature can
  // exist, which is an empty result, not a failure to report.
  const bool any_normal = std::any_of (normals->begin (), normals->end (), [] (const pcl::Normal& n) {
    return std::isfinite (n.normal_x) && std::isfinite (n.normal_y) && std::isfinite (n.normal_z);
  });
  if (extent > 0.0 && any_normal)
    detector.compute (result.keypoints);
  else
    PCL_DEBUG ("[pcl_symmetry::SymmetryDetector::detect] %s: no keypoints possible (%s)\n",
               scan.path.c_str (), extent > 0.0 ? "no point has a normal" : "all points coincide");
  result.resolved.keypoint_scales = detector.getScales ();
  std::vector<int> keypoint_points;  // keypoint -> index into cloud
  if (const auto indices = detector.getKeypointsIndices ())  // null when not computed
    for (const int i : indices->indices)
      keypoint_points.push_back (i);
  for (const int i : keypoint_points)
    result.keypoint_indices.push_back (to_scan[static_cast<std::size_t> (i)]);
  result.timings_ms.emplace_back ("keypoints", millisecondsSince (start));

  start = Clock::now ();
  report ("descriptors", 0.0);
  if (stop ())
    return result;
  pcl::PointCloud<RingCurvatureSignature56> descriptors;
  if (!result.keypoints.empty ()) {
    RingCurvatureHistogram<pcl::PointXYZ, pcl::Normal> describer;
    pcl::IndicesPtr indices (new pcl::Indices (keypoint_points.begin (), keypoint_points.end ()));
    describer.setInputCloud (cloud);
    describer.setInputNormals (normals);
    describer.setIndices (indices);
    describer.setScalesFromKeypoints (result.keypoints);
    describer.setNumberOfThreads (threads);
    describer.compute (descriptors);
  }
  result.timings_ms.emplace_back ("descriptors", millisecondsSince (start));

  // Feature graph and RANSAC subgraph matching (ch. 2.3.2, 2.4).
  start = Clock::now ();
  report ("graph", 0.0);
  if (stop ())
    return result;
  auto graph = std::make_shared<FeatureGraph> ();
  if (!result.keypoints.empty () && descriptors.size () == result.keypoints.size ())
    graph->buildFromKeypoints (result.keypoints, descriptors, p.graph.neighbours);
  result.graph = graph;
  result.timings_ms.emplace_back ("graph", millisecondsSince (start));

  start = Clock::now ();
  report ("matching", 0.0);
  if (stop ())
    return result;
  SymmetrySet matched;
  {
    const auto configure = [&] (FeatureGraphMatcher& matcher, int min_features) {
      matcher.setInputGraph (graph);
      matcher.setSeed (p.seed);
      matcher.setEpsilon (p.matching.epsilon);
      matcher.setPositionTolerance (p.matching.position_tolerance);
      matcher.setNormalTolerance (p.matching.normal_tolerance);
      matcher.setDescriptorTolerance (p.matching.descriptor_tolerance);
      matcher.setScaleTolerance (p.matching.scale_tolerance);
      matcher.setAllowReflections (p.matching.allow_reflections);
      matcher.setNumberOfIterations (p.matching.iterations);
      matcher.setMinInstances (p.matching.min_instances);
      matcher.setMinFeatures (min_features);
      matcher.setNumberOfThreads (threads);
      if (p.matching.icp_verification)
        matcher.setCandidateVerifier (IcpCandidateVerifier<pcl::PointXYZ> (cloud, graph));
    };
    const bool weak_pass = p.matching.weak_min_features > 0 && p.matching.weak_min_features < p.matching.min_features;
    const double share = weak_pass ? 0.5 : 1.0;  // of the matching's progress
    FeatureGraphMatcher matcher;
    configure (matcher, p.matching.min_features);
    // Not cancelled inside (a cancelled match () logs an error; matching is short): the
    // check before growing stops the run.
    matcher.setProgressCallback ([&] (double f) {
      report ("matching", share * f);
      return true;
    });
    if (graph->numNodes () > 0)
      matcher.match (matched);
    result.matching = matcher.getResult ();
    // The second pass: outside the first pass's patterns, instances of fewer features (a
    // glyph with two keypoints), which the growing checks on the data around them
    // (growing.verify_below_seeds).
    if (weak_pass && graph->numNodes () > 0) {
      FeatureGraphMatcher weak;
      configure (weak, p.matching.weak_min_features);
      weak.setExcludedNodes (nodesOfMatchedPatterns (*graph, result.matching));
      weak.setProgressCallback ([&] (double f) {
        report ("matching", share + share * f);
        return true;
      });
      SymmetrySet more;
      weak.match (more);
      for (InstanceSet& set : more.instance_sets)
        matched.instance_sets.push_back (std::move (set));
      for (const MatchedSet& set : weak.getResult ().sets)
        result.matching.sets.push_back (set);
    }
  }
  result.timings_ms.emplace_back ("matching", millisecondsSince (start));

  // Simultaneous region growing (ch. 2.5, 2.6): features are keypoint indices, which map to
  // cloud indices through keypoint_points.
  start = Clock::now ();
  report ("growing", 0.0);
  if (stop ())
    return result;
  SymmetricRegionGrowing<pcl::PointXYZ, pcl::Normal> growing;
  growing.setInputCloud (cloud);
  growing.setInputNormals (normals);
  growing.setParameters (p.growing);
  growing.setNumberOfThreads (static_cast<int> (threads));
  growing.setSearchTree (tree, result.resolved.spacing);
  std::vector<float> keypoint_scales;  // keypoint -> its scale, the seed alignment's radius
  keypoint_scales.reserve (result.keypoints.size ());
  for (const PointKeypoint& k : result.keypoints)
    keypoint_scales.push_back (k.scale);
  growing.setSymmetry (matched, keypoint_points, keypoint_scales);
  growing.setAllowReflections (p.matching.allow_reflections);
  growing.setProgressCallback ([&] (double f) {
    report ("growing", f);
    return !(cancel_ && cancel_ ());
  });
  std::vector<pcl::PointIndices> regions;
  if (!matched.instance_sets.empty ())
    growing.extract (regions);  // nothing to grow otherwise
  result.resolved.growing = growing.getStatistics ();
  result.timings_ms.emplace_back ("growing", millisecondsSince (start));
  report ("growing", 1.0);
  if (stop ())
    return result;

  // Back to the scan's indices: points via to_scan, features stay keypoint indices.
  const SymmetrySet& grown = growing.getResult ();
  result.point_residuals.assign (scan.cloud->size (), std::numeric_limits<float>::quiet_NaN ());
  const std::vector<float>& residuals = growing.getPointResiduals ();
  for (std::size_t i = 0; i < residuals.size (); ++i)
    result.point_residuals[static_cast<std::size_t> (to_scan[i])] = residuals[i];
  symmetry.instance_sets = grown.instance_sets;
  int set_id = 0, instance_id = 0;
  for (InstanceSet& set : symmetry.instance_sets) {
    set.id = ++set_id;
    for (Instance& instance : set.instances) {
      instance.id = ++instance_id;
      for (int& index : instance.point_indices)
        index = to_scan[static_cast<std::size_t> (index)];
      result.points_covered += instance.point_indices.size ();
    }
  }
  for (const auto& t : result.timings_ms)
    symmetry.timings_ms[t.first] = t.second;
  const GrowingStatistics& g = result.resolved.growing;
  symmetry.parameters["seed"] = static_cast<std::int64_t> (p.seed);
  symmetry.parameters["spacing"] = result.resolved.spacing;
  symmetry.parameters["noise"] = g.noise;
  symmetry.parameters["keypoints.count"] = static_cast<std::int64_t> (result.keypoints.size ());
  symmetry.parameters["matching.allow_reflections"] = p.matching.allow_reflections;
  symmetry.parameters["growing.method"] = toString (g.method);
  symmetry.parameters["growing.distance_tolerance"] = g.distance_tolerance;
  symmetry.parameters["growing.normal_tolerance_deg"] = g.method == GrowingMethod::point_wise
                                                           ? p.growing.point_normal_tolerance_deg
                                                           : p.growing.normal_tolerance_deg;
  symmetry.parameters["growing.cell_size"] = g.cell_size;
  symmetry.parameters["growing.mls_sigma"] = g.mls_sigma;
  return result;
}

} // namespace pcl_symmetry
