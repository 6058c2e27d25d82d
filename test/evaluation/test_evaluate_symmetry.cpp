#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/evaluation/evaluate_symmetry.h>
#include <pcl_symmetry/io/detection_output.h>

#include "support/temp_dir.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

using pcl_symmetry::EvaluationOptions;
using pcl_symmetry::EvaluationResult;
using pcl_symmetry::Instance;
using pcl_symmetry::InstanceSet;
using pcl_symmetry::SymmetrySet;
using pcl_symmetry::evaluateDirectories;
using pcl_symmetry::evaluateSymmetry;
using pcl_symmetry::toJson;

namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

Eigen::Matrix4d
rigid (double angle, const Eigen::Vector3d& t)
{
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity ();
  m.topLeftCorner<3, 3> () =
      Eigen::AngleAxisd (angle, Eigen::Vector3d::UnitZ ()).toRotationMatrix ();
  m.topRightCorner<3, 1> () = t;
  return m;
}

Eigen::Matrix4d
translation (double x, double y, double z)
{
  return rigid (0.0, Eigen::Vector3d (x, y, z));
}

/** A grid of nx x ny x nz points, 0.1 m apart: an urshape. */
std::vector<Eigen::Vector3d>
grid (int nx, int ny, int nz)
{
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      for (int k = 0; k < nz; ++k)
        points.emplace_back (0.1 * i, 0.1 * j, 0.1 * k);
  return points;
}

/** The test scene, in the local frame:
  * - set 1 ("boxes"): a 6 x 5 x 4 grid (120 points) placed three times: instance 1 at the
  *   origin, instance 2 moved by 2 m along x, instance 3 mirrored (x -> -x) and moved by 5 m;
  * - set 2 ("bars"): a 10 x 4 x 3 grid (120 points): instance 4 moved to y = 3, instance 5
  *   turned by 30 degrees about z and moved to (3, 3, 0.5);
  * - 200 unlabelled background points (indices 600..799) on the plane z = -1. */
struct Scene
{
  Cloud cloud;
  SymmetrySet truth;
};

void
addInstance (Scene& scene, InstanceSet& set, int id, const std::vector<Eigen::Vector3d>& shape,
             const Eigen::Matrix4d& transform)
{
  Instance instance;
  instance.id = id;
  instance.transform = transform;
  for (const Eigen::Vector3d& p : shape) {
    const Eigen::Vector3d q = (transform * p.homogeneous ()).head<3> ();
    instance.point_indices.push_back (static_cast<int> (scene.cloud.size ()));
    scene.cloud.push_back (pcl::PointXYZ (static_cast<float> (q.x ()), static_cast<float> (q.y ()),
                                          static_cast<float> (q.z ())));
  }
  instance.num_points = instance.point_indices.size ();
  set.instances.push_back (instance);
}

Scene
makeScene ()
{
  Scene scene;
  const std::vector<Eigen::Vector3d> box = grid (6, 5, 4);
  const std::vector<Eigen::Vector3d> bar = grid (10, 4, 3);
  InstanceSet boxes;
  boxes.id = 1;
  boxes.name = "boxes";
  addInstance (scene, boxes, 1, box, Eigen::Matrix4d::Identity ());
  addInstance (scene, boxes, 2, box, translation (2, 0, 0));
  Eigen::Matrix4d mirrored = translation (5, 0, 0);
  mirrored (0, 0) = -1.0;
  addInstance (scene, boxes, 3, box, mirrored);
  InstanceSet bars;
  bars.id = 2;
  bars.name = "bars";
  addInstance (scene, bars, 4, bar, translation (0, 3, 0));
  addInstance (scene, bars, 5, bar, rigid (EIGEN_PI / 6.0, Eigen::Vector3d (3, 3, 0.5)));
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 10; ++j)
      scene.cloud.push_back (pcl::PointXYZ (0.5f * i, 0.5f * j, -1.0f));
  scene.truth.instance_sets = {boxes, bars};
  scene.truth.num_input_points = scene.cloud.size ();
  scene.truth.producer = "test_evaluate_symmetry";
  return scene;
}

