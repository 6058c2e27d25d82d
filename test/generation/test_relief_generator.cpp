#include "truth_checks.h"

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/generation/glyph_plane.h>
#include <pcl_symmetry/generation/height_field_glyph.h>
#include <pcl_symmetry/generation/random_stream.h>
#include <pcl_symmetry/generation/relief_generator.h>

#include <gtest/gtest.h>
#include <omp.h>
#include <pcl/common/centroid.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

using namespace pcl_symmetry;

namespace {

constexpr double kPi = 3.14159265358979323846;

ReliefParameters
small (std::uint32_t seed = 1, std::size_t points = 200000, double noise = 0.0)
{
  ReliefParameters parameters;
  parameters.seed = seed;
  parameters.num_points = points;
  parameters.noise = noise;
  return parameters;
}

/** RMS difference between glyph \a a and glyph \a b rotated by \a angle (and mirrored),
  * relative to the RMS height of \a a, over a polar grid of the unit disc. */
double
relativeDifference (const GlyphShape& a, const GlyphShape& b, double angle, bool mirrored)
{
  double difference = 0.0;
  double norm = 0.0;
  for (int ri = 1; ri <= 20; ++ri)
    for (int ti = 0; ti < 72; ++ti) {
      const double r = ri / 21.0;
      const double t = ti * 2.0 * kPi / 72.0;
      const Eigen::Vector2d uv (r * std::cos (t), r * std::sin (t));
      const double c = std::cos (angle), s = std::sin (angle);
      Eigen::Vector2d q (c * uv.x () + s * uv.y (), -s * uv.x () + c * uv.y ());
      if (mirrored)
        q.y () = -q.y ();
      const double ha = a.height (uv);
      const double hb = b.height (q);
      difference += r * (ha - hb) * (ha - hb);
      norm += r * ha * ha;
    }
  return std::sqrt (difference / norm);
}

/** The consistency measures of one instance mapped into its reference's frame. */
struct Agreement
{
  /** Fraction of the points with a reference point within the point-to-point tolerance. */
  double near = 0.0;
  /** Fraction of the points within the point-to-plane tolerance of the nearest reference
    * point's tangent plane (its true normal): a much sharper test of a height field. */
  double on_surface = 0.0;
  /** The same over the raised points only (height over a quarter of the amplitude plus two
    * noise sigmas), the
    * glyph's features: the plain parts of the disc match under any in-plane motion. */
  double raised_on_surface = 0.0;
  std::size_t raised = 0;
};

Agreement
agreement (const GeneratedScene& scene, const Instance& reference, const Instance& instance,
           const Eigen::Matrix4d& to_reference, double amplitude, double sigma)
{
  const auto target = test::instancePoints (scene, reference);
  const double spacing = test::medianSpacing (target);
  // Point to point: noise of both points (3 sigma each) plus twice the sampling spacing.
  const double near_tolerance = 6.0 * sigma + 2.0 * spacing;
  // Point to plane: the noise, plus the height-field's bending over a sampling step
  // (curvature up to about amplitude / (0.04 m)^2 for the narrowest features).
  const double plane_tolerance = 6.0 * sigma + 0.25 * spacing;
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud (target);
  std::vector<int> k (1);
  std::vector<float> d2 (1);
  Agreement result;
  std::size_t near = 0, on_surface = 0, raised_on_surface = 0, n = 0;
  for (int index : instance.point_indices) {
    const pcl::PointNormal& p = (*scene.cloud)[static_cast<std::size_t> (index)];
    const Eigen::Vector4d q4 = to_reference * Eigen::Vector4d (p.x, p.y, p.z, 1.0);
    const pcl::PointXYZ q (static_cast<float> (q4.x ()), static_cast<float> (q4.y ()),
                           static_cast<float> (q4.z ()));
    if (tree.nearestKSearch (q, 1, k, d2) != 1)
      continue;
    ++n;
    near += d2[0] <= near_tolerance * near_tolerance ? 1 : 0;
    const pcl::PointNormal& r =
        (*scene.cloud)[static_cast<std::size_t> (reference.point_indices[static_cast<std::size_t> (k[0])])];
    const double residual = std::abs (r.normal_x * (q.x - r.x) + r.normal_y * (q.y - r.y) +
                                      r.normal_z * (q.z - r.z));
    const bool fits = residual <= plane_tolerance;
    on_surface += fits ? 1 : 0;
    if (p.z > amplitude / 4.0 + 2.0 * sigma) {
      ++result.raised;
      raised_on_surface += fits ? 1 : 0;
    }
  }
  result.near = n ? static_cast<double> (near) / n : 0.0;
  result.on_surface = n ? static_cast<double> (on_surface) / n : 0.0;
  result.raised_on_surface =
      result.raised ? static_cast<double> (raised_on_surface) / result.raised : 0.0;
  return result;
}

/** Every instance of every set mapped into the reference frame (T_i^-1) agrees with the
  * reference: at least 95 % of its points by each measure. */
void
expectConsistent (const GeneratedScene& scene, double amplitude, double sigma)
{
  for (const InstanceSet& set : scene.truth.instance_sets) {
    const Instance& first = set.instances.front ();
    for (std::size_t i = 1; i < set.instances.size (); ++i) {
      const Instance& instance = set.instances[i];
      const Agreement a =
          agreement (scene, first, instance, instance.transform.inverse (), amplitude, sigma);
      EXPECT_GE (a.near, 0.95) << set.name << " instance " << instance.id;
      EXPECT_GE (a.on_surface, 0.95) << set.name << " instance " << instance.id;
      EXPECT_GT (a.raised, 50u) << set.name << " instance " << instance.id;
      EXPECT_GE (a.raised_on_surface, 0.95) << set.name << " instance " << instance.id;
      if (std::getenv ("PCL_SYMMETRY_TEST_VERBOSE"))
        std::printf ("%s %d: near %.3f on_surface %.3f raised %zu raised_on_surface %.3f\n",
                     set.name.c_str (), instance.id, a.near, a.on_surface, a.raised,
                     a.raised_on_surface);
      // Same size: the support discs are equal.
      EXPECT_NEAR (static_cast<double> (instance.point_indices.size ()),
                   static_cast<double> (first.point_indices.size ()),
                   0.1 * static_cast<double> (first.point_indices.size ()));
    }
  }
}

} // namespace

