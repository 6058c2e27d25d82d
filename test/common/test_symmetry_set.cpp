#include <pcl_symmetry/common/symmetry_set.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <stdexcept>

using pcl_symmetry::Instance;
using pcl_symmetry::InstanceSet;
using pcl_symmetry::SymmetrySet;

namespace {

Eigen::Matrix4d
rigid (double angle, const Eigen::Vector3d& axis, const Eigen::Vector3d& t)
{
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity ();
  m.topLeftCorner<3, 3> () = Eigen::AngleAxisd (angle, axis.normalized ()).toRotationMatrix ();
  m.topRightCorner<3, 1> () = t;
  return m;
}

SymmetrySet
twoSets ()
{
  SymmetrySet symmetry;
  InstanceSet windows;
  windows.id = 1;
  Instance a;
  a.id = 1;
  a.point_indices = {0, 1, 2};
  Instance b;
  b.id = 2;
  b.transform = rigid (0.0, Eigen::Vector3d::UnitZ (), Eigen::Vector3d (2, 0, 0));
  b.point_indices = {3, 4, 5};
  windows.instances = {a, b};
  InstanceSet doors;
  doors.id = 2;
  Instance c;
  c.id = 3;
  c.point_indices = {7};
  Instance d;
  d.id = 4;
  d.transform = rigid (0.3, Eigen::Vector3d (1, 2, 3), Eigen::Vector3d (0, 5, 1));
  d.transform.col (0) *= -1.0; // a mirrored copy
  d.point_indices = {8};
  doors.instances = {c, d};
  symmetry.instance_sets = {windows, doors};
  return symmetry;
}

} // namespace

TEST (SymmetrySet, CountsAndLookups)
{
  const SymmetrySet symmetry = twoSets ();
  EXPECT_EQ (symmetry.numInstances (), 4u);
  ASSERT_NE (symmetry.findInstance (4), nullptr);
  EXPECT_EQ (symmetry.findInstance (4)->point_indices, std::vector<int> ({8}));
  EXPECT_EQ (symmetry.findInstance (5), nullptr);
  ASSERT_NE (symmetry.findSetOfInstance (3), nullptr);
  EXPECT_EQ (symmetry.findSetOfInstance (3)->id, 2);
  EXPECT_TRUE (symmetry.validate (9).empty ()) << symmetry.validate (9);
}

TEST (SymmetrySet, ReflectionAndScale)
{
  const SymmetrySet symmetry = twoSets ();
  EXPECT_FALSE (symmetry.findInstance (2)->isReflection ());
  EXPECT_TRUE (symmetry.findInstance (4)->isReflection ());
  EXPECT_NEAR (symmetry.findInstance (4)->scale (), 1.0, 1e-12);
  Instance scaled;
  scaled.transform.topLeftCorner<3, 3> () *= 2.5;
  EXPECT_NEAR (scaled.scale (), 2.5, 1e-12);
  EXPECT_TRUE (pcl_symmetry::isSimilarityTransform (scaled.transform));
}

TEST (SymmetrySet, LabelsRoundTrip)
{
  SymmetrySet symmetry = twoSets ();
  const std::vector<std::uint32_t> labels = symmetry.labels (10);
  EXPECT_EQ (labels, std::vector<std::uint32_t> ({1, 1, 1, 2, 2, 2, 0, 3, 4, 0}));
  SymmetrySet copy = twoSets ();
  for (auto& set : copy.instance_sets)
    for (auto& instance : set.instances)
      instance.point_indices.clear ();
  copy.assignPointsFromLabels (labels);
  EXPECT_EQ (copy.findInstance (2)->point_indices, std::vector<int> ({3, 4, 5}));
  EXPECT_EQ (copy.findInstance (2)->num_points, 3u);
  EXPECT_EQ (copy.labels (10), labels);
}