Instance&
instanceOf (SymmetrySet& symmetry, int id)
{
  for (InstanceSet& set : symmetry.instance_sets)
    for (Instance& instance : set.instances)
      if (instance.id == id)
        return instance;
  throw std::logic_error ("no instance " + std::to_string (id));
}

/** An instance of \a n background points starting at background point \a first. */
Instance
backgroundInstance (int id, int first, int n)
{
  Instance instance;
  instance.id = id;
  for (int i = 0; i < n; ++i)
    instance.point_indices.push_back (600 + first + i);
  instance.num_points = instance.point_indices.size ();
  return instance;
}

void
expectPerfect (const EvaluationResult& result)
{
  EXPECT_DOUBLE_EQ (result.instance_recall, 1.0);
  EXPECT_DOUBLE_EQ (result.precision, 1.0);
  EXPECT_DOUBLE_EQ (result.set_purity, 1.0);
  EXPECT_TRUE (result.has_transform_error);
  EXPECT_NEAR (result.median_transform_error, 0.0, 1e-12);
  EXPECT_EQ (result.found, 5u);
  EXPECT_EQ (result.true_instances, 5u);
  // Set 1: 3 x 2 ordered pairs, set 2: 2 x 1.
  EXPECT_EQ (result.transform_pairs, 8u);
}

} // namespace

TEST (EvaluateSymmetry, TruthAgainstItselfIsPerfect)
{
  const Scene scene = makeScene ();
  const EvaluationResult result = evaluateSymmetry (scene.truth, scene.truth, scene.cloud);
  expectPerfect (result);
  EXPECT_DOUBLE_EQ (result.median_transform_error, 0.0);
  EXPECT_EQ (result.true_instances_ignored, 0u);
  EXPECT_EQ (result.true_sets, 2u);
  EXPECT_EQ (result.predicted_sets, 2u);
  EXPECT_EQ (result.predicted_instances, 5u);
  EXPECT_EQ (result.predicted_instances_counted, 5u);
  ASSERT_EQ (result.matches.size (), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    const int id = static_cast<int> (i) + 1;
    EXPECT_EQ (result.matches[i].true_id, id);
    EXPECT_EQ (result.matches[i].predicted_id, id);
    EXPECT_EQ (result.matches[i].true_set_id, id <= 3 ? 1 : 2);
    EXPECT_EQ (result.matches[i].predicted_set_id, id <= 3 ? 1 : 2);
    EXPECT_EQ (result.matches[i].overlap, 120u);
    EXPECT_DOUBLE_EQ (result.matches[i].coverage, 1.0);
  }
}

TEST (EvaluateSymmetry, EmptyPredictionHasZeroRecall)
{
  const Scene scene = makeScene ();
  SymmetrySet empty;
  const EvaluationResult result = evaluateSymmetry (scene.truth, empty, scene.cloud);
  EXPECT_DOUBLE_EQ (result.instance_recall, 0.0);
  EXPECT_DOUBLE_EQ (result.precision, 0.0);
  EXPECT_DOUBLE_EQ (result.set_purity, 0.0);
  EXPECT_FALSE (result.has_transform_error);
  EXPECT_TRUE (std::isnan (result.median_transform_error));
  EXPECT_EQ (result.found, 0u);
  EXPECT_EQ (result.predicted_instances, 0u);
  EXPECT_EQ (result.predicted_sets, 0u);
  EXPECT_EQ (result.true_instances, 5u);
}

