// RayCaster::closest (exact point-to-surface distance) and facadeSurfaces, the generator's
// geometry it measures against.
#include <pcl_symmetry/generation/facade_generator.h>
#include <pcl_symmetry/generation/random_stream.h>
#include <pcl_symmetry/generation/ray_caster.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <variant>

using pcl_symmetry::RayCaster;

namespace {

/** closest() on \a caster, which must find a surface. */
RayCaster::Closest
nearestOf (const RayCaster& caster, const Eigen::Vector3d& query,
           int label = RayCaster::kAnyLabel)
{
  RayCaster::Closest nearest;
  EXPECT_TRUE (caster.closest (query, nearest, label));
  return nearest;
}

} // namespace

TEST (RayCasterClosest, Rectangle)
{
  RayCaster caster;
  caster.addRectangle (1, Eigen::Vector3d (0, 0, 0), Eigen::Vector3d (10, 0, 5), 7); // y = 0
  caster.build ();
  // Over the rectangle: the foot of the perpendicular, from either side.
  RayCaster::Closest nearest = nearestOf (caster, Eigen::Vector3d (4, -0.3, 2));
  EXPECT_DOUBLE_EQ (0.3, nearest.distance);
  EXPECT_TRUE (nearest.point.isApprox (Eigen::Vector3d (4, 0, 2)));
  EXPECT_EQ (7, nearest.label);
  EXPECT_EQ (0, nearest.surface);
  EXPECT_DOUBLE_EQ (0.3, nearestOf (caster, Eigen::Vector3d (4, 0.3, 2)).distance);
  // Beside it: the nearest edge point; beyond a corner: the corner.
  EXPECT_DOUBLE_EQ (5.0, nearestOf (caster, Eigen::Vector3d (14, 3, 2)).distance);
  nearest = nearestOf (caster, Eigen::Vector3d (-1, 0, 7));
  EXPECT_DOUBLE_EQ (std::sqrt (5.0), nearest.distance);
  EXPECT_TRUE (nearest.point.isApprox (Eigen::Vector3d (0, 0, 5)));
  // On it.
  EXPECT_DOUBLE_EQ (0.0, nearestOf (caster, Eigen::Vector3d (10, 0, 0)).distance);
}

TEST (RayCasterClosest, BoxFromOutsideAndInside)
{
  RayCaster caster;
  caster.addBox (Eigen::Vector3d (0, 0, 0), Eigen::Vector3d (4, 2, 1), 1);
  caster.build ();
  // Outside: a face, an edge, a corner.
  EXPECT_DOUBLE_EQ (0.5, nearestOf (caster, Eigen::Vector3d (2, 1, 1.5)).distance);
  EXPECT_DOUBLE_EQ (5.0, nearestOf (caster, Eigen::Vector3d (7, 6, 0.5)).distance);
  EXPECT_DOUBLE_EQ (std::sqrt (3.0), nearestOf (caster, Eigen::Vector3d (-1, -1, -1)).distance);
  // Inside: the nearest face (here z = 1), not 0: the box is a solid's surface.
  const RayCaster::Closest nearest = nearestOf (caster, Eigen::Vector3d (1, 1, 0.8));
  EXPECT_NEAR (0.2, nearest.distance, 1e-12);
  EXPECT_TRUE (nearest.point.isApprox (Eigen::Vector3d (1, 1, 1)));
  // On a face.
  EXPECT_DOUBLE_EQ (0.0, nearestOf (caster, Eigen::Vector3d (4, 0.5, 0.5)).distance);
}

