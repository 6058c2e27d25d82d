#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/graph/feature_graph.h>
#include <pcl_symmetry/matching/feature_graph_matcher.h>
#include <pcl_symmetry/matching/icp_candidate_verifier.h>
#include <pcl_symmetry/matching/rigid_fit.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <thread>
#include <vector>

namespace {

using Cloud = pcl::PointCloud<pcl::PointNormal>;
using Verifier = pcl_symmetry::IcpCandidateVerifier<pcl::PointNormal>;
using Status = pcl_symmetry::IcpVerificationStatus;

constexpr double kPi = 3.14159265358979323846;
constexpr float kScale = 0.25f;     // every feature's scale, metres
constexpr double kDensity = 4000.0; // points per square metre (spacing about 16 mm)
constexpr double kNoise = 0.001;    // Gaussian noise, metres
// Point-to-point ICP between two independent samplings of a surface ends within a fraction
// of the point spacing of the truth: the refined transform must be within these.
constexpr double kRefinedDeg = 1.0;
constexpr double kRefinedMetres = 0.005;

// The object, in its own frame: the box [0, 1] x [0, 0.6] x [0, 0.4] with a hemispherical
// bump of radius 0.12 on its top face at (0.25, 0.18): no rotational or mirror symmetry.
const Eigen::Vector3d kBoxSize (1.0, 0.6, 0.4);
const Eigen::Vector3d kBumpCentre (0.25, 0.18, 0.4);
constexpr double kBumpRadius = 0.12;

/** Uniform samples of the box surface (and the bump), mapped by \a pose, plus noise. */
void
sampleObject (const Eigen::Affine3d& pose, bool with_bump, std::mt19937& rng, Cloud& cloud)
{
  std::uniform_real_distribution<double> uniform (0.0, 1.0);
  std::normal_distribution<double> noise (0.0, kNoise);
  const auto add = [&] (const Eigen::Vector3d& p) {
    const Eigen::Vector3d q =
        pose * p + Eigen::Vector3d (noise (rng), noise (rng), noise (rng));
    pcl::PointNormal point;
    point.x = static_cast<float> (q.x ());
    point.y = static_cast<float> (q.y ());
    point.z = static_cast<float> (q.z ());
    point.normal_x = point.normal_y = point.normal_z = 0.0f;
    point.curvature = 0.0f;
    cloud.push_back (point);
  };
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    const double area = kBoxSize[u] * kBoxSize[v];
    for (int side = 0; side < 2; ++side) {
      const int count = static_cast<int> (area * kDensity);
      for (int i = 0; i < count; ++i) {
        Eigen::Vector3d p;
        p[axis] = side * kBoxSize[axis];
        p[u] = uniform (rng) * kBoxSize[u];
        p[v] = uniform (rng) * kBoxSize[v];
        const bool under_bump = axis == 2 && side == 1 &&
                                (p - kBumpCentre).head<2> ().norm () < kBumpRadius;
        if (!(with_bump && under_bump))
          add (p);
      }
    }
  }
  if (with_bump) {
    const int count = static_cast<int> (2.0 * kPi * kBumpRadius * kBumpRadius * kDensity);
    for (int i = 0; i < count; ++i) {
      const double z = uniform (rng), phi = 2.0 * kPi * uniform (rng);
      const double r = std::sqrt (1.0 - z * z);
      add (kBumpCentre + kBumpRadius * Eigen::Vector3d (r * std::cos (phi), r * std::sin (phi), z));
    }
  }
}

/** The features of one copy, in the object's frame (position, normal). */
struct LocalFeature
{
  Eigen::Vector3d position;
  Eigen::Vector3d normal;
};

const std::vector<LocalFeature>&
localFeatures ()
{
  static const std::vector<LocalFeature> features = {
      {{0.0, 0.0, 0.4}, Eigen::Vector3d (-1, -1, 1).normalized ()}, // corner near the bump
      {kBumpCentre + Eigen::Vector3d (0, 0, kBumpRadius), Eigen::Vector3d::UnitZ ()}, // bump top
      {{1.0, 0.6, 0.0}, Eigen::Vector3d (1, 1, -1).normalized ()},  // far bottom corner
      {{1.0, 0.0, 0.4}, Eigen::Vector3d (1, -1, 1).normalized ()}}; // far top corner
  return features;
}
constexpr int kFeaturesPerCopy = 4;