TEST (EvaluateSymmetry, RelabelledPredictionIsStillPerfect)
{
  const Scene scene = makeScene ();
  // Sets in the other order with new ids, instances reversed and renumbered.
  SymmetrySet relabelled = scene.truth;
  std::swap (relabelled.instance_sets[0], relabelled.instance_sets[1]);
  relabelled.instance_sets[0].id = 9;
  relabelled.instance_sets[1].id = 7;
  int next_id = 40;
  for (InstanceSet& set : relabelled.instance_sets) {
    std::reverse (set.instances.begin (), set.instances.end ());
    for (Instance& instance : set.instances)
      instance.id = next_id--;
  }
  const EvaluationResult result = evaluateSymmetry (scene.truth, relabelled, scene.cloud);
  expectPerfect (result);
  ASSERT_EQ (result.matches.size (), 5u);
  // Sets 2 and 1 became 9 and 7; instances 5, 4, 3, 2, 1 became 40, 39, 38, 37, 36.
  EXPECT_EQ (result.matches[0].predicted_id, 36);
  EXPECT_EQ (result.matches[3].predicted_id, 39);
  EXPECT_EQ (result.matches[4].predicted_id, 40);
  EXPECT_EQ (result.matches[0].predicted_set_id, 7);
  EXPECT_EQ (result.matches[4].predicted_set_id, 9);
}

TEST (EvaluateSymmetry, MergedInstancesArePenalised)
{
  const Scene scene = makeScene ();
  SymmetrySet merged = scene.truth;
  InstanceSet& boxes = merged.instance_sets[0];
  boxes.instances[0].point_indices.insert (boxes.instances[0].point_indices.end (),
                                           boxes.instances[1].point_indices.begin (),
                                           boxes.instances[1].point_indices.end ());
  boxes.instances.erase (boxes.instances.begin () + 1);
  const EvaluationResult result = evaluateSymmetry (scene.truth, merged, scene.cloud);
  // The 240-point prediction covers true instances 1 and 2 fully; it counts for one of them
  // (equal overlap and coverage: the lower true id, 1).
  EXPECT_DOUBLE_EQ (result.instance_recall, 4.0 / 5.0);
  EXPECT_DOUBLE_EQ (result.precision, 1.0);
  EXPECT_DOUBLE_EQ (result.set_purity, 1.0);
  EXPECT_EQ (result.found, 4u);
  EXPECT_EQ (result.predicted_instances, 4u);
  ASSERT_EQ (result.matches.size (), 4u);
  EXPECT_EQ (result.matches[0].true_id, 1);
  EXPECT_EQ (result.matches[0].predicted_id, 1);
  EXPECT_EQ (result.matches[1].true_id, 3);
  // Set 1 keeps instances 1 and 3 (2 ordered pairs), set 2 has 2.
  EXPECT_EQ (result.transform_pairs, 4u);
  EXPECT_NEAR (result.median_transform_error, 0.0, 1e-12);
}

TEST (EvaluateSymmetry, SmallPredictionsAreLeftOutOfPrecision)
{
  const Scene scene = makeScene ();
  SymmetrySet predicted = scene.truth;
  InstanceSet junk;
  junk.id = 3;
  junk.instances.push_back (backgroundInstance (6, 0, 50));
  predicted.instance_sets.push_back (junk);

  EvaluationResult result = evaluateSymmetry (scene.truth, predicted, scene.cloud);
  EXPECT_EQ (result.predicted_instances, 6u);
  EXPECT_EQ (result.predicted_instances_counted, 5u);
  EXPECT_DOUBLE_EQ (result.precision, 1.0);
  EXPECT_DOUBLE_EQ (result.instance_recall, 1.0);
  EXPECT_EQ (result.predicted_sets, 3u);

  // A false instance of 150 points counts.
  predicted.instance_sets.back ().instances.push_back (backgroundInstance (7, 50, 150));
  result = evaluateSymmetry (scene.truth, predicted, scene.cloud);
  EXPECT_EQ (result.predicted_instances_counted, 6u);
  EXPECT_DOUBLE_EQ (result.precision, 5.0 / 6.0);

  // min_predicted_points = 0 counts every prediction.
  EvaluationOptions options;
  options.min_predicted_points = 0;
  result = evaluateSymmetry (scene.truth, predicted, scene.cloud, options);
  EXPECT_EQ (result.predicted_instances_counted, 7u);
  EXPECT_DOUBLE_EQ (result.precision, 5.0 / 7.0);
  EXPECT_EQ (result.options.min_predicted_points, 0u);
}

