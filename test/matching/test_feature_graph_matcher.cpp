#include "matching/synthetic_constellations.h"

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/common/symmetry_set.h>
#include <pcl_symmetry/graph/feature_graph.h>
#include <pcl_symmetry/matching/feature_graph_matcher.h>
#include <pcl_symmetry/matching/match_result.h>

#include <gtest/gtest.h>

#include <pcl/console/print.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <iomanip>
#include <limits>
#include <map>
#include <memory>
#include <numeric>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

using pcl_symmetry::FeatureGraph;
using pcl_symmetry::FeatureGraphMatcher;
using pcl_symmetry::FeatureNode;
using pcl_symmetry::MatchedInstance;
using pcl_symmetry::MatchedSet;
using pcl_symmetry::MatchResult;
using pcl_symmetry::ParameterError;
using pcl_symmetry::SymmetrySet;
using pcl_symmetry::test::buildConstellationScene;
using pcl_symmetry::test::buildRandomScene;
using pcl_symmetry::test::ConstellationOptions;
using pcl_symmetry::test::ConstellationScene;
using pcl_symmetry::test::mirrored;
using pcl_symmetry::test::randomRotationTranslation;
using pcl_symmetry::test::rotationTranslation;
using pcl_symmetry::test::translation;

namespace {

// ---------------------------------------------------------------------------------------------
// Comparing a match result with the truth of a synthetic scene.

/** What one matched instance corresponds to in the truth. */
struct InstanceTruth
{
  /** Copy most of its features belong to (-1: mostly outliers or nothing matched). */
  int copy = -1;
  /** Matched features, and how many of them lie in that copy. */
  int matched = 0;
  int in_copy = 0;
  /** Correspondences (urshape feature k <-> this instance's feature k, both non-outliers)
    * that pair the same motif feature, of those that can be compared. */
  int correct = 0;
  int comparable = 0;
  /** Against truth_copy * truth_urshape_copy^-1 (only when both copies are known). */
  bool compared = false;
  double determinant = 0.0;
  double expected_determinant = 0.0;
  double rotation_error_deg = 0.0;
  /** |T c - T_expected c| / motif size, c = centroid of the urshape's features. */
  double translation_error = 0.0;

