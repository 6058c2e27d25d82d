#pragma once

/** \file truth_checks.h  Shared checks of generated scenes: bit-identical comparison of two
  * scenes, and the consistency of the ground-truth transforms with the points. */

#include <pcl_symmetry/generation/scene.h>

#include <gtest/gtest.h>
#include <pcl/kdtree/kdtree_flann.h>

#include <algorithm>
#include <cstring>
#include <vector>

namespace pcl_symmetry {
namespace test {

/** The points of \a instance, mapped by \a to_frame. */
inline pcl::PointCloud<pcl::PointXYZ>::Ptr
instancePoints (const GeneratedScene& scene, const Instance& instance,
                const Eigen::Matrix4d& to_frame = Eigen::Matrix4d::Identity ())
{
  pcl::PointCloud<pcl::PointXYZ>::Ptr points (new pcl::PointCloud<pcl::PointXYZ>);
  for (int index : instance.point_indices) {
    const pcl::PointNormal& p = (*scene.cloud)[static_cast<std::size_t> (index)];
    const Eigen::Vector4d q = to_frame * Eigen::Vector4d (p.x, p.y, p.z, 1.0);
    points->push_back (pcl::PointXYZ (static_cast<float> (q.x ()), static_cast<float> (q.y ()),
                                      static_cast<float> (q.z ())));
  }
  return points;
}

/** Median distance of a point of \a cloud to its nearest other point. */
inline double
medianSpacing (const pcl::PointCloud<pcl::PointXYZ>::Ptr& cloud)
{
  if (cloud->size () < 2)
    return 0.0;
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud (cloud);
  std::vector<double> distances;
  std::vector<int> indices (2);
  std::vector<float> squared (2);
  for (const auto& point : *cloud)
    if (tree.nearestKSearch (point, 2, indices, squared) == 2)
      distances.push_back (std::sqrt (squared[1]));
  std::nth_element (distances.begin (), distances.begin () + distances.size () / 2,
                    distances.end ());
  return distances[distances.size () / 2];
}

/** Fraction of \a query points with a point of \a target within \a tolerance. */
inline double
fractionWithin (const pcl::PointCloud<pcl::PointXYZ>& query,
                const pcl::PointCloud<pcl::PointXYZ>::Ptr& target, double tolerance)
{
  if (query.empty () || target->empty ())
    return 0.0;
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud (target);
  std::vector<int> indices (1);
  std::vector<float> squared (1);
  std::size_t close = 0;
  for (const auto& point : query)
    if (tree.nearestKSearch (point, 1, indices, squared) == 1 &&
        squared[0] <= tolerance * tolerance)
      ++close;
  return static_cast<double> (close) / static_cast<double> (query.size ());
}

/** Two scenes are identical: every point bit for bit, the truth's sets, ids, transforms,
  * point indices and parameters. */
inline void
expectIdentical (const GeneratedScene& a, const GeneratedScene& b)
{
  ASSERT_EQ (a.cloud->size (), b.cloud->size ());
  for (std::size_t i = 0; i < a.cloud->size (); ++i) {
    const pcl::PointNormal& p = (*a.cloud)[i];
    const pcl::PointNormal& q = (*b.cloud)[i];
    const float pa[6] = {p.x, p.y, p.z, p.normal_x, p.normal_y, p.normal_z};
    const float qa[6] = {q.x, q.y, q.z, q.normal_x, q.normal_y, q.normal_z};
    ASSERT_EQ (0, std::memcmp (pa, qa, sizeof (pa))) << "point " << i;
  }
  ASSERT_EQ (a.truth.instance_sets.size (), b.truth.instance_sets.size ());
  for (std::size_t s = 0; s < a.truth.instance_sets.size (); ++s) {
    const InstanceSet& sa = a.truth.instance_sets[s];
    const InstanceSet& sb = b.truth.instance_sets[s];
    EXPECT_EQ (sa.id, sb.id);
    EXPECT_EQ (sa.name, sb.name);
    ASSERT_EQ (sa.instances.size (), sb.instances.size ());
    for (std::size_t i = 0; i < sa.instances.size (); ++i) {
      EXPECT_EQ (sa.instances[i].id, sb.instances[i].id);
      EXPECT_TRUE (sa.instances[i].transform == sb.instances[i].transform);
      EXPECT_EQ (sa.instances[i].point_indices, sb.instances[i].point_indices);
    }
  }
  EXPECT_TRUE (a.truth.parameters == b.truth.parameters);
  EXPECT_EQ (a.truth.producer, b.truth.producer);
  EXPECT_EQ (a.truth.num_input_points, b.truth.num_input_points);
}

/** \return true when some point differs between the scenes (or their sizes differ). */
inline bool
pointsDiffer (const GeneratedScene& a, const GeneratedScene& b)
{
  if (a.cloud->size () != b.cloud->size ())
    return true;
  for (std::size_t i = 0; i < a.cloud->size (); ++i) {
    const pcl::PointNormal& p = (*a.cloud)[i];
    const pcl::PointNormal& q = (*b.cloud)[i];
    if (p.x != q.x || p.y != q.y || p.z != q.z)
      return true;
  }
  return false;
}

/** Structural checks every generated scene must pass. */
inline void
expectValidTruth (const GeneratedScene& scene, const std::string& kind)
{
  EXPECT_EQ (scene.kind, kind);
  EXPECT_EQ ("", scene.truth.validate (scene.cloud->size ()));
  EXPECT_EQ (scene.truth.num_input_points, scene.cloud->size ());
  EXPECT_EQ (scene.truth.producer, "pcl_symmetry_generate " + kind);
  ASSERT_TRUE (scene.truth.parameters.count ("seed"));
  EXPECT_TRUE (scene.truth.offset.isZero ());
  for (const InstanceSet& set : scene.truth.instance_sets) {
    EXPECT_FALSE (set.name.empty ());
    ASSERT_FALSE (set.instances.empty ());
    EXPECT_TRUE (set.instances.front ().transform.isApprox (Eigen::Matrix4d::Identity (), 1e-12))
        << set.name << ": the reference instance must have the identity transform";
    for (const Instance& instance : set.instances) {
      EXPECT_NEAR (1.0, instance.scale (), 1e-9);
      EXPECT_EQ (instance.num_points, instance.point_indices.size ());
    }
  }
  for (const auto& point : *scene.cloud) {
    ASSERT_TRUE (std::isfinite (point.x) && std::isfinite (point.y) && std::isfinite (point.z));
    ASSERT_NEAR (1.0, Eigen::Vector3f (point.normal_x, point.normal_y, point.normal_z).norm (), 1e-4);
  }
}

} // namespace test
} // namespace pcl_symmetry