TEST (EvaluateSymmetry, WrongTranslationGivesItsLengthAsError)
{
  const Scene scene = makeScene ();
  SymmetrySet predicted = scene.truth;
  // Instances 2 (set 1) and 5 (set 2) predicted 0.1 m off along x.
  for (const int id : {2, 5})
    instanceOf (predicted, id).transform =
        translation (0.1, 0, 0) * instanceOf (predicted, id).transform;
  const EvaluationResult result = evaluateSymmetry (scene.truth, predicted, scene.cloud);
  // Pairs with instance 2 or 5 in them are 0.1 m off on every point, (1, 3) and (3, 1) are
  // exact: six pairs of 0.1 and two of 0, median 0.1.
  EXPECT_DOUBLE_EQ (result.instance_recall, 1.0);
  EXPECT_EQ (result.transform_pairs, 8u);
  ASSERT_TRUE (result.has_transform_error);
  EXPECT_NEAR (result.median_transform_error, 0.1, 1e-9);

  // Only instance 5 off: two bad pairs of eight, the median ignores them.
  SymmetrySet one_bad = scene.truth;
  instanceOf (one_bad, 5).transform = translation (0.1, 0, 0) * instanceOf (one_bad, 5).transform;
  EXPECT_NEAR (evaluateSymmetry (scene.truth, one_bad, scene.cloud).median_transform_error, 0.0,
               1e-9);
}

TEST (EvaluateSymmetry, MissingMirrorIsMeasured)
{
  const Scene scene = makeScene ();
  SymmetrySet predicted = scene.truth;
  // Instance 3 predicted as a plain translation by 5 m instead of a mirrored copy.
  instanceOf (predicted, 3).transform = translation (5, 0, 0);
  const EvaluationResult result = evaluateSymmetry (scene.truth, predicted, scene.cloud);
  // Pair (1, 3): true x -> (5 - x, y, z), predicted x -> (5 + x, y, z): error 2|x| averaged over
  // the box, x in {0, 0.1, ..., 0.5}: 2 * 0.25 = 0.5. Pair (3, 1) measures on instance 3's
  // points, x' = 5 - x, true x' -> 5 - x', predicted x' -> x' - 5: again 2|5 - x'| = 2|x|.
  // Pairs (2, 3) and (3, 2): the same by the translation. Set 2: exact. So four pairs of 0.5
  // and four of 0: the median of an even count is the mean of the middle two, 0.25.
  EXPECT_EQ (result.transform_pairs, 8u);
  EXPECT_NEAR (result.median_transform_error, 0.25, 1e-6);
}

TEST (EvaluateSymmetry, CoverageThreshold)
{
  const Scene scene = makeScene ();
  const auto keep = [&scene] (std::size_t n) {
    SymmetrySet predicted = scene.truth;
    std::vector<int>& indices = instanceOf (predicted, 4).point_indices;
    indices.resize (n);
    instanceOf (predicted, 4).num_points = n;
    return evaluateSymmetry (scene.truth, predicted, scene.cloud);
  };
  // 59 of 120 points (49.2 %): not found; the 59-point prediction is not counted either.
  EvaluationResult result = keep (59);
  EXPECT_DOUBLE_EQ (result.instance_recall, 4.0 / 5.0);
  EXPECT_EQ (result.predicted_instances_counted, 4u);
  EXPECT_DOUBLE_EQ (result.precision, 1.0);
  // Exactly half and 61 points (50.8 %): found.
  EXPECT_DOUBLE_EQ (keep (60).instance_recall, 1.0);
  result = keep (61);
  EXPECT_DOUBLE_EQ (result.instance_recall, 1.0);
  ASSERT_EQ (result.matches.size (), 5u);
  EXPECT_EQ (result.matches[3].overlap, 61u);
  EXPECT_DOUBLE_EQ (result.matches[3].coverage, 61.0 / 120.0);

  // A stricter threshold.
  SymmetrySet predicted = scene.truth;
  instanceOf (predicted, 4).point_indices.resize (61);
  EvaluationOptions options;
  options.min_coverage = 0.6;
  EXPECT_DOUBLE_EQ (evaluateSymmetry (scene.truth, predicted, scene.cloud, options).instance_recall,
                    4.0 / 5.0);
  options.min_coverage = 0.3;
  EXPECT_DOUBLE_EQ (evaluateSymmetry (scene.truth, predicted, scene.cloud, options).instance_recall,
                    1.0);
}

