#include "truth_checks.h"

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/generation/composite_solid.h>
#include <pcl_symmetry/generation/parts_generator.h>
#include <pcl_symmetry/generation/random_stream.h>

#include <gtest/gtest.h>
#include <omp.h>
#include <pcl/common/centroid.h>

#include <cmath>

using namespace pcl_symmetry;

namespace {

constexpr double kPi = 3.14159265358979323846;

PartsParameters
small (std::uint32_t seed = 1, std::size_t points = 80000, double noise = 0.0)
{
  PartsParameters parameters;
  parameters.seed = seed;
  parameters.num_points = points;
  parameters.noise = noise;
  return parameters;
}

/** Fraction of instance \a i's points mapped into the reference frame within tolerance of the
  * reference's points, using \a transform for the instance. */
double
fraction (const GeneratedScene& scene, const InstanceSet& set, std::size_t i,
          const Eigen::Matrix4d& transform, double sigma)
{
  const auto reference = test::instancePoints (scene, set.instances.front ());
  // Noise of both points (3 sigma each) plus a few times the median nearest-neighbour spacing
  // (random uniform sampling: the median spacing is about 0.47 / sqrt(density)).
  const double tolerance = 6.0 * sigma + 4.0 * test::medianSpacing (reference);
  const auto mapped = test::instancePoints (scene, set.instances[i], transform.inverse ());
  return test::fractionWithin (*mapped, reference, tolerance);
}

} // namespace

TEST (CompositeSolid, SamplesTheOuterSurfaceUniformly)
{
  // Two overlapping unit cubes: the union is a 2 x 1 x 1 box, area 10.
  CompositeSolid solid ("bar");
  solid.addBox (Eigen::Vector3d (0, 0, 0), Eigen::Vector3d (1.2, 1, 1));
  solid.addBox (Eigen::Vector3d (0.8, 0, 0), Eigen::Vector3d (2, 1, 1));
  std::mt19937 rng = makeRandomStream (1, 0);
  std::vector<Eigen::Vector3d> points, normals;
  solid.sampleSurface (20000, rng, points, normals);
  ASSERT_EQ (20000u, points.size ());
  std::size_t end_faces = 0;
  for (std::size_t i = 0; i < points.size (); ++i) {
    const Eigen::Vector3d& p = points[i];
    // On the union's boundary, never inside.
    const bool on_boundary = p.x () <= 1e-9 || p.x () >= 2 - 1e-9 || p.y () <= 1e-9 ||
                             p.y () >= 1 - 1e-9 || p.z () <= 1e-9 || p.z () >= 1 - 1e-9;
    ASSERT_TRUE (on_boundary) << p.transpose ();
    ASSERT_NEAR (1.0, normals[i].norm (), 1e-12);
    if (std::abs (normals[i].x ()) > 0.5)
      ++end_faces;
  }
  // The two end faces are 2 of the 10 m^2.
  EXPECT_NEAR (0.2, static_cast<double> (end_faces) / points.size (), 0.01);
  EXPECT_THROW (solid.addBox (Eigen::Vector3d (0, 0, 0), Eigen::Vector3d (0, 1, 1)), ParameterError);

  // Two cubes touching face to face: the shared face is inside the union, never sampled.
  CompositeSolid touching ("touching");
  touching.addBox (Eigen::Vector3d (0, 0, 0), Eigen::Vector3d (1, 1, 1));
  touching.addBox (Eigen::Vector3d (1, 0, 0), Eigen::Vector3d (2, 1, 1));
  touching.sampleSurface (20000, rng, points, normals);
  for (std::size_t i = 0; i < points.size (); ++i)
    ASSERT_FALSE (std::abs (points[i].x () - 1.0) < 1e-9 && std::abs (normals[i].x ()) > 0.5)
        << points[i].transpose ();
}

TEST (PartsGenerator, PartsHaveNoRotationalSelfSymmetry)
{
  // A rotation taking a part onto itself would make its true transform ambiguous: check that
  // rotating by 90 / 180 degrees about each axis moves a noticeable share of its surface.
  for (int type = 0; type < numPartTypes (); ++type) {
    const CompositeSolid part = partsObject (type);
    std::mt19937 rng = makeRandomStream (1, 0);
    std::vector<Eigen::Vector3d> points, normals;
    part.sampleSurface (6000, rng, points, normals);
    pcl::PointCloud<pcl::PointXYZ>::Ptr cloud (new pcl::PointCloud<pcl::PointXYZ>);
    for (const auto& p : points)
      cloud->push_back (pcl::PointXYZ (p.x (), p.y (), p.z ()));
    const double tolerance = 3.0 * test::medianSpacing (cloud);
    for (int axis = 0; axis < 3; ++axis)
      for (double angle : {kPi / 2, kPi}) {
        const Eigen::Matrix3d r = Eigen::AngleAxisd (angle, Eigen::Vector3d::Unit (axis)).toRotationMatrix ();
        pcl::PointCloud<pcl::PointXYZ> rotated;
        for (const auto& p : points) {
          const Eigen::Vector3d q = r * p;
          rotated.push_back (pcl::PointXYZ (q.x (), q.y (), q.z ()));
        }
        EXPECT_LT (test::fractionWithin (rotated, cloud, tolerance), 0.95)
            << part.name () << " axis " << axis << " angle " << angle;
      }
  }
  EXPECT_THROW (partsObject (4), ParameterError);
}

