/** Tests of SymmetricRegionGrowing: the growing stage alone, from given correct transforms.
  * The regions must match the true instances (scored with evaluateSymmetry), stay disjoint,
  * grow over holes, be the same at any thread count, and bad input must fail cleanly. */

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/evaluation/evaluate_symmetry.h>
#include <pcl_symmetry/generation/generate_scene.h>
#include <pcl_symmetry/segmentation/symmetric_region_growing.h>

#include <gtest/gtest.h>

#include <pcl/console/print.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>

#include <cmath>
#include <iostream>
#include <map>
#include <random>
#include <set>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

using pcl_symmetry::GrowingMethod;
using pcl_symmetry::SymmetricRegionGrowing;
using pcl_symmetry::SymmetrySet;

namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using Normals = pcl::PointCloud<pcl::Normal>;

struct Scene
{
  Cloud::Ptr cloud{new Cloud};
  Normals::Ptr normals{new Normals};
  SymmetrySet truth;
};

Scene
generated (const std::string& kind, std::size_t points, std::uint32_t seed = 1)
{
  pcl_symmetry::GenerateOptions options;
  options.seed = seed;
  options.num_points = points;
  const pcl_symmetry::GeneratedScene scene = pcl_symmetry::generateScene (kind, options);
  Scene out;
  for (const auto& p : *scene.cloud) {
    out.cloud->push_back (pcl::PointXYZ (p.x, p.y, p.z));
    out.normals->push_back (pcl::Normal (p.normal_x, p.normal_y, p.normal_z));
  }
  out.truth = scene.truth;
  return out;
}

/** The truth as growing seeds: its transforms, and as "features" a few points of every
  * instance (the points nearest to the images of a few reference points, as a matcher would
  * give corresponding features). */
SymmetrySet
seedsFromTruth (const Scene& scene, std::size_t features_per_instance = 4)
{
  SymmetrySet seeds = scene.truth;
  for (auto& set : seeds.instance_sets)
    for (auto& instance : set.instances) {
      instance.feature_indices.clear ();
      const std::size_t n = instance.point_indices.size ();
      for (std::size_t k = 0; k < features_per_instance && n > 0; ++k)
        instance.feature_indices.push_back (instance.point_indices[(2 * k + 1) * n / (2 * features_per_instance)]);
      instance.point_indices.clear ();
      instance.num_points = 0;
    }
  return seeds;
}

struct Grown
{
  SymmetrySet result;
  pcl_symmetry::GrowingStatistics statistics;
  std::vector<pcl::PointIndices> regions;
};

Grown
grow (const Scene& scene, const SymmetrySet& seeds, GrowingMethod method, bool with_normals = true)
{
  SymmetricRegionGrowing<pcl::PointXYZ, pcl::Normal> growing;
  growing.setInputCloud (scene.cloud);
  if (with_normals)
    growing.setInputNormals (scene.normals);
  growing.setSymmetry (seeds);
  growing.setMethod (method);
  Grown out;
  growing.extract (out.regions);
  out.result = growing.getResult ();
  out.statistics = growing.getStatistics ();
  return out;
}

pcl_symmetry::EvaluationResult
score (const Scene& scene, const SymmetrySet& result)
{
  return pcl_symmetry::evaluateSymmetry (scene.truth, result, *scene.cloud);
}

void
print (const std::string& what, const pcl_symmetry::EvaluationResult& e, const Grown& g)
{
  std::cout << what << ": recall " << e.instance_recall << ", precision " << e.precision
            << ", purity " << e.set_purity << ", transform error " << e.median_transform_error
            << " m; covered " << g.statistics.points_covered << ", accepted " << g.statistics.accepted
            << ", rejected " << g.statistics.rejected << ", holes " << g.statistics.holes
            << ", spacing " << g.statistics.spacing << ", noise " << g.statistics.noise
            << ", tolerance " << g.statistics.distance_tolerance << std::endl;
}

/** The true instances nobody found, with the share of their points the best predicted
  * instance holds (what a failing test prints). */