TEST (EvaluateSymmetry, ExactHalvesGoToTheLowerPredictedId)
{
  const Scene scene = makeScene ();
  SymmetrySet predicted = scene.truth;
  Instance& four = instanceOf (predicted, 4);
  Instance second_half = four;
  second_half.id = 41;
  second_half.point_indices.assign (four.point_indices.begin () + 60, four.point_indices.end ());
  four.point_indices.resize (60);
  four.id = 42;
  predicted.instance_sets[1].instances.push_back (second_half);
  const EvaluationResult result = evaluateSymmetry (scene.truth, predicted, scene.cloud);
  EXPECT_DOUBLE_EQ (result.instance_recall, 1.0);
  EXPECT_EQ (result.predicted_instances, 6u);
  // Both halves have 60 < 100 points: counted are the other four, all matched.
  EXPECT_EQ (result.predicted_instances_counted, 4u);
  EXPECT_DOUBLE_EQ (result.precision, 1.0);
  ASSERT_EQ (result.matches.size (), 5u);
  EXPECT_EQ (result.matches[3].true_id, 4);
  EXPECT_EQ (result.matches[3].predicted_id, 41);
}

TEST (EvaluateSymmetry, SplitSetLowersPurity)
{
  const Scene scene = makeScene ();
  SymmetrySet predicted = scene.truth;
  InstanceSet other;
  other.id = 3;
  other.instances.push_back (predicted.instance_sets[0].instances.back ());
  predicted.instance_sets[0].instances.pop_back ();
  predicted.instance_sets.push_back (other);
  const EvaluationResult result = evaluateSymmetry (scene.truth, predicted, scene.cloud);
  // Set 1: 2 of its 3 found instances share a predicted set; set 2: 2 of 2.
  EXPECT_DOUBLE_EQ (result.set_purity, 4.0 / 5.0);
  EXPECT_DOUBLE_EQ (result.instance_recall, 1.0);
  EXPECT_DOUBLE_EQ (result.precision, 1.0);
  EXPECT_EQ (result.predicted_sets, 3u);
  // Only instances in the same true and predicted set are paired: (1, 2), (2, 1), (4, 5), (5, 4).
  EXPECT_EQ (result.transform_pairs, 4u);

  // One predicted set for everything: purity looks at true sets only, so it stays 1.
  SymmetrySet one_set = scene.truth;
  for (Instance& instance : one_set.instance_sets[1].instances)
    one_set.instance_sets[0].instances.push_back (instance);
  one_set.instance_sets.pop_back ();
  const EvaluationResult merged = evaluateSymmetry (scene.truth, one_set, scene.cloud);
  EXPECT_DOUBLE_EQ (merged.set_purity, 1.0);
  EXPECT_EQ (merged.transform_pairs, 8u);
}