  double
  purity () const
  {
    return matched > 0 ? double (in_copy) / matched : 0.0;
  }
  double
  correctShare () const
  {
    return comparable > 0 ? double (correct) / comparable : 0.0;
  }
};

int
majorityCopy (const ConstellationScene& scene, const MatchedInstance& instance, int* in_copy)
{
  std::map<int, int> votes;
  for (const int node : instance.features)
    if (node >= 0)
      ++votes[scene.copy_of[static_cast<std::size_t> (node)]];
  int best = -1, best_votes = 0;
  for (const auto& [copy, count] : votes)
    if (count > best_votes) {
      best = copy;
      best_votes = count;
    }
  *in_copy = best_votes;
  return best;
}

/** Angle (degrees) between two orthogonal matrices of the same handedness; 180 otherwise. */
double
rotationErrorDeg (const Eigen::Matrix3d& a, const Eigen::Matrix3d& b)
{
  if (a.determinant () * b.determinant () < 0.0)
    return 180.0;
  const double c = std::clamp (((a.transpose () * b).trace () - 1.0) / 2.0, -1.0, 1.0);
  return std::acos (c) * 180.0 / M_PI;
}

std::vector<InstanceTruth>
analyse (const ConstellationScene& scene, const FeatureGraph& graph, const MatchedSet& set)
{
  std::vector<InstanceTruth> out (set.instances.size ());
  if (set.instances.empty ())
    return out;
  for (std::size_t j = 0; j < set.instances.size (); ++j) {
    InstanceTruth& t = out[j];
    t.copy = majorityCopy (scene, set.instances[j], &t.in_copy);
    t.matched = static_cast<int> (std::count_if (set.instances[j].features.begin (),
                                                 set.instances[j].features.end (),
                                                 [] (int node) { return node >= 0; }));
  }
  const MatchedInstance& urshape = set.instances.front ();
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero ();
  int count = 0;
  for (const int node : urshape.features)
    if (node >= 0) {
      centroid += graph.node (static_cast<std::size_t> (node)).position.cast<double> ();
      ++count;
    }
  if (count > 0)
    centroid /= count;
  const Eigen::Vector4d c (centroid.x (), centroid.y (), centroid.z (), 1.0);

  for (std::size_t j = 0; j < set.instances.size (); ++j) {
    InstanceTruth& t = out[j];
    const MatchedInstance& instance = set.instances[j];
    for (std::size_t k = 0; k < instance.features.size () && k < urshape.features.size (); ++k) {
      const int a = urshape.features[k], b = instance.features[k];
      if (a < 0 || b < 0)
        continue;
      const int fa = scene.motif_feature[static_cast<std::size_t> (a)];
      const int fb = scene.motif_feature[static_cast<std::size_t> (b)];
      if (fa < 0 || fb < 0)
        continue;
      ++t.comparable;
      if (fa == fb)
        ++t.correct;
    }
    t.determinant = instance.transform.topLeftCorner<3, 3> ().determinant ();
    if (t.copy >= 0 && out[0].copy >= 0) {
      const Eigen::Matrix4d expected =
          scene.truth[static_cast<std::size_t> (t.copy)] *
          scene.truth[static_cast<std::size_t> (out[0].copy)].inverse ();
      t.compared = true;
      t.expected_determinant = expected.topLeftCorner<3, 3> ().determinant ();
      t.rotation_error_deg = rotationErrorDeg (instance.transform.topLeftCorner<3, 3> (),
                                               expected.topLeftCorner<3, 3> ());
      t.translation_error = ((instance.transform - expected) * c).head<3> ().norm () / scene.motif_size;
    }
  }
  return out;
}

/** The whole result, one line per instance, for failure messages and the report. */
std::string
describe (const ConstellationScene& scene, const FeatureGraph& graph, const MatchResult& result)
{
  std::ostringstream os;
  os << std::fixed << std::setprecision (3);
  os << "match result: converged " << result.converged << ", " << result.sets.size ()
     << " sets, score " << result.score << ", best iteration " << result.best_iteration
     << ", candidate edge pairs " << result.candidate_edge_pairs << ", descriptor tolerance "
     << result.descriptor_tolerance << "; truth: " << scene.truth.size () << " copies (sizes";
  for (const int size : scene.copy_sizes)
    os << " " << size;
  os << "), " << scene.num_outliers << " outliers, " << graph.numNodes () << " nodes, "
     << graph.numEdges () << " edges\n";
  for (std::size_t s = 0; s < result.sets.size (); ++s) {
    const MatchedSet& set = result.sets[s];
    const std::vector<InstanceTruth> truth = analyse (scene, graph, set);
    os << "  set " << s << ": " << set.instances.size () << " instances, seed edge ("
       << set.seed_a << ", " << set.seed_b << ")\n";
    for (std::size_t j = 0; j < set.instances.size (); ++j) {
      const InstanceTruth& t = truth[j];
      const MatchedInstance& instance = set.instances[j];
      os << "    instance " << j << ": copy " << t.copy << ", matched " << instance.num_matched
         << "/" << instance.features.size () << " (" << t.in_copy << " in that copy), correct "
         << t.correct << "/" << t.comparable << ", rms " << instance.rms << ", det "
         << t.determinant;
      if (t.compared)
        os << " (truth " << t.expected_determinant << "), rotation error " << t.rotation_error_deg
           << " deg, translation error " << t.translation_error << " x motif size";
      os << "\n";
    }
  }
  return os.str ();
}

/** Structural invariants of any result (independent of the truth). */
void
expectWellFormed (const MatchResult& result, const FeatureGraph& graph, const FeatureGraphMatcher& matcher)
{
  EXPECT_TRUE (result.converged);
  std::set<int> used;
  for (std::size_t s = 0; s < result.sets.size (); ++s) {
    const MatchedSet& set = result.sets[s];
    ASSERT_GE (set.instances.size (), static_cast<std::size_t> (matcher.getMinInstances ())) << "set " << s;
    const std::size_t length = set.instances.front ().features.size ();
    EXPECT_GE (length, static_cast<std::size_t> (matcher.getMinFeatures ())) << "set " << s;
    EXPECT_EQ (set.instances.front ().transform, Eigen::Matrix4d::Identity ()) << "set " << s;
    // The urshape's sites come from every instance, so the first instance may lack some.
    EXPECT_GE (set.instances.front ().num_matched, static_cast<std::size_t> (matcher.getMinFeatures ())) << "set " << s;
    for (std::size_t j = 0; j < set.instances.size (); ++j) {
      const MatchedInstance& instance = set.instances[j];
      ASSERT_EQ (instance.features.size (), length) << "set " << s << " instance " << j;
      std::size_t matched = 0;
      for (const int node : instance.features) {
        if (node < 0) {
          EXPECT_EQ (node, -1);
          continue;
        }
        ++matched;
        ASSERT_LT (static_cast<std::size_t> (node), graph.numNodes ());
        EXPECT_TRUE (used.insert (node).second)
            << "node " << node << " is in two instances (set " << s << ", instance " << j << ")";
      }
      EXPECT_EQ (instance.num_matched, matched) << "set " << s << " instance " << j;
      const Eigen::Matrix3d r = instance.transform.topLeftCorner<3, 3> ();
      EXPECT_LT ((r.transpose () * r - Eigen::Matrix3d::Identity ()).cwiseAbs ().maxCoeff (), 1e-6);
      EXPECT_NEAR (std::abs (r.determinant ()), 1.0, 1e-6);
      if (!matcher.getAllowReflections ()) {
        EXPECT_GT (r.determinant (), 0.0) << "mirror although reflections are off";
      }
      EXPECT_EQ (instance.transform.row (3), Eigen::RowVector4d (0, 0, 0, 1));
      EXPECT_GE (instance.rms, 0.0);
    }
  }
  if (!result.iteration_scores.empty ()) {
    EXPECT_EQ (result.iteration_scores.size (), static_cast<std::size_t> (matcher.getNumberOfIterations ()));
    ASSERT_GE (result.best_iteration, 0);
    ASSERT_LT (static_cast<std::size_t> (result.best_iteration), result.iteration_scores.size ());
    EXPECT_EQ (result.score, *std::max_element (result.iteration_scores.begin (), result.iteration_scores.end ()));
    EXPECT_EQ (result.score, result.iteration_scores[static_cast<std::size_t> (result.best_iteration)]);
  }
}

/** Every instance of \a set is one truth copy (distinct copies), its correspondences pair the
  * same motif features, and its transform is truth_copy * truth_urshape^-1. */
void
expectSetMatchesTruth (const ConstellationScene& scene, const FeatureGraph& graph,
                       const MatchedSet& set, double max_rotation_deg, double max_translation,
                       double min_purity = 0.9, double min_correct = 0.9)
{
  // One failure listing every instance that is off (the SCOPED_TRACE of the caller shows
  // the whole result once).
  const std::vector<InstanceTruth> truth = analyse (scene, graph, set);
  std::set<int> copies;
  std::ostringstream problems;
  std::size_t bad = 0;
  for (std::size_t j = 0; j < truth.size (); ++j) {
    const InstanceTruth& t = truth[j];
    std::ostringstream what;
    if (t.copy < 0)
      what << " mostly outliers;";
    else if (!copies.insert (t.copy).second)
      what << " copy " << t.copy << " is already another instance;";
    if (t.purity () < min_purity)
      what << " only " << t.in_copy << " of " << t.matched << " features in copy " << t.copy << ";";
    if (t.correctShare () < min_correct)
      what << " " << t.correct << " of " << t.comparable << " correspondences correct;";
    if (!t.compared)
      what << " transform not comparable;";
    else {
      if (std::abs (t.determinant - t.expected_determinant) > 1e-6)
        what << " det " << t.determinant << " but truth " << t.expected_determinant << ";";
      if (!(t.rotation_error_deg < max_rotation_deg))
        what << " rotation error " << t.rotation_error_deg << " deg;";
      if (!(t.translation_error < max_translation))
        what << " translation error " << t.translation_error << " x motif size;";
    }
    if (!what.str ().empty ()) {
      ++bad;
      problems << "\n  instance " << j << ":" << what.str ();
    }
  }
  EXPECT_EQ (bad, 0u) << bad << " of " << truth.size ()
                      << " instances do not match the truth (limits: rotation " << max_rotation_deg
                      << " deg, translation " << max_translation << " x motif size, purity "
                      << min_purity << ", correct " << min_correct << "):" << problems.str ();
}

/** The copies the instances of \a set correspond to. */
std::set<int>
copiesOf (const ConstellationScene& scene, const FeatureGraph& graph, const MatchedSet& set)
{
  std::set<int> copies;
  for (const InstanceTruth& t : analyse (scene, graph, set))
    copies.insert (t.copy);
  return copies;
}

std::shared_ptr<FeatureGraph>
makeGraph (const ConstellationScene& scene, int k)
{
  auto graph = std::make_shared<FeatureGraph> ();
  graph->buildKnn (scene.nodes, k);
  return graph;
}

struct MatchRun
{
  bool ok = false;
  SymmetrySet symmetry;
  MatchResult result;
};

MatchRun
runMatcher (FeatureGraphMatcher& matcher, const std::shared_ptr<FeatureGraph>& graph)
{
  MatchRun run;
  matcher.setInputGraph (graph);
  run.ok = matcher.match (run.symmetry);
  run.result = matcher.getResult ();
  return run;
}

/** The index of the set with the most instances (-1 if none). */
int
largestSet (const MatchResult& result)
{
  int best = -1;
  for (std::size_t s = 0; s < result.sets.size (); ++s)
    if (best < 0 || result.sets[s].instances.size () > result.sets[static_cast<std::size_t> (best)].instances.size ())
      best = static_cast<int> (s);
  return best;
}

/** Four translated copies, far enough apart that they do not overlap (not a lattice). */
std::vector<Eigen::Matrix4d>
translatedCopies ()
{
  return {translation (0.0, 0.0, 0.0), translation (2.3, 0.2, 0.1), translation (-0.4, 2.1, 0.3),
          translation (2.5, 2.6, -0.2)};
}

/** Four copies under arbitrary 3D rotations. */
std::vector<Eigen::Matrix4d>
rotatedCopies (std::uint32_t seed, int count = 4, double spacing = 2.5)
{
  std::mt19937 rng (seed);
  std::vector<Eigen::Matrix4d> truth;
  for (int c = 0; c < count; ++c)
    truth.push_back (randomRotationTranslation (rng, spacing * (c % 3), spacing * (c / 3), 0.3 * (c % 2)));
  return truth;
}

/** Cells of a columns x rows lattice, like windows on a facade: a flat motif of 8 features on
  * a curved patch, its normals from the surface. Checks, for each scene seed, that the largest
  * set has one instance per cell (at most \a missing cells left out; not pairs or halves of
  * cells), the whole motif and the true motions, and that the sets use each cell once. */
void
expectOneInstancePerCell (int columns, int rows, const std::vector<std::uint32_t>& seeds, int missing)
{
  const int cells = columns * rows;
  std::vector<Eigen::Matrix4d> truth;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < columns; ++c)
      truth.push_back (translation (1.6 * c, 1.4 * r, 0.0));
  for (const std::uint32_t seed : seeds) {
    SCOPED_TRACE ("scene seed " + std::to_string (seed));
    ConstellationOptions options;
    options.seed = seed;
    options.motif_features = 8;
    options.surface_normals = true;
    const ConstellationScene scene = buildConstellationScene (truth, options);
    const auto graph = makeGraph (scene, 20);
    FeatureGraphMatcher matcher;
    const MatchRun run = runMatcher (matcher, graph);
    SCOPED_TRACE (describe (scene, *graph, run.result));
    ASSERT_TRUE (run.ok);
    expectWellFormed (run.result, *graph, matcher);
    const int main = largestSet (run.result);
    ASSERT_GE (main, 0);
    const MatchedSet& set = run.result.sets[static_cast<std::size_t> (main)];
    EXPECT_GE (static_cast<int> (set.instances.size ()), cells - missing);
    EXPECT_LE (static_cast<int> (set.instances.size ()), cells);
    // Each instance is one cell: at most the motif's features, all from that cell.
    EXPECT_LE (set.instances.front ().features.size (), static_cast<std::size_t> (options.motif_features));
    EXPECT_GE (set.instances.front ().features.size (), static_cast<std::size_t> (options.motif_features - 1));
    expectSetMatchesTruth (scene, *graph, set, 2.0, 0.01, 1.0, 1.0);
    std::size_t total = 0;
    for (const MatchedSet& other : run.result.sets)
      total += other.instances.size ();
    EXPECT_LE (total, static_cast<std::size_t> (cells));
  }
}

