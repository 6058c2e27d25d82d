/** \file test_urshape_builder.cpp  buildUrshape () and urshapeCoverage () with known answers:
  * the reconstructed urshape of noisy copies lies on the true surface, each instance gets back
  * only the part of the urshape it had, and points the urshape does not represent are named. */

#include <pcl_symmetry/filters/urshape_builder.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using pcl_symmetry::buildUrshape;
using pcl_symmetry::InstanceSet;
using pcl_symmetry::PsymUrshape;
using pcl_symmetry::UrshapeCoverage;
using pcl_symmetry::UrshapeMode;
using pcl_symmetry::UrshapeOptions;

namespace {

/** Copies of a 0.6 x 0.4 m plate at z = 0 with a 0.1 m box bump on it (the urshape), sampled
  * on a 1 cm grid with Gaussian noise of \a sigma along z, each moved by its transform. */
struct Copies
{
  std::vector<Eigen::Vector3f> points;
  InstanceSet set;
};

/** Height of the plate with its bump at (x, y). */
float
height (float x, float y)
{
  return (x > 0.2f && x < 0.3f && y > 0.1f && y < 0.2f) ? 0.05f : 0.0f;
}

void
addCopy (Copies& copies, const Eigen::Matrix4d& transform, float sigma, float max_x, std::mt19937& random,
         int id)
{
  std::normal_distribution<float> noise (0.0f, sigma);
  pcl_symmetry::Instance instance;
  instance.id = id;
  instance.transform = transform;
  for (int i = 0; i <= 60; ++i)
    for (int j = 0; j <= 40; ++j) {
      const float x = 0.01f * static_cast<float> (i), y = 0.01f * static_cast<float> (j);
      if (x > max_x)
        continue;
      const Eigen::Vector4d u (x, y, height (x, y) + noise (random), 1.0);
      instance.point_indices.push_back (static_cast<int> (copies.points.size ()));
      copies.points.push_back ((transform * u).head<3> ().cast<float> ());
    }
  instance.num_points = instance.point_indices.size ();
  copies.set.instances.push_back (instance);
}

Eigen::Matrix4d
moved (double dx, double angle)
{
  Eigen::Affine3d motion = Eigen::Translation3d (dx, 0.5, 0.2) * Eigen::AngleAxisd (angle, Eigen::Vector3d::UnitZ ());
  return motion.matrix ();
}

} // namespace

TEST (UrshapeBuilder, ReconstructedUrshapeLiesOnTheTrueSurface)
{
  std::mt19937 random (3);
  Copies copies;
  copies.set.id = 1;
  for (int k = 0; k < 8; ++k)
    addCopy (copies, moved (1.0 * k, 0.3 * k), 0.003f, 1.0f, random, k + 1);
  UrshapeOptions options;
  options.voxel_size = 0.01;
  // Squared error of an urshape-frame point away from the bump's walls (where the surface is
  // one plane), or -1 there.
  const auto flat_error = [] (const Eigen::Vector3d& u) {
    const bool near_wall = u.x () > 0.18 && u.x () < 0.32 && u.y () > 0.08 && u.y () < 0.22 &&
                           !(u.x () > 0.22 && u.x () < 0.28 && u.y () > 0.12 && u.y () < 0.18);
    return near_wall ? -1.0
                     : std::pow (u.z () - height (static_cast<float> (u.x ()), static_cast<float> (u.y ())), 2);
  };
  double sums[3] = {0.0, 0.0, 0.0}; // input, merged, reconstructed
  std::size_t counts[3] = {0, 0, 0};
  const auto add = [&] (int which, const Eigen::Vector3d& u) {
    const double e = flat_error (u);
    if (e >= 0.0) {
      sums[which] += e;
      ++counts[which];
    }
  };
  for (const auto& instance : copies.set.instances)
    for (const int i : instance.point_indices)
      add (0, (instance.transform.inverse () *
               copies.points[static_cast<std::size_t> (i)].cast<double> ().homogeneous ())
                  .head<3> ());
  for (const UrshapeMode mode : {UrshapeMode::merged, UrshapeMode::reconstructed}) {
    options.mode = mode;
    const PsymUrshape urshape = buildUrshape (copies.set, copies.points, nullptr, options);
    ASSERT_GT (urshape.points.size (), 1000u);
    for (const Eigen::Vector3d& u : urshape.points)
      add (mode == UrshapeMode::merged ? 1 : 2, u);
  }
  const double input_rms = std::sqrt (sums[0] / static_cast<double> (counts[0]));
  const double merged_rms = std::sqrt (sums[1] / static_cast<double> (counts[1]));
  const double reconstructed_rms = std::sqrt (sums[2] / static_cast<double> (counts[2]));
  // 8 copies averaged: the noise drops by about sqrt (8) on the reconstructed surface; the
  // voxel centroids of the merged urshape average fewer points (one voxel's worth).
  EXPECT_NEAR (input_rms, 0.003, 0.0003);
  EXPECT_LT (reconstructed_rms, 0.5 * input_rms);
  EXPECT_LT (reconstructed_rms, merged_rms);
}

