#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/io/detection_output.h>
#include <pcl_symmetry/io/symmetry_json.h>

#include "support/temp_dir.h"

#include <gtest/gtest.h>

#include <pcl/io/pcd_io.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using pcl_symmetry::InputError;
using pcl_symmetry::SymmetrySet;
using pcl_symmetry::test::TempDir;

namespace {

pcl::PointCloud<pcl::PointXYZ>
lineCloud (std::size_t n)
{
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (std::size_t i = 0; i < n; ++i)
    cloud.push_back (pcl::PointXYZ (0.125f * static_cast<float> (i), 1.0f, -2.0f));
  return cloud;
}

SymmetrySet
twoInstances (const Eigen::Vector3d& offset)
{
  SymmetrySet symmetry;
  symmetry.offset = offset;
  pcl_symmetry::InstanceSet set;
  set.id = 1;
  pcl_symmetry::Instance a;
  a.id = 1;
  a.point_indices = {0, 1, 2};
  pcl_symmetry::Instance b;
  b.id = 2;
  b.transform (0, 3) = 0.5;
  b.point_indices = {4, 5, 6};
  set.instances = {a, b};
  symmetry.instance_sets = {set};
  return symmetry;
}

} // namespace

TEST (DetectionOutput, WritesTheContract)
{
  TempDir dir;
  const auto cloud = lineCloud (8);
  const Eigen::Vector3d offset (500000.0, 4000000.0, 0.0);
  pcl_symmetry::writeDetectionOutput (dir.path ("out"), cloud, twoInstances (offset));

  pcl::PointCloud<pcl::PointXYZL> labels;
  ASSERT_EQ (pcl::io::loadPCDFile (dir.path ("out/labels.pcd"), labels), 0);
  ASSERT_EQ (labels.size (), 8u);
  const std::vector<std::uint32_t> expected = {1, 1, 1, 0, 2, 2, 2, 0};
  for (std::size_t i = 0; i < labels.size (); ++i) {
    EXPECT_EQ (labels[i].label, expected[i]) << i;
    // x y z are in file coordinates, as float.
    EXPECT_EQ (labels[i].x, static_cast<float> (cloud[i].x + offset.x ()));
    EXPECT_EQ (labels[i].y, static_cast<float> (cloud[i].y + offset.y ()));
  }
  const SymmetrySet read = pcl_symmetry::readSymmetryFile (dir.path ("out/symmetry.json"));
  EXPECT_EQ (read.num_input_points, 8u);
  EXPECT_EQ (read.offset, offset);
  // Exactly the two files, no temporaries left.
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator (dir.path ("out")))
    names.push_back (entry.path ().filename ().string ());
  std::sort (names.begin (), names.end ());
  EXPECT_EQ (names, (std::vector<std::string>{"labels.pcd", "symmetry.json"}));
}

TEST (DetectionOutput, ReadBackFillsPointIndices)
{
  TempDir dir;
  pcl_symmetry::writeDetectionOutput (dir.path (), lineCloud (8),
                                      twoInstances (Eigen::Vector3d::Zero ()));
  const pcl_symmetry::DetectionOutput output = pcl_symmetry::readDetectionOutput (dir.path ());
  EXPECT_EQ (output.labels.size (), 8u);
  EXPECT_EQ (output.symmetry.findInstance (2)->point_indices, std::vector<int> ({4, 5, 6}));
  EXPECT_EQ (output.symmetry.findInstance (1)->num_points, 3u);
  EXPECT_DOUBLE_EQ (output.symmetry.findInstance (2)->transform (0, 3), 0.5);
}

