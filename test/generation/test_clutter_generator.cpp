#include "truth_checks.h"

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/generation/clutter_generator.h>
#include <pcl_symmetry/generation/relief_generator.h>

#include <gtest/gtest.h>
#include <omp.h>

using namespace pcl_symmetry;

namespace {

ClutterParameters
small (std::uint32_t seed = 1, std::size_t points = 40000)
{
  ClutterParameters parameters;
  parameters.seed = seed;
  parameters.num_points = points;
  return parameters;
}

} // namespace

TEST (ClutterGenerator, HasNoInstances)
{
  const GeneratedScene scene = generateClutter (small ());
  test::expectValidTruth (scene, "none");
  EXPECT_TRUE (scene.truth.instance_sets.empty ());
  EXPECT_EQ (0u, scene.truth.numInstances ());
  const auto labels = scene.truth.labels (scene.cloud->size ());
  EXPECT_EQ (static_cast<long> (labels.size ()), std::count (labels.begin (), labels.end (), 0u));
}

TEST (ClutterGenerator, SimilarToTheRelief)
{
  // Same plane, point count and amount of relief as the relief scene.
  ReliefParameters relief;
  relief.num_points = 40000;
  const GeneratedScene a = generateRelief (relief);
  const GeneratedScene b = generateClutter (small ());
  EXPECT_EQ (a.cloud->size (), b.cloud->size ());
  auto raised = [] (const GeneratedScene& scene) {
    std::size_t n = 0;
    for (const auto& p : *scene.cloud)
      n += p.z > 0.01f ? 1 : 0;
    return static_cast<double> (n);
  };
  EXPECT_GT (raised (b), 0.25 * raised (a));
  EXPECT_LT (raised (b), 4.0 * raised (a));
}

TEST (ClutterGenerator, DeterministicForASeedAndAnyThreadCount)
{
  const int threads = omp_get_max_threads ();
  omp_set_num_threads (1);
  const GeneratedScene one = generateClutter (small (7));
  omp_set_num_threads (std::max (2, threads));
  const GeneratedScene two = generateClutter (small (7));
  omp_set_num_threads (threads);
  test::expectIdentical (one, two);
  EXPECT_TRUE (test::pointsDiffer (one, generateClutter (small (8))));
}

TEST (ClutterGenerator, RejectsBadParameters)
{
  ClutterParameters parameters;
  parameters.min_glyph_radius = 0.6; // above max_glyph_radius
  EXPECT_THROW (parameters.validate (), ParameterError);
  parameters = ClutterParameters ();
  parameters.num_points = 5;
  EXPECT_THROW (generateClutter (parameters), ParameterError);
}