/** Rotation of \a degrees about \a axis through \a centre. */
Eigen::Affine3d
rotationAbout (const Eigen::Vector3d& centre, const Eigen::Vector3d& axis, double degrees)
{
  return Eigen::Translation3d (centre) *
         Eigen::AngleAxisd (degrees * kPi / 180.0, axis.normalized ()) *
         Eigen::Translation3d (-centre);
}

double
determinant (const Eigen::Matrix4d& transform)
{
  return transform.topLeftCorner<3, 3> ().determinant ();
}

/** Angle (degrees) of the rotation part of a^-1 b (both rigid or both mirrored). */
double
rotationDifferenceDeg (const Eigen::Matrix4d& a, const Eigen::Matrix4d& b)
{
  const Eigen::Matrix3d r = a.topLeftCorner<3, 3> ().transpose () * b.topLeftCorner<3, 3> ();
  return std::acos (std::max (-1.0, std::min (1.0, 0.5 * (r.trace () - 1.0)))) * 180.0 / kPi;
}

/** The scene: four copies of the object, plus a graph node in empty space.
  * Copy A (nodes 0-3): the object as is; B (4-7): rotated 40 degrees and moved; C (8-11): a
  * mirror image (det -1); D (12-15): the box without the bump, moved. Node 16 is far from
  * every point. Every copy is sampled independently (different points, different noise). */
class IcpCandidateVerifierTest : public ::testing::Test
{
protected:
  static void
  SetUpTestSuite ()
  {
    pose_b_ = Eigen::Translation3d (3.0, 1.0, 0.5) *
              Eigen::AngleAxisd (40.0 * kPi / 180.0, Eigen::Vector3d (0.2, 0.3, 1.0).normalized ());
    pose_c_ = Eigen::Translation3d (-2.5, 2.0, 0.0) *
              Eigen::AngleAxisd (25.0 * kPi / 180.0, Eigen::Vector3d::UnitZ ()) *
              Eigen::Scaling (-1.0, 1.0, 1.0);
    pose_d_ = Eigen::Affine3d (Eigen::Translation3d (0.0, -3.0, 0.0));

    cloud_.reset (new Cloud);
    std::mt19937 rng (7);
    sampleObject (Eigen::Affine3d::Identity (), true, rng, *cloud_);
    sampleObject (pose_b_, true, rng, *cloud_);
    sampleObject (pose_c_, true, rng, *cloud_);
    sampleObject (pose_d_, false, rng, *cloud_);

    std::vector<pcl_symmetry::FeatureNode> nodes;
    for (const Eigen::Affine3d& pose : {Eigen::Affine3d::Identity (), pose_b_, pose_c_, pose_d_})
      for (const LocalFeature& feature : localFeatures ()) {
        pcl_symmetry::FeatureNode node;
        node.position = (pose * feature.position).cast<float> ();
        node.normal = (pose.linear () * feature.normal).normalized ().cast<float> ();
        node.scale = kScale;
        nodes.push_back (node);
      }
    pcl_symmetry::FeatureNode empty;
    empty.position = Eigen::Vector3f (10.0f, 10.0f, 10.0f);
    empty.scale = kScale;
    nodes.push_back (empty);
    auto graph = std::make_shared<pcl_symmetry::FeatureGraph> ();
    graph->buildKnn (nodes, 3);
    graph_ = graph;
  }

  static void
  TearDownTestSuite ()
  {
    cloud_.reset ();
    graph_.reset ();
  }

  /** \a truth perturbed by a rotation of \a degrees about the centroid of the A features
    * \a source and a translation \a shift (metres). */
  static Eigen::Matrix4d
  perturbed (const Eigen::Affine3d& truth, const std::vector<int>& source, double degrees,
             const Eigen::Vector3d& shift)
  {
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero ();
    for (const int i : source)
      centroid += localFeatures ()[i].position;
    centroid /= static_cast<double> (source.size ());
    return (truth * Eigen::Translation3d (shift) *
            rotationAbout (centroid, Eigen::Vector3d (1.0, -1.0, 0.5), degrees))
        .matrix ();
  }