void
printMissed (const Scene& scene, const SymmetrySet& result)
{
  const std::vector<std::uint32_t> labels = result.labels (scene.cloud->size ());
  for (const auto& set : scene.truth.instance_sets)
    for (const auto& instance : set.instances) {
      std::map<std::uint32_t, std::size_t> count;
      for (const int p : instance.point_indices)
        ++count[labels[static_cast<std::size_t> (p)]];
      std::size_t best = 0;
      for (const auto& c : count)
        if (c.first != 0)
          best = std::max (best, c.second);
      const double share = instance.point_indices.empty () ? 1.0 : double (best) / instance.point_indices.size ();
      if (share < 0.5)
        std::cout << "  missed: set " << set.id << " (" << set.name << ") instance " << instance.id
                  << (instance.isReflection () ? " mirrored" : "") << ", " << instance.point_indices.size ()
                  << " points, best share " << share << ", unlabelled " << count[0] << std::endl;
    }
}

} // namespace

TEST (SymmetricRegionGrowing, FacadeFromTrueTransformsPointWise)
{
  const Scene scene = generated ("facade", 100000);
  const Grown g = grow (scene, seedsFromTruth (scene), GrowingMethod::point_wise);
  const auto e = score (scene, g.result);
  print ("facade point-wise", e, g);
  printMissed (scene, g.result);
  EXPECT_EQ (g.statistics.method, GrowingMethod::point_wise);
  EXPECT_GE (e.instance_recall, 0.9);
  EXPECT_GE (e.precision, 0.9);
  EXPECT_GE (e.set_purity, 0.9);
  EXPECT_LE (e.median_transform_error, 0.02);  // ICP refinement keeps the true transforms
  EXPECT_EQ (g.result.validate (scene.cloud->size ()), "");
}

TEST (SymmetricRegionGrowing, FacadeFromTrueTransformsGrid)
{
  const Scene scene = generated ("facade", 100000);
  const Grown g = grow (scene, seedsFromTruth (scene), GrowingMethod::grid);
  const auto e = score (scene, g.result);
  print ("facade grid", e, g);
  EXPECT_EQ (g.statistics.method, GrowingMethod::grid);
  EXPECT_GE (e.instance_recall, 0.9);
  EXPECT_GE (e.precision, 0.9);
  EXPECT_GE (e.set_purity, 0.9);
  EXPECT_LE (e.median_transform_error, 0.02);  // ICP refinement keeps the true transforms
  EXPECT_EQ (g.result.validate (scene.cloud->size ()), "");
}

TEST (SymmetricRegionGrowing, ReliefFromTrueTransforms)
{
  const Scene scene = generated ("relief", 100000);
  for (const GrowingMethod method : {GrowingMethod::point_wise, GrowingMethod::grid}) {
    const Grown g = grow (scene, seedsFromTruth (scene), method, false);
    const auto e = score (scene, g.result);
    print ("relief " + pcl_symmetry::toString (method), e, g);
    EXPECT_GE (e.instance_recall, 0.9) << pcl_symmetry::toString (method);
    EXPECT_GE (e.precision, 0.9) << pcl_symmetry::toString (method);
    EXPECT_EQ (g.result.validate (scene.cloud->size ()), "");
  }
}

TEST (SymmetricRegionGrowing, GrowsOverAHoleInOneInstance)
{
  const Scene full = generated ("facade", 100000);
  // Cut a hole of 0.25 m radius into the middle of the first window's points.
  const auto& window = full.truth.instance_sets.front ().instances[1];
  const Eigen::Vector3f centre =
      (*full.cloud)[window.point_indices[window.point_indices.size () / 2]].getVector3fMap ();
  Scene holed;
  std::vector<int> new_index (full.cloud->size (), -1);
  for (std::size_t i = 0; i < full.cloud->size (); ++i) {
    if (((*full.cloud)[i].getVector3fMap () - centre).norm () < 0.25f)
      continue;
    new_index[i] = static_cast<int> (holed.cloud->size ());
    holed.cloud->push_back ((*full.cloud)[i]);
    holed.normals->push_back ((*full.normals)[i]);
  }
  ASSERT_LT (holed.cloud->size (), full.cloud->size ());
  holed.truth = full.truth;
  holed.truth.num_input_points = holed.cloud->size ();
  for (auto& set : holed.truth.instance_sets)
    for (auto& instance : set.instances) {
      std::vector<int> kept;
      for (const int p : instance.point_indices)
        if (new_index[static_cast<std::size_t> (p)] >= 0)
          kept.push_back (new_index[static_cast<std::size_t> (p)]);
      instance.point_indices = kept;
      instance.num_points = kept.size ();
    }
  const Grown g = grow (holed, seedsFromTruth (holed), GrowingMethod::grid);
  const auto e = score (holed, g.result);
  print ("facade with a hole", e, g);
  printMissed (holed, g.result);
  EXPECT_GE (e.instance_recall, 0.9);
  // The holed window itself: most of its remaining points are found, on both sides of the hole.
  const auto labels = g.result.labels (holed.cloud->size ());
  const auto& holed_window = holed.truth.instance_sets.front ().instances[1];
  std::size_t labelled = 0;
  for (const int p : holed_window.point_indices)
    labelled += labels[static_cast<std::size_t> (p)] != 0 ? 1 : 0;
  EXPECT_GE (static_cast<double> (labelled), 0.8 * holed_window.point_indices.size ());
  EXPECT_GT (g.statistics.holes, 0u);
}

