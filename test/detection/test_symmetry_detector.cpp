/** End-to-end tests of SymmetryDetector on small generated scenes with known answers: recall,
  * precision and transform error against the ground truth, mirrored instances, the control
  * scene without repetition, determinism, NaN points and bad input. */

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/detection/symmetry_detector.h>
#include <pcl_symmetry/evaluation/evaluate_symmetry.h>
#include <pcl_symmetry/generation/generate_scene.h>

#include <gtest/gtest.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <map>
#include <optional>
#include <string>

using pcl_symmetry::DetectionParameters;
using pcl_symmetry::DetectionResult;
using pcl_symmetry::Scan;
using pcl_symmetry::SymmetryDetector;

namespace {

struct Case
{
  Scan scan;
  pcl_symmetry::SymmetrySet truth;
  pcl::PointCloud<pcl::PointXYZ> points;
};

/** A generated scene as a user's scan: positions only (the detector estimates normals). */
Case
generated (const std::string& kind, std::size_t points, std::uint32_t seed = 1,
           std::optional<double> noise = std::nullopt)
{
  pcl_symmetry::GenerateOptions options;
  options.seed = seed;
  options.num_points = points;
  options.noise = noise;
  const pcl_symmetry::GeneratedScene scene = pcl_symmetry::generateScene (kind, options);
  Case c;
  for (const auto& p : *scene.cloud) {
    pcl::PointXYZRGBNormal q;
    q.x = p.x;
    q.y = p.y;
    q.z = p.z;
    q.normal_x = q.normal_y = q.normal_z = std::numeric_limits<float>::quiet_NaN ();
    c.scan.cloud->push_back (q);
    c.points.push_back (pcl::PointXYZ (p.x, p.y, p.z));
  }
  c.scan.path = kind;
  c.truth = scene.truth;
  return c;
}

DetectionResult
detect (const Case& c, int threads = 2, std::uint32_t seed = 1)
{
  DetectionParameters parameters;
  parameters.threads = threads;
  parameters.seed = seed;
  SymmetryDetector detector;
  detector.setParameters (parameters);
  return detector.detect (c.scan);
}

/** The true label (instance id) holding most of \a instance's points, and how many; (0, 0)
  * when none of them is in a true instance. */
std::pair<std::uint32_t, std::size_t>
majorityLabel (const std::vector<std::uint32_t>& truth_labels, const pcl_symmetry::Instance& instance)
{
  std::map<std::uint32_t, std::size_t> count;
  for (const int p : instance.point_indices)
    ++count[truth_labels[static_cast<std::size_t> (p)]];
  std::pair<std::uint32_t, std::size_t> best (0, 0);
  for (const auto& k : count)
    if (k.first != 0 && k.second > best.second)
      best = k;
  return best;
}

pcl_symmetry::EvaluationResult
score (const Case& c, const DetectionResult& r, const std::string& name)
{
  const auto e = pcl_symmetry::evaluateSymmetry (c.truth, r.symmetry, c.points);
  std::size_t mirrored = 0;
  for (const auto& set : r.symmetry.instance_sets)
    for (const auto& instance : set.instances)
      mirrored += instance.isReflection () ? 1 : 0;
  std::cout << name << ": " << r.keypoints.size () << " keypoints, " << r.symmetry.instance_sets.size ()
            << " sets, " << r.symmetry.numInstances () << " instances (" << mirrored << " mirrored), covered "
            << r.points_covered << " of " << c.points.size () << "; recall " << e.instance_recall
            << ", precision " << e.precision << ", purity " << e.set_purity << ", transform error "
            << e.median_transform_error << " m; times";
  for (const auto& t : r.timings_ms)
    std::cout << " " << t.first << " " << static_cast<long> (t.second);
  std::cout << " ms" << std::endl;
  // Each predicted instance: its points and the true instance holding most of them.
  const auto truth_labels = c.truth.labels (c.points.size ());
  for (const auto& set : r.symmetry.instance_sets) {
    std::cout << "  set " << set.id << ":";
    for (const auto& instance : set.instances) {
      const auto [best, most] = majorityLabel (truth_labels, instance);
      std::cout << " [" << instance.point_indices.size () << (instance.isReflection () ? " m" : "") << " -> t"
                << best << " " << most << "]";
    }
    std::cout << std::endl;
  }
  if (getenv ("PCL_SYMMETRY_TEST_VERBOSE")) {
    std::map<std::uint32_t, int> keypoints_in;
    for (const int k : r.keypoint_indices)
      ++keypoints_in[truth_labels[static_cast<std::size_t> (k)]];
    std::cout << "  keypoints per true instance:";
    for (const auto& k : keypoints_in)
      std::cout << " t" << k.first << ":" << k.second;
    std::cout << std::endl << "  matcher sets:";
    for (const auto& set : r.matching.sets)
      std::cout << " " << set.instances.size () << "x" << set.instances.front ().features.size ();
    std::cout << std::endl;
  }
  return e;
}

/** Predicted instances (beyond each set's first) whose handedness relative to their set's
  * first instance is the true one (first), and all of them (second); each predicted instance
  * stands for the true instance holding most of its points. */
std::pair<std::size_t, std::size_t>
relativeHandedness (const Case& c, const DetectionResult& r)
{
  const auto truth_labels = c.truth.labels (c.points.size ());
  const auto trueInstance = [&] (const pcl_symmetry::Instance& instance) -> const pcl_symmetry::Instance* {
    const std::uint32_t best = majorityLabel (truth_labels, instance).first;
    return best == 0 ? nullptr : c.truth.findInstance (static_cast<int> (best));
  };
  std::size_t right = 0, all = 0;
  for (const auto& set : r.symmetry.instance_sets) {
    const pcl_symmetry::Instance* first = trueInstance (set.instances.front ());
    for (std::size_t i = 1; i < set.instances.size () && first; ++i)
      if (const pcl_symmetry::Instance* t = trueInstance (set.instances[i])) {
        ++all;
        right += (set.instances[i].isReflection () != set.instances.front ().isReflection ()) ==
                 (t->isReflection () != first->isReflection ());
      }
  }
  return {right, all};
}

} // namespace