TEST (UrshapeBuilder, EachInstanceGetsBackWhatItHad)
{
  std::mt19937 random (5);
  Copies copies;
  copies.set.id = 1;
  addCopy (copies, moved (0.0, 0.0), 0.001f, 1.0f, random, 1);
  addCopy (copies, moved (1.0, 0.5), 0.001f, 1.0f, random, 2);
  addCopy (copies, moved (2.0, 1.0), 0.001f, 0.3f, random, 3); // only the half x <= 0.3
  UrshapeOptions options;
  options.voxel_size = 0.01;
  const PsymUrshape urshape = buildUrshape (copies.set, copies.points, nullptr, options);
  const UrshapeCoverage coverage = pcl_symmetry::urshapeCoverage (copies.set, copies.points, urshape, 0.01);
  ASSERT_EQ (coverage.restore.size (), 3u);
  EXPECT_TRUE (coverage.unrepresented.empty ());
  std::size_t whole = 0, half = 0, beyond = 0;
  for (std::size_t u = 0; u < urshape.points.size (); ++u) {
    whole += coverage.restore[0][u];
    EXPECT_EQ (coverage.restore[0][u], coverage.restore[1][u]);
    half += coverage.restore[2][u];
    beyond += coverage.restore[2][u] && urshape.points[u].x () > 0.3 + 0.015 + 1e-6;
  }
  EXPECT_EQ (whole, urshape.points.size ());
  // Columns x <= 0.3 (31 of 61) and the 1.5 spacings beyond, plus the bump's walls.
  EXPECT_GT (static_cast<double> (half) / static_cast<double> (whole), 0.5);
  EXPECT_LT (static_cast<double> (half) / static_cast<double> (whole), 0.6);
  EXPECT_EQ (beyond, 0u); // none farther than 1.5 spacings from the instance's own points
}

TEST (UrshapeBuilder, PointsTheUrshapeDoesNotRepresentAreNamed)
{
  std::mt19937 random (7);
  Copies copies;
  copies.set.id = 1;
  for (int k = 0; k < 5; ++k)
    addCopy (copies, moved (1.0 * k, 0.0), 0.001f, 1.0f, random, k + 1);
  // The last copy has a post of its own, 10 cm high, that no other copy has.
  pcl_symmetry::Instance& odd = copies.set.instances.back ();
  std::vector<int> post;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) {
      const Eigen::Vector4d u (0.5 + 0.005 * i, 0.3 + 0.005 * j, 0.1, 1.0);
      post.push_back (static_cast<int> (copies.points.size ()));
      odd.point_indices.push_back (post.back ());
      copies.points.push_back ((odd.transform * u).head<3> ().cast<float> ());
    }
  UrshapeOptions options;
  options.voxel_size = 0.01;
  options.min_support = 0.5; // the post is seen by one copy in five: not in the urshape
  const PsymUrshape urshape = buildUrshape (copies.set, copies.points, nullptr, options);
  const UrshapeCoverage coverage = pcl_symmetry::urshapeCoverage (copies.set, copies.points, urshape, 0.01);
  EXPECT_EQ (coverage.unrepresented, post);
  for (const Eigen::Vector3d& u : urshape.points)
    EXPECT_LT (u.z (), 0.08);
  EXPECT_THROW (pcl_symmetry::urshapeCoverage (copies.set, copies.points, urshape, 0.0), std::invalid_argument);
}