TEST (HeightFieldGlyph, KindsAreNeitherRotationNorMirrorSymmetricNorAlike)
{
  ASSERT_EQ (3, numGlyphKinds ());
  for (int k = 0; k < numGlyphKinds (); ++k) {
    const GlyphShape a = glyphKind (k);
    EXPECT_NEAR (0.0, relativeDifference (a, a, 0.0, false), 1e-12);
    for (int l = 0; l < numGlyphKinds (); ++l) {
      const GlyphShape b = glyphKind (l);
      for (int step = 0; step < 360; step += 3)
        for (bool mirrored : {false, true}) {
          // A glyph is of course close to itself turned by a few degrees.
          if (k == l && !mirrored && (step < 30 || step > 330))
            continue;
          EXPECT_GT (relativeDifference (a, b, step * kPi / 180.0, mirrored), 0.3)
              << a.name << " vs " << b.name << " rotated " << step << (mirrored ? " mirrored" : "");
        }
    }
  }
  EXPECT_THROW (glyphKind (3), ParameterError);
  // Faded to zero at the rim, zero outside.
  EXPECT_NEAR (0.0, glyphKind (0).height (Eigen::Vector2d (0.9999, 0.0)), 1e-6);
  EXPECT_EQ (0.0, glyphKind (1).height (Eigen::Vector2d (1.5, 0.0)));
}