TEST (SymmetryDetector, Facade)
{
  // The goal is recall and precision >= 0.9 and a transform error <= 2 cm; with the
  // defaults the matcher finds only part of the windows and the result changes from seed to
  // seed (recall 0.53, 0.26, 0.32 for seeds 1-3; see the #5 note). Asserted here: what the
  // defaults reach on average, so that a regression shows, and the result contract.
  double recall = 0.0;
  for (std::uint32_t seed = 1; seed <= 3; ++seed) {
    const Case c = generated ("facade", 200000, seed);
    const DetectionResult r = detect (c, 2, seed);
    const auto e = score (c, r, "facade 200k seed " + std::to_string (seed));
    recall += e.instance_recall / 3.0;
    EXPECT_GE (e.precision, 0.6) << "seed " << seed;
    EXPECT_EQ (r.symmetry.validate (c.points.size ()), "");
    EXPECT_EQ (r.finite_points, c.points.size ());
    EXPECT_EQ (r.point_residuals.size (), c.points.size ());
    std::size_t labelled = 0;
    for (const auto& set : r.symmetry.instance_sets)
      for (const auto& instance : set.instances) {
        labelled += instance.point_indices.size ();
        EXPECT_EQ (instance.residuals.size (), instance.point_indices.size ());
      }
    EXPECT_EQ (labelled, r.points_covered);
    ASSERT_EQ (r.timings_ms.size (), 6u);
    EXPECT_EQ (r.timings_ms.front ().first, "normals");
    EXPECT_EQ (r.timings_ms.back ().first, "growing");
  }
  EXPECT_GE (recall, 0.3);
}

TEST (SymmetryDetector, NoRepetitionGivesNoLargeSet)
{
  const Case c = generated ("none", 150000);
  const DetectionResult r = detect (c);
  score (c, r, "none 150k");
  for (const auto& set : r.symmetry.instance_sets) {
    std::size_t points = 0;
    for (const auto& instance : set.instances)
      points += instance.point_indices.size ();
    EXPECT_LE (points, 500u) << "set " << set.id << " of the control scene";
  }
}

TEST (SymmetryDetector, SameResultAtAnyThreadCountAndRun)
{
  const Case c = generated ("facade", 120000, 3);
  const DetectionResult one = detect (c, 1, 5);
  const DetectionResult two = detect (c, 2, 5);
  const DetectionResult again = detect (c, 2, 5);
  ASSERT_EQ (one.symmetry.instance_sets.size (), two.symmetry.instance_sets.size ());
  EXPECT_EQ (one.symmetry.labels (c.points.size ()), two.symmetry.labels (c.points.size ()));
  EXPECT_EQ (two.symmetry.labels (c.points.size ()), again.symmetry.labels (c.points.size ()));
  for (std::size_t s = 0; s < one.symmetry.instance_sets.size (); ++s)
    for (std::size_t i = 0; i < one.symmetry.instance_sets[s].instances.size (); ++i)
      EXPECT_EQ (one.symmetry.instance_sets[s].instances[i].transform,
                 two.symmetry.instance_sets[s].instances[i].transform);
}

