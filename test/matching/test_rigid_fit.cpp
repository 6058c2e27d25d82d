#include <pcl_symmetry/matching/rigid_fit.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace {

using pcl_symmetry::fitRigidTransform;
using pcl_symmetry::RigidFit;
using pcl_symmetry::RigidFitOptions;

/** A uniformly distributed random rotation (a random unit quaternion). */
Eigen::Matrix3d
randomRotation (std::mt19937& rng)
{
  std::normal_distribution<double> gauss (0.0, 1.0);
  Eigen::Quaterniond q (gauss (rng), gauss (rng), gauss (rng), gauss (rng));
  q.normalize ();
  return q.toRotationMatrix ();
}

Eigen::Vector3d
randomVector (std::mt19937& rng, double half_extent)
{
  std::uniform_real_distribution<double> uniform (-half_extent, half_extent);
  return {uniform (rng), uniform (rng), uniform (rng)};
}

Eigen::Vector3d
randomUnit (std::mt19937& rng)
{
  std::normal_distribution<double> gauss (0.0, 1.0);
  Eigen::Vector3d v (gauss (rng), gauss (rng), gauss (rng));
  return v.normalized ();
}

Eigen::Matrix3Xd
randomPoints (std::mt19937& rng, int n, double half_extent = 0.5)
{
  Eigen::Matrix3Xd points (3, n);
  for (int i = 0; i < n; ++i)
    points.col (i) = randomVector (rng, half_extent);
  return points;
}

Eigen::Matrix4d
makeTransform (const Eigen::Matrix3d& linear, const Eigen::Vector3d& translation)
{
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity ();
  t.topLeftCorner<3, 3> () = linear;
  t.topRightCorner<3, 1> () = translation;
  return t;
}

Eigen::Matrix3Xd
applyTransform (const Eigen::Matrix4d& t, const Eigen::Matrix3Xd& points)
{
  return (t.topLeftCorner<3, 3> () * points).colwise () + Eigen::Vector3d (t.topRightCorner<3, 1> ());
}

/** Angle (degrees) of the rotation a^-1 b (a, b orthogonal, same handedness). */
double
rotationErrorDeg (const Eigen::Matrix3d& a, const Eigen::Matrix3d& b)
{
  const double c = std::clamp (((a.transpose () * b).trace () - 1.0) / 2.0, -1.0, 1.0);
  return std::acos (c) * 180.0 / M_PI;
}

const Eigen::Matrix3Xd kNoNormals (3, 0);

} // namespace

TEST (RigidFit, RecoversRandomMotionsFromThreeOrMorePoints)
{
  std::mt19937 rng (11);
  for (int trial = 0; trial < 50; ++trial) {
    const int n = 3 + trial % 8;
    const Eigen::Matrix3Xd src = randomPoints (rng, n);
    const Eigen::Matrix4d truth = makeTransform (randomRotation (rng), randomVector (rng, 5.0));
    const Eigen::Matrix3Xd dst = applyTransform (truth, src);

    const RigidFit fit = fitRigidTransform (src, dst, kNoNormals, kNoNormals, RigidFitOptions ());
    ASSERT_TRUE (fit.valid) << "trial " << trial << ", n = " << n;
    EXPECT_LT ((fit.transform - truth).cwiseAbs ().maxCoeff (), 1e-9) << "trial " << trial;
    EXPECT_LT (fit.rms, 1e-9);
    EXPECT_NEAR ((fit.transform.topLeftCorner<3, 3> ().determinant ()), 1.0, 1e-12);
    EXPECT_EQ (fit.transform.row (3), Eigen::RowVector4d (0, 0, 0, 1));
  }
}

TEST (RigidFit, IdentityForIdenticalSets)
{
  std::mt19937 rng (2);
  const Eigen::Matrix3Xd src = randomPoints (rng, 6);
  const RigidFit fit = fitRigidTransform (src, src, kNoNormals, kNoNormals, RigidFitOptions ());
  ASSERT_TRUE (fit.valid);
  EXPECT_LT ((fit.transform - Eigen::Matrix4d::Identity ()).cwiseAbs ().maxCoeff (), 1e-12);
  EXPECT_LT (fit.rms, 1e-12);
}

