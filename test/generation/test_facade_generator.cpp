#include "truth_checks.h"

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/generation/facade_generator.h>

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>

using namespace pcl_symmetry;

namespace {

FacadeParameters
small (std::uint32_t seed = 1, std::size_t points = 60000)
{
  FacadeParameters parameters;
  parameters.seed = seed;
  parameters.num_points = points;
  return parameters;
}

/** The default scene at 200k points, generated once for the read-only tests. */
const GeneratedScene&
sharedScene ()
{
  static const GeneratedScene scene = generateFacade (small (1, 200000));
  return scene;
}

const InstanceSet&
setNamed (const GeneratedScene& scene, const std::string& name)
{
  for (const InstanceSet& set : scene.truth.instance_sets)
    if (set.name == name)
      return set;
  throw std::runtime_error ("no set " + name);
}

/** For every instance of \a set: the fraction of its points that, mapped into the reference
  * frame (T_i^-1), lie within tolerance of the union of all other instances' points mapped
  * the same way. The union, not the reference alone, because each window is seen from its
  * own angle: a reveal visible in one window may be hidden in the reference. */
std::vector<double>
consistency (const GeneratedScene& scene, const InstanceSet& set, double sigma,
             const std::vector<Eigen::Matrix4d>& transforms)
{
  std::vector<pcl::PointCloud<pcl::PointXYZ>::Ptr> mapped;
  for (std::size_t i = 0; i < set.instances.size (); ++i)
    mapped.push_back (test::instancePoints (scene, set.instances[i], transforms[i].inverse ()));
  std::vector<double> fractions;
  for (std::size_t i = 0; i < set.instances.size (); ++i) {
    if (mapped[i]->size () < 50) {
      fractions.push_back (1.0); // (almost) fully shadowed: nothing to compare
      continue;
    }
    pcl::PointCloud<pcl::PointXYZ>::Ptr others (new pcl::PointCloud<pcl::PointXYZ>);
    for (std::size_t j = 0; j < set.instances.size (); ++j)
      if (j != i)
        *others += *mapped[j];
    // Tolerance: range noise of both points (3 sigma each) plus the instance's own sampling
    // spacing (the other windows are sampled at other positions).
    const double tolerance = 6.0 * sigma + test::medianSpacing (mapped[i]);
    fractions.push_back (test::fractionWithin (*mapped[i], others, tolerance));
  }
  return fractions;
}

std::vector<Eigen::Matrix4d>
transformsOf (const InstanceSet& set)
{
  std::vector<Eigen::Matrix4d> transforms;
  for (const Instance& instance : set.instances)
    transforms.push_back (instance.transform);
  return transforms;
}

} // namespace

TEST (FacadeGenerator, TruthIsValidAndShaped)
{
  const GeneratedScene& scene = sharedScene ();
  test::expectValidTruth (scene, "facade");
  ASSERT_EQ (2u, scene.truth.instance_sets.size ());
  const InstanceSet& a = setNamed (scene, "window_a");
  const InstanceSet& b = setNamed (scene, "window_b");
  EXPECT_EQ (15u, a.instances.size ()); // 3 floors x 5 bays
  EXPECT_EQ (4u, b.instances.size ());  // ground floor bays except the door's
  // Type A are translations; type B right of the door are mirrored.
  for (const Instance& instance : a.instances) {
    EXPECT_FALSE (instance.isReflection ());
    const Eigen::Matrix3d linear = instance.transform.topLeftCorner<3, 3> ();
    EXPECT_TRUE (linear.isIdentity (1e-12));
  }
  int mirrored = 0;
  for (const Instance& instance : b.instances)
    if (instance.isReflection ()) {
      ++mirrored;
      const Eigen::Matrix3d linear = instance.transform.topLeftCorner<3, 3> ();
      EXPECT_NEAR (-1.0, linear.determinant (), 1e-12);
    }
  EXPECT_EQ (2, mirrored);
  // Points that belong to no window (wall, street, door, tree, car) exist, and are most.
  const std::vector<std::uint32_t> labels = scene.truth.labels (scene.cloud->size ());
  const auto unlabelled = std::count (labels.begin (), labels.end (), 0u);
  EXPECT_GT (static_cast<std::size_t> (unlabelled), scene.cloud->size () / 2);
  EXPECT_LT (static_cast<std::size_t> (unlabelled), scene.cloud->size ());
}