  /** Largest distance (metres) between the A features \a source mapped by \a a and by \a b. */
  static double
  featureDisplacement (const Eigen::Matrix4d& a, const Eigen::Matrix4d& b,
                       const std::vector<int>& source)
  {
    double largest = 0.0;
    for (const int i : source) {
      const Eigen::Vector4d p = localFeatures ()[i].position.homogeneous ();
      largest = std::max (largest, (a * p - b * p).norm ());
    }
    return largest;
  }

  static std::vector<int>
  nodesOf (int copy, const std::vector<int>& features)
  {
    std::vector<int> nodes;
    for (const int i : features)
      nodes.push_back (copy * kFeaturesPerCopy + i);
    return nodes;
  }

  static Cloud::Ptr cloud_;
  static std::shared_ptr<const pcl_symmetry::FeatureGraph> graph_;
  static Eigen::Affine3d pose_b_, pose_c_, pose_d_;
};

Cloud::Ptr IcpCandidateVerifierTest::cloud_;
std::shared_ptr<const pcl_symmetry::FeatureGraph> IcpCandidateVerifierTest::graph_;
Eigen::Affine3d IcpCandidateVerifierTest::pose_b_;
Eigen::Affine3d IcpCandidateVerifierTest::pose_c_;
Eigen::Affine3d IcpCandidateVerifierTest::pose_d_;

TEST_F (IcpCandidateVerifierTest, AcceptsPerturbedCandidateAndRefinesIt)
{
  const Verifier verifier (cloud_, graph_);
  const std::vector<std::vector<int>> feature_sets = {{0, 1}, {2, 3}, {0, 1, 2, 3}};
  for (const std::vector<int>& features : feature_sets) {
    const Eigen::Matrix4d candidate =
        perturbed (pose_b_, features, 3.0, Eigen::Vector3d (0.02, -0.015, 0.01));
    ASSERT_GT (rotationDifferenceDeg (pose_b_.matrix (), candidate), 2.9);
    ASSERT_GT (featureDisplacement (pose_b_.matrix (), candidate, features), 0.025);

    const pcl_symmetry::IcpVerificationResult result =
        verifier.verify (candidate, features, nodesOf (1, features));
    EXPECT_EQ (result.status, Status::kAccepted) << pcl_symmetry::toString (result.status);
    EXPECT_FALSE (result.mirrored);
    EXPECT_TRUE (result.converged);
    EXPECT_LE (result.fitness, result.fitness_threshold);
    EXPECT_NEAR (result.fitness_threshold, std::pow (0.1 * kScale, 2), 1e-9);
    EXPECT_GT (result.source_points, 100u);
    EXPECT_LE (result.source_points, 500u);
    EXPECT_GT (result.target_points, 2 * result.source_points); // full density
    EXPECT_LT (rotationDifferenceDeg (pose_b_.matrix (), result.transform), kRefinedDeg);
    EXPECT_LT (featureDisplacement (pose_b_.matrix (), result.transform, features), kRefinedMetres);

    Eigen::Matrix4d transform = candidate;
    EXPECT_TRUE (verifier (transform, features, nodesOf (1, features)));
    EXPECT_EQ (transform, result.transform); // written back, the same as verify ()
    EXPECT_NEAR (determinant (transform), 1.0, 1e-5);
  }
}

TEST_F (IcpCandidateVerifierTest, AcceptsExactCandidateWithoutMovingIt)
{
  const Verifier verifier (cloud_, graph_);
  const pcl_symmetry::IcpVerificationResult result =
      verifier.verify (pose_b_.matrix (), {0, 1}, nodesOf (1, {0, 1}));
  EXPECT_EQ (result.status, Status::kAccepted) << pcl_symmetry::toString (result.status);
  EXPECT_LT (result.rotation_change_deg, 0.5);
  EXPECT_LT (result.translation_change, 0.005);
}