TEST (RigidFit, RecoversRandomMotionsFromTwoPointsWithNormals)
{
  std::mt19937 rng (12);
  RigidFitOptions options;
  options.normal_weight = 0.25;
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Matrix3Xd src = randomPoints (rng, 2);
    Eigen::Matrix3Xd src_normals (3, 2);
    src_normals.col (0) = randomUnit (rng);
    src_normals.col (1) = randomUnit (rng);
    const Eigen::Matrix3d rotation = randomRotation (rng);
    const Eigen::Matrix4d truth = makeTransform (rotation, randomVector (rng, 5.0));
    const Eigen::Matrix3Xd dst = applyTransform (truth, src);
    const Eigen::Matrix3Xd dst_normals = rotation * src_normals;

    const RigidFit fit = fitRigidTransform (src, dst, src_normals, dst_normals, options);
    ASSERT_TRUE (fit.valid) << "trial " << trial;
    EXPECT_LT ((fit.transform - truth).cwiseAbs ().maxCoeff (), 1e-8) << "trial " << trial;
    EXPECT_LT (fit.rms, 1e-8);
  }
}

TEST (RigidFit, TwoPointsWithoutNormalsAreUndetermined)
{
  std::mt19937 rng (13);
  const Eigen::Matrix3Xd src = randomPoints (rng, 2);
  const Eigen::Matrix4d truth = makeTransform (randomRotation (rng), randomVector (rng, 1.0));
  const Eigen::Matrix3Xd dst = applyTransform (truth, src);
  // No normals at all, and normals given but with zero weight: the rotation about the line
  // through the two points is free.
  EXPECT_FALSE (fitRigidTransform (src, dst, kNoNormals, kNoNormals, RigidFitOptions ()).valid);
  Eigen::Matrix3Xd normals (3, 2);
  normals.col (0) = randomUnit (rng);
  normals.col (1) = randomUnit (rng);
  RigidFitOptions zero_weight;
  zero_weight.normal_weight = 0.0;
  EXPECT_FALSE (fitRigidTransform (src, dst, normals, truth.topLeftCorner<3, 3> () * normals,
                                   zero_weight).valid);
}

TEST (RigidFit, ReflectionOnlyWhenAllowed)
{
  std::mt19937 rng (14);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Matrix3Xd src = randomPoints (rng, 8);
    // A mirror across a random plane through the origin, then a rigid motion.
    const Eigen::Vector3d axis = randomUnit (rng);
    const Eigen::Matrix3d mirror = Eigen::Matrix3d::Identity () - 2.0 * axis * axis.transpose ();
    const Eigen::Matrix3d linear = randomRotation (rng) * mirror;
    ASSERT_NEAR (linear.determinant (), -1.0, 1e-12);
    const Eigen::Matrix4d truth = makeTransform (linear, randomVector (rng, 3.0));
    const Eigen::Matrix3Xd dst = applyTransform (truth, src);

    RigidFitOptions allowed;
    allowed.allow_reflection = true;
    const RigidFit mirrored = fitRigidTransform (src, dst, kNoNormals, kNoNormals, allowed);
    ASSERT_TRUE (mirrored.valid);
    EXPECT_NEAR ((mirrored.transform.topLeftCorner<3, 3> ().determinant ()), -1.0, 1e-9);
    EXPECT_LT ((mirrored.transform - truth).cwiseAbs ().maxCoeff (), 1e-9) << "trial " << trial;
    EXPECT_LT (mirrored.rms, 1e-9);

    const RigidFit proper = fitRigidTransform (src, dst, kNoNormals, kNoNormals, RigidFitOptions ());
    ASSERT_TRUE (proper.valid);
    const Eigen::Matrix3d r = proper.transform.topLeftCorner<3, 3> ();
    EXPECT_NEAR (r.determinant (), 1.0, 1e-9);
    EXPECT_LT ((r.transpose () * r - Eigen::Matrix3d::Identity ()).cwiseAbs ().maxCoeff (), 1e-9);
    // A proper rotation cannot reproduce a mirrored, non-planar point set.
    EXPECT_GT (proper.rms, 1e-3) << "trial " << trial;
  }
}

