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

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <limits>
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

/** Grow \a seeds on \a scene with \a parameters (the scene's normals unless \a with_normals
  * is false). */
Grown
growWithParameters (const Scene& scene, const SymmetrySet& seeds,
                    const pcl_symmetry::RegionGrowingParameters& parameters, bool with_normals = true)
{
  SymmetricRegionGrowing<pcl::PointXYZ, pcl::Normal> growing;
  growing.setInputCloud (scene.cloud);
  if (with_normals)
    growing.setInputNormals (scene.normals);
  growing.setSymmetry (seeds);
  growing.setParameters (parameters);
  Grown out;
  growing.extract (out.regions);
  out.result = growing.getResult ();
  out.statistics = growing.getStatistics ();
  return out;
}

Grown
grow (const Scene& scene, const SymmetrySet& seeds, GrowingMethod method, bool with_normals = true)
{
  pcl_symmetry::RegionGrowingParameters parameters;
  parameters.method = method;
  return growWithParameters (scene, seeds, parameters, with_normals);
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

/** The index of \a scene's point nearest to \a where (brute force: test clouds are small). */
int
nearestPoint (const Scene& scene, const Eigen::Vector3d& where)
{
  int best = -1;
  double best_distance = std::numeric_limits<double>::max ();
  for (std::size_t p = 0; p < scene.cloud->size (); ++p) {
    const double d = ((*scene.cloud)[p].getVector3fMap ().cast<double> () - where).norm ();
    if (d < best_distance) {
      best_distance = d;
      best = static_cast<int> (p);
    }
  }
  return best;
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
  EXPECT_LE (e.median_transform_error, 0.005);  // ICP refinement keeps the true transforms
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
  EXPECT_LE (e.median_transform_error, 0.005);  // ICP refinement keeps the true transforms
  EXPECT_EQ (g.result.validate (scene.cloud->size ()), "");
}

TEST (SymmetricRegionGrowing, RefinementCorrectsTransformsSlidAlongTheWall)
{
  // Every window instance but the reference slid 20 mm along the wall (alternately left and
  // right): the discrete matches' typical error on a facade. The refinement (ICP pairs and the
  // pose graph) must bring them back; without it the error stays.
  const Scene scene = generated ("facade", 100000);
  SymmetrySet seeds = seedsFromTruth (scene);
  int sign = 1;
  for (auto& set : seeds.instance_sets)
    for (std::size_t k = 1; k < set.instances.size (); ++k, sign = -sign) {
      Eigen::Matrix4d slide = Eigen::Matrix4d::Identity ();
      slide (0, 3) = 0.02 * sign;
      set.instances[k].transform = slide * set.instances[k].transform;
    }
  for (const bool refine : {false, true}) {
    pcl_symmetry::RegionGrowingParameters parameters;
    parameters.refine_transforms = refine;
    const Grown g = growWithParameters (scene, seeds, parameters);
    const auto e = score (scene, g.result);
    print (refine ? "slid, refined" : "slid, not refined", e, g);
    EXPECT_GE (e.instance_recall, 0.9);
    if (refine)
      EXPECT_LE (e.median_transform_error, 0.005);
    else
      EXPECT_GE (e.median_transform_error, 0.015);
  }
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

// ---------------------------------------------------------------------------------------------
// Mirrored instances after ICP refinement (preferProperMotions): small height-field pieces,
// far apart, built here so that which motions fit is known exactly.

namespace {

/** A piece of surface in its own frame: z = height (x, y) where inside (x, y), within the
  * rectangle [-half.x, half.x] x [-half.y, half.y] (metres). */
struct Piece
{
  Eigen::Vector2d half;
  std::function<bool (double, double)> inside;
  std::function<double (double, double)> height;

  Eigen::Vector3d
  point (double x, double y) const
  {
    return {x, y, height (x, y)};
  }
  Eigen::Vector3d
  normal (double x, double y) const
  {
    const double d = 1e-5;
    const double dx = (height (x + d, y) - height (x - d, y)) / (2 * d);
    const double dy = (height (x, y + d) - height (x, y - d)) / (2 * d);
    return Eigen::Vector3d (-dx, -dy, 1.0).normalized ();
  }
};

/** cos^2 (pi u / 2) on [-1, 1], 0 outside: a smooth bump profile with flat ends. */
double
bumpProfile (double u)
{
  if (std::abs (u) >= 1.0)
    return 0.0;
  const double c = std::cos (M_PI * u / 2.0);
  return c * c;
}

/** Mirror symmetric about x = 0 (and y = 0): a smooth box-like bump, 0.6 x 0.4 m, 0.1 m high. */
Piece
symmetricBump ()
{
  Piece piece;
  piece.half = Eigen::Vector2d (0.3, 0.2);
  piece.inside = [] (double, double) { return true; };
  piece.height = [] (double x, double y) { return 0.1 * bumpProfile (x / 0.3) * bumpProfile (y / 0.2); };
  return piece;
}

/** No mirror symmetry: an L-shaped footprint (a long arm along x, a short one up at its left
  * end) with a bump on the right end of the long arm. */
Piece
lShapedBump ()
{
  Piece piece;
  piece.half = Eigen::Vector2d (0.3, 0.25);
  piece.inside = [] (double x, double y) { return y <= -0.05 || x <= -0.15; };
  piece.height = [] (double x, double y) {
    return 0.08 * std::exp (-((x - 0.15) * (x - 0.15) + (y + 0.125) * (y + 0.125)) / 0.006);
  };
  return piece;
}

/** The reflection across the plane x = 0 of the piece's frame, then \a motion. */
Eigen::Matrix4d
mirroredInX (const Eigen::Matrix4d& motion)
{
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity ();
  m (0, 0) = -1.0;
  return motion * m;
}

Eigen::Matrix4d
translated (double x, double y, double z)
{
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity ();
  t.topRightCorner<3, 1> () = Eigen::Vector3d (x, y, z);
  return t;
}

/** One copy of \a piece per placement (piece frame -> scene), each sampled on its own jittered
  * grid of \a spacing; the truth is one set, transforms placement_i placement_0^-1. */
Scene
piecesScene (const Piece& piece, const std::vector<Eigen::Matrix4d>& placements, double spacing,
             std::uint32_t seed)
{
  std::mt19937 rng (seed);
  std::uniform_real_distribution<double> jitter (-0.3 * spacing, 0.3 * spacing);
  Scene scene;
  pcl_symmetry::InstanceSet set;
  set.id = 1;
  set.name = "piece";
  for (std::size_t c = 0; c < placements.size (); ++c) {
    pcl_symmetry::Instance instance;
    instance.id = static_cast<int> (c) + 1;
    instance.transform = placements[c] * placements.front ().inverse ();
    const Eigen::Matrix3d linear = placements[c].topLeftCorner<3, 3> ();
    for (double gx = -piece.half.x (); gx <= piece.half.x () + 1e-9; gx += spacing)
      for (double gy = -piece.half.y (); gy <= piece.half.y () + 1e-9; gy += spacing) {
        const double x = gx + jitter (rng), y = gy + jitter (rng);
        if (!piece.inside (x, y))
          continue;
        const Eigen::Vector3d p = linear * piece.point (x, y) + placements[c].topRightCorner<3, 1> ();
        const Eigen::Vector3d n = linear * piece.normal (x, y);
        instance.point_indices.push_back (static_cast<int> (scene.cloud->size ()));
        scene.cloud->push_back (pcl::PointXYZ (static_cast<float> (p.x ()), static_cast<float> (p.y ()),
                                               static_cast<float> (p.z ())));
        scene.normals->push_back (pcl::Normal (static_cast<float> (n.x ()), static_cast<float> (n.y ()),
                                               static_cast<float> (n.z ())));
      }
    instance.num_points = instance.point_indices.size ();
    set.instances.push_back (instance);
  }
  scene.truth.instance_sets.push_back (set);
  scene.truth.num_input_points = scene.cloud->size ();
  return scene;
}

/** Growing seeds as a matcher would give them: transforms \a given (urshape = copy 0's frame)
  * and, for every instance, the points of its copy nearest to the images of \a features
  * (urshape frame) under its given transform. */
SymmetrySet
seedsWithTransforms (const Scene& scene, const std::vector<Eigen::Matrix4d>& given,
                     const std::vector<Eigen::Vector3d>& features)
{
  SymmetrySet seeds = scene.truth;
  auto& instances = seeds.instance_sets.front ().instances;
  for (std::size_t j = 0; j < instances.size (); ++j) {
    auto& instance = instances[j];
    instance.transform = given[j];
    instance.feature_indices.clear ();
    for (const Eigen::Vector3d& f : features) {
      const Eigen::Vector3f where = (given[j].topLeftCorner<3, 3> () * f + given[j].topRightCorner<3, 1> ()).cast<float> ();
      int best = -1;
      float best_distance = std::numeric_limits<float>::max ();
      for (const int p : instance.point_indices) {
        const float d = ((*scene.cloud)[static_cast<std::size_t> (p)].getVector3fMap () - where).norm ();
        if (d < best_distance) {
          best_distance = d;
          best = p;
        }
      }
      instance.feature_indices.push_back (best);
    }
    instance.point_indices.clear ();
    instance.num_points = 0;
  }
  return seeds;
}

/** Largest displacement between \a transform and \a truth over the points of \a region
  * (indices of \a scene's reference copy, the urshape frame). */
double
transformError (const Scene& scene, const std::vector<int>& region, const Eigen::Matrix4d& transform,
                const Eigen::Matrix4d& truth)
{
  double worst = 0.0;
  for (const int p : region) {
    const Eigen::Vector4d x ((*scene.cloud)[static_cast<std::size_t> (p)].x, (*scene.cloud)[static_cast<std::size_t> (p)].y,
                             (*scene.cloud)[static_cast<std::size_t> (p)].z, 1.0);
    worst = std::max (worst, ((transform - truth) * x).head<3> ().norm ());
  }
  return worst;
}

/** Share of the points of true instance \a j that the result gives to instance \a j. */
double
coveredShare (const Scene& scene, const SymmetrySet& result, std::size_t j)
{
  const auto& truth = scene.truth.instance_sets.front ().instances[j].point_indices;
  const auto& found = result.instance_sets.front ().instances[j].point_indices;
  const std::set<int> mine (found.begin (), found.end ());
  std::size_t hit = 0;
  for (const int p : truth)
    hit += mine.count (p);
  return truth.empty () ? 0.0 : double (hit) / double (truth.size ());
}

double
determinant (const Eigen::Matrix4d& transform)
{
  return transform.topLeftCorner<3, 3> ().determinant ();
}

constexpr double kPieceSpacing = 0.01;

} // namespace

TEST (SymmetricRegionGrowing, MirroredSeedOfASymmetricPieceTakesTheProperMotion)
{
  // Three translated copies of a mirror-symmetric bump. Copy 2 is given the mirrored transform
  // that also maps the piece onto it (the reflection across the copy's symmetry plane after
  // the translation); after refinement it must be the proper translation. (Sampling seeds
  // 1-12 were swept: largest displacement from the truth 3e-5 m, both methods.)
  const std::vector<Eigen::Matrix4d> placements = {translated (0, 0, 0), translated (1.23, 0.07, 0.02),
                                                   translated (2.41, -0.05, 0.11)};
  const Scene scene = piecesScene (symmetricBump (), placements, kPieceSpacing, 7);
  const std::vector<Eigen::Matrix4d> given = {placements[0], placements[1], mirroredInX (placements[2])};
  ASSERT_LT (determinant (given[2]), 0.0);
  // Features in mirror pairs, as a keypoint detector finds them on a symmetric piece.
  const Piece piece = symmetricBump ();
  const std::vector<Eigen::Vector3d> features = {piece.point (-0.15, 0.08), piece.point (0.15, 0.08),
                                                 piece.point (-0.1, -0.1), piece.point (0.1, -0.1)};
  const SymmetrySet seeds = seedsWithTransforms (scene, given, features);
  const auto& reference = scene.truth.instance_sets.front ().instances.front ().point_indices;
  for (const GrowingMethod method : {GrowingMethod::point_wise, GrowingMethod::grid}) {
    SCOPED_TRACE (pcl_symmetry::toString (method));
    const Grown g = grow (scene, seeds, method);
    print ("symmetric piece, mirrored seed, " + pcl_symmetry::toString (method), score (scene, g.result), g);
    ASSERT_EQ (g.result.instance_sets.size (), 1u);
    const auto& instances = g.result.instance_sets.front ().instances;
    ASSERT_EQ (instances.size (), 3u);
    EXPECT_EQ (g.result.validate (scene.cloud->size ()), "");
    for (std::size_t j = 0; j < 3; ++j)
      EXPECT_GE (coveredShare (scene, g.result, j), 0.9) << "instance " << j;
    // The mirrored instance took the proper motion: the true translation.
    const Eigen::Matrix4d& switched = instances[2].transform;
    EXPECT_NEAR (determinant (switched), 1.0, 1e-4);
    const double error = transformError (scene, reference, switched, placements[2]);
    std::cout << "  instance 2: det " << determinant (switched) << ", largest displacement from the truth "
              << error << " m" << std::endl;
    EXPECT_LT (error, 0.2 * kPieceSpacing);
    // The proper copy stays proper and accurate.
    EXPECT_NEAR (determinant (instances[1].transform), 1.0, 1e-4);
    EXPECT_LT (transformError (scene, reference, instances[1].transform, placements[1]), 0.2 * kPieceSpacing);
  }

  // Without the refinement the given (mirrored) transform is kept: the switch is its doing.
  SymmetricRegionGrowing<pcl::PointXYZ, pcl::Normal> growing;
  growing.setInputCloud (scene.cloud);
  growing.setInputNormals (scene.normals);
  growing.setSymmetry (seeds);
  pcl_symmetry::RegionGrowingParameters parameters = growing.getParameters ();
  parameters.refine_transforms = false;
  growing.setParameters (parameters);
  std::vector<pcl::PointIndices> regions;
  growing.extract (regions);
  ASSERT_EQ (growing.getResult ().instance_sets.size (), 1u);
  EXPECT_LT (determinant (growing.getResult ().instance_sets.front ().instances[2].transform), 0.0);
}

TEST (SymmetricRegionGrowing, MirroredCopyOfAnAsymmetricPieceStaysMirrored)
{
  // An L-shaped bump (no mirror symmetry), a translated copy and a true mirror image, each
  // given its correct transform: no proper motion explains the mirror image (a translation
  // overlaps at most about 60 % of the L with its mirror image), so it stays. (Sampling seeds
  // 1-12 were swept: largest displacement from the truth 2.3e-4 m, both methods.)
  const Eigen::Matrix4d mirror = mirroredInX (translated (2.37, 0.06, 0.09));
  const std::vector<Eigen::Matrix4d> placements = {translated (0, 0, 0), translated (1.21, -0.04, 0.03), mirror};
  const Scene scene = piecesScene (lShapedBump (), placements, kPieceSpacing, 8);
  const Piece piece = lShapedBump ();
  const std::vector<Eigen::Vector3d> features = {piece.point (0.15, -0.125), piece.point (-0.05, -0.15),
                                                 piece.point (-0.22, 0.15), piece.point (-0.22, -0.1)};
  const SymmetrySet seeds = seedsWithTransforms (scene, placements, features);
  const auto& reference = scene.truth.instance_sets.front ().instances.front ().point_indices;
  for (const GrowingMethod method : {GrowingMethod::point_wise, GrowingMethod::grid}) {
    SCOPED_TRACE (pcl_symmetry::toString (method));
    const Grown g = grow (scene, seeds, method);
    print ("asymmetric piece, mirrored copy, " + pcl_symmetry::toString (method), score (scene, g.result), g);
    ASSERT_EQ (g.result.instance_sets.size (), 1u);
    const auto& instances = g.result.instance_sets.front ().instances;
    ASSERT_EQ (instances.size (), 3u);
    EXPECT_EQ (g.result.validate (scene.cloud->size ()), "");
    for (std::size_t j = 0; j < 3; ++j)
      EXPECT_GE (coveredShare (scene, g.result, j), 0.9) << "instance " << j;
    const Eigen::Matrix4d& kept = instances[2].transform;
    EXPECT_NEAR (determinant (kept), -1.0, 1e-4);
    const double error = transformError (scene, reference, kept, mirror);
    std::cout << "  instance 2: det " << determinant (kept) << ", largest displacement from the truth "
              << error << " m" << std::endl;
    EXPECT_LT (error, 0.2 * kPieceSpacing);
    EXPECT_NEAR (determinant (instances[1].transform), 1.0, 1e-4);
    EXPECT_LT (transformError (scene, reference, instances[1].transform, placements[1]), 0.2 * kPieceSpacing);
  }
}

namespace {

/** Grow \a seeds on \a scene (point-wise) with the seed alignment and the refinement after the
  * first pass switched as given, and no check of few-feature instances (these scenes have
  * three copies: too few for a set of two-feature instances, which the check wants four of). */
Grown
growWith (const Scene& scene, const SymmetrySet& seeds, bool align_seeds, bool refine_transforms)
{
  pcl_symmetry::RegionGrowingParameters parameters;
  parameters.method = GrowingMethod::point_wise;
  parameters.align_seeds = align_seeds;
  parameters.refine_transforms = refine_transforms;
  parameters.verify_below_seeds = 0;
  return growWithParameters (scene, seeds, parameters);
}

/** The reflection across the vertical plane (normal to z) through \a a and \a b. */
Eigen::Matrix4d
reflectionThrough (const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  const Eigen::Vector3d line = Eigen::Vector3d (b.x () - a.x (), b.y () - a.y (), 0.0).normalized ();
  const Eigen::Vector3d across = line.cross (Eigen::Vector3d::UnitZ ()).normalized ();
  Eigen::Matrix4d s = Eigen::Matrix4d::Identity ();
  s.topLeftCorner<3, 3> () -= 2.0 * across * across.transpose ();
  s.topRightCorner<3, 1> () = 2.0 * across.dot (a) * across;
  return s;
}

} // namespace

TEST (SymmetricRegionGrowing, TwoFeatureMirrorImageGetsItsReflectionAtTheSeeds)
{
  // An L-shaped bump, a translated copy and a true mirror image, matched by two features each.
  // Two features with upright normals fit the mirror image as well through a proper motion (the
  // true reflection after the reflection in the vertical plane through the features): that is
  // the transform given. The seed alignment must find the reflection, before any growing.
  const Eigen::Matrix4d mirror = mirroredInX (translated (2.37, 0.06, 0.09));
  const std::vector<Eigen::Matrix4d> placements = {translated (0, 0, 0), translated (1.21, -0.04, 0.03), mirror};
  const Scene scene = piecesScene (lShapedBump (), placements, kPieceSpacing, 8);
  const Piece piece = lShapedBump ();
  const std::vector<Eigen::Vector3d> features = {piece.point (0.15, -0.125), piece.point (-0.22, 0.15)};
  const Eigen::Matrix4d proper = mirror * reflectionThrough (features[0], features[1]);
  ASSERT_GT (determinant (proper), 0.0);
  for (const Eigen::Vector3d& f : features)  // it fits both features exactly
    ASSERT_LT (((proper - mirror) * f.homogeneous ()).norm (), 1e-9);
  const SymmetrySet seeds = seedsWithTransforms (scene, {placements[0], placements[1], proper}, features);
  const auto& reference = scene.truth.instance_sets.front ().instances.front ().point_indices;

  const Grown aligned = growWith (scene, seeds, true, false);
  print ("two features, mirror image given a proper motion, seed alignment", score (scene, aligned.result), aligned);
  ASSERT_EQ (aligned.result.instance_sets.size (), 1u);
  const auto& instances = aligned.result.instance_sets.front ().instances;
  ASSERT_EQ (instances.size (), 3u);
  EXPECT_EQ (aligned.statistics.seed_mirrored, 1u);
  EXPECT_NEAR (determinant (instances[2].transform), -1.0, 1e-4);
  const double error = transformError (scene, reference, instances[2].transform, mirror);
  std::cout << "  instance 2: det " << determinant (instances[2].transform)
            << ", largest displacement from the truth " << error << " m" << std::endl;
  EXPECT_LT (error, 0.2 * kPieceSpacing);
  for (std::size_t j = 0; j < 3; ++j)
    EXPECT_GE (coveredShare (scene, aligned.result, j), 0.9) << "instance " << j;
  // With the refinement after growing as well, it stays mirrored (no proper motion explains it).
  const Grown refined = growWith (scene, seeds, true, true);
  ASSERT_EQ (refined.result.instance_sets.size (), 1u);
  ASSERT_EQ (refined.result.instance_sets.front ().instances.size (), 3u);
  EXPECT_NEAR (determinant (refined.result.instance_sets.front ().instances[2].transform), -1.0, 1e-4);

  // Without the seed alignment the proper motion is grown, and it covers little of the copy.
  const Grown unaligned = growWith (scene, seeds, false, false);
  EXPECT_EQ (unaligned.statistics.seed_mirrored, 0u);
  bool covered = false;
  for (const auto& set : unaligned.result.instance_sets)
    if (set.instances.size () == 3)
      covered = coveredShare (scene, unaligned.result, 2) >= 0.9;
  EXPECT_FALSE (covered);
}

TEST (SymmetricRegionGrowing, FewFeatureInstancesAreCheckedOnTheData)
{
  // Six copies of the L-shaped bump, matched by two features each: four translated copies, a
  // mirror image given the proper motion that fits its two features, and copy 5 given a false
  // match: a quarter turn about the bump, which lays the bump on the bump but not the L on the
  // L. The check keeps the five true instances (the mirror image with its reflection) and drops
  // the false one.
  const Eigen::Matrix4d mirror = mirroredInX (translated (2.37, 0.06, 0.09));
  const std::vector<Eigen::Matrix4d> placements = {translated (0, 0, 0),       translated (1.21, -0.04, 0.03),
                                                   mirror,                     translated (3.55, 0.02, -0.04),
                                                   translated (4.74, -0.03, 0.0), translated (5.93, 0.05, 0.02)};
  const Scene scene = piecesScene (lShapedBump (), placements, kPieceSpacing, 11);
  const Piece piece = lShapedBump ();
  const std::vector<Eigen::Vector3d> features = {piece.point (0.15, -0.125), piece.point (-0.22, 0.15)};
  std::vector<Eigen::Matrix4d> given = placements;
  given[2] = mirror * reflectionThrough (features[0], features[1]);
  Eigen::Matrix4d quarter = Eigen::Matrix4d::Identity ();  // about the vertical through the bump
  quarter.topLeftCorner<3, 3> () = Eigen::AngleAxisd (M_PI / 2.0, Eigen::Vector3d::UnitZ ()).toRotationMatrix ();
  const Eigen::Vector3d bump (0.15, -0.125, 0.0);
  quarter.topRightCorner<3, 1> () = bump - quarter.topLeftCorner<3, 3> () * bump;
  given[5] = placements[5] * quarter;
  const SymmetrySet seeds = seedsWithTransforms (scene, given, features);
  const auto& reference = scene.truth.instance_sets.front ().instances.front ().point_indices;

  pcl_symmetry::RegionGrowingParameters parameters;
  parameters.method = GrowingMethod::point_wise;
  ASSERT_EQ (parameters.verify_below_seeds, 4);  // the default checks two-feature instances
  const Grown checked = growWithParameters (scene, seeds, parameters);
  print ("two features, six copies, one false match", score (scene, checked.result), checked);
  EXPECT_EQ (checked.statistics.unverified_instances, 1u);
  ASSERT_EQ (checked.result.instance_sets.size (), 1u);
  const auto& instances = checked.result.instance_sets.front ().instances;
  ASSERT_EQ (instances.size (), 5u);
  for (std::size_t j = 0; j < 5; ++j) {
    EXPECT_EQ (instances[j].id, static_cast<int> (j) + 1);
    EXPECT_GE (coveredShare (scene, checked.result, j), 0.9) << "instance " << j;
    // The mirror image within a spacing: the L is flat, so point-to-plane ICP cannot fix its
    // turn about the round bump, which its start (the reflection through the seeds) sets.
    const double error = transformError (scene, reference, instances[j].transform, placements[j]);
    EXPECT_LT (error, (j == 2 ? 1.0 : 0.2) * kPieceSpacing) << "instance " << j;
  }
  EXPECT_NEAR (determinant (instances[2].transform), -1.0, 1e-4);

  // Unchecked, the false match is grown too: over its copy, which it does not fit.
  parameters.verify_below_seeds = 0;
  const Grown unchecked = growWithParameters (scene, seeds, parameters);
  EXPECT_EQ (unchecked.statistics.unverified_instances, 0u);
  ASSERT_EQ (unchecked.result.instance_sets.size (), 1u);
  EXPECT_EQ (unchecked.result.instance_sets.front ().instances.size (), 6u);

  // Three true two-feature instances are too little evidence: the set is dropped.
  parameters.verify_below_seeds = 4;
  SymmetrySet three = seedsWithTransforms (scene, given, features);
  three.instance_sets.front ().instances.resize (3);
  const Grown few = growWithParameters (scene, three, parameters);
  EXPECT_TRUE (few.result.instance_sets.empty ());
  EXPECT_EQ (few.statistics.unverified_instances, 3u);
}

TEST (SymmetricRegionGrowing, FewFeatureSetOfTwoPiecesIsSplit)
{
  // One matched set of eight two-feature instances over two different pieces: four copies of
  // the L-shaped bump (the reference among them) and four of the box-like bump, whose two
  // features a match paired with the L's. The reference confirms its own kind only; the four
  // box-like copies confirm each other and become a set of their own.
  const std::vector<Eigen::Matrix4d> l_places = {translated (0, 0, 0), translated (1.21, -0.04, 0.03),
                                                 translated (2.42, 0.05, 0.0), translated (3.6, -0.02, 0.02)};
  const std::vector<Eigen::Matrix4d> box_places = {translated (0.02, 1.3, 0.0), translated (1.2, 1.27, 0.02),
                                                   translated (2.45, 1.33, -0.01), translated (3.62, 1.29, 0.01)};
  const Scene l_scene = piecesScene (lShapedBump (), l_places, kPieceSpacing, 12);
  const Scene box_scene = piecesScene (symmetricBump (), box_places, kPieceSpacing, 13);
  Scene scene = l_scene;
  const int offset = static_cast<int> (l_scene.cloud->size ());
  *scene.cloud += *box_scene.cloud;
  *scene.normals += *box_scene.normals;
  for (pcl_symmetry::Instance instance : box_scene.truth.instance_sets.front ().instances) {
    instance.id += 4;
    for (int& p : instance.point_indices)
      p += offset;
    scene.truth.instance_sets.front ().instances.push_back (instance);
  }
  scene.truth.num_input_points = scene.cloud->size ();
  const Piece piece = lShapedBump ();
  const std::vector<Eigen::Vector3d> features = {piece.point (0.15, -0.125), piece.point (-0.22, 0.15)};
  std::vector<Eigen::Matrix4d> given = l_places;
  given.insert (given.end (), box_places.begin (), box_places.end ());
  const SymmetrySet seeds = seedsWithTransforms (scene, given, features);

  pcl_symmetry::RegionGrowingParameters parameters;
  parameters.method = GrowingMethod::point_wise;
  const Grown grown = growWithParameters (scene, seeds, parameters);
  EXPECT_EQ (grown.statistics.split_sets, 1u);
  EXPECT_EQ (grown.statistics.unverified_instances, 0u);
  ASSERT_EQ (grown.result.instance_sets.size (), 2u);
  EXPECT_EQ (grown.result.validate (scene.cloud->size ()), "");
  const auto ids = [] (const pcl_symmetry::InstanceSet& set) {
    std::set<int> out;
    for (const auto& instance : set.instances)
      out.insert (instance.id);
    return out;
  };
  EXPECT_EQ (ids (grown.result.instance_sets[0]), (std::set<int>{1, 2, 3, 4}));
  EXPECT_EQ (ids (grown.result.instance_sets[1]), (std::set<int>{5, 6, 7, 8}));
  EXPECT_NE (grown.result.instance_sets[0].id, grown.result.instance_sets[1].id);
  // The split set's transforms carry its first copy onto the others.
  const auto& split = grown.result.instance_sets[1].instances;
  const auto& box_reference = scene.truth.instance_sets.front ().instances[4].point_indices;
  for (std::size_t j = 1; j < 4; ++j) {
    const Eigen::Matrix4d relative = split[j].transform * split[0].transform.inverse ();
    const Eigen::Matrix4d truth = box_places[j] * box_places[0].inverse ();
    EXPECT_LT (transformError (scene, box_reference, relative, truth), 0.2 * kPieceSpacing) << "copy " << j;
  }
}

TEST (SymmetricRegionGrowing, SeedAlignmentCorrectsAnInaccurateMatch)
{
  // Copies of the box-like bump (its flanks fix the motion for point-to-plane ICP; the L's
  // round bump would leave the turn about it open); copy 1 is given its transform off by
  // 2 degrees about z and 1.5 cm, as a match of a few features with noisy positions is. The
  // seed alignment alone (no refinement after growing) brings it within a fifth of the spacing.
  const std::vector<Eigen::Matrix4d> placements = {translated (0, 0, 0), translated (1.23, 0.07, 0.02),
                                                   translated (2.41, -0.05, 0.11)};
  const Scene scene = piecesScene (symmetricBump (), placements, kPieceSpacing, 9);
  const Piece piece = symmetricBump ();
  const std::vector<Eigen::Vector3d> features = {piece.point (-0.15, 0.08), piece.point (0.15, 0.08),
                                                 piece.point (-0.1, -0.1), piece.point (0.1, -0.1)};
  Eigen::Matrix4d off = Eigen::Matrix4d::Identity ();
  off.topLeftCorner<3, 3> () = Eigen::AngleAxisd (2.0 * M_PI / 180.0, Eigen::Vector3d::UnitZ ()).toRotationMatrix ();
  off.topRightCorner<3, 1> () = Eigen::Vector3d (0.012, -0.009, 0.0);
  const std::vector<Eigen::Matrix4d> given = {placements[0], placements[1] * off, placements[2]};
  const SymmetrySet seeds = seedsWithTransforms (scene, given, features);
  const auto& reference = scene.truth.instance_sets.front ().instances.front ().point_indices;
  const double before = transformError (scene, reference, given[1], placements[1]);
  ASSERT_GT (before, 1.5 * kPieceSpacing);

  const Grown aligned = growWith (scene, seeds, true, false);
  ASSERT_EQ (aligned.result.instance_sets.size (), 1u);
  ASSERT_EQ (aligned.result.instance_sets.front ().instances.size (), 3u);
  const double after = transformError (scene, reference, aligned.result.instance_sets.front ().instances[1].transform,
                                       placements[1]);
  std::cout << "  instance 1: largest displacement from the truth " << before << " m given, " << after
            << " m after the seed alignment" << std::endl;
  EXPECT_LT (after, 0.2 * kPieceSpacing);
  EXPECT_GE (aligned.statistics.seed_aligned, 1u);
  EXPECT_EQ (aligned.statistics.seed_mirrored, 0u);
  EXPECT_GE (coveredShare (scene, aligned.result, 1), 0.9);
}

TEST (SymmetricRegionGrowing, SetCompletionFindsTheInstanceTheMatchingMissed)
{
  // Four box-like bumps in a row; the matching found the first three. The composition
  // T_2 T_1^-1 T_2 puts the pattern on the fourth, which then joins the set and grows.
  const std::vector<Eigen::Matrix4d> placements = {translated (0, 0, 0), translated (1.2, 0.03, 0.0),
                                                   translated (2.4, 0.06, 0.0), translated (3.6, 0.09, 0.0)};
  const Scene scene = piecesScene (symmetricBump (), placements, kPieceSpacing, 10);
  const Piece piece = symmetricBump ();
  const std::vector<Eigen::Vector3d> features = {piece.point (-0.15, 0.08), piece.point (0.15, 0.08),
                                                 piece.point (-0.1, -0.1), piece.point (0.1, -0.1)};
  SymmetrySet seeds = seedsWithTransforms (scene, placements, features);
  seeds.instance_sets.front ().instances.pop_back ();  // the missed one
  const auto& reference = scene.truth.instance_sets.front ().instances.front ().point_indices;

  const Grown completed = growWith (scene, seeds, true, true);
  print ("four in a row, three matched", score (scene, completed.result), completed);
  ASSERT_EQ (completed.result.instance_sets.size (), 1u);
  const auto& instances = completed.result.instance_sets.front ().instances;
  ASSERT_EQ (instances.size (), 4u);
  EXPECT_EQ (completed.statistics.completed_instances, 1u);
  EXPECT_EQ (completed.result.validate (scene.cloud->size ()), "");
  EXPECT_EQ (instances[3].id, 4);  // a new id after the given ones
  for (std::size_t j = 0; j < 4; ++j)
    EXPECT_GE (coveredShare (scene, completed.result, j), 0.9) << "instance " << j;
  const double error = transformError (scene, reference, instances[3].transform, placements[3]);
  std::cout << "  instance 3: largest displacement from the truth " << error << " m" << std::endl;
  EXPECT_LT (error, 0.2 * kPieceSpacing);

  // Without the completion the fourth stays unfound.
  pcl_symmetry::RegionGrowingParameters parameters;
  parameters.complete_sets = false;
  const Grown without = growWithParameters (scene, seeds, parameters);
  ASSERT_EQ (without.result.instance_sets.size (), 1u);
  EXPECT_EQ (without.result.instance_sets.front ().instances.size (), 3u);
  EXPECT_EQ (without.statistics.completed_instances, 0u);
}

TEST (SymmetricRegionGrowing, SetCompletionFindsAnInstanceAtAFreeFeature)
{
  // Three box-like bumps in a row, matched; a fourth lies apart and turned by 40 degrees,
  // where no composition of the row's transforms lands. One keypoint of it went unmatched
  // (it had no partner to match with): the reference carried onto that free feature, turned
  // about its normal, finds it. (The bump's oblong footprint fixes the turn for ICP; it is
  // mirror symmetric in x and in y, so the transform is right up to those symmetries.)
  const Eigen::Matrix4d turned = [] {
    Eigen::Matrix4d t = translated (1.1, 1.6, 0.02);
    t.topLeftCorner<3, 3> () = Eigen::AngleAxisd (40.0 * M_PI / 180.0, Eigen::Vector3d::UnitZ ()).toRotationMatrix ();
    return t;
  }();
  const std::vector<Eigen::Matrix4d> placements = {translated (0, 0, 0), translated (1.2, 0.03, 0.0),
                                                   translated (2.4, 0.06, 0.0), turned};
  const Scene scene = piecesScene (symmetricBump (), placements, kPieceSpacing, 17);
  const Piece piece = symmetricBump ();
  // Three features per instance: a set of four or more would keep two free features of a
  // missed instance, and the matching's instance search would find it by the edge between them.
  const std::vector<Eigen::Vector3d> features = {piece.point (-0.15, 0.08), piece.point (0.15, 0.08),
                                                 piece.point (0.1, -0.1)};
  SymmetrySet seeds = seedsWithTransforms (scene, placements, features);
  // Keypoint indices instead of cloud indices, plus the fourth copy's bump top, unmatched.
  std::vector<int> feature_points;
  auto& instances = seeds.instance_sets.front ().instances;
  const int free_feature = instances[3].feature_indices.front ();
  instances.pop_back ();
  for (auto& instance : instances)
    for (int& f : instance.feature_indices) {
      feature_points.push_back (f);
      f = static_cast<int> (feature_points.size ()) - 1;
    }
  feature_points.push_back (free_feature);
  const std::vector<float> feature_scales (feature_points.size (), 0.12f);

  SymmetricRegionGrowing<pcl::PointXYZ, pcl::Normal> growing;
  growing.setInputCloud (scene.cloud);
  growing.setInputNormals (scene.normals);
  growing.setSymmetry (seeds, feature_points, feature_scales);
  pcl_symmetry::RegionGrowingParameters parameters;
  parameters.method = GrowingMethod::point_wise;
  growing.setParameters (parameters);
  std::vector<pcl::PointIndices> regions;
  growing.extract (regions);
  const SymmetrySet& result = growing.getResult ();
  EXPECT_EQ (growing.getStatistics ().completed_instances, 1u);
  ASSERT_EQ (result.instance_sets.size (), 1u);
  ASSERT_EQ (result.instance_sets.front ().instances.size (), 4u);
  const auto& reference = scene.truth.instance_sets.front ().instances.front ().point_indices;
  double error = std::numeric_limits<double>::max ();
  for (const double sx : {1.0, -1.0})
    for (const double sy : {1.0, -1.0}) {
      Eigen::Matrix4d symmetry = Eigen::Matrix4d::Identity ();
      symmetry (0, 0) = sx;
      symmetry (1, 1) = sy;
      error = std::min (error, transformError (scene, reference, result.instance_sets.front ().instances[3].transform,
                                               placements[3] * symmetry));
    }
  std::cout << "  the turned copy: largest displacement from the truth " << error << " m" << std::endl;
  EXPECT_LT (error, 0.2 * kPieceSpacing);
  EXPECT_GE (coveredShare (scene, result, 3), 0.9);

  // Without the free feature, nothing reaches it.
  feature_points.pop_back ();
  growing.setSymmetry (seeds, feature_points, std::vector<float> (feature_points.size (), 0.12f));
  growing.extract (regions);
  EXPECT_EQ (growing.getStatistics ().completed_instances, 0u);
  EXPECT_EQ (growing.getResult ().instance_sets.front ().instances.size (), 3u);
}

TEST (SymmetricRegionGrowing, SetCompletionReplacesAWrongTransform)
{
  // Four L-shaped bumps in a row; the matching gave the fourth a transform turned by 90
  // degrees about its centre, which neither the seed alignment nor ICP undoes. Its region
  // explains the reference clearly worse than the others'; the composition T_2 T_1^-1 T_2
  // explains that place as well as they do, and replaces the transform (same instance id).
  const std::vector<Eigen::Matrix4d> placements = {translated (0, 0, 0), translated (1.2, 0.03, 0.0),
                                                   translated (2.4, 0.06, 0.0), translated (3.6, 0.09, 0.0)};
  const Scene scene = piecesScene (lShapedBump (), placements, kPieceSpacing, 16);
  const Piece piece = lShapedBump ();
  const std::vector<Eigen::Vector3d> features = {piece.point (0.15, -0.125), piece.point (0.0, -0.2),
                                                 piece.point (-0.25, 0.2), piece.point (-0.25, -0.15)};
  std::vector<Eigen::Matrix4d> given = placements;
  Eigen::Matrix4d turn = Eigen::Matrix4d::Identity ();
  turn.topLeftCorner<3, 3> () = Eigen::AngleAxisd (M_PI / 2.0, Eigen::Vector3d::UnitZ ()).toRotationMatrix ();
  given[3] = placements[3] * turn;
  const SymmetrySet seeds = seedsWithTransforms (scene, given, features);
  const auto& reference = scene.truth.instance_sets.front ().instances.front ().point_indices;
  ASSERT_GT (transformError (scene, reference, given[3], placements[3]), 0.2);

  pcl_symmetry::RegionGrowingParameters parameters;
  parameters.method = GrowingMethod::point_wise;
  const Grown grown = growWithParameters (scene, seeds, parameters);
  print ("four in a row, the fourth turned", score (scene, grown.result), grown);
  std::cout << "  replaced " << grown.statistics.replaced_transforms << ", completed "
            << grown.statistics.completed_instances << std::endl;
  ASSERT_EQ (grown.result.instance_sets.size (), 1u);
  const auto& instances = grown.result.instance_sets.front ().instances;
  ASSERT_EQ (instances.size (), 4u);
  EXPECT_EQ (grown.statistics.replaced_transforms, 1u);
  EXPECT_EQ (grown.statistics.completed_instances, 0u);
  EXPECT_EQ (instances[3].id, 4);
  EXPECT_LT (transformError (scene, reference, instances[3].transform, placements[3]), 0.2 * kPieceSpacing);
  EXPECT_GE (coveredShare (scene, grown.result, 3), 0.9);
}

TEST (SymmetricRegionGrowing, SetCompletionDropsAnInstanceTheDataContradict)
{
  // The window set of the facade from its true transforms, plus one more "instance": the
  // reference window turned by 90 degrees about the wall normal and put on the wall halfway
  // between two windows of a row (a wrong match of the kind seen on the 1M-point facade). No
  // composition lands there, and the data there (wall, the windows' reveals) disagree with
  // the window: it is dropped, and the true windows stay.
  const Scene scene = generated ("facade", 100000);
  SymmetrySet seeds = seedsFromTruth (scene);
  auto& windows = seeds.instance_sets.front ().instances;
  const auto& truth = scene.truth.instance_sets.front ().instances;
  const auto centreOf = [&] (const std::vector<int>& indices) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero ();
    for (const int p : indices)
      c += (*scene.cloud)[static_cast<std::size_t> (p)].getVector3fMap ().cast<double> ();
    return Eigen::Vector3d (c / static_cast<double> (indices.size ()));
  };
  const Eigen::Vector3d centre = centreOf (truth.front ().point_indices);
  // The nearest window beside the reference (the same height, along the wall).
  double best = std::numeric_limits<double>::max ();
  Eigen::Vector3d beside = centre;
  for (std::size_t k = 1; k < truth.size (); ++k) {
    const Eigen::Vector3d c = centreOf (truth[k].point_indices);
    if (std::abs (c.z () - centre.z ()) < 0.1 && (c - centre).norm () < best) {
      best = (c - centre).norm ();
      beside = c;
    }
  }
  ASSERT_LT (best, 10.0);
  Eigen::Affine3d wrong = Eigen::Translation3d (0.5 * (centre + beside)) *
                          Eigen::AngleAxisd (M_PI / 2.0, Eigen::Vector3d::UnitY ()) * Eigen::Translation3d (-centre);
  pcl_symmetry::Instance extra = windows.front ();
  extra.id = 1000;
  extra.transform = wrong.matrix ();
  extra.feature_indices.clear ();
  for (const int f : windows.front ().feature_indices)
    extra.feature_indices.push_back (
        nearestPoint (scene, wrong * (*scene.cloud)[static_cast<std::size_t> (f)].getVector3fMap ().cast<double> ()));
  windows.push_back (extra);

  pcl_symmetry::RegionGrowingParameters parameters;
  const Grown grown = growWithParameters (scene, seeds, parameters);
  const auto e = score (scene, grown.result);
  print ("facade and a window turned between two", e, grown);
  std::cout << "  contradicted " << grown.statistics.contradicted_instances << ", replaced "
            << grown.statistics.replaced_transforms << std::endl;
  EXPECT_EQ (grown.statistics.contradicted_instances, 1u);
  for (const auto& set : grown.result.instance_sets)
    for (const auto& instance : set.instances)
      EXPECT_NE (instance.id, 1000);
  EXPECT_GE (e.instance_recall, 0.9);
  EXPECT_GE (e.precision, 0.9);
  EXPECT_EQ (grown.result.validate (scene.cloud->size ()), "");
}

TEST (SymmetricRegionGrowing, NestedSetIsRemovedAndTheLargerSetGrowsThere)
{
  // Four box-like bumps in a row, matched as set A on points near their corners; set B pairs
  // copies 1 and 2 again on points near their tops, moved by A's own motion: A's symmetry
  // seen a second time, inside A's pattern. Set C pairs two L-shaped bumps elsewhere with the
  // same motion: a symmetry of its own. B goes, C stays, and A grows over all four copies.
  const std::vector<Eigen::Matrix4d> a_places = {translated (0, 0, 0), translated (1.2, 0.02, 0.0),
                                                 translated (2.4, -0.01, 0.02), translated (3.6, 0.03, 0.0)};
  const std::vector<Eigen::Matrix4d> c_places = {translated (0.0, 1.3, 0.0), translated (1.2, 1.3, 0.0)};
  const Scene a_scene = piecesScene (symmetricBump (), a_places, kPieceSpacing, 14);
  const Scene c_scene = piecesScene (lShapedBump (), c_places, kPieceSpacing, 15);
  Scene scene = a_scene;
  *scene.cloud += *c_scene.cloud;
  *scene.normals += *c_scene.normals;
  scene.truth.num_input_points = scene.cloud->size ();

  // A set of \a placements' copies of \a piece, urshape = the first copy, with the scene points
  // nearest to the images of \a features (piece frame) as seeds.
  const auto matchedSet = [&scene] (int id, const Piece& piece, const std::vector<Eigen::Matrix4d>& placements,
                                    const std::vector<Eigen::Vector2d>& features) {
    pcl_symmetry::InstanceSet set;
    set.id = id;
    for (std::size_t c = 0; c < placements.size (); ++c) {
      pcl_symmetry::Instance instance;
      instance.id = 10 * id + static_cast<int> (c);
      instance.transform = placements[c] * placements.front ().inverse ();
      for (const Eigen::Vector2d& f : features) {
        const Eigen::Vector3d p = placements[c].topLeftCorner<3, 3> () * piece.point (f.x (), f.y ()) +
                                  placements[c].topRightCorner<3, 1> ();
        instance.feature_indices.push_back (nearestPoint (scene, p));
      }
      set.instances.push_back (instance);
    }
    return set;
  };
  SymmetrySet seeds;
  seeds.num_input_points = scene.cloud->size ();
  seeds.instance_sets.push_back (matchedSet (1, symmetricBump (), a_places,
                                             {{-0.26, -0.17}, {0.26, -0.17}, {-0.26, 0.17}, {0.24, 0.18}}));
  seeds.instance_sets.push_back (matchedSet (2, symmetricBump (), {a_places[1], a_places[2]},
                                             {{-0.05, -0.04}, {0.06, -0.03}, {0.0, 0.05}, {0.03, 0.02}}));
  seeds.instance_sets.push_back (matchedSet (3, lShapedBump (), c_places,
                                             {{0.15, -0.125}, {0.0, -0.2}, {-0.25, 0.2}, {-0.25, -0.15}}));

  pcl_symmetry::RegionGrowingParameters parameters;
  parameters.method = GrowingMethod::point_wise;
  const Grown grown = growWithParameters (scene, seeds, parameters);
  EXPECT_EQ (grown.statistics.nested_sets, 1u);
  EXPECT_EQ (grown.result.validate (scene.cloud->size ()), "");
  ASSERT_EQ (grown.result.instance_sets.size (), 2u);
  EXPECT_EQ (grown.result.instance_sets[0].id, 1);
  EXPECT_EQ (grown.result.instance_sets[1].id, 3);
  ASSERT_EQ (grown.result.instance_sets[0].instances.size (), 4u);
  for (std::size_t j = 0; j < 4; ++j)
    EXPECT_GE (coveredShare (scene, grown.result, j), 0.9) << "copy " << j;

  // Kept, set 2 grows in copies 1 and 2 first and holds points there.
  parameters.remove_nested_sets = false;
  const Grown kept = growWithParameters (scene, seeds, parameters);
  EXPECT_EQ (kept.statistics.nested_sets, 0u);
  ASSERT_EQ (kept.result.instance_sets.size (), 3u);
  EXPECT_EQ (kept.result.instance_sets[1].id, 2);
  EXPECT_GT (kept.result.instance_sets[1].instances[0].point_indices.size (), 0u);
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