TEST_F (IcpCandidateVerifierTest, VerifiesMirroredCopy)
{
  const Verifier verifier (cloud_, graph_);
  for (const std::vector<int>& features : std::vector<std::vector<int>>{{0, 1}, {0, 1, 2, 3}}) {
    const Eigen::Matrix4d candidate =
        perturbed (pose_c_, features, 3.0, Eigen::Vector3d (-0.015, 0.02, 0.01));
    const pcl_symmetry::IcpVerificationResult result =
        verifier.verify (candidate, features, nodesOf (2, features));
    EXPECT_EQ (result.status, Status::kAccepted) << pcl_symmetry::toString (result.status);
    EXPECT_TRUE (result.mirrored);
    EXPECT_NEAR (determinant (result.transform), -1.0, 1e-5);
    EXPECT_LT (rotationDifferenceDeg (pose_c_.matrix (), result.transform), kRefinedDeg);
    EXPECT_LT (featureDisplacement (pose_c_.matrix (), result.transform, features), kRefinedMetres);
  }
}

TEST_F (IcpCandidateVerifierTest, RejectsProperCandidateOntoMirroredCopy)
{
  // The best rigid (det +1) fit of all four features onto the mirror image.
  const std::vector<int> features = {0, 1, 2, 3};
  Eigen::Matrix3Xd src (3, 4), dst (3, 4);
  for (int i = 0; i < 4; ++i) {
    src.col (i) = localFeatures ()[i].position;
    dst.col (i) = pose_c_ * localFeatures ()[i].position;
  }
  pcl_symmetry::RigidFitOptions options;
  options.allow_reflection = false;
  const pcl_symmetry::RigidFit fit =
      pcl_symmetry::fitRigidTransform (src, dst, Eigen::Matrix3Xd (3, 0),
                                       Eigen::Matrix3Xd (3, 0), options);
  ASSERT_TRUE (fit.valid);
  const Verifier verifier (cloud_, graph_);
  Eigen::Matrix4d transform = fit.transform;
  EXPECT_FALSE (verifier (transform, features, nodesOf (2, features)));
  EXPECT_EQ (transform, fit.transform); // untouched on rejection
}

TEST_F (IcpCandidateVerifierTest, RejectsCandidateOntoEmptySpace)
{
  const Verifier verifier (cloud_, graph_);
  // Target node far from every point: no target patch.
  Eigen::Affine3d to_empty (Eigen::Translation3d (Eigen::Vector3d (10.0, 10.0, 10.0) -
                                                  localFeatures ()[0].position));
  pcl_symmetry::IcpVerificationResult result = verifier.verify (to_empty.matrix (), {0}, {16});
  EXPECT_EQ (result.status, Status::kEmptyTargetPatch) << pcl_symmetry::toString (result.status);
  EXPECT_EQ (result.target_points, 0u);
  // The right target nodes but a transform that puts the patch 1 m beside them.
  const Eigen::Matrix4d beside =
      (Eigen::Translation3d (0.0, 0.0, 1.0) * pose_b_).matrix ();
  Eigen::Matrix4d transform = beside;
  EXPECT_FALSE (verifier (transform, {0, 1}, nodesOf (1, {0, 1})));
  EXPECT_EQ (transform, beside);
  result = verifier.verify (beside, {0, 1}, nodesOf (1, {0, 1}));
  EXPECT_EQ (result.status, Status::kNoOverlap) << pcl_symmetry::toString (result.status);
}

TEST_F (IcpCandidateVerifierTest, RejectsDifferentShapeButAcceptsItsEqualPart)
{
  const Verifier verifier (cloud_, graph_);
  // D lacks the bump: the corner and the bump top of A do not fit there...
  const Eigen::Matrix4d candidate =
      perturbed (pose_d_, {0, 1}, 2.0, Eigen::Vector3d (0.01, 0.01, -0.01));
  const pcl_symmetry::IcpVerificationResult wrong =
      verifier.verify (candidate, {0, 1}, nodesOf (3, {0, 1}));
  EXPECT_FALSE (wrong.accepted ());
  EXPECT_GT (wrong.fitness, wrong.fitness_threshold);
  // ...the two far corners do (D equals A there).
  const Eigen::Matrix4d far_candidate =
      perturbed (pose_d_, {2, 3}, 2.0, Eigen::Vector3d (0.01, 0.01, -0.01));
  const pcl_symmetry::IcpVerificationResult right =
      verifier.verify (far_candidate, {2, 3}, nodesOf (3, {2, 3}));
  EXPECT_EQ (right.status, Status::kAccepted) << pcl_symmetry::toString (right.status);
  EXPECT_LT (featureDisplacement (pose_d_.matrix (), right.transform, {2, 3}), kRefinedMetres);
}