TEST (RigidFit, ProperMotionStaysProperWhenReflectionsAllowed)
{
  std::mt19937 rng (15);
  RigidFitOptions allowed;
  allowed.allow_reflection = true;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Matrix3Xd src = randomPoints (rng, 6);
    const Eigen::Matrix4d truth = makeTransform (randomRotation (rng), randomVector (rng, 3.0));
    const RigidFit fit =
        fitRigidTransform (src, applyTransform (truth, src), kNoNormals, kNoNormals, allowed);
    ASSERT_TRUE (fit.valid);
    EXPECT_NEAR ((fit.transform.topLeftCorner<3, 3> ().determinant ()), 1.0, 1e-9);
    EXPECT_LT ((fit.transform - truth).cwiseAbs ().maxCoeff (), 1e-9);
  }
}

TEST (RigidFit, PlanarPointsPreferTheProperRotation)
{
  // Points in a plane: a mirror across that plane leaves them in place, so the proper and
  // the mirrored fit are equally good; the documented choice is the proper rotation.
  std::mt19937 rng (16);
  Eigen::Matrix3Xd src = randomPoints (rng, 6);
  src.row (2).setZero ();
  const Eigen::Matrix4d truth = makeTransform (randomRotation (rng), randomVector (rng, 1.0));
  RigidFitOptions allowed;
  allowed.allow_reflection = true;
  const RigidFit fit =
      fitRigidTransform (src, applyTransform (truth, src), kNoNormals, kNoNormals, allowed);
  ASSERT_TRUE (fit.valid);
  EXPECT_NEAR ((fit.transform.topLeftCorner<3, 3> ().determinant ()), 1.0, 1e-9);
  EXPECT_LT ((fit.transform - truth).cwiseAbs ().maxCoeff (), 1e-8);
}

TEST (RigidFit, CollinearPointsWithoutNormalsAreInvalid)
{
  std::mt19937 rng (17);
  const Eigen::Vector3d origin = randomVector (rng, 1.0);
  const Eigen::Vector3d direction = randomUnit (rng);
  Eigen::Matrix3Xd src (3, 5);
  for (int i = 0; i < 5; ++i)
    src.col (i) = origin + (0.1 * i - 0.2) * direction;
  const Eigen::Matrix4d truth = makeTransform (randomRotation (rng), randomVector (rng, 1.0));
  const Eigen::Matrix3Xd dst = applyTransform (truth, src);

  const RigidFit fit = fitRigidTransform (src, dst, kNoNormals, kNoNormals, RigidFitOptions ());
  EXPECT_FALSE (fit.valid);
  EXPECT_EQ (fit.transform, Eigen::Matrix4d::Identity ());

  // Normals along the same line do not help either.
  Eigen::Matrix3Xd line_normals (3, 5);
  for (int i = 0; i < 5; ++i)
    line_normals.col (i) = direction;
  RigidFitOptions options;
  options.normal_weight = 0.25;
  EXPECT_FALSE (fitRigidTransform (src, dst, line_normals,
                                   truth.topLeftCorner<3, 3> () * line_normals, options).valid);

  // One normal off the line makes it determined.
  Eigen::Matrix3Xd normals = line_normals;
  normals.col (2) = direction.unitOrthogonal ();
  const RigidFit with_normals =
      fitRigidTransform (src, dst, normals, truth.topLeftCorner<3, 3> () * normals, options);
  ASSERT_TRUE (with_normals.valid);
  EXPECT_LT ((with_normals.transform - truth).cwiseAbs ().maxCoeff (), 1e-8);
}

