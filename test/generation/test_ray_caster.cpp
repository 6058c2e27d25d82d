#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/generation/random_stream.h>
#include <pcl_symmetry/generation/ray_caster.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using pcl_symmetry::RayCaster;

TEST (RayCaster, RectangleHitAndNormalFacesTheRay)
{
  RayCaster caster;
  caster.addRectangle (1, Eigen::Vector3d (0, 0, 0), Eigen::Vector3d (10, 0, 5), 7);
  caster.build ();
  RayCaster::Hit hit;
  ASSERT_TRUE (caster.intersect (Eigen::Vector3d (5, -10, 2), Eigen::Vector3d (0, 1, 0), hit));
  EXPECT_DOUBLE_EQ (10.0, hit.distance);
  EXPECT_EQ (7, hit.label);
  EXPECT_EQ (0, hit.surface);
  EXPECT_TRUE (hit.normal.isApprox (Eigen::Vector3d (0, -1, 0)));
  // From behind: two-sided, the normal flips.
  ASSERT_TRUE (caster.intersect (Eigen::Vector3d (5, 3, 2), Eigen::Vector3d (0, -1, 0), hit));
  EXPECT_TRUE (hit.normal.isApprox (Eigen::Vector3d (0, 1, 0)));
  // Outside the bounds and parallel rays miss.
  EXPECT_FALSE (caster.intersect (Eigen::Vector3d (11, -10, 2), Eigen::Vector3d (0, 1, 0), hit));
  EXPECT_FALSE (caster.intersect (Eigen::Vector3d (5, -10, 2), Eigen::Vector3d (1, 0, 0), hit));
  // Beyond max_distance.
  EXPECT_FALSE (caster.intersect (Eigen::Vector3d (5, -10, 2), Eigen::Vector3d (0, 1, 0), hit, 9.0));
}

TEST (RayCaster, BoxSphereCylinder)
{
  RayCaster caster;
  caster.addBox (Eigen::Vector3d (-1, -1, -1), Eigen::Vector3d (1, 1, 1), 1);
  caster.addSphere (Eigen::Vector3d (10, 0, 0), 2.0, 2);
  caster.addVerticalCylinder (Eigen::Vector3d (0, 10, 0), 0.5, 3.0, 3);
  caster.build ();
  RayCaster::Hit hit;
  ASSERT_TRUE (caster.intersect (Eigen::Vector3d (-5, 0.2, 0.3), Eigen::Vector3d (1, 0, 0), hit));
  EXPECT_DOUBLE_EQ (4.0, hit.distance);
  EXPECT_EQ (1, hit.label);
  EXPECT_TRUE (hit.normal.isApprox (Eigen::Vector3d (-1, 0, 0)));

  ASSERT_TRUE (caster.intersect (Eigen::Vector3d (10, 0, 10), Eigen::Vector3d (0, 0, -1), hit));
  EXPECT_NEAR (8.0, hit.distance, 1e-12);
  EXPECT_EQ (2, hit.label);
  EXPECT_TRUE (hit.normal.isApprox (Eigen::Vector3d (0, 0, 1)));

  // Cylinder side, and its top cap from above.
  ASSERT_TRUE (caster.intersect (Eigen::Vector3d (-5, 10, 1), Eigen::Vector3d (1, 0, 0), hit));
  EXPECT_NEAR (4.5, hit.distance, 1e-12);
  EXPECT_EQ (3, hit.label);
  EXPECT_TRUE (hit.normal.isApprox (Eigen::Vector3d (-1, 0, 0)));
  ASSERT_TRUE (caster.intersect (Eigen::Vector3d (0.1, 10, 5), Eigen::Vector3d (0, 0, -1), hit));
  EXPECT_NEAR (2.0, hit.distance, 1e-12);
  EXPECT_TRUE (hit.normal.isApprox (Eigen::Vector3d (0, 0, 1)));
  // Over the cylinder's top: miss.
  EXPECT_FALSE (caster.intersect (Eigen::Vector3d (-5, 10, 3.5), Eigen::Vector3d (1, 0, 0), hit));
}