TEST_F (IcpCandidateVerifierTest, LimitsTheChangeIcpMayMake)
{
  const std::vector<int> features = {0, 1};
  const Eigen::Matrix4d candidate =
      perturbed (pose_b_, features, 3.0, Eigen::Vector3d (0.02, -0.015, 0.01));
  Verifier verifier (cloud_, graph_);
  verifier.setMaxRotationChange (1.0);
  EXPECT_EQ (verifier.verify (candidate, features, nodesOf (1, features)).status,
             Status::kRotationChange);
  verifier.setMaxRotationChange (10.0);
  verifier.setMaxTranslationChange (0.04); // 1 cm, the candidate is about 3 cm off
  EXPECT_EQ (verifier.verify (candidate, features, nodesOf (1, features)).status,
             Status::kTranslationChange);
}

TEST_F (IcpCandidateVerifierTest, SkipsPairsWithoutCounterpart)
{
  const Verifier verifier (cloud_, graph_);
  const Eigen::Matrix4d candidate =
      perturbed (pose_b_, {0, 1}, 3.0, Eigen::Vector3d (0.02, -0.015, 0.01));
  const pcl_symmetry::IcpVerificationResult result =
      verifier.verify (candidate, {0, 1}, {4, -1});
  EXPECT_EQ (result.status, Status::kAccepted) << pcl_symmetry::toString (result.status);
  EXPECT_LT (featureDisplacement (pose_b_.matrix (), result.transform, {0}), kRefinedMetres);
}

TEST_F (IcpCandidateVerifierTest, PointTypeOnlySelectsTheInput)
{
  pcl::PointCloud<pcl::PointXYZ>::Ptr xyz (new pcl::PointCloud<pcl::PointXYZ>);
  pcl::PointCloud<pcl::PointXYZRGBNormal>::Ptr rgbn (new pcl::PointCloud<pcl::PointXYZRGBNormal>);
  for (const pcl::PointNormal& p : *cloud_) {
    xyz->push_back (pcl::PointXYZ (p.x, p.y, p.z));
    pcl::PointXYZRGBNormal q;
    q.x = p.x;
    q.y = p.y;
    q.z = p.z;
    rgbn->push_back (q);
  }
  const Eigen::Matrix4d candidate =
      perturbed (pose_b_, {0, 1}, 3.0, Eigen::Vector3d (0.02, -0.015, 0.01));
  const auto expected = Verifier (cloud_, graph_).verify (candidate, {0, 1}, {4, 5});
  const auto a = pcl_symmetry::IcpCandidateVerifier<pcl::PointXYZ> (xyz, graph_)
                     .verify (candidate, {0, 1}, {4, 5});
  const auto b = pcl_symmetry::IcpCandidateVerifier<pcl::PointXYZRGBNormal> (rgbn, graph_)
                     .verify (candidate, {0, 1}, {4, 5});
  EXPECT_TRUE (expected.accepted ());
  EXPECT_EQ (a.transform, expected.transform);
  EXPECT_EQ (b.transform, expected.transform);
}

TEST_F (IcpCandidateVerifierTest, IgnoresNonFinitePoints)
{
  Cloud::Ptr with_nan (new Cloud (*cloud_));
  pcl::PointNormal bad;
  bad.x = bad.y = bad.z = std::numeric_limits<float>::quiet_NaN ();
  with_nan->insert (with_nan->begin (), bad);
  with_nan->push_back (bad);
  const Eigen::Matrix4d candidate =
      perturbed (pose_b_, {0, 1}, 3.0, Eigen::Vector3d (0.02, -0.015, 0.01));
  const auto result = Verifier (with_nan, graph_).verify (candidate, {0, 1}, {4, 5});
  EXPECT_TRUE (result.accepted ());
  const auto clean = Verifier (cloud_, graph_).verify (candidate, {0, 1}, {4, 5});
  EXPECT_EQ (result.transform, clean.transform);
}