TEST (FacadeGenerator, PointCountNearRequested)
{
  // Tolerance: 5 % (the pilot scan estimates the fraction of rays that return).
  EXPECT_NEAR (200000.0, static_cast<double> (sharedScene ().cloud->size ()), 10000.0);
  const GeneratedScene smaller = generateFacade (small (1, 60000));
  EXPECT_NEAR (60000.0, static_cast<double> (smaller.cloud->size ()), 3000.0);
}

TEST (FacadeGenerator, DeterministicForASeedAndAnyThreadCount)
{
  const int threads = omp_get_max_threads ();
  omp_set_num_threads (1);
  const GeneratedScene one = generateFacade (small (4, 30000));
  omp_set_num_threads (std::max (2, threads));
  const GeneratedScene two = generateFacade (small (4, 30000));
  omp_set_num_threads (threads);
  test::expectIdentical (one, two);
  const GeneratedScene other = generateFacade (small (5, 30000));
  EXPECT_TRUE (test::pointsDiffer (one, other));
}

TEST (FacadeGenerator, TransformsMapWindowsOntoEachOther)
{
  const GeneratedScene& scene = sharedScene ();
  const double sigma = FacadeParameters ().range_noise;
  for (const InstanceSet& set : scene.truth.instance_sets) {
    const std::vector<double> fractions = consistency (scene, set, sigma, transformsOf (set));
    for (std::size_t i = 0; i < fractions.size (); ++i)
      EXPECT_GE (fractions[i], 0.95) << set.name << " instance " << set.instances[i].id;
  }
}

TEST (FacadeGenerator, WrongTransformsAreCaught)
{
  // The check above must be able to fail. Move one type-A transform by 10 cm (about twice the
  // tolerance) in x and in z, and drop the mirror of one type-B transform (the shop window's
  // side panel then lands on the glass).
  const GeneratedScene& scene = sharedScene ();
  const double sigma = FacadeParameters ().range_noise;
  const InstanceSet& a = setNamed (scene, "window_a");
  std::vector<Eigen::Matrix4d> shifted = transformsOf (a);
  shifted[6] (0, 3) += 0.1;
  shifted[6] (2, 3) += 0.1;
  EXPECT_LT (consistency (scene, a, sigma, shifted)[6], 0.8);

  // A mirrored transform is Translate(c_i) * diag(-1, 1, 1) * Translate(-c_ref) with c the
  // windows' centres; the same placement without the mirror is Translate(c_i - c_ref).
  const InstanceSet& b = setNamed (scene, "window_b");
  const FacadeParameters defaults;
  const double c_ref = defaults.side_margin + 0.5 * defaults.bay_width; // bay 0
  std::vector<Eigen::Matrix4d> unmirrored = transformsOf (b);
  const std::size_t k = 2; // bay 3, right of the door
  ASSERT_TRUE (b.instances[k].isReflection ());
  const Eigen::Matrix4d t = b.instances[k].transform;
  unmirrored[k] = Eigen::Matrix4d::Identity ();
  unmirrored[k] (0, 3) = t (0, 3) - 2.0 * c_ref;
  unmirrored[k] (1, 3) = t (1, 3);
  unmirrored[k] (2, 3) = t (2, 3);
  EXPECT_LT (consistency (scene, b, sigma, unmirrored)[k], 0.8);
}