class FeatureGraphMatcherTest : public ::testing::Test
{
protected:
  void
  SetUp () override
  {
    verbosity_ = pcl::console::getVerbosityLevel ();
  }
  void
  TearDown () override
  {
    pcl::console::setVerbosityLevel (verbosity_);
  }
  pcl::console::VERBOSITY_LEVEL verbosity_ = pcl::console::L_INFO;
};

} // namespace

// ---------------------------------------------------------------------------------------------
// Known answers.

TEST_F (FeatureGraphMatcherTest, TranslatedCopies)
{
  ConstellationOptions options;
  options.seed = 3;
  const ConstellationScene scene = buildConstellationScene (translatedCopies (), options);
  const auto graph = makeGraph (scene, 12);
  FeatureGraphMatcher matcher;
  matcher.setSeed (1);
  const MatchRun run = runMatcher (matcher, graph);
  SCOPED_TRACE (describe (scene, *graph, run.result));
  ASSERT_TRUE (run.ok);
  expectWellFormed (run.result, *graph, matcher);
  ASSERT_EQ (run.result.sets.size (), 1u);
  const MatchedSet& set = run.result.sets.front ();
  ASSERT_EQ (set.instances.size (), 4u);
  for (const MatchedInstance& instance : set.instances)
    EXPECT_EQ (instance.num_matched, 12u) << "noise-free complete copies match every feature";
  expectSetMatchesTruth (scene, *graph, set, 2.0, 0.01, 1.0, 1.0);
  EXPECT_EQ (copiesOf (scene, *graph, set), (std::set<int>{0, 1, 2, 3}));
  for (const MatchedInstance& instance : set.instances) {
    // A pure translation: the rotation part is the identity.
    EXPECT_LT ((instance.transform.topLeftCorner<3, 3> () - Eigen::Matrix3d::Identity ()).cwiseAbs ().maxCoeff (), 1e-3);
    EXPECT_LT (instance.rms, 1e-3);
  }
}

TEST_F (FeatureGraphMatcherTest, ExcludedNodesAreLeftAlone)
{
  // Four copies; the nodes of copy 3 are excluded (as if an earlier match had taken them): the
  // set holds the other three, and no instance uses an excluded node.
  ConstellationOptions options;
  options.seed = 3;
  const ConstellationScene scene = buildConstellationScene (translatedCopies (), options);
  const auto graph = makeGraph (scene, 12);
  std::vector<int> excluded;
  for (std::size_t n = 0; n < scene.copy_of.size (); ++n)
    if (scene.copy_of[n] == 3)
      excluded.push_back (static_cast<int> (n));
  ASSERT_FALSE (excluded.empty ());
  excluded.push_back (-1);  // ignored, as are indices past the graph
  excluded.push_back (static_cast<int> (graph->numNodes ()) + 5);
  FeatureGraphMatcher matcher;
  matcher.setSeed (1);
  matcher.setExcludedNodes (excluded);
  EXPECT_EQ (matcher.getExcludedNodes ().size (), excluded.size ());
  const MatchRun run = runMatcher (matcher, graph);
  SCOPED_TRACE (describe (scene, *graph, run.result));
  ASSERT_TRUE (run.ok);
  expectWellFormed (run.result, *graph, matcher);
  ASSERT_EQ (run.result.sets.size (), 1u);
  EXPECT_EQ (copiesOf (scene, *graph, run.result.sets.front ()), (std::set<int>{0, 1, 2}));
  for (const MatchedInstance& instance : run.result.sets.front ().instances)
    for (const int node : instance.features) {
      if (node >= 0)
        EXPECT_NE (scene.copy_of[static_cast<std::size_t> (node)], 3) << "node " << node;
    }
}

TEST_F (FeatureGraphMatcherTest, EverySeedEdgeAsTheThesisFindsTheSameCopies)
{
  // setSeedEdgesPerFeature (0): every edge is a seed candidate (thesis ch. 2.4.5), not only
  // each feature's shortest one; the answer on complete copies must not change.
  ConstellationOptions options;
  options.seed = 3;
  const ConstellationScene scene = buildConstellationScene (translatedCopies (), options);
  const auto graph = makeGraph (scene, 12);
  FeatureGraphMatcher matcher;
  matcher.setSeedEdgesPerFeature (0);
  const MatchRun run = runMatcher (matcher, graph);
  SCOPED_TRACE (describe (scene, *graph, run.result));
  ASSERT_TRUE (run.ok);
  expectWellFormed (run.result, *graph, matcher);
  ASSERT_EQ (run.result.sets.size (), 1u);
  const MatchedSet& set = run.result.sets.front ();
  ASSERT_EQ (set.instances.size (), 4u);
  for (const MatchedInstance& instance : set.instances)
    EXPECT_EQ (instance.num_matched, 12u);
  expectSetMatchesTruth (scene, *graph, set, 2.0, 0.01, 1.0, 1.0);
  EXPECT_EQ (copiesOf (scene, *graph, set), (std::set<int>{0, 1, 2, 3}));
}