TEST (RayCasterClosest, SphereAndCylinder)
{
  RayCaster caster;
  caster.addSphere (Eigen::Vector3d (10, 0, 0), 2.0, 2);
  caster.addVerticalCylinder (Eigen::Vector3d (0, 10, 1), 0.5, 3.0, 3); // z 1 .. 4, no bottom
  caster.build ();
  EXPECT_NEAR (1.0, nearestOf (caster, Eigen::Vector3d (13, 0, 0)).distance, 1e-12);
  EXPECT_NEAR (1.5, nearestOf (caster, Eigen::Vector3d (10, 0, 0.5)).distance, 1e-12); // inside
  EXPECT_NEAR (2.0, nearestOf (caster, Eigen::Vector3d (10, 0, 0)).distance, 1e-12);   // centre

  // Cylinder: beside the side, over the cap, beyond the rim (to the rim's circle).
  RayCaster::Closest nearest = nearestOf (caster, Eigen::Vector3d (0, 12, 2));
  EXPECT_NEAR (1.5, nearest.distance, 1e-12);
  EXPECT_EQ (3, nearest.label);
  EXPECT_TRUE (nearest.point.isApprox (Eigen::Vector3d (0, 10.5, 2)));
  EXPECT_NEAR (0.7, nearestOf (caster, Eigen::Vector3d (0.2, 10, 4.7)).distance, 1e-12);
  EXPECT_NEAR (std::sqrt (2.0), nearestOf (caster, Eigen::Vector3d (1.5, 10, 5)).distance, 1e-12);
  // Inside, near the open bottom: the side is nearer than the cap, and there is no base.
  EXPECT_NEAR (0.4, nearestOf (caster, Eigen::Vector3d (0.1, 10, 1.05)).distance, 1e-12);
  // Under the open bottom, on the axis: the side's lower rim.
  EXPECT_NEAR (std::sqrt (0.25 + 1.0), nearestOf (caster, Eigen::Vector3d (0, 10, 0)).distance,
               1e-12);
}

TEST (RayCasterClosest, LabelFilterSearchRadiusAndBuild)
{
  RayCaster caster;
  caster.addRectangle (2, Eigen::Vector3d (0, 0, 0), Eigen::Vector3d (1, 1, 0), 4);   // z = 0
  caster.addRectangle (2, Eigen::Vector3d (0, 0, 1), Eigen::Vector3d (1, 1, 1), 5);   // z = 1
  caster.addRectangle (2, Eigen::Vector3d (0, 0, 0.2), Eigen::Vector3d (1, 1, 0.2), 4);
  RayCaster::Closest nearest;
  EXPECT_FALSE (caster.closest (Eigen::Vector3d (0.5, 0.5, 0.1), nearest)); // not built
  caster.build ();
  // Halfway between two surfaces of label 4: the first added wins.
  nearest = nearestOf (caster, Eigen::Vector3d (0.5, 0.5, 0.1));
  EXPECT_NEAR (0.1, nearest.distance, 1e-12);
  EXPECT_EQ (4, nearest.label);
  EXPECT_EQ (0, nearest.surface);
  // Only label 5.
  nearest = nearestOf (caster, Eigen::Vector3d (0.5, 0.5, 0.1), 5);
  EXPECT_NEAR (0.9, nearest.distance, 1e-12);
  EXPECT_EQ (1, nearest.surface);
  EXPECT_FALSE (caster.closest (Eigen::Vector3d (0.5, 0.5, 0.1), nearest, 6)); // no such label
  EXPECT_FALSE (caster.closest (Eigen::Vector3d (0.5, 0.5, 3), nearest, 4, 1.0)); // 2.8 away
  EXPECT_TRUE (caster.closest (Eigen::Vector3d (0.5, 0.5, 3), nearest, 4, 3.0));
  EXPECT_NEAR (2.8, nearest.distance, 1e-12);
}