TEST (RigidFit, CoincidentPointsAreInvalid)
{
  Eigen::Matrix3Xd src (3, 4);
  src.colwise () = Eigen::Vector3d (0.3, -0.2, 1.0);
  const Eigen::Matrix3Xd dst = src.colwise () + Eigen::Vector3d (1.0, 0.0, 0.0);
  EXPECT_FALSE (fitRigidTransform (src, dst, kNoNormals, kNoNormals, RigidFitOptions ()).valid);
}

TEST (RigidFit, EmptyAndMismatchedInputIsInvalid)
{
  const Eigen::Matrix3Xd empty (3, 0);
  EXPECT_FALSE (fitRigidTransform (empty, empty, kNoNormals, kNoNormals, RigidFitOptions ()).valid);

  std::mt19937 rng (18);
  const Eigen::Matrix3Xd src = randomPoints (rng, 5);
  const Eigen::Matrix3Xd dst = randomPoints (rng, 4);
  const RigidFit fit = fitRigidTransform (src, dst, kNoNormals, kNoNormals, RigidFitOptions ());
  EXPECT_FALSE (fit.valid);
  EXPECT_EQ (fit.transform, Eigen::Matrix4d::Identity ());
}

TEST (RigidFit, NonFiniteInputIsInvalid)
{
  std::mt19937 rng (19);
  const Eigen::Matrix3Xd src = randomPoints (rng, 5);
  const Eigen::Matrix4d truth = makeTransform (randomRotation (rng), randomVector (rng, 1.0));
  const Eigen::Matrix3Xd dst = applyTransform (truth, src);
  const double nan = std::numeric_limits<double>::quiet_NaN ();
  const double inf = std::numeric_limits<double>::infinity ();

  Eigen::Matrix3Xd bad_src = src;
  bad_src (1, 3) = nan;
  EXPECT_FALSE (fitRigidTransform (bad_src, dst, kNoNormals, kNoNormals, RigidFitOptions ()).valid);
  Eigen::Matrix3Xd bad_dst = dst;
  bad_dst (0, 0) = inf;
  EXPECT_FALSE (fitRigidTransform (src, bad_dst, kNoNormals, kNoNormals, RigidFitOptions ()).valid);
  // The clean input still fits (the failure came from the NaN, not the data).
  EXPECT_TRUE (fitRigidTransform (src, dst, kNoNormals, kNoNormals, RigidFitOptions ()).valid);
}

TEST (RigidFit, NoiseGivesSmallError)
{
  std::mt19937 rng (20);
  std::normal_distribution<double> noise (0.0, 0.002);   // 2 mm on a 1 m constellation
  double worst_angle = 0.0, worst_translation = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Matrix3Xd src = randomPoints (rng, 20);
    const Eigen::Matrix4d truth = makeTransform (randomRotation (rng), randomVector (rng, 3.0));
    Eigen::Matrix3Xd dst = applyTransform (truth, src);
    for (Eigen::Index i = 0; i < dst.size (); ++i)
      dst.data ()[i] += noise (rng);

    const RigidFit fit = fitRigidTransform (src, dst, kNoNormals, kNoNormals, RigidFitOptions ());
    ASSERT_TRUE (fit.valid);
    const double angle =
        rotationErrorDeg (fit.transform.topLeftCorner<3, 3> (), truth.topLeftCorner<3, 3> ());
    // Compare the motion where the points are (the centroid), not at the far origin.
    const Eigen::Vector3d centroid = src.rowwise ().mean ();
    const Eigen::Vector4d c (centroid.x (), centroid.y (), centroid.z (), 1.0);
    const double translation = ((fit.transform - truth) * c).norm ();
    worst_angle = std::max (worst_angle, angle);
    worst_translation = std::max (worst_translation, translation);
    // rms is close to the noise (3 axes x 2 mm -> ~3.5 mm), never far above it.
    EXPECT_GT (fit.rms, 0.001);
    EXPECT_LT (fit.rms, 0.006);
  }
  EXPECT_LT (worst_angle, 1.0);
  EXPECT_LT (worst_translation, 0.005);
}