TEST (GlyphPlane, PlacementMatrixMatchesToLocal)
{
  GlyphPlacement g;
  g.centre = Eigen::Vector2d (3.0, 4.0);
  g.angle = 0.7;
  g.radius = 0.5;
  for (bool mirrored : {false, true}) {
    g.mirrored = mirrored;
    const Eigen::Vector2d uv (0.3, -0.2);
    const Eigen::Vector4d world = g.matrix () * Eigen::Vector4d (0.5 * uv.x (), 0.5 * uv.y (), 0, 1);
    EXPECT_TRUE (g.toLocal (world.head<2> ()).isApprox (uv, 1e-12));
    const Eigen::Matrix3d linear = g.matrix ().topLeftCorner<3, 3> ();
    EXPECT_NEAR (mirrored ? -1.0 : 1.0, linear.determinant (), 1e-12);
  }
}

TEST (ReliefGenerator, TruthIsValidWithMirroredInstances)
{
  const GeneratedScene scene = generateRelief (small ());
  test::expectValidTruth (scene, "relief");
  ASSERT_EQ (3u, scene.truth.instance_sets.size ());
  EXPECT_EQ (50u, scene.truth.numInstances ());
  int mirrored = 0;
  for (const InstanceSet& set : scene.truth.instance_sets) {
    EXPECT_FALSE (set.instances.front ().isReflection ());
    for (const Instance& instance : set.instances) {
      const Eigen::Matrix3d linear = instance.transform.topLeftCorner<3, 3> ();
      if (instance.isReflection ()) {
        ++mirrored;
        EXPECT_NEAR (-1.0, linear.determinant (), 1e-12);
      }
      // In-plane motions: z is kept.
      EXPECT_NEAR (1.0, linear (2, 2), 1e-12);
      EXPECT_NEAR (0.0, instance.transform (2, 3), 1e-12);
      EXPECT_GT (instance.point_indices.size (), 400u);
    }
  }
  EXPECT_GE (mirrored, 3); // at least one per kind
  // Distractors and the plane: label 0 points exist.
  const auto labels = scene.truth.labels (scene.cloud->size ());
  EXPECT_GT (std::count (labels.begin (), labels.end (), 0u), 0);
}

TEST (ReliefGenerator, PointCountNearRequested)
{
  // n x n grid, n = round(sqrt(N)): within 2 sqrt(N) + 1 of N.
  for (std::size_t n : {10000u, 90000u, 123456u}) {
    const GeneratedScene scene = generateRelief (small (1, n));
    EXPECT_NEAR (static_cast<double> (n), static_cast<double> (scene.cloud->size ()),
                 2.0 * std::sqrt (static_cast<double> (n)) + 1.0);
  }
}

TEST (ReliefGenerator, DeterministicForASeedAndAnyThreadCount)
{
  const int threads = omp_get_max_threads ();
  omp_set_num_threads (1);
  const GeneratedScene one = generateRelief (small (3, 40000, 0.1));
  omp_set_num_threads (std::max (2, threads));
  const GeneratedScene two = generateRelief (small (3, 40000, 0.1));
  omp_set_num_threads (threads);
  test::expectIdentical (one, two);
  const GeneratedScene other = generateRelief (small (4, 40000, 0.1));
  EXPECT_TRUE (test::pointsDiffer (one, other));
  EXPECT_FALSE (one.truth.instance_sets[0].instances[1].transform ==
                other.truth.instance_sets[0].instances[1].transform);
}

TEST (ReliefGenerator, TransformsMapGlyphsOntoEachOther)
{
  const ReliefParameters clean = small ();
  expectConsistent (generateRelief (clean), clean.amplitude, 0.0);
  // With the thesis's 10 % noise.
  const ReliefParameters noisy = small (2, 200000, 0.1);
  expectConsistent (generateRelief (noisy), noisy.amplitude, noisy.noise * noisy.amplitude);
}