TEST (EvaluateSymmetry, NoneScene)
{
  Scene scene = makeScene ();
  SymmetrySet none;
  none.num_input_points = scene.cloud.size ();
  EvaluationResult result = evaluateSymmetry (none, none, scene.cloud);
  EXPECT_DOUBLE_EQ (result.instance_recall, 1.0);
  EXPECT_DOUBLE_EQ (result.precision, 1.0);
  EXPECT_DOUBLE_EQ (result.set_purity, 1.0);
  EXPECT_FALSE (result.has_transform_error);
  EXPECT_EQ (result.true_instances, 0u);

  // A false detection of 150 points in a scene without symmetry: precision 0.
  SymmetrySet predicted;
  InstanceSet junk;
  junk.id = 1;
  junk.instances.push_back (backgroundInstance (1, 0, 150));
  predicted.instance_sets.push_back (junk);
  result = evaluateSymmetry (none, predicted, scene.cloud);
  EXPECT_DOUBLE_EQ (result.instance_recall, 1.0);
  EXPECT_DOUBLE_EQ (result.precision, 0.0);
  EXPECT_DOUBLE_EQ (result.set_purity, 1.0);
  EXPECT_EQ (result.predicted_instances_counted, 1u);
}

TEST (EvaluateSymmetry, EmptyTrueInstancesAreIgnored)
{
  Scene scene = makeScene ();
  Instance hidden;
  hidden.id = 99;
  scene.truth.instance_sets[0].instances.push_back (hidden);
  const EvaluationResult result = evaluateSymmetry (scene.truth, scene.truth, scene.cloud);
  expectPerfect (result);
  EXPECT_EQ (result.true_instances_ignored, 1u);
}

TEST (EvaluateSymmetry, BadInputThrows)
{
  const Scene scene = makeScene ();
  const auto expectInvalid = [&scene] (const SymmetrySet& truth, const SymmetrySet& predicted,
                                       const std::string& needle) {
    try {
      evaluateSymmetry (truth, predicted, scene.cloud);
      ADD_FAILURE () << "no exception, expected one mentioning \"" << needle << "\"";
    }
    catch (const std::invalid_argument& e) {
      EXPECT_NE (std::string (e.what ()).find (needle), std::string::npos) << e.what ();
    }
  };

  SymmetrySet moved = scene.truth;
  moved.offset = Eigen::Vector3d (1, 0, 0);
  expectInvalid (scene.truth, moved, "offset");

  SymmetrySet bigger = scene.truth;
  bigger.num_input_points = scene.cloud.size () + 1;
  expectInvalid (bigger, scene.truth, "801 points");
  expectInvalid (scene.truth, bigger, "801 points");

  SymmetrySet outside = scene.truth;
  instanceOf (outside, 2).point_indices.push_back (800);
  expectInvalid (scene.truth, outside, "outside the cloud");

  SymmetrySet overlapping = scene.truth;
  const int shared = instanceOf (overlapping, 2).point_indices[0];
  instanceOf (overlapping, 1).point_indices.push_back (shared);
  expectInvalid (scene.truth, overlapping, "also belongs to instance");

  SymmetrySet unloaded = scene.truth;
  instanceOf (unloaded, 3).point_indices.clear ();
  expectInvalid (unloaded, scene.truth, "no point_indices");

  SymmetrySet duplicate = scene.truth;
  instanceOf (duplicate, 5).id = 4;
  expectInvalid (scene.truth, duplicate, "used twice");

  EvaluationOptions options;
  options.min_coverage = 0.0;
  EXPECT_THROW (evaluateSymmetry (scene.truth, scene.truth, scene.cloud, options),
                pcl_symmetry::ParameterError);
  options.min_coverage = 1.5;
  EXPECT_THROW (evaluateSymmetry (scene.truth, scene.truth, scene.cloud, options),
                std::invalid_argument);
  options.min_coverage = 1.0;
  EXPECT_NO_THROW (evaluateSymmetry (scene.truth, scene.truth, scene.cloud, options));
}