TEST_F (IcpCandidateVerifierTest, ThreadSafeAndDeterministic)
{
  // One const verifier, used as FeatureGraphMatcher uses it: through the std::function.
  const Verifier verifier (cloud_, graph_);
  const pcl_symmetry::FeatureGraphMatcher::CandidateVerifier function = verifier;
  struct Job
  {
    Eigen::Matrix4d transform;
    std::vector<int> source, target;
  };
  std::vector<Job> jobs;
  for (int k = 0; k < 4; ++k) {
    const double degrees = 1.0 + k;
    jobs.push_back ({perturbed (pose_b_, {0, 1}, degrees, Eigen::Vector3d (0.01 * k, 0, 0)),
                     {0, 1}, nodesOf (1, {0, 1})});
    jobs.push_back ({perturbed (pose_c_, {2, 3}, degrees, Eigen::Vector3d (0, 0.01 * k, 0)),
                     {2, 3}, nodesOf (2, {2, 3})});
    jobs.push_back ({perturbed (pose_d_, {0, 1}, degrees, Eigen::Vector3d::Zero ()), {0, 1},
                     nodesOf (3, {0, 1})});
  }
  std::vector<Eigen::Matrix4d> serial;
  std::vector<bool> serial_ok;
  for (const Job& job : jobs) {
    Eigen::Matrix4d t = job.transform;
    serial_ok.push_back (function (t, job.source, job.target));
    serial.push_back (t);
  }
  constexpr int kThreads = 4;
  std::vector<std::vector<Eigen::Matrix4d>> parallel (
      kThreads, std::vector<Eigen::Matrix4d> (jobs.size ()));
  std::vector<std::vector<int>> parallel_ok (kThreads, std::vector<int> (jobs.size ()));
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back ([&, t] {
      for (int repeat = 0; repeat < 3; ++repeat)
        for (std::size_t j = 0; j < jobs.size (); ++j) {
          const std::size_t i = (j + static_cast<std::size_t> (t)) % jobs.size ();
          Eigen::Matrix4d transform = jobs[i].transform;
          parallel_ok[t][i] = function (transform, jobs[i].source, jobs[i].target);
          parallel[t][i] = transform;
        }
    });
  for (std::thread& thread : threads)
    thread.join ();
  for (std::size_t i = 0; i < jobs.size (); ++i) {
    EXPECT_EQ (serial_ok[i], i % 3 != 2) << "job " << i; // D lacks the bump
    for (int t = 0; t < kThreads; ++t) {
      EXPECT_EQ (parallel_ok[t][i] != 0, serial_ok[i]) << "job " << i << ", thread " << t;
      EXPECT_EQ (parallel[t][i], serial[i]) << "job " << i << ", thread " << t;
    }
  }
}

TEST_F (IcpCandidateVerifierTest, NoInputRejectsEverything)
{
  Eigen::Matrix4d transform = pose_b_.matrix ();
  const Verifier nothing;
  EXPECT_FALSE (nothing (transform, {0, 1}, {4, 5}));
  EXPECT_EQ (nothing.verify (transform, {0, 1}, {4, 5}).status, Status::kNoInput);

  Verifier no_graph;
  no_graph.setInputCloud (cloud_);
  EXPECT_FALSE (no_graph (transform, {0, 1}, {4, 5}));
  Verifier no_cloud;
  no_cloud.setInputGraph (graph_);
  EXPECT_FALSE (no_cloud (transform, {0, 1}, {4, 5}));
  no_cloud.setInputCloud (Cloud::Ptr (new Cloud));           // empty
  EXPECT_FALSE (no_cloud (transform, {0, 1}, {4, 5}));
  Cloud::Ptr only_nan (new Cloud);
  pcl::PointNormal bad;
  bad.x = bad.y = bad.z = std::numeric_limits<float>::quiet_NaN ();
  only_nan->push_back (bad);
  no_cloud.setInputCloud (only_nan);                          // no finite point
  EXPECT_EQ (no_cloud.verify (transform, {0, 1}, {4, 5}).status, Status::kNoInput);
  EXPECT_EQ (transform, pose_b_.matrix ());
}