TEST (PartsGenerator, TruthIsValidWithMirroredChairs)
{
  const GeneratedScene scene = generateParts (small ());
  test::expectValidTruth (scene, "parts");
  ASSERT_EQ (4u, scene.truth.instance_sets.size ());
  const std::vector<std::string> names{"chair", "l_bracket", "mug", "hammer"};
  const std::vector<std::size_t> copies{5, 4, 4, 3};
  for (std::size_t s = 0; s < 4; ++s) {
    const InstanceSet& set = scene.truth.instance_sets[s];
    EXPECT_EQ (names[s], set.name);
    ASSERT_EQ (copies[s], set.instances.size ());
    for (std::size_t i = 0; i < set.instances.size (); ++i) {
      const Eigen::Matrix3d linear = set.instances[i].transform.topLeftCorner<3, 3> ();
      const bool mirrored = s == 0 && i >= 3; // the last two chairs
      EXPECT_EQ (mirrored, set.instances[i].isReflection ()) << set.name << " " << i;
      EXPECT_NEAR (mirrored ? -1.0 : 1.0, linear.determinant (), 1e-9);
      // Every copy of a type gets the same number of points.
      EXPECT_EQ (set.instances.front ().point_indices.size (), set.instances[i].point_indices.size ());
    }
  }
  // Distractors: some points with label 0.
  const auto labels = scene.truth.labels (scene.cloud->size ());
  EXPECT_GT (std::count (labels.begin (), labels.end (), 0u), 100);
  // Everything inside the volume.
  for (const auto& p : *scene.cloud) {
    ASSERT_GE (p.x, 0.0f);
    ASSERT_LE (p.x, 3.0f);
  }
}

TEST (PartsGenerator, PointCountNearRequested)
{
  // Rounding per object: within (number of objects) / 2.
  const GeneratedScene scene = generateParts (small (1, 123457));
  EXPECT_NEAR (123457.0, static_cast<double> (scene.cloud->size ()), 9.0);
}

TEST (PartsGenerator, DeterministicForASeedAndAnyThreadCount)
{
  const int threads = omp_get_max_threads ();
  omp_set_num_threads (1);
  const GeneratedScene one = generateParts (small (2, 30000, 0.002));
  omp_set_num_threads (std::max (2, threads));
  const GeneratedScene two = generateParts (small (2, 30000, 0.002));
  omp_set_num_threads (threads);
  test::expectIdentical (one, two);
  EXPECT_TRUE (test::pointsDiffer (one, generateParts (small (3, 30000, 0.002))));
}

TEST (PartsGenerator, TransformsMapPartsOntoEachOther)
{
  for (double noise : {0.0, 0.003}) {
    const GeneratedScene scene = generateParts (small (1, 80000, noise));
    for (const InstanceSet& set : scene.truth.instance_sets)
      for (std::size_t i = 1; i < set.instances.size (); ++i)
        EXPECT_GE (fraction (scene, set, i, set.instances[i].transform, noise), 0.95)
            << set.name << " " << i << " noise " << noise;
  }
}

TEST (PartsGenerator, WrongTransformsAreCaught)
{
  const GeneratedScene scene = generateParts (small ());
  const InstanceSet& chairs = scene.truth.instance_sets.front ();
  for (std::size_t i = 1; i < chairs.instances.size (); ++i) {
    const Eigen::Matrix4d& t = chairs.instances[i].transform;
    // Rotated by 30 degrees about the instance's own vertical axis through its centroid.
    const auto points = test::instancePoints (scene, chairs.instances[i]);
    Eigen::Vector4f centroid;
    pcl::compute3DCentroid (*points, centroid);
    const Eigen::Vector3d c = centroid.head<3> ().cast<double> ();
    const Eigen::Matrix4d spin = (Eigen::Translation3d (c) *
                                  Eigen::AngleAxisd (kPi / 6, Eigen::Vector3d::UnitZ ()) *
                                  Eigen::Translation3d (-c))
                                     .matrix ();
    EXPECT_LT (fraction (scene, chairs, i, spin * t, 0.0), 0.8) << i;
    if (chairs.instances[i].isReflection ()) {
      // The mirrored chair mapped without its mirror (mirror about its centroid's x plane in the
      // reference frame): the armrest is on the wrong side.
      const Eigen::Vector4d c_ref4 = t.inverse () * Eigen::Vector4d (c.x (), c.y (), c.z (), 1.0);
      const Eigen::Vector3d c_ref = c_ref4.head<3> ();
      const Eigen::Matrix4d flip = (Eigen::Translation3d (c_ref) *
                                    Eigen::Affine3d (Eigen::Scaling (-1.0, 1.0, 1.0)) *
                                    Eigen::Translation3d (-c_ref))
                                       .matrix ();
      EXPECT_LT (fraction (scene, chairs, i, t * flip, 0.0), 0.9) << i;
    }
  }
}

TEST (PartsGenerator, RejectsBadParameters)
{
  PartsParameters parameters;
  parameters.copies = {};
  EXPECT_THROW (generateParts (parameters), ParameterError);
  parameters = PartsParameters ();
  parameters.mirrored_copies = 5; // copies[0] = 5: the reference cannot be mirrored
  EXPECT_THROW (parameters.validate (), ParameterError);
  parameters = PartsParameters ();
  parameters.volume_size = 1.0; // 18 objects do not fit
  try {
    generateParts (parameters);
    FAIL () << "placed in a 1 m cube";
  }
  catch (const ParameterError& e) {
    EXPECT_NE (std::string (e.what ()).find ("PartsParameters::volume_size"), std::string::npos);
  }
}