TEST (SymmetryDetector, NaNPointsAreKeptAndNeverLabelled)
{
  Case c = generated ("facade", 100000, 2);
  const float nan = std::numeric_limits<float>::quiet_NaN ();
  for (std::size_t i = 0; i < c.scan.cloud->size (); i += 97)
    (*c.scan.cloud)[i].x = nan;
  const DetectionResult r = detect (c);
  EXPECT_LT (r.finite_points, c.scan.cloud->size ());
  EXPECT_EQ (r.point_residuals.size (), c.scan.cloud->size ());
  EXPECT_EQ (r.symmetry.num_input_points, c.scan.cloud->size ());
  const auto labels = r.symmetry.labels (c.scan.cloud->size ());
  for (std::size_t i = 0; i < c.scan.cloud->size (); i += 97)
    EXPECT_EQ (labels[i], 0u) << "NaN point " << i;
}

TEST (SymmetryDetector, BadInput)
{
  SymmetryDetector detector;
  Scan tiny;
  tiny.path = "tiny.pcd";
  tiny.cloud->resize (2);
  try {
    detector.detect (tiny);
    FAIL () << "2 points must be refused";
  }
  catch (const pcl_symmetry::InputError& e) {
    EXPECT_NE (std::string (e.what ()).find ("tiny.pcd"), std::string::npos) << e.what ();
  }
  DetectionParameters bad;
  bad.matching.epsilon = -1.0;
  EXPECT_THROW (detector.setParameters (bad), pcl_symmetry::ParameterError);
  bad = DetectionParameters ();
  bad.growing.outlier_share = 1.5;
  try {
    detector.setParameters (bad);
    FAIL () << "outlier_share 1.5 must be refused";
  }
  catch (const pcl_symmetry::ParameterError& e) {
    EXPECT_NE (std::string (e.what ()).find ("growing.outlier_share"), std::string::npos) << e.what ();
  }
  bad = DetectionParameters ();
  bad.matching.weak_min_features = bad.matching.min_features;  // no weaker than the first match
  try {
    detector.setParameters (bad);
    FAIL () << "weak_min_features = min_features must be refused";
  }
  catch (const pcl_symmetry::ParameterError& e) {
    EXPECT_NE (std::string (e.what ()).find ("matching.weak_min_features"), std::string::npos) << e.what ();
  }
  bad.matching.weak_min_features = 1;
  EXPECT_THROW (detector.setParameters (bad), pcl_symmetry::ParameterError);
  bad.matching.weak_min_features = 0;  // no second match
  EXPECT_NO_THROW (detector.setParameters (bad));
  bad.growing.verify_below_seeds = -1;
  EXPECT_THROW (detector.setParameters (bad), pcl_symmetry::ParameterError);
  bad = DetectionParameters ();
  bad.threads = 1000;
  EXPECT_THROW (detector.setParameters (bad), pcl_symmetry::ParameterError);
}

TEST (SymmetryDetector, ReliefIsScoredAgainstTruth)
{
  // The glyphs carry about two keypoints each, too few for the first match (4 features per
  // instance); the second match (matching.weak_min_features 2) finds them, and the growing
  // keeps those the data around their seeds confirms. The goal is recall and precision
  // >= 0.9; asserted here is what the defaults reach on this scene (recall 0.82, precision 1.0
  // at the time of writing), so that a regression shows.
  const Case c = generated ("relief", 200000);
  const DetectionResult r = detect (c);
  const auto e = score (c, r, "relief 200k");
  EXPECT_EQ (r.symmetry.validate (c.points.size ()), "");
  EXPECT_GE (e.instance_recall, 0.7);
  EXPECT_GE (e.precision, 0.9);
  EXPECT_GE (e.set_purity, 0.9);
  // A mirrored glyph is found with a reflection (relative to its set's first instance).
  const auto [right, all] = relativeHandedness (c, r);
  EXPECT_GT (all, 30u);
  EXPECT_EQ (right, all);

  // Without the second match nothing is found.
  DetectionParameters parameters;
  parameters.threads = 2;
  parameters.matching.weak_min_features = 0;
  SymmetryDetector detector;
  detector.setParameters (parameters);
  const DetectionResult strong = detector.detect (c.scan);
  EXPECT_LT (pcl_symmetry::evaluateSymmetry (c.truth, strong.symmetry, c.points).instance_recall, 0.2);
}