TEST_F (FeatureGraphMatcherTest, CopiesUnderArbitraryRotations)
{
  for (const std::uint32_t seed : {5u, 6u}) {
    SCOPED_TRACE ("scene seed " + std::to_string (seed));
    ConstellationOptions options;
    options.seed = seed;
    const ConstellationScene scene = buildConstellationScene (rotatedCopies (seed), options);
    const auto graph = makeGraph (scene, 12);
    FeatureGraphMatcher matcher;
    const MatchRun run = runMatcher (matcher, graph);
    SCOPED_TRACE (describe (scene, *graph, run.result));
    ASSERT_TRUE (run.ok);
    expectWellFormed (run.result, *graph, matcher);
    ASSERT_EQ (run.result.sets.size (), 1u);
    const MatchedSet& set = run.result.sets.front ();
    ASSERT_EQ (set.instances.size (), 4u);
    for (const MatchedInstance& instance : set.instances)
      EXPECT_EQ (instance.num_matched, 12u);
    expectSetMatchesTruth (scene, *graph, set, 2.0, 0.01, 1.0, 1.0);
  }
}

TEST_F (FeatureGraphMatcherTest, MirroredCopyOnlyWithReflections)
{
  // Copy 0 and its mirror image (mirror across a tilted plane, then moved away).
  const std::vector<Eigen::Matrix4d> truth = {
      translation (0.0, 0.0, 0.0),
      mirrored (Eigen::Vector3d (1.0, 0.3, -0.2), rotationTranslation (40.0, Eigen::Vector3d (0.2, 1.0, 0.5), 2.6, 0.4, 0.0))};
  ConstellationOptions options;
  options.seed = 7;
  const ConstellationScene scene = buildConstellationScene (truth, options);
  ASSERT_LT ((scene.truth[1].topLeftCorner<3, 3> ().determinant ()), 0.0);
  const auto graph = makeGraph (scene, 12);
  const std::size_t m = static_cast<std::size_t> (options.motif_features);

  {
    SCOPED_TRACE ("reflections off");
    FeatureGraphMatcher matcher;
    const MatchRun run = runMatcher (matcher, graph);
    SCOPED_TRACE (describe (scene, *graph, run.result));
    ASSERT_TRUE (run.ok);
    expectWellFormed (run.result, *graph, matcher);
    // The mirror is not a rigid motion: no set relates the two copies beyond chance
    // coincidences of a few features.
    for (const MatchedSet& set : run.result.sets)
      for (const MatchedInstance& instance : set.instances)
        EXPECT_LT (instance.num_matched, m / 2) << "a proper motion matched half the mirror image";
  }
  {
    SCOPED_TRACE ("reflections on");
    FeatureGraphMatcher matcher;
    matcher.setAllowReflections (true);
    const MatchRun run = runMatcher (matcher, graph);
    SCOPED_TRACE (describe (scene, *graph, run.result));
    ASSERT_TRUE (run.ok);
    expectWellFormed (run.result, *graph, matcher);
    ASSERT_EQ (run.result.sets.size (), 1u);
    const MatchedSet& set = run.result.sets.front ();
    ASSERT_EQ (set.instances.size (), 2u);
    EXPECT_EQ (set.instances[1].num_matched, m);
    EXPECT_NEAR ((set.instances[1].transform.topLeftCorner<3, 3> ().determinant ()), -1.0, 1e-6);
    expectSetMatchesTruth (scene, *graph, set, 2.0, 0.01, 1.0, 1.0);
    ASSERT_EQ (run.symmetry.instance_sets.size (), 1u);
    ASSERT_EQ (run.symmetry.instance_sets[0].instances.size (), 2u);
    EXPECT_TRUE (run.symmetry.instance_sets[0].instances[1].isReflection ());
  }
}

TEST_F (FeatureGraphMatcherTest, ProperAndMirroredCopies)
{
  // Copies 0 and 1 are related by a rotation, copy 2 is a mirror image of both.
  std::mt19937 rng (8);
  const std::vector<Eigen::Matrix4d> truth = {
      translation (0.0, 0.0, 0.0), randomRotationTranslation (rng, 2.6, 0.0, 0.2),
      mirrored (Eigen::Vector3d (0.1, 1.0, 0.4), randomRotationTranslation (rng, 0.3, 2.7, 0.0))};
  ConstellationOptions options;
  options.seed = 9;
  const ConstellationScene scene = buildConstellationScene (truth, options);
  const auto graph = makeGraph (scene, 12);
  const std::size_t m = static_cast<std::size_t> (options.motif_features);

  {
    SCOPED_TRACE ("reflections off");
    FeatureGraphMatcher matcher;
    const MatchRun run = runMatcher (matcher, graph);
    SCOPED_TRACE (describe (scene, *graph, run.result));
    ASSERT_TRUE (run.ok);
    expectWellFormed (run.result, *graph, matcher);
    const int main = largestSet (run.result);
    ASSERT_GE (main, 0);
    const MatchedSet& set = run.result.sets[static_cast<std::size_t> (main)];
    // The proper pair, whole; the mirror image, if at all, only as a chance partial match.
    std::vector<const MatchedInstance*> whole;
    const std::vector<InstanceTruth> t = analyse (scene, *graph, set);
    for (std::size_t j = 0; j < set.instances.size (); ++j) {
      if (t[j].copy == 2) {
        EXPECT_LT (set.instances[j].num_matched, m / 2) << "the mirror image matched properly";
      }
      else
        whole.push_back (&set.instances[j]);
    }
    ASSERT_EQ (whole.size (), 2u);
    for (const MatchedInstance* instance : whole)
      EXPECT_EQ (instance->num_matched, m);
    std::set<int> copies;
    for (std::size_t j = 0; j < set.instances.size (); ++j)
      if (t[j].copy != 2) {
        copies.insert (t[j].copy);
        EXPECT_NEAR (t[j].determinant, 1.0, 1e-6);
        if (t[0].copy != 2) {
          EXPECT_LT (t[j].rotation_error_deg, 2.0);
          EXPECT_LT (t[j].translation_error, 0.01);
        }
      }
    EXPECT_EQ (copies, (std::set<int>{0, 1}));
  }
  {
    SCOPED_TRACE ("reflections on");
    FeatureGraphMatcher matcher;
    matcher.setAllowReflections (true);
    const MatchRun run = runMatcher (matcher, graph);
    SCOPED_TRACE (describe (scene, *graph, run.result));
    ASSERT_TRUE (run.ok);
    expectWellFormed (run.result, *graph, matcher);
    ASSERT_EQ (run.result.sets.size (), 1u);
    const MatchedSet& set = run.result.sets.front ();
    ASSERT_EQ (set.instances.size (), 3u);
    for (const MatchedInstance& instance : set.instances)
      EXPECT_EQ (instance.num_matched, m);
    // Signs of the determinants follow the truth (checked in expectSetMatchesTruth): the
    // mirror image is det -1 from a proper urshape, the proper copies det -1 from a mirrored one.
    expectSetMatchesTruth (scene, *graph, set, 2.0, 0.01, 1.0, 1.0);
    EXPECT_EQ (copiesOf (scene, *graph, set), (std::set<int>{0, 1, 2}));
  }
}