TEST (FacadeGenerator, OccluderCastsAShadowAndDensityVaries)
{
  const GeneratedScene& scene = sharedScene ();
  const InstanceSet& a = setNamed (scene, "window_a");
  std::vector<std::size_t> counts;
  for (const Instance& instance : a.instances)
    counts.push_back (instance.point_indices.size ());
  std::vector<std::size_t> sorted = counts;
  std::sort (sorted.begin (), sorted.end ());
  const double median = static_cast<double> (sorted[sorted.size () / 2]);
  // The tree hides most of one window of the lattice: compared with the same scan without
  // the tree, one window loses more than 30 % of its points, and no other more than 10 %.
  FacadeParameters no_tree = small (1, 200000);
  no_tree.tree = false;
  const GeneratedScene clear = generateFacade (no_tree);
  const InstanceSet& clear_a = setNamed (clear, "window_a");
  int shadowed = 0;
  for (std::size_t i = 0; i < counts.size (); ++i) {
    const double ratio = static_cast<double> (counts[i]) /
                         static_cast<double> (clear_a.instances[i].point_indices.size ());
    if (ratio < 0.7)
      ++shadowed;
    else
      EXPECT_GT (ratio, 0.9) << "window " << a.instances[i].id;
  }
  EXPECT_EQ (1, shadowed);
  EXPECT_LT (static_cast<double> (sorted.front ()), 0.7 * median);

  // Density: points per square metre of plain wall near the scanner vs the far top corner.
  const double width = std::get<double> (scene.truth.parameters.at ("derived_facade_width"));
  const double height = std::get<double> (scene.truth.parameters.at ("derived_facade_height"));
  const double scanner_x = std::get<double> (scene.truth.parameters.at ("derived_scanner_x"));
  std::size_t near = 0, far = 0;
  for (const auto& p : *scene.cloud) {
    if (std::abs (p.y) > 0.02)
      continue;
    if (std::abs (p.x - scanner_x) < 0.5 && p.z > 3.1 && p.z < 4.1)
      ++near; // 1 m x 1 m between the shop windows' lintels and the first floor's sills
    if (p.x > width - 0.9 && p.x < width - 0.1 && p.z > height - 1.5 && p.z < height - 0.7)
      ++far; // 0.8 m x 0.8 m of parapet at the far corner
  }
  EXPECT_GT (static_cast<double> (near) / 1.0, 3.0 * static_cast<double> (far) / 0.64);
  EXPECT_GT (far, 0u);
}

TEST (FacadeGenerator, NoiseFreePointsLieOnTheSurfacesWithNormalsTowardTheScanner)
{
  FacadeParameters parameters = small (1, 20000);
  parameters.range_noise = 0.0;
  const GeneratedScene scene = generateFacade (parameters);
  const Eigen::Vector3f scanner (
      static_cast<float> (std::get<double> (scene.truth.parameters.at ("derived_scanner_x"))),
      static_cast<float> (std::get<double> (scene.truth.parameters.at ("derived_scanner_y"))),
      static_cast<float> (std::get<double> (scene.truth.parameters.at ("derived_scanner_z"))));
  std::size_t on_wall = 0;
  for (const auto& p : *scene.cloud) {
    const Eigen::Vector3f point (p.x, p.y, p.z);
    const Eigen::Vector3f normal (p.normal_x, p.normal_y, p.normal_z);
    ASSERT_GT (normal.dot (scanner - point), 0.0f);
    if (std::abs (p.y) < 1e-4f && normal.y () < -0.999f)
      ++on_wall;
  }
  // Most returns come from the wall face itself (y = 0, normal -y).
  EXPECT_GT (on_wall, scene.cloud->size () / 2);
}

TEST (FacadeGenerator, WallMarginJoinsTheWindowInstances)
{
  FacadeParameters parameters = small (1, 30000);
  const GeneratedScene plain = generateFacade (parameters);
  parameters.wall_margin = 0.2;
  const GeneratedScene margin = generateFacade (parameters);
  EXPECT_EQ ("", margin.truth.validate (margin.cloud->size ()));
  EXPECT_GT (margin.truth.instance_sets[0].instances[0].point_indices.size (),
             plain.truth.instance_sets[0].instances[0].point_indices.size () + 100);
  parameters.wall_margin = 1.5; // bands would overlap
  EXPECT_THROW (generateFacade (parameters), ParameterError);
}

TEST (FacadeGenerator, RejectsBadParameters)
{
  FacadeParameters parameters;
  parameters.num_points = 10;
  EXPECT_THROW (parameters.validate (), ParameterError);
  parameters = FacadeParameters ();
  parameters.range_noise = -1.0;
  EXPECT_THROW (generateFacade (parameters), ParameterError);
  parameters = FacadeParameters ();
  parameters.columns = 2;
  try {
    parameters.validate ();
    FAIL () << "columns = 2 accepted";
  }
  catch (const ParameterError& e) {
    EXPECT_NE (std::string (e.what ()).find ("FacadeParameters::columns"), std::string::npos);
  }
  parameters = FacadeParameters ();
  parameters.bay_width = 1.0;
  EXPECT_THROW (parameters.validate (), ParameterError);
  parameters = FacadeParameters ();
  parameters.tree_column = 9;
  EXPECT_THROW (parameters.validate (), ParameterError);
  parameters.tree = false; // the tree's parameters are ignored without a tree
  EXPECT_NO_THROW (parameters.validate ());
}