TEST (RigidFit, NormalsWeighInOnNoisyPositions)
{
  // Two points with exact normals and noisy positions: the fit still gives a rotation close to
  // the truth (the normals fix it), and rms measures positions only.
  std::mt19937 rng (21);
  std::normal_distribution<double> noise (0.0, 0.001);
  RigidFitOptions options;
  options.normal_weight = 1.0;
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::Matrix3Xd src (3, 2);
    src.col (0) = Eigen::Vector3d (-0.5, 0.0, 0.0);
    src.col (1) = Eigen::Vector3d (0.5, 0.0, 0.0);
    Eigen::Matrix3Xd src_normals (3, 2);
    src_normals.col (0) = Eigen::Vector3d (0.0, 1.0, 0.0);
    src_normals.col (1) = Eigen::Vector3d (0.0, 0.0, 1.0);
    const Eigen::Matrix3d rotation = randomRotation (rng);
    const Eigen::Matrix4d truth = makeTransform (rotation, randomVector (rng, 2.0));
    Eigen::Matrix3Xd dst = applyTransform (truth, src);
    for (Eigen::Index i = 0; i < dst.size (); ++i)
      dst.data ()[i] += noise (rng);
    const RigidFit fit =
        fitRigidTransform (src, dst, src_normals, rotation * src_normals, options);
    ASSERT_TRUE (fit.valid);
    EXPECT_LT (rotationErrorDeg (fit.transform.topLeftCorner<3, 3> (), rotation), 0.5);
    EXPECT_LT (fit.rms, 0.005);
  }
}

TEST (RigidFit, ForcedReflection)
{
  std::mt19937 rng (22);
  RigidFitOptions forced;
  forced.force_reflection = true;
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::Matrix3Xd src = randomPoints (rng, 8);
    const Eigen::Vector3d axis = randomUnit (rng);
    const Eigen::Matrix3d mirror = Eigen::Matrix3d::Identity () - 2.0 * axis * axis.transpose ();

    // Mirrored data: recovered exactly.
    const Eigen::Matrix4d mirrored_truth = makeTransform (randomRotation (rng) * mirror, randomVector (rng, 3.0));
    const RigidFit exact =
        fitRigidTransform (src, applyTransform (mirrored_truth, src), kNoNormals, kNoNormals, forced);
    ASSERT_TRUE (exact.valid);
    EXPECT_LT ((exact.transform - mirrored_truth).cwiseAbs ().maxCoeff (), 1e-9) << "trial " << trial;

    // Proper data: still a mirror (it takes precedence over allow_reflection), so it cannot fit.
    const Eigen::Matrix4d proper_truth = makeTransform (randomRotation (rng), randomVector (rng, 3.0));
    RigidFitOptions both = forced;
    both.allow_reflection = true;
    const RigidFit mirrored_fit =
        fitRigidTransform (src, applyTransform (proper_truth, src), kNoNormals, kNoNormals, both);
    ASSERT_TRUE (mirrored_fit.valid);
    EXPECT_NEAR ((mirrored_fit.transform.topLeftCorner<3, 3> ().determinant ()), -1.0, 1e-9);
    EXPECT_GT (mirrored_fit.rms, 1e-3);
  }

  // Planar points: the mirror across their plane fixes them, so a forced reflection fits
  // a proper motion exactly (det -1, rms 0).
  Eigen::Matrix3Xd planar = randomPoints (rng, 6);
  planar.row (2).setZero ();
  const Eigen::Matrix4d truth = makeTransform (randomRotation (rng), randomVector (rng, 1.0));
  const RigidFit fit = fitRigidTransform (planar, applyTransform (truth, planar), kNoNormals, kNoNormals, forced);
  ASSERT_TRUE (fit.valid);
  EXPECT_NEAR ((fit.transform.topLeftCorner<3, 3> ().determinant ()), -1.0, 1e-9);
  EXPECT_LT (fit.rms, 1e-9);
}