TEST_F (FeatureGraphMatcherTest, LatticeOfCellsGivesOneInstancePerCell)
{
  // 5 x 4 cells. Seeds 10-17, plus 100 and 104, which a sweep over 100-109 found to give
  // urshapes made of half of two neighbouring cells.
  expectOneInstancePerCell (5, 4, {10u, 11u, 12u, 13u, 14u, 15u, 16u, 17u, 100u, 104u}, 2);
}

TEST_F (FeatureGraphMatcherTest, LargeLatticeFindsEveryCell)
{
  // 12 x 8 cells: more instances than feature expansion tries every proposal against, so the
  // sites come from a spread of instances and are ranked on a sample of them.
  expectOneInstancePerCell (12, 8, {10u, 11u, 12u}, 4);
}

TEST_F (FeatureGraphMatcherTest, DropoutAndOutliers)
{
  // 6 rotated copies of a 15-feature motif, 20 % of the features dropped, 20 % outliers.
  // Seed 100 (from a sweep over 100-109) gave a spurious set of 3-feature instances with
  // wrong correspondences.
  for (const std::uint32_t seed : {11u, 12u, 100u}) {
    SCOPED_TRACE ("scene seed " + std::to_string (seed));
    ConstellationOptions options;
    options.seed = seed;
    options.motif_features = 15;
    options.dropout = 0.2;
    options.outlier_share = 0.2;
    const ConstellationScene scene = buildConstellationScene (rotatedCopies (seed + 1, 6), options);
    const auto graph = makeGraph (scene, 20);
    FeatureGraphMatcher matcher;
    const MatchRun run = runMatcher (matcher, graph);
    SCOPED_TRACE (describe (scene, *graph, run.result));
    ASSERT_TRUE (run.ok);
    expectWellFormed (run.result, *graph, matcher);
    const int main = largestSet (run.result);
    ASSERT_GE (main, 0);
    const MatchedSet& set = run.result.sets[static_cast<std::size_t> (main)];
    EXPECT_GE (set.instances.size (), 5u) << "most of the 6 copies";
    expectSetMatchesTruth (scene, *graph, set, 2.0, 0.01, 0.9, 0.9);
    // Every set, not only the largest, is made of true copies with correct correspondences.
    for (std::size_t s = 0; s < run.result.sets.size (); ++s) {
      SCOPED_TRACE ("set " + std::to_string (s));
      expectSetMatchesTruth (scene, *graph, run.result.sets[s], 2.0, 0.01, 0.9, 0.9);
    }
    // Most of the surviving copy features are found, few outliers are taken.
    int matched_copy = 0, matched_outliers = 0;
    for (const MatchedSet& s : run.result.sets)
      for (const MatchedInstance& instance : s.instances)
        for (const int node : instance.features)
          if (node >= 0)
            ++(scene.copy_of[static_cast<std::size_t> (node)] >= 0 ? matched_copy : matched_outliers);
    int copy_nodes = 0;
    for (const int size : scene.copy_sizes)
      copy_nodes += size;
    EXPECT_GE (matched_copy, copy_nodes * 6 / 10) << matched_copy << " of " << copy_nodes;
    EXPECT_LE (matched_outliers, std::max (1, matched_copy / 20));
  }
}

TEST_F (FeatureGraphMatcherTest, NoisyPositionsNormalsAndDescriptors)
{
  // (scene seed, rotations seed); 105 and 107 come from a sweep over 100-109, where one copy
  // was reported as two instances.
  const std::vector<std::pair<std::uint32_t, std::uint32_t>> seeds = {{13u, 14u}, {105u, 107u}, {107u, 109u}};
  for (const auto& [seed, rotations] : seeds) {
    SCOPED_TRACE ("scene seed " + std::to_string (seed));
    ConstellationOptions options;
    options.seed = seed;
    options.position_noise = 0.01;      // 5 % of the feature scale, 1 % of the motif
    options.normal_noise_deg = 3.0;
    options.descriptor_noise = 0.02;    // random descriptors are ~1.6 apart
    const ConstellationScene scene = buildConstellationScene (rotatedCopies (rotations), options);
    const auto graph = makeGraph (scene, 12);
    FeatureGraphMatcher matcher;
    const MatchRun run = runMatcher (matcher, graph);
    SCOPED_TRACE (describe (scene, *graph, run.result));
    ASSERT_TRUE (run.ok);
    expectWellFormed (run.result, *graph, matcher);
    ASSERT_EQ (run.result.sets.size (), 1u);
    const MatchedSet& set = run.result.sets.front ();
    ASSERT_EQ (set.instances.size (), 4u);
    for (const MatchedInstance& instance : set.instances) {
      EXPECT_GE (instance.num_matched, 10u);
      EXPECT_LT (instance.rms, 0.05);
    }
    expectSetMatchesTruth (scene, *graph, set, 5.0, 0.05, 1.0, 1.0);
  }
}

namespace {

/** \a scene with every copy keeping only \a keep of the motif's features, a different random
  * subset per copy (drawn with \a seed); outliers are kept. Nodes are renumbered. */
ConstellationScene
keepSubsetPerCopy (const ConstellationScene& scene, int keep, std::uint32_t seed)
{
  const int m = static_cast<int> (scene.motif_positions.size ());
  std::mt19937 rng (seed);
  std::vector<std::vector<bool>> kept (scene.truth.size (), std::vector<bool> (static_cast<std::size_t> (m), false));
  for (auto& copy : kept) {
    std::vector<int> order (static_cast<std::size_t> (m));
    std::iota (order.begin (), order.end (), 0);
    std::shuffle (order.begin (), order.end (), rng);
    for (int k = 0; k < keep && k < m; ++k)
      copy[static_cast<std::size_t> (order[static_cast<std::size_t> (k)])] = true;
  }
  ConstellationScene out = scene;
  out.nodes.clear ();
  out.copy_of.clear ();
  out.motif_feature.clear ();
  out.copy_sizes.assign (scene.truth.size (), 0);
  for (std::size_t i = 0; i < scene.nodes.size (); ++i) {
    const int c = scene.copy_of[i], f = scene.motif_feature[i];
    if (c >= 0 && !kept[static_cast<std::size_t> (c)][static_cast<std::size_t> (f)])
      continue;
    out.nodes.push_back (scene.nodes[i]);
    out.nodes.back ().source_index = static_cast<int> (out.nodes.size ()) - 1;
    out.copy_of.push_back (c);
    out.motif_feature.push_back (f);
    if (c >= 0)
      ++out.copy_sizes[static_cast<std::size_t> (c)];
  }
  return out;
}

} // namespace

