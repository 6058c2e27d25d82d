#include <pcl_symmetry/features/slippage_analysis.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <functional>
#include <random>

using pcl_symmetry::SlippageMoments;

namespace {

/** A sampled surface patch: point and unit normal for parameters (u, v) in [-1, 1]^2. */
using Surface = std::function<void (double u, double v, Eigen::Vector3d& p, Eigen::Vector3d& n)>;

SlippageMoments
sample (const Surface& surface, const Eigen::Affine3d& motion = Eigen::Affine3d::Identity (),
        int grid = 40)
{
  SlippageMoments moments;
  for (int i = 0; i < grid; ++i)
    for (int j = 0; j < grid; ++j) {
      const double u = -1.0 + 2.0 * (i + 0.5) / grid;
      const double v = -1.0 + 2.0 * (j + 0.5) / grid;
      Eigen::Vector3d p, n;
      surface (u, v, p, n);
      moments.add (motion * p, motion.linear () * n);
    }
  return moments;
}

int
slippableMotions (const Surface& surface, double scale = 1.0)
{
  return pcl_symmetry::analyseSlippage (pcl_symmetry::slippageMatrix (sample (surface), scale))
      .num_slippable;
}

void
plane (double u, double v, Eigen::Vector3d& p, Eigen::Vector3d& n)
{
  p = Eigen::Vector3d (u, v, 0.0);
  n = Eigen::Vector3d::UnitZ ();
}

void
sphere (double u, double v, Eigen::Vector3d& p, Eigen::Vector3d& n)
{
  const double theta = 0.6 * M_PI * u, phi = 0.5 + 0.4 * M_PI * v;
  n = Eigen::Vector3d (std::cos (theta) * std::sin (phi), std::sin (theta) * std::sin (phi),
                       std::cos (phi));
  p = 1.5 * n;
}

void
cylinder (double u, double v, Eigen::Vector3d& p, Eigen::Vector3d& n)
{
  const double theta = 0.8 * M_PI * u;
  n = Eigen::Vector3d (std::cos (theta), std::sin (theta), 0.0);
  p = Eigen::Vector3d (0.0, 0.0, v) + 0.7 * n;
}

/** A screw (helicoid-like) surface: x = r cos t, y = r sin t, z = pitch t. */
void
helicoid (double u, double v, Eigen::Vector3d& p, Eigen::Vector3d& n)
{
  const double r = 0.4 + 0.6 * (u + 1.0), t = 1.5 * v, pitch = 0.3;
  p = Eigen::Vector3d (r * std::cos (t), r * std::sin (t), pitch * t);
  const Eigen::Vector3d dr (std::cos (t), std::sin (t), 0.0);
  const Eigen::Vector3d dt (-r * std::sin (t), r * std::cos (t), pitch);
  n = dr.cross (dt).normalized ();
}

/** Three faces of a cube meeting at the origin, each a third of the parameter square. */
void
corner (double u, double v, Eigen::Vector3d& p, Eigen::Vector3d& n)
{
  const double a = 0.5 * (u + 1.0), b = 0.5 * (v + 1.0);
  if (u < -1.0 / 3.0) {
    p = Eigen::Vector3d (0.0, a * 3.0, b);
    n = Eigen::Vector3d::UnitX ();
  }
  else if (u < 1.0 / 3.0) {
    p = Eigen::Vector3d ((a - 1.0 / 3.0) * 3.0, 0.0, b);
    n = Eigen::Vector3d::UnitY ();
  }
  else {
    p = Eigen::Vector3d ((a - 2.0 / 3.0) * 3.0, b, 0.0);
    n = Eigen::Vector3d::UnitZ ();
  }
}

} // namespace

TEST (SlippageAnalysis, KnownSlippableMotions)
{
  EXPECT_EQ (slippableMotions (plane), 3);
  EXPECT_EQ (slippableMotions (sphere, 1.5), 3);
  EXPECT_EQ (slippableMotions (cylinder), 2);
  EXPECT_EQ (slippableMotions (helicoid), 1);
  EXPECT_EQ (slippableMotions (corner), 0);
}

TEST (SlippageAnalysis, InvariantToRigidMotionAndOrigin)
{
  const Eigen::Affine3d motion = Eigen::Translation3d (10.0, -4.0, 2.5) *
                                 Eigen::AngleAxisd (0.9, Eigen::Vector3d (1, 2, -1).normalized ());
  const auto a = pcl_symmetry::analyseSlippage (pcl_symmetry::slippageMatrix (sample (corner), 1.0));
  const auto b = pcl_symmetry::analyseSlippage (
      pcl_symmetry::slippageMatrix (sample (corner, motion), 1.0));
  EXPECT_LT ((a.eigenvalues - b.eigenvalues).cwiseAbs ().maxCoeff (), 1e-9);
  EXPECT_NEAR (a.uniqueness, b.uniqueness, 1e-9);
  EXPECT_GT (a.uniqueness, 0.01);
}

TEST (SlippageAnalysis, ScaleNormalisationMakesTheMeasureScaleFree)
{
  const Eigen::Affine3d grow (Eigen::Scaling (3.0));
  const auto small = pcl_symmetry::analyseSlippage (pcl_symmetry::slippageMatrix (sample (corner), 1.0));
  const auto large =
      pcl_symmetry::analyseSlippage (pcl_symmetry::slippageMatrix (sample (corner, grow), 3.0));
  EXPECT_NEAR (small.uniqueness, large.uniqueness, 1e-9);
}

TEST (SlippageAnalysis, PlaneSlidesInItsOwnPlane)
{
  const auto analysis =
      pcl_symmetry::analyseSlippage (pcl_symmetry::slippageMatrix (sample (plane), 1.0));
  ASSERT_EQ (analysis.num_slippable, 3);
  // The slippable motions: rotation about z and translations along x and y.
  Eigen::Matrix<double, 6, 3> expected = Eigen::Matrix<double, 6, 3>::Zero ();
  expected (2, 0) = expected (3, 1) = expected (4, 2) = 1.0;
  const Eigen::Matrix<double, 6, 3> found = analysis.eigenvectors.leftCols<3> ();
  // Same subspace: projecting the expected basis onto the found one keeps it whole.
  EXPECT_NEAR ((found * found.transpose () * expected - expected).norm (), 0.0, 1e-9);
}

TEST (SlippageAnalysis, EmptyAndDegenerate)
{
  EXPECT_TRUE (pcl_symmetry::slippageMatrix (SlippageMoments (), 1.0).isZero ());
  const auto analysis = pcl_symmetry::analyseSlippage (pcl_symmetry::Matrix6d::Zero ());
  EXPECT_TRUE (std::isnan (analysis.uniqueness));
  EXPECT_EQ (analysis.num_slippable, 6);
}