TEST (EvaluateSymmetry, JsonLine)
{
  const Scene scene = makeScene ();
  const std::string line = toJson (evaluateSymmetry (scene.truth, scene.truth, scene.cloud));
  EXPECT_EQ (line.find ('\n'), std::string::npos);
  const nlohmann::json json = nlohmann::json::parse (line);
  EXPECT_DOUBLE_EQ (json.at ("instance_recall").get<double> (), 1.0);
  EXPECT_DOUBLE_EQ (json.at ("precision").get<double> (), 1.0);
  EXPECT_DOUBLE_EQ (json.at ("set_purity").get<double> (), 1.0);
  EXPECT_DOUBLE_EQ (json.at ("median_transform_error").get<double> (), 0.0);
  EXPECT_EQ (json.at ("transform_pairs").get<int> (), 8);
  EXPECT_EQ (json.at ("true_instances").get<int> (), 5);
  EXPECT_EQ (json.at ("true_instances_ignored").get<int> (), 0);
  EXPECT_EQ (json.at ("true_sets").get<int> (), 2);
  EXPECT_EQ (json.at ("predicted_instances").get<int> (), 5);
  EXPECT_EQ (json.at ("predicted_instances_counted").get<int> (), 5);
  EXPECT_EQ (json.at ("predicted_sets").get<int> (), 2);
  EXPECT_EQ (json.at ("found").get<int> (), 5);
  EXPECT_DOUBLE_EQ (json.at ("min_coverage").get<double> (), 0.5);
  EXPECT_EQ (json.at ("min_predicted_points").get<int> (), 100);
  ASSERT_EQ (json.at ("matches").size (), 5u);
  EXPECT_EQ (json.at ("matches")[4], nlohmann::json ({5, 5}));

  SymmetrySet empty;
  const nlohmann::json none =
      nlohmann::json::parse (toJson (evaluateSymmetry (scene.truth, empty, scene.cloud)));
  EXPECT_TRUE (none.at ("median_transform_error").is_null ());
  EXPECT_TRUE (none.at ("matches").empty ());
}

namespace {

/** The scene written twice: ground truth with offset (100, -50, 10), and a relabelled
  * prediction in file coordinates (offset 0), transforms converted accordingly. */
struct Written
{
  pcl_symmetry::test::TempDir dir;
  Scene scene;
  SymmetrySet predicted;
  Cloud predicted_cloud;
};

void
writeBoth (Written& w)
{
  w.scene = makeScene ();
  w.scene.truth.offset = Eigen::Vector3d (100, -50, 10);
  w.predicted = w.scene.truth;
  w.predicted.offset = Eigen::Vector3d::Zero ();
  w.predicted.producer = "test prediction";
  int id = 11;
  for (InstanceSet& set : w.predicted.instance_sets) {
    set.id += 20;
    for (Instance& instance : set.instances) {
      instance.id = id++;
      instance.transform =
          w.predicted.toLocalFrame (w.scene.truth.toFileFrame (instance.transform));
    }
  }
  w.predicted_cloud = w.scene.cloud;
  for (pcl::PointXYZ& p : w.predicted_cloud) {
    p.x += 100.0f;
    p.y -= 50.0f;
    p.z += 10.0f;
  }
  pcl_symmetry::writeDetectionOutput (w.dir.path ("gt"), w.scene.cloud, w.scene.truth);
  pcl_symmetry::writeDetectionOutput (w.dir.path ("result"), w.predicted_cloud, w.predicted);
}

} // namespace

TEST (EvaluateDirectories, RoundTrip)
{
  Written w;
  writeBoth (w);
  const EvaluationResult result = evaluateDirectories (w.dir.path ("gt"), w.dir.path ("result"));
  EXPECT_DOUBLE_EQ (result.instance_recall, 1.0);
  EXPECT_DOUBLE_EQ (result.precision, 1.0);
  EXPECT_DOUBLE_EQ (result.set_purity, 1.0);
  ASSERT_TRUE (result.has_transform_error);
  // Float coordinates near 100 and transforms through two frames: micrometres.
  EXPECT_NEAR (result.median_transform_error, 0.0, 1e-4);
  EXPECT_EQ (result.transform_pairs, 8u);
  ASSERT_EQ (result.matches.size (), 5u);
  EXPECT_EQ (result.matches[0].predicted_id, 11);
  EXPECT_EQ (result.matches[4].predicted_set_id, 22);
  const nlohmann::json json = nlohmann::json::parse (toJson (result));
  EXPECT_EQ (json.at ("found").get<int> (), 5);

  // Against itself too.
  expectPerfect (evaluateDirectories (w.dir.path ("gt"), w.dir.path ("gt")));
}