TEST_F (FeatureGraphMatcherTest, UrshapeGainsSitesTheFirstInstanceLacks)
{
  // 8 rotated copies of a 12-feature motif, far apart; every copy keeps its own random 8 of
  // the 12 features (67 %), so no copy has the whole motif and the first instance lacks
  // features that other copies have: those must still become sites of the urshape.
  // Seeds 1-60 were swept (urshapes of 8-12 sites, 1-4 more than the first instance has);
  // seed 30 is the one that gives a second set (of copies 4, 5, 7).
  const int copies = 8, motif = 12, keep = 8;
  for (const std::uint32_t seed : {1u, 2u, 3u, 4u, 30u}) {
    SCOPED_TRACE ("scene seed " + std::to_string (seed));
    ConstellationOptions options;
    options.seed = seed;
    options.motif_features = motif;
    const ConstellationScene scene =
        keepSubsetPerCopy (buildConstellationScene (rotatedCopies (seed + 100, copies, 4.0), options), keep, seed + 200);
    ASSERT_EQ (scene.nodes.size (), static_cast<std::size_t> (copies * keep));
    const auto graph = makeGraph (scene, 12);
    FeatureGraphMatcher matcher;
    const MatchRun run = runMatcher (matcher, graph);
    SCOPED_TRACE (describe (scene, *graph, run.result));
    ASSERT_TRUE (run.ok);
    // (c) structural invariants.
    expectWellFormed (run.result, *graph, matcher);
    // Features that only a few copies share may form a further, smaller set of those copies
    // (a site needs the feature support share, 4 of the 8); every set must still be true.
    for (std::size_t s = 0; s < run.result.sets.size (); ++s) {
      SCOPED_TRACE ("set " + std::to_string (s));
      expectSetMatchesTruth (scene, *graph, run.result.sets[s], 1.0, 0.01, 1.0, 1.0);
    }
    const int main = largestSet (run.result);
    ASSERT_GE (main, 0);
    const MatchedSet& set = run.result.sets[static_cast<std::size_t> (main)];

    // (a) every copy is an instance, with the true transform and correspondences.
    ASSERT_EQ (set.instances.size (), static_cast<std::size_t> (copies));
    std::set<int> all;
    for (int c = 0; c < copies; ++c)
      all.insert (c);
    EXPECT_EQ (copiesOf (scene, *graph, set), all);

    // (b) the urshape has more sites than the first instance has features ...
    const MatchedInstance& first = set.instances.front ();
    const std::size_t sites = first.features.size ();
    EXPECT_GT (sites, first.num_matched) << "no site was added from another copy";
    EXPECT_LE (first.num_matched, static_cast<std::size_t> (keep));
    EXPECT_LE (sites, static_cast<std::size_t> (motif));
    // ... and each site is one motif feature in every instance that has it; the sites the
    // first instance lacks are features its copy really does not have.
    const int first_copy = analyse (scene, *graph, set).front ().copy;
    ASSERT_GE (first_copy, 0);
    std::set<int> first_copy_features;
    for (std::size_t i = 0; i < scene.nodes.size (); ++i)
      if (scene.copy_of[i] == first_copy)
        first_copy_features.insert (scene.motif_feature[i]);
    std::set<int> site_features;
    for (std::size_t s = 0; s < sites; ++s) {
      std::set<int> features;
      std::size_t holders = 0;
      for (const MatchedInstance& instance : set.instances)
        if (instance.features[s] >= 0) {
          features.insert (scene.motif_feature[static_cast<std::size_t> (instance.features[s])]);
          ++holders;
        }
      ASSERT_EQ (features.size (), 1u) << "site " << s << " pairs different motif features";
      EXPECT_GE (holders, 2u) << "site " << s;
      const int feature = *features.begin ();
      EXPECT_TRUE (site_features.insert (feature).second) << "motif feature " << feature << " is two sites";
      if (first.features[s] < 0) {
        EXPECT_EQ (first_copy_features.count (feature), 0u)
            << "site " << s << " (motif feature " << feature << ") was in the first copy but not matched";
      }
    }
  }
}

TEST_F (FeatureGraphMatcherTest, NoRepetitionGivesNoInstanceSet)
{
  // The layout of TranslatedCopies, but every box has its own random motif.
  for (const std::uint32_t seed : {15u, 16u, 17u, 18u}) {
    SCOPED_TRACE ("scene seed " + std::to_string (seed));
    ConstellationOptions options;
    options.seed = seed;
    const ConstellationScene scene = buildRandomScene (translatedCopies (), options);
    const auto graph = makeGraph (scene, 12);
    FeatureGraphMatcher matcher;
    const MatchRun run = runMatcher (matcher, graph);
    SCOPED_TRACE (describe (scene, *graph, run.result));
    ASSERT_TRUE (run.ok);
    EXPECT_TRUE (run.result.converged);
    EXPECT_TRUE (run.result.sets.empty ());
    EXPECT_TRUE (run.symmetry.instance_sets.empty ());
    EXPECT_EQ (run.symmetry.numInstances (), 0u);
  }
}

TEST_F (FeatureGraphMatcherTest, FeaturesWithoutDescriptorNeverMatch)
{
  // Three copies, but copy 1 has no descriptors: only copies 0 and 2 form the set.
  std::mt19937 rng (17);
  const std::vector<Eigen::Matrix4d> truth = {translation (0, 0, 0), randomRotationTranslation (rng, 2.5, 0, 0),
                                              randomRotationTranslation (rng, 0, 2.5, 0)};
  ConstellationOptions options;
  options.seed = 17;
  ConstellationScene scene = buildConstellationScene (truth, options);
  for (std::size_t i = 0; i < scene.nodes.size (); ++i)
    if (scene.copy_of[i] == 1)
      scene.nodes[i].descriptor.clear ();
  const auto graph = makeGraph (scene, 12);
  FeatureGraphMatcher matcher;
  const MatchRun run = runMatcher (matcher, graph);
  SCOPED_TRACE (describe (scene, *graph, run.result));
  ASSERT_TRUE (run.ok);
  expectWellFormed (run.result, *graph, matcher);
  ASSERT_EQ (run.result.sets.size (), 1u);
  for (const MatchedInstance& instance : run.result.sets[0].instances)
    for (const int node : instance.features)
      if (node >= 0) {
        EXPECT_TRUE (graph->node (static_cast<std::size_t> (node)).hasDescriptor ());
      }
  EXPECT_EQ (copiesOf (scene, *graph, run.result.sets[0]), (std::set<int>{0, 2}));
  expectSetMatchesTruth (scene, *graph, run.result.sets[0], 2.0, 0.01, 1.0, 1.0);
}