TEST (SymmetrySet, LabelsRejectOutOfRange)
{
  const SymmetrySet symmetry = twoSets ();
  EXPECT_THROW (symmetry.labels (8), std::out_of_range);
  SymmetrySet copy = twoSets ();
  EXPECT_THROW (copy.assignPointsFromLabels ({0, 9}), std::invalid_argument);
}

TEST (SymmetrySet, ValidateNamesTheProblem)
{
  SymmetrySet duplicate_id = twoSets ();
  duplicate_id.instance_sets[1].instances[0].id = 2;
  EXPECT_EQ (duplicate_id.validate (), "instance_sets[1].instances[0].id: 2 is used twice");

  SymmetrySet overlapping = twoSets ();
  overlapping.instance_sets[1].instances[1].point_indices = {2};
  EXPECT_EQ (overlapping.validate (),
             "instance_sets[1].instances[1].point_indices: point 2 belongs to two instances");

  SymmetrySet outside = twoSets ();
  EXPECT_EQ (outside.validate (8),
             "instance_sets[1].instances[1].point_indices: 8 is outside the cloud of 8 points");

  SymmetrySet sheared = twoSets ();
  sheared.instance_sets[0].instances[1].transform (0, 1) = 0.5;
  EXPECT_EQ (sheared.validate (), "instance_sets[0].instances[1].transform: linear part is "
                                  "not a rotation times a uniform scale");

  SymmetrySet zero_set = twoSets ();
  zero_set.instance_sets[0].id = 0;
  EXPECT_EQ (zero_set.validate (), "instance_sets[0].id: 0 is not >= 1");

  SymmetrySet bad_residuals = twoSets ();
  bad_residuals.instance_sets[0].instances[0].residuals = {0.1f};
  EXPECT_EQ (bad_residuals.validate (),
             "instance_sets[0].instances[0].residuals: 1 residuals for 3 points");
}

TEST (SymmetrySet, FileFrameConversionIsExactInverse)
{
  SymmetrySet symmetry = twoSets ();
  symmetry.offset = Eigen::Vector3d (500000.0, 4200000.0, 300.0);
  const Eigen::Matrix4d local = symmetry.findInstance (4)->transform;
  const Eigen::Matrix4d file = symmetry.toFileFrame (local);
  // The file transform applied to file coordinates agrees with the local one.
  const Eigen::Vector3d x_local (1.5, -2.0, 0.25);
  const Eigen::Vector3d x_file = x_local + symmetry.offset;
  const Eigen::Vector3d mapped_file = (file * x_file.homogeneous ()).head<3> ();
  const Eigen::Vector3d mapped_local = (local * x_local.homogeneous ()).head<3> ();
  EXPECT_LT ((mapped_file - symmetry.offset - mapped_local).norm (), 1e-8);
  EXPECT_LT ((symmetry.toLocalFrame (file) - local).cwiseAbs ().maxCoeff (), 1e-8);
}

TEST (SymmetrySet, SimilarityCheck)
{
  std::string why;
  Eigen::Matrix4d bad_row = Eigen::Matrix4d::Identity ();
  bad_row (3, 0) = 1.0;
  EXPECT_FALSE (pcl_symmetry::isSimilarityTransform (bad_row, 1e-6, &why));
  EXPECT_EQ (why, "last row is not 0 0 0 1");
  Eigen::Matrix4d singular = Eigen::Matrix4d::Identity ();
  singular (2, 2) = 0.0;
  EXPECT_FALSE (pcl_symmetry::isSimilarityTransform (singular, 1e-6, &why));
  EXPECT_EQ (why, "linear part is singular");
  Eigen::Matrix4d nan = Eigen::Matrix4d::Identity ();
  nan (0, 3) = std::numeric_limits<double>::quiet_NaN ();
  EXPECT_FALSE (pcl_symmetry::isSimilarityTransform (nan, 1e-6, &why));
  EXPECT_EQ (why, "has a non-finite entry");
}