TEST (EvaluateDirectories, DifferentCloudsAreRejected)
{
  Written w;
  writeBoth (w);
  const auto expectInputError = [&w] (const std::string& result_dir, const std::string& needle) {
    try {
      evaluateDirectories (w.dir.path ("gt"), result_dir);
      ADD_FAILURE () << "no exception, expected one mentioning \"" << needle << "\"";
    }
    catch (const pcl_symmetry::InputError& e) {
      const std::string what = e.what ();
      EXPECT_NE (what.find (needle), std::string::npos) << what;
      EXPECT_NE (what.find (w.dir.path ("gt")), std::string::npos) << what;
      EXPECT_NE (what.find (result_dir), std::string::npos) << what;
    }
  };

  // One point moved by 1 m (the tolerance near 100 is 0.1 m).
  Cloud moved = w.predicted_cloud;
  moved[700].z += 1.0f;
  pcl_symmetry::writeDetectionOutput (w.dir.path ("moved"), moved, w.predicted);
  expectInputError (w.dir.path ("moved"), "differ at point 700");

  // One point fewer.
  Cloud shorter = w.predicted_cloud;
  shorter.resize (shorter.size () - 1);
  SymmetrySet shorter_symmetry = w.predicted;
  shorter_symmetry.num_input_points = shorter.size ();
  pcl_symmetry::writeDetectionOutput (w.dir.path ("shorter"), shorter, shorter_symmetry);
  expectInputError (w.dir.path ("shorter"), "799");

  // A missing result directory.
  EXPECT_THROW (evaluateDirectories (w.dir.path ("gt"), w.dir.path ("missing")),
                pcl_symmetry::InputError);
}

TEST (EvaluateApp, PrintsOneJsonLine)
{
  const std::string app = std::string (PCL_SYMMETRY_BINARY_DIR) + "/bin/pcl_symmetry_evaluate";
  if (!std::filesystem::exists (app))
    GTEST_SKIP () << app << " is not built";
  Written w;
  writeBoth (w);
  const std::string out = w.dir.path ("out.txt");
  const std::string err = w.dir.path ("err.txt");
  const std::string command = "'" + app + "' '" + w.dir.path ("gt") + "' '" +
                              w.dir.path ("result") + "' --min-points 200 > '" + out + "' 2> '" +
                              err + "'";
  ASSERT_EQ (std::system (command.c_str ()), 0);
  std::ifstream stream (out);
  std::stringstream text;
  text << stream.rdbuf ();
  const std::string line = text.str ();
  ASSERT_FALSE (line.empty ());
  EXPECT_EQ (line.find ('\n'), line.size () - 1);
  const nlohmann::json json = nlohmann::json::parse (line);
  EXPECT_DOUBLE_EQ (json.at ("instance_recall").get<double> (), 1.0);
  // With --min-points 200 no 120-point prediction is counted: precision 0.
  EXPECT_EQ (json.at ("predicted_instances_counted").get<int> (), 0);
  EXPECT_DOUBLE_EQ (json.at ("precision").get<double> (), 0.0);

  const std::string bad = "'" + app + "' '" + w.dir.path ("gt") + "' '" + w.dir.path ("nope") +
                          "' > '" + out + "' 2> '" + err + "'";
  EXPECT_NE (std::system (bad.c_str ()), 0);
  std::ifstream error_stream (err);
  std::string first_line;
  std::getline (error_stream, first_line);
  EXPECT_NE (first_line.find ("pcl_symmetry_evaluate: error:"), std::string::npos) << first_line;
}