TEST (RayCaster, NearestOfSeveralAndFirstAddedWinsTies)
{
  RayCaster caster;
  caster.addRectangle (1, Eigen::Vector3d (0, 5, 0), Eigen::Vector3d (1, 5, 1), 1);
  caster.addRectangle (1, Eigen::Vector3d (0, 3, 0), Eigen::Vector3d (1, 3, 1), 2);
  caster.addRectangle (1, Eigen::Vector3d (0, 3, 0), Eigen::Vector3d (1, 3, 1), 3); // same plane
  caster.build ();
  RayCaster::Hit hit;
  ASSERT_TRUE (caster.intersect (Eigen::Vector3d (0.5, 0, 0.5), Eigen::Vector3d (0, 1, 0), hit));
  EXPECT_EQ (2, hit.label);
  EXPECT_DOUBLE_EQ (3.0, hit.distance);
}

TEST (RayCaster, BvhAgreesWithBruteForce)
{
  std::mt19937 rng = pcl_symmetry::makeRandomStream (5, 0);
  std::uniform_real_distribution<double> coordinate (-10.0, 10.0);
  std::uniform_real_distribution<double> size (0.1, 2.0);
  auto vector = [&] (std::uniform_real_distribution<double>& d) {
    Eigen::Vector3d v;
    for (int k = 0; k < 3; ++k)
      v[k] = d (rng);
    return v;
  };
  RayCaster all;
  std::vector<RayCaster> singles (300);
  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector3d a = vector (coordinate);
    const Eigen::Vector3d s = vector (size);
    switch (i % 4) {
    case 0:
      all.addBox (a, a + s, i);
      singles[i].addBox (a, a + s, i);
      break;
    case 1:
      all.addSphere (a, s.x (), i);
      singles[i].addSphere (a, s.x (), i);
      break;
    case 2:
      all.addVerticalCylinder (a, s.x (), s.z (), i);
      singles[i].addVerticalCylinder (a, s.x (), s.z (), i);
      break;
    default: {
      const int axis = i % 3;
      Eigen::Vector3d b = a + s;
      b[axis] = a[axis];
      all.addRectangle (axis, a, b, i);
      singles[i].addRectangle (axis, a, b, i);
    }
    }
    singles[i].build ();
  }
  all.build ();
  std::normal_distribution<double> normal (0.0, 1.0);
  int hits = 0;
  for (int r = 0; r < 2000; ++r) {
    const Eigen::Vector3d origin = 2.0 * vector (coordinate);
    Eigen::Vector3d direction;
    for (int k = 0; k < 3; ++k)
      direction[k] = normal (rng);
    direction.normalize ();
    RayCaster::Hit hit, single;
    double best = 1e30;
    int best_label = -1;
    for (const RayCaster& caster : singles)
      if (caster.intersect (origin, direction, single) && single.distance < best) {
        best = single.distance;
        best_label = single.label;
      }
    const bool found = all.intersect (origin, direction, hit);
    ASSERT_EQ (best_label >= 0, found) << "ray " << r;
    if (found) {
      ++hits;
      EXPECT_EQ (best_label, hit.label) << "ray " << r;
      EXPECT_DOUBLE_EQ (best, hit.distance) << "ray " << r;
      EXPECT_LT (hit.normal.dot (direction), 0.0) << "ray " << r;
    }
  }
  EXPECT_GT (hits, 100);
}

TEST (RayCaster, RejectsBadSurfaces)
{
  RayCaster caster;
  EXPECT_THROW (caster.addBox (Eigen::Vector3d (0, 0, 0), Eigen::Vector3d (1, 0, 1), 0),
                pcl_symmetry::ParameterError);
  EXPECT_THROW (caster.addSphere (Eigen::Vector3d (0, 0, 0), 0.0, 0), pcl_symmetry::ParameterError);
  EXPECT_THROW (caster.addRectangle (3, 0.0, Eigen::Vector2d (0, 0), Eigen::Vector2d (1, 1), 0),
                pcl_symmetry::ParameterError);
  EXPECT_THROW (caster.addRectangle (1, Eigen::Vector3d (0, 0, 0), Eigen::Vector3d (1, 1, 1), 0),
                pcl_symmetry::ParameterError);
  EXPECT_THROW (caster.addVerticalCylinder (Eigen::Vector3d (0, 0, 0), 1.0, -1.0, 0),
                pcl_symmetry::ParameterError);
  // Not built: nothing is hit.
  caster.addSphere (Eigen::Vector3d (0, 0, 0), 1.0, 0);
  RayCaster::Hit hit;
  EXPECT_FALSE (caster.intersect (Eigen::Vector3d (-5, 0, 0), Eigen::Vector3d (1, 0, 0), hit));
}