TEST_F (IcpCandidateVerifierTest, RejectsInvalidCandidates)
{
  const Verifier verifier (cloud_, graph_);
  const Eigen::Matrix4d good = pose_b_.matrix ();
  const auto status = [&] (const Eigen::Matrix4d& t, const std::vector<int>& s,
                           const std::vector<int>& d) { return verifier.verify (t, s, d).status; };
  EXPECT_EQ (status (good, {0, 1}, {4}), Status::kInvalidCandidate);     // sizes differ
  EXPECT_EQ (status (good, {}, {}), Status::kInvalidCandidate);          // empty
  EXPECT_EQ (status (good, {0, 17}, {4, 5}), Status::kInvalidCandidate); // out of range
  EXPECT_EQ (status (good, {0, -2}, {4, 5}), Status::kInvalidCandidate);
  EXPECT_EQ (status (good, {0, -1}, {-1, 5}), Status::kInvalidCandidate); // no full pair
  Eigen::Matrix4d nan = good;
  nan (0, 3) = std::numeric_limits<double>::quiet_NaN ();
  EXPECT_EQ (status (nan, {0, 1}, {4, 5}), Status::kInvalidCandidate);
  Eigen::Matrix4d scaled = good;
  scaled.topLeftCorner<3, 3> () *= 1.1;
  EXPECT_EQ (status (scaled, {0, 1}, {4, 5}), Status::kInvalidCandidate);
  Eigen::Matrix4d transform = scaled;
  EXPECT_FALSE (verifier (transform, {0, 1}, {4, 5}));
  EXPECT_EQ (transform, scaled);
}

TEST (IcpCandidateVerifier, DefaultsAndBadParameters)
{
  Verifier verifier;
  EXPECT_DOUBLE_EQ (verifier.getPatchRadius (), 1.0);
  EXPECT_DOUBLE_EQ (verifier.getTargetPatchFactor (), 1.5);
  EXPECT_EQ (verifier.getMaxPatchPoints (), 500);
  EXPECT_EQ (verifier.getMaximumIterations (), 20);
  EXPECT_DOUBLE_EQ (verifier.getMaxCorrespondenceDistance (), 0.25);
  EXPECT_DOUBLE_EQ (verifier.getFitnessTolerance (), 0.1);
  EXPECT_DOUBLE_EQ (verifier.getMaxTranslationChange (), 0.5);
  EXPECT_DOUBLE_EQ (verifier.getMaxRotationChange (), 10.0);
  EXPECT_DOUBLE_EQ (verifier.getMinOverlap (), 0.1);
  EXPECT_EQ (verifier.getInputCloud (), nullptr);
  EXPECT_EQ (verifier.getInputGraph (), nullptr);

  const double nan = std::numeric_limits<double>::quiet_NaN ();
  using pcl_symmetry::ParameterError;
  EXPECT_THROW (verifier.setPatchRadius (0.0), ParameterError);
  EXPECT_THROW (verifier.setPatchRadius (nan), ParameterError);
  EXPECT_THROW (verifier.setTargetPatchFactor (0.9), ParameterError);
  EXPECT_THROW (verifier.setMaxPatchPoints (2), ParameterError);
  EXPECT_THROW (verifier.setMaximumIterations (0), ParameterError);
  EXPECT_THROW (verifier.setMaxCorrespondenceDistance (-0.1), ParameterError);
  EXPECT_THROW (verifier.setFitnessTolerance (0.0), ParameterError);
  EXPECT_THROW (verifier.setMaxTranslationChange (-1.0), ParameterError);
  EXPECT_THROW (verifier.setMaxRotationChange (181.0), ParameterError);
  EXPECT_THROW (verifier.setMaxRotationChange (nan), ParameterError);
  EXPECT_THROW (verifier.setMinOverlap (1.5), ParameterError);
  EXPECT_DOUBLE_EQ (verifier.getPatchRadius (), 1.0); // unchanged by the failed calls
  verifier.setPatchRadius (0.5);
  EXPECT_DOUBLE_EQ (verifier.getPatchRadius (), 0.5);
}

} // namespace