TEST_F (FeatureGraphMatcherTest, MinInstancesAndMinFeaturesAreRespected)
{
  ConstellationOptions options;
  options.seed = 18;
  const std::vector<Eigen::Matrix4d> truth = {translation (0, 0, 0), translation (2.4, 0.3, 0),
                                              translation (0.2, 2.5, 0.1)};
  const ConstellationScene scene = buildConstellationScene (truth, options);
  const auto graph = makeGraph (scene, 12);
  {
    FeatureGraphMatcher matcher;
    const MatchRun run = runMatcher (matcher, graph);
    SCOPED_TRACE (describe (scene, *graph, run.result));
    ASSERT_TRUE (run.ok);
    ASSERT_EQ (run.result.sets.size (), 1u);
    EXPECT_EQ (run.result.sets[0].instances.size (), 3u);
  }
  {
    FeatureGraphMatcher matcher;
    matcher.setMinInstances (4);   // only 3 copies exist
    const MatchRun run = runMatcher (matcher, graph);
    SCOPED_TRACE (describe (scene, *graph, run.result));
    ASSERT_TRUE (run.ok);
    EXPECT_TRUE (run.result.sets.empty ());
  }
  {
    FeatureGraphMatcher matcher;
    matcher.setMinFeatures (options.motif_features + 1);   // larger than the motif
    const MatchRun run = runMatcher (matcher, graph);
    SCOPED_TRACE (describe (scene, *graph, run.result));
    ASSERT_TRUE (run.ok);
    EXPECT_TRUE (run.result.sets.empty ());
  }
}

TEST_F (FeatureGraphMatcherTest, SymmetrySetMirrorsTheResult)
{
  ConstellationOptions options;
  options.seed = 19;
  ConstellationScene scene = buildConstellationScene (rotatedCopies (20, 3), options);
  for (FeatureNode& node : scene.nodes)   // keypoint indices differ from graph node indices
    node.source_index += 1000;
  const auto graph = makeGraph (scene, 12);
  FeatureGraphMatcher matcher;
  const MatchRun run = runMatcher (matcher, graph);
  SCOPED_TRACE (describe (scene, *graph, run.result));
  ASSERT_TRUE (run.ok);
  ASSERT_EQ (run.result.sets.size (), 1u);
  ASSERT_EQ (run.symmetry.instance_sets.size (), run.result.sets.size ());
  EXPECT_EQ (run.symmetry.validate (), "");
  EXPECT_EQ (run.symmetry.numInstances (), 3u);
  for (std::size_t s = 0; s < run.result.sets.size (); ++s) {
    const MatchedSet& matched = run.result.sets[s];
    const auto& set = run.symmetry.instance_sets[s];
    EXPECT_GE (set.id, 1);
    ASSERT_EQ (set.instances.size (), matched.instances.size ());
    for (std::size_t j = 0; j < set.instances.size (); ++j) {
      const auto& instance = set.instances[j];
      EXPECT_GE (instance.id, 1);
      EXPECT_TRUE (instance.transform.isApprox (matched.instances[j].transform, 1e-12) ||
                   instance.transform == matched.instances[j].transform);
      EXPECT_TRUE (instance.point_indices.empty ());
      ASSERT_EQ (instance.feature_indices.size (), matched.instances[j].features.size ());
      for (std::size_t k = 0; k < instance.feature_indices.size (); ++k) {
        const int node = matched.instances[j].features[k];
        const int expected = node < 0 ? -1 : graph->node (static_cast<std::size_t> (node)).source_index;
        EXPECT_EQ (instance.feature_indices[k], expected);
      }
      // score = share of the urshape matched
      EXPECT_NEAR (instance.score,
                   double (matched.instances[j].num_matched) / double (matched.instances[0].features.size ()),
                   1e-9);
    }
    EXPECT_EQ (set.instances[0].transform, Eigen::Matrix4d::Identity ());
  }
  // A second match overwrites, never appends.
  SymmetrySet again = run.symmetry;
  ASSERT_TRUE (matcher.match (again));
  EXPECT_EQ (again.instance_sets.size (), run.symmetry.instance_sets.size ());
  EXPECT_EQ (again.numInstances (), run.symmetry.numInstances ());
}

// ---------------------------------------------------------------------------------------------
// Determinism.

namespace {

void
expectIdentical (const MatchResult& a, const MatchResult& b)
{
  EXPECT_EQ (a.converged, b.converged);
  EXPECT_EQ (a.score, b.score);
  EXPECT_EQ (a.best_iteration, b.best_iteration);
  EXPECT_EQ (a.iteration_scores, b.iteration_scores);
  EXPECT_EQ (a.candidate_edge_pairs, b.candidate_edge_pairs);
  EXPECT_EQ (a.descriptor_tolerance, b.descriptor_tolerance);
  ASSERT_EQ (a.sets.size (), b.sets.size ());
  for (std::size_t s = 0; s < a.sets.size (); ++s) {
    EXPECT_EQ (a.sets[s].seed_a, b.sets[s].seed_a);
    EXPECT_EQ (a.sets[s].seed_b, b.sets[s].seed_b);
    ASSERT_EQ (a.sets[s].instances.size (), b.sets[s].instances.size ());
    for (std::size_t j = 0; j < a.sets[s].instances.size (); ++j) {
      const MatchedInstance& x = a.sets[s].instances[j];
      const MatchedInstance& y = b.sets[s].instances[j];
      EXPECT_EQ (x.features, y.features) << "set " << s << " instance " << j;
      EXPECT_EQ (x.transform, y.transform) << "set " << s << " instance " << j << " (bitwise)";
      EXPECT_EQ (x.num_matched, y.num_matched);
      EXPECT_EQ (x.rms, y.rms);
    }
  }
}

} // namespace

TEST_F (FeatureGraphMatcherTest, SameSeedSameResultAtAnyThreadCount)
{
  ConstellationOptions options;
  options.seed = 21;
  options.motif_features = 15;
  options.dropout = 0.2;
  options.outlier_share = 0.2;
  options.position_noise = 0.005;
  options.descriptor_noise = 0.02;
  const ConstellationScene scene = buildConstellationScene (rotatedCopies (22, 6), options);
  const auto graph = makeGraph (scene, 20);

  MatchResult reference;
  for (const unsigned int threads : {1u, 2u, 2u, 1u}) {
    SCOPED_TRACE ("threads " + std::to_string (threads));
    FeatureGraphMatcher matcher;
    matcher.setSeed (42);
    matcher.setNumberOfThreads (threads);
    const MatchRun run = runMatcher (matcher, graph);
    ASSERT_TRUE (run.ok);
    ASSERT_FALSE (run.result.sets.empty ()) << describe (scene, *graph, run.result);
    if (reference.iteration_scores.empty ())
      reference = run.result;
    else
      expectIdentical (reference, run.result);
  }
  EXPECT_EQ (reference.iteration_scores.size (), 10u);
}

// ---------------------------------------------------------------------------------------------
// Failure modes, callbacks.

TEST_F (FeatureGraphMatcherTest, NoInputGraphReturnsFalse)
{
  pcl::console::setVerbosityLevel (pcl::console::L_ALWAYS);   // the expected PCL_ERROR
  FeatureGraphMatcher matcher;
  SymmetrySet symmetry;
  symmetry.instance_sets.resize (2);   // stale content is cleared
  EXPECT_FALSE (matcher.match (symmetry));
  EXPECT_FALSE (matcher.getResult ().converged);
  EXPECT_TRUE (matcher.getResult ().sets.empty ());
  EXPECT_TRUE (symmetry.instance_sets.empty ());
  matcher.setInputGraph (nullptr);
  EXPECT_FALSE (matcher.match (symmetry));
}