TEST (ReliefGenerator, WrongTransformsAreCaught)
{
  // Turning a transform by 20 degrees about the glyph's centre, or dropping its mirror, must
  // break the check above.
  const ReliefParameters parameters = small ();
  const GeneratedScene scene = generateRelief (parameters);
  for (const InstanceSet& set : scene.truth.instance_sets) {
    const Instance& first = set.instances.front ();
    const auto reference = test::instancePoints (scene, first);
    Eigen::Vector4f centroid;
    pcl::compute3DCentroid (*reference, centroid);
    const Eigen::Vector3d centre (centroid.x (), centroid.y (), 0.0);
    const Eigen::Matrix4d turn =
        (Eigen::Translation3d (centre) *
         Eigen::AngleAxisd (20.0 * kPi / 180.0, Eigen::Vector3d::UnitZ ()) *
         Eigen::Translation3d (-centre))
            .matrix ();
    // Mirror about the line through the reference centre along the reference's x axis.
    const Eigen::Matrix4d flip = (Eigen::Translation3d (centre) *
                                  Eigen::Affine3d (Eigen::Scaling (1.0, -1.0, 1.0)) *
                                  Eigen::Translation3d (-centre))
                                     .matrix ();
    for (std::size_t i = 1; i < set.instances.size (); ++i) {
      const Instance& instance = set.instances[i];
      const Eigen::Matrix4d turned = instance.transform * turn;
      const double turned_agreement =
          agreement (scene, first, instance, turned.inverse (), parameters.amplitude, 0.0)
              .raised_on_surface;
      EXPECT_LT (turned_agreement, 0.6) << set.name << " " << instance.id << " turned";
      if (std::getenv ("PCL_SYMMETRY_TEST_VERBOSE"))
        std::printf ("%s %d turned: raised_on_surface %.3f\n", set.name.c_str (), instance.id,
                     turned_agreement);
      if (instance.isReflection ()) {
        const Eigen::Matrix4d proper = instance.transform * flip; // det +1, same place
        EXPECT_LT (agreement (scene, first, instance, proper.inverse (), parameters.amplitude, 0.0)
                       .raised_on_surface,
                   0.6)
            << set.name << " " << instance.id << " unmirrored";
      }
    }
  }
}

TEST (ReliefGenerator, NoiseIsAFractionOfTheAmplitude)
{
  ReliefParameters parameters = small (1, 40000, 0.0);
  parameters.num_glyphs = 1;
  parameters.num_kinds = 1;
  parameters.num_distractors = 0;
  parameters.noise = 0.25;
  const GeneratedScene scene = generateRelief (parameters);
  // Away from the single glyph the plane is z = 0 plus noise of std 0.25 * amplitude.
  const auto& set = scene.truth.instance_sets.front ();
  std::vector<std::uint32_t> labels = scene.truth.labels (scene.cloud->size ());
  double sum = 0.0, squares = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < scene.cloud->size (); ++i)
    if (labels[i] == 0) {
      sum += (*scene.cloud)[i].z;
      squares += (*scene.cloud)[i].z * (*scene.cloud)[i].z;
      ++n;
    }
  const double mean = sum / n;
  EXPECT_NEAR (0.0, mean, 0.002);
  EXPECT_NEAR (0.25 * parameters.amplitude, std::sqrt (squares / n - mean * mean), 0.001);
  EXPECT_EQ (1u, set.instances.size ());
}

TEST (ReliefGenerator, RejectsBadParameters)
{
  ReliefParameters parameters;
  parameters.num_kinds = 4;
  EXPECT_THROW (generateRelief (parameters), ParameterError);
  parameters = ReliefParameters ();
  parameters.noise = -0.1;
  EXPECT_THROW (parameters.validate (), ParameterError);
  parameters = ReliefParameters ();
  parameters.num_glyphs = 500; // does not fit the 12 m plane
  try {
    generateRelief (parameters);
    FAIL () << "500 glyphs placed";
  }
  catch (const ParameterError& e) {
    EXPECT_NE (std::string (e.what ()).find ("ReliefParameters::plane_size"), std::string::npos);
  }
}