TEST (SymmetricRegionGrowing, RegionsAreDisjointAndTheSameAtAnyThreadCount)
{
  const Scene scene = generated ("facade", 60000, 4);
  const SymmetrySet seeds = seedsFromTruth (scene);
  for (const GrowingMethod method : {GrowingMethod::point_wise, GrowingMethod::grid}) {
#ifdef _OPENMP
    omp_set_num_threads (1);
#endif
    const Grown one = grow (scene, seeds, method);
#ifdef _OPENMP
    omp_set_num_threads (2);
#endif
    const Grown two = grow (scene, seeds, method);
    ASSERT_FALSE (one.regions.empty ());
    EXPECT_EQ (one.result.labels (scene.cloud->size ()), two.result.labels (scene.cloud->size ()));
    std::set<int> seen;
    for (const auto& region : two.regions)
      for (const int p : region.indices)
        EXPECT_TRUE (seen.insert (p).second) << "point " << p << " in two regions";
    EXPECT_EQ (seen.size (), two.statistics.points_covered);
  }
}

TEST (SymmetricRegionGrowing, BadInputGivesEmptyRegions)
{
  pcl::console::setVerbosityLevel (pcl::console::L_ALWAYS);
  SymmetricRegionGrowing<pcl::PointXYZ, pcl::Normal> growing;
  std::vector<pcl::PointIndices> regions (3);
  growing.extract (regions);  // no input
  EXPECT_TRUE (regions.empty ());

  growing.setInputCloud (Cloud::Ptr (new Cloud));
  regions.resize (1);
  growing.extract (regions);  // empty cloud
  EXPECT_TRUE (regions.empty ());

  const Scene scene = generated ("facade", 60000, 5);
  growing.setInputCloud (scene.cloud);
  Normals::Ptr short_normals (new Normals);
  short_normals->resize (10);
  growing.setInputNormals (short_normals);
  growing.setSymmetry (seedsFromTruth (scene));
  growing.extract (regions);  // size mismatch
  EXPECT_TRUE (regions.empty ());

  growing.setInputNormals (scene.normals);
  SymmetrySet beyond = seedsFromTruth (scene);
  beyond.instance_sets.front ().instances.front ().feature_indices.push_back (static_cast<int> (scene.cloud->size ()) + 5);
  growing.setSymmetry (beyond);
  growing.extract (regions);  // a seed beyond the cloud
  EXPECT_TRUE (regions.empty ());
  pcl::console::setVerbosityLevel (pcl::console::L_INFO);

  EXPECT_THROW (growing.setNumberOfNeighbours (0), pcl_symmetry::ParameterError);
  EXPECT_THROW (growing.setDistanceTolerance (-1.0), pcl_symmetry::ParameterError);
  EXPECT_THROW (growing.setNormalTolerance (0.0), pcl_symmetry::ParameterError);
  EXPECT_THROW (growing.setNormalTolerance (120.0), pcl_symmetry::ParameterError);
  EXPECT_THROW (growing.setCellSize (std::nan ("")), pcl_symmetry::ParameterError);
  pcl_symmetry::RegionGrowingParameters p;
  p.hole_share = 1.0;
  EXPECT_THROW (growing.setParameters (p), pcl_symmetry::ParameterError);
  EXPECT_THROW (pcl_symmetry::growingMethodFromString ("voxel"), pcl_symmetry::ParameterError);
  EXPECT_EQ (pcl_symmetry::growingMethodFromString ("grid"), GrowingMethod::grid);
}