TEST_F (FeatureGraphMatcherTest, EmptyGraphGivesEmptyResult)
{
  FeatureGraphMatcher matcher;
  matcher.setInputGraph (std::make_shared<FeatureGraph> ());
  SymmetrySet symmetry;
  EXPECT_TRUE (matcher.match (symmetry));
  EXPECT_TRUE (matcher.getResult ().converged);
  EXPECT_TRUE (matcher.getResult ().sets.empty ());
  EXPECT_TRUE (symmetry.instance_sets.empty ());

  // A built graph with nodes but no edges: nothing to match either.
  auto lonely = std::make_shared<FeatureGraph> ();
  lonely->buildFromEdges (buildConstellationScene ({translation (0, 0, 0), translation (3, 0, 0)}).nodes, {});
  matcher.setInputGraph (lonely);
  EXPECT_TRUE (matcher.match (symmetry));
  EXPECT_TRUE (matcher.getResult ().sets.empty ());
}

TEST_F (FeatureGraphMatcherTest, BadParametersThrow)
{
  FeatureGraphMatcher matcher;
  const double nan = std::numeric_limits<double>::quiet_NaN ();
  EXPECT_THROW (matcher.setEpsilon (0.0), ParameterError);
  EXPECT_THROW (matcher.setEpsilon (-1.0), ParameterError);
  EXPECT_THROW (matcher.setEpsilon (nan), ParameterError);
  EXPECT_THROW (matcher.setPositionTolerance (0.0), ParameterError);
  EXPECT_THROW (matcher.setPositionTolerance (-0.5), ParameterError);
  EXPECT_THROW (matcher.setNormalTolerance (0.0), ParameterError);
  EXPECT_THROW (matcher.setNormalTolerance (180.5), ParameterError);
  EXPECT_THROW (matcher.setNormalTolerance (nan), ParameterError);
  EXPECT_THROW (matcher.setDescriptorTolerance (-0.1), ParameterError);
  EXPECT_THROW (matcher.setScaleTolerance (-1.0), ParameterError);
  EXPECT_THROW (matcher.setNumberOfIterations (0), ParameterError);
  EXPECT_THROW (matcher.setMinInstances (1), ParameterError);
  EXPECT_THROW (matcher.setMinFeatures (1), ParameterError);
  EXPECT_THROW (matcher.setFeatureSupport (0.0), ParameterError);
  EXPECT_THROW (matcher.setFeatureSupport (1.01), ParameterError);
  EXPECT_THROW (matcher.setInstanceSearchEdges (-1), ParameterError);
  EXPECT_THROW (matcher.setSeedEdgesPerFeature (-1), ParameterError);

  // A rejected value leaves the defaults, as documented.
  EXPECT_EQ (matcher.getEpsilon (), 1.0);
  EXPECT_EQ (matcher.getPositionTolerance (), 0.5);
  EXPECT_EQ (matcher.getNormalTolerance (), 30.0);
  EXPECT_EQ (matcher.getDescriptorTolerance (), 0.0);
  EXPECT_EQ (matcher.getScaleTolerance (), 0.75);
  EXPECT_EQ (matcher.getNumberOfIterations (), 10);
  EXPECT_EQ (matcher.getMinInstances (), 2);
  EXPECT_EQ (matcher.getMinFeatures (), 4);
  EXPECT_EQ (matcher.getFeatureSupport (), 0.5);
  EXPECT_EQ (matcher.getInstanceSearchEdges (), 64);
  EXPECT_EQ (matcher.getSeedEdgesPerFeature (), 1);
  EXPECT_EQ (matcher.getMaxSeedFailures (), 50);
  EXPECT_EQ (matcher.getSeed (), 1u);
  EXPECT_FALSE (matcher.getAllowReflections ());

  // The boundaries of the documented ranges are accepted.
  EXPECT_NO_THROW (matcher.setNormalTolerance (180.0));
  EXPECT_NO_THROW (matcher.setDescriptorTolerance (0.0));
  EXPECT_NO_THROW (matcher.setScaleTolerance (0.0));
  EXPECT_NO_THROW (matcher.setNumberOfIterations (1));
  EXPECT_NO_THROW (matcher.setMinInstances (2));
  EXPECT_NO_THROW (matcher.setMinFeatures (2));
  EXPECT_NO_THROW (matcher.setFeatureSupport (1.0));
  EXPECT_NO_THROW (matcher.setInstanceSearchEdges (0));
  EXPECT_NO_THROW (matcher.setSeedEdgesPerFeature (0));
  EXPECT_NO_THROW (matcher.setEpsilon (0.5));
  EXPECT_EQ (matcher.getNormalTolerance (), 180.0);
  EXPECT_EQ (matcher.getFeatureSupport (), 1.0);
  EXPECT_EQ (matcher.getEpsilon (), 0.5);
}

TEST_F (FeatureGraphMatcherTest, ProgressCallbackAndCancel)
{
  ConstellationOptions options;
  options.seed = 23;
  const ConstellationScene scene = buildConstellationScene (rotatedCopies (24, 3), options);
  const auto graph = makeGraph (scene, 12);

  std::vector<double> reported;
  FeatureGraphMatcher matcher;
  matcher.setProgressCallback ([&reported] (double progress) {
    reported.push_back (progress);
    return true;
  });
  const MatchRun run = runMatcher (matcher, graph);
  ASSERT_TRUE (run.ok);
  ASSERT_FALSE (reported.empty ());
  EXPECT_LE (reported.size (), static_cast<std::size_t> (matcher.getNumberOfIterations ()) + 1);
  EXPECT_TRUE (std::is_sorted (reported.begin (), reported.end ()));
  for (const double p : reported) {
    EXPECT_GE (p, 0.0);
    EXPECT_LE (p, 1.0);
  }
  EXPECT_DOUBLE_EQ (reported.back (), 1.0);

  pcl::console::setVerbosityLevel (pcl::console::L_ALWAYS);
  FeatureGraphMatcher cancelling;
  cancelling.setProgressCallback ([] (double) { return false; });
  SymmetrySet symmetry;
  cancelling.setInputGraph (graph);
  EXPECT_FALSE (cancelling.match (symmetry));
  EXPECT_TRUE (symmetry.instance_sets.empty ());
}

TEST_F (FeatureGraphMatcherTest, VerifierCanRejectEveryCandidate)
{
  ConstellationOptions options;
  options.seed = 25;
  const ConstellationScene scene = buildConstellationScene (rotatedCopies (26, 3), options);
  const auto graph = makeGraph (scene, 12);
  std::atomic<int> calls{0};
  FeatureGraphMatcher matcher;
  matcher.setCandidateVerifier ([&calls] (Eigen::Matrix4d&, const std::vector<int>& source,
                                          const std::vector<int>& target) {
    EXPECT_EQ (source.size (), target.size ());
    ++calls;
    return false;
  });
  const MatchRun run = runMatcher (matcher, graph);
  SCOPED_TRACE (describe (scene, *graph, run.result));
  ASSERT_TRUE (run.ok);
  EXPECT_GT (calls.load (), 0);
  EXPECT_TRUE (run.result.sets.empty ());
  EXPECT_TRUE (run.symmetry.instance_sets.empty ());
}