TEST (RayCasterClosest, HierarchyAgreesWithBruteForceAndWithIntersect)
{
  // 300 random surfaces, each its own label: the brute force is the minimum over the labels.
  std::mt19937 rng = pcl_symmetry::makeRandomStream (5, 1);
  std::uniform_real_distribution<double> coordinate (0.0, 20.0);
  std::uniform_real_distribution<double> extent (0.05, 1.5);
  RayCaster caster;
  constexpr int kSurfaces = 300;
  for (int i = 0; i < kSurfaces; ++i) {
    const Eigen::Vector3d a (coordinate (rng), coordinate (rng), coordinate (rng));
    const Eigen::Vector3d size (extent (rng), extent (rng), extent (rng));
    switch (i % 4) {
    case 0:
      caster.addRectangle (i % 3, a[i % 3], Eigen::Vector2d (a[(i + 1) % 3], a[(i + 2) % 3]),
                           Eigen::Vector2d (a[(i + 1) % 3] + size.x (), a[(i + 2) % 3] + size.y ()), i);
      break;
    case 1:
      caster.addBox (a, a + size, i);
      break;
    case 2:
      caster.addSphere (a, size.x (), i);
      break;
    default:
      caster.addVerticalCylinder (a, size.x (), size.z (), i);
    }
  }
  caster.build ();
  std::uniform_real_distribution<double> around (-2.0, 22.0);
  for (int q = 0; q < 200; ++q) {
    const Eigen::Vector3d query (around (rng), around (rng), around (rng));
    const RayCaster::Closest nearest = nearestOf (caster, query);
    double brute = 1e30;
    for (int label = 0; label < kSurfaces; ++label)
      brute = std::min (brute, nearestOf (caster, query, label).distance);
    ASSERT_EQ (brute, nearest.distance) << "query " << query.transpose ();
    EXPECT_NEAR (nearest.distance, (nearest.point - query).norm (), 1e-12);
  }
  // A ray's hit point is on the surface it reports.
  const Eigen::Vector3d origin (10, -30, 10);
  std::uniform_real_distribution<double> target (0.0, 20.0);
  int hits = 0;
  for (int r = 0; r < 500; ++r) {
    const Eigen::Vector3d direction =
        (Eigen::Vector3d (target (rng), target (rng), target (rng)) - origin).normalized ();
    RayCaster::Hit hit;
    if (!caster.intersect (origin, direction, hit))
      continue;
    ++hits;
    EXPECT_NEAR (0.0, nearestOf (caster, origin + hit.distance * direction, hit.label).distance,
                 1e-9);
  }
  EXPECT_GT (hits, 50);
}

TEST (FacadeSurfaces, NoiseFreePointsLieOnTheSurfacesOfTheirInstance)
{
  pcl_symmetry::FacadeParameters parameters;
  parameters.num_points = 20000;
  parameters.range_noise = 0.0;
  const RayCaster surfaces = pcl_symmetry::facadeSurfaces (parameters);
  const pcl_symmetry::GeneratedScene scene = pcl_symmetry::generateFacade (parameters);
  EXPECT_EQ (std::get<std::int64_t> (scene.truth.parameters.at ("derived_surfaces")),
             static_cast<std::int64_t> (surfaces.size ()));
  std::size_t checked = 0;
  for (const auto& set : scene.truth.instance_sets)
    for (const auto& instance : set.instances) {
      for (int i : instance.point_indices) {
        const Eigen::Vector3d p = (*scene.cloud)[static_cast<std::size_t> (i)].getVector3fMap ().cast<double> ();
        RayCaster::Closest nearest;
        ASSERT_TRUE (surfaces.closest (p, nearest, instance.id));
        ASSERT_LT (nearest.distance, 1e-5) << "instance " << instance.id << " at " << p.transpose ();
        ++checked;
      }
      // The reference's surfaces, moved by the instance's transform, are the instance's.
      if (!instance.point_indices.empty ()) {
        const Eigen::Vector3d p =
            (*scene.cloud)[static_cast<std::size_t> (instance.point_indices[0])].getVector3fMap ().cast<double> ();
        const Eigen::Vector4d u = instance.transform.inverse () * p.homogeneous ();
        EXPECT_LT (nearestOf (surfaces, u.head<3> (), set.instances[0].id).distance, 1e-5);
      }
    }
  EXPECT_GT (checked, 1000u);
  // With noise the points leave the surface along their rays, by no more than a few sigma.
  parameters.range_noise = 0.003;
  const pcl_symmetry::GeneratedScene noisy = pcl_symmetry::generateFacade (parameters);
  const auto& window = noisy.truth.instance_sets[0].instances[0];
  double largest = 0.0;
  for (int i : window.point_indices)
    largest = std::max (largest, nearestOf (surfaces, (*noisy.cloud)[static_cast<std::size_t> (i)]
                                                           .getVector3fMap ().cast<double> (),
                                            window.id).distance);
  EXPECT_GT (largest, 0.001);
  EXPECT_LT (largest, 0.02);
}