TEST (DetectionOutput, IsDeterministicByteForByte)
{
  TempDir dir;
  const auto symmetry = twoInstances (Eigen::Vector3d (10.0, 20.0, 30.0));
  pcl_symmetry::writeDetectionOutput (dir.path ("a"), lineCloud (8), symmetry);
  pcl_symmetry::writeDetectionOutput (dir.path ("b"), lineCloud (8), symmetry);
  for (const char* name : {"labels.pcd", "symmetry.json"}) {
    std::ifstream a (dir.path (std::string ("a/") + name), std::ios::binary);
    std::ifstream b (dir.path (std::string ("b/") + name), std::ios::binary);
    const std::string sa ((std::istreambuf_iterator<char> (a)), {});
    const std::string sb ((std::istreambuf_iterator<char> (b)), {});
    EXPECT_FALSE (sa.empty ());
    EXPECT_EQ (sa, sb) << name;
  }
}

TEST (DetectionOutput, EmptyCloudGivesEmptyLabels)
{
  TempDir dir;
  pcl_symmetry::writeDetectionOutput (dir.path (), pcl::PointCloud<pcl::PointXYZ> (),
                                      SymmetrySet ());
  const auto output = pcl_symmetry::readDetectionOutput (dir.path ());
  EXPECT_EQ (output.labels.size (), 0u);
  EXPECT_EQ (output.symmetry.numInstances (), 0u);
}

TEST (DetectionOutput, InvalidSymmetryWritesNothing)
{
  TempDir dir;
  SymmetrySet symmetry = twoInstances (Eigen::Vector3d::Zero ());
  symmetry.instance_sets[0].instances[1].point_indices.push_back (8); // beyond the cloud
  EXPECT_THROW (pcl_symmetry::writeDetectionOutput (dir.path ("out"), lineCloud (8), symmetry),
                std::invalid_argument);
  EXPECT_FALSE (fs::exists (dir.path ("out/labels.pcd")));
  EXPECT_FALSE (fs::exists (dir.path ("out/symmetry.json")));
}

TEST (DetectionOutput, OutputDirectoryThatIsAFile)
{
  TempDir dir;
  std::ofstream (dir.path ("file")) << "keep me";
  EXPECT_THROW (pcl_symmetry::writeDetectionOutput (dir.path ("file"), lineCloud (8),
                                                    twoInstances (Eigen::Vector3d::Zero ())),
                pcl_symmetry::OutputError);
  std::ifstream file (dir.path ("file"));
  EXPECT_EQ (std::string ((std::istreambuf_iterator<char> (file)), {}), "keep me");
}

TEST (DetectionOutput, ReadErrorsNameTheFile)
{
  TempDir dir;
  pcl_symmetry::writeDetectionOutput (dir.path (), lineCloud (8),
                                      twoInstances (Eigen::Vector3d::Zero ()));
  // A labels.pcd with a label that names no instance.
  pcl::PointCloud<pcl::PointXYZL> labels;
  pcl::io::loadPCDFile (dir.path ("labels.pcd"), labels);
  labels[3].label = 9;
  pcl::io::savePCDFileBinary (dir.path ("labels.pcd"), labels);
  try {
    pcl_symmetry::readDetectionOutput (dir.path ());
    FAIL ();
  }
  catch (const InputError& e) {
    EXPECT_NE (std::string (e.what ()).find ("labels.pcd: point 3 has label 9"),
               std::string::npos)
        << e.what ();
  }
  // A labels.pcd of the wrong size.
  labels.resize (5);
  labels.width = 5;
  labels[3].label = 0;
  pcl::io::savePCDFileBinary (dir.path ("labels.pcd"), labels);
  try {
    pcl_symmetry::readDetectionOutput (dir.path ());
    FAIL ();
  }
  catch (const InputError& e) {
    EXPECT_NE (std::string (e.what ()).find ("has 5 points but symmetry.json says "
                                             "num_input_points = 8"),
               std::string::npos)
        << e.what ();
  }
  // A PCD without a label field.
  pcl::io::savePCDFileBinary (dir.path ("labels.pcd"), lineCloud (8));
  EXPECT_THROW (pcl_symmetry::readDetectionOutput (dir.path ()), InputError);
  fs::remove (dir.path ("labels.pcd"));
  EXPECT_THROW (pcl_symmetry::readDetectionOutput (dir.path ()), InputError);
  EXPECT_THROW (pcl_symmetry::readDetectionOutput (dir.path ("nowhere")), InputError);
}
