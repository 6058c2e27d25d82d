/* truthFromLabels (): ground truth from per-point class and instance columns. Synthetic scans
 * with a known answer, the failure modes, and the two labelled NUIST facades of ../shared/data
 * (PCL_SYMMETRY_SHARED_DATA_DIR; skipped when absent). The NUIST counts were read from the files
 * with awk (columns 5 and 6). */
#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/evaluation/evaluate_symmetry.h>
#include <pcl_symmetry/evaluation/labelled_truth.h>
#include <pcl_symmetry/io/scan_io.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

using pcl_symmetry::InputError;
using pcl_symmetry::Scan;
using pcl_symmetry::SymmetrySet;
using pcl_symmetry::truthFromLabels;

namespace {

const std::map<int, std::string> kWindowsAndDoors = {{1, "window"}, {2, "door"}};

/** A scan of points (i, 0, 0) with the given class and instance columns. */
Scan
labelledScan (const std::vector<double>& classes, const std::vector<double>& instances)
{
  Scan scan;
  scan.path = "synthetic.xyz";
  for (std::size_t i = 0; i < classes.size (); ++i) {
    pcl::PointXYZRGBNormal p;
    p.x = static_cast<float> (i);
    p.y = p.z = 0.0f;
    scan.cloud->push_back (p);
  }
  scan.scalar_fields.emplace_back ("column_3", std::vector<double> (classes.size (), 7.0));
  scan.scalar_fields.emplace_back ("column_4", classes);
  scan.scalar_fields.emplace_back ("column_5", instances);
  return scan;
}

/** The points of \a scan's cloud as x y z. */
pcl::PointCloud<pcl::PointXYZ>
xyzOf (const Scan& scan)
{
  pcl::PointCloud<pcl::PointXYZ> xyz;
  for (const auto& p : *scan.cloud)
    xyz.push_back (pcl::PointXYZ (p.x, p.y, p.z));
  return xyz;
}

/** Expect \a call to throw InputError whose message contains every one of \a parts. */
template <typename Call>
void
expectInputError (Call call, const std::vector<std::string>& parts)
{
  try {
    call ();
    ADD_FAILURE () << "no InputError";
  }
  catch (const InputError& error) {
    const std::string message = error.what ();
    for (const std::string& part : parts)
      EXPECT_NE (message.find (part), std::string::npos) << "'" << part << "' not in: " << message;
    EXPECT_EQ (message.find ('\n'), std::string::npos) << "not one line: " << message;
  }
}

std::string
sharedFile (const std::string& name)
{
  const std::filesystem::path path = std::filesystem::path (PCL_SYMMETRY_SHARED_DATA_DIR) / name;
  return std::filesystem::is_regular_file (path) ? path.string () : std::string ();
}

std::vector<std::size_t>
instanceSizes (const pcl_symmetry::InstanceSet& set)
{
  std::vector<std::size_t> sizes;
  for (const auto& instance : set.instances)
    sizes.push_back (instance.point_indices.size ());
  return sizes;
}

} // namespace

TEST (TruthFromLabels, OneSetPerListedClassOneInstancePerLabel)
{
  //                           0  1  2  3  4  5  6  7  8  9
  const Scan scan = labelledScan ({0, 1, 1, 2, 1, 2, 0, 1, 2, 2},
                                  {1, 3, 1, 1, 3, 1, 2, 1, 5, 5});
  const SymmetrySet truth = truthFromLabels (scan, "column_4", "column_5", kWindowsAndDoors);
  EXPECT_EQ (truth.validate (scan.cloud->size ()), "");
  EXPECT_EQ (truth.num_input_points, 10u);
  EXPECT_TRUE (truth.offset.isZero ());
  ASSERT_EQ (truth.instance_sets.size (), 2u);

  const auto& windows = truth.instance_sets[0];
  EXPECT_EQ (windows.id, 1);
  EXPECT_EQ (windows.name, "window");
  ASSERT_EQ (windows.instances.size (), 2u); // labels 1 and 3, in this order
  EXPECT_EQ (windows.instances[0].id, 1);
  EXPECT_EQ (windows.instances[0].point_indices, (std::vector<int>{2, 7}));
  EXPECT_EQ (windows.instances[1].id, 2);
  EXPECT_EQ (windows.instances[1].point_indices, (std::vector<int>{1, 4}));
  EXPECT_EQ (windows.instances[1].num_points, 2u);

  // Door label 1 is not window label 1: labels are numbered per class.
  const auto& doors = truth.instance_sets[1];
  EXPECT_EQ (doors.id, 2);
  EXPECT_EQ (doors.name, "door");
  ASSERT_EQ (doors.instances.size (), 2u);
  EXPECT_EQ (doors.instances[0].id, 3);
  EXPECT_EQ (doors.instances[0].point_indices, (std::vector<int>{3, 5}));
  EXPECT_EQ (doors.instances[1].id, 4);
  EXPECT_EQ (doors.instances[1].point_indices, (std::vector<int>{8, 9}));

  for (const auto& set : truth.instance_sets)
    for (const auto& instance : set.instances) {
      EXPECT_TRUE (instance.transform.isIdentity ());
      EXPECT_TRUE (instance.residuals.empty ());
      EXPECT_TRUE (instance.feature_indices.empty ());
    }
  EXPECT_EQ (std::get<std::string> (truth.parameters.at ("class_field")), "column_4");
  EXPECT_EQ (std::get<std::string> (truth.parameters.at ("class.2")), "door");
  EXPECT_NE (truth.producer.find ("synthetic.xyz"), std::string::npos);
}

TEST (TruthFromLabels, UnlistedAndAbsentClassesGetNoSet)
{
  const Scan scan = labelledScan ({0, 1, 1, 3, 3}, {1, 1, 2, 1, 1});
  const SymmetrySet truth =
      truthFromLabels (scan, "column_4", "column_5", {{1, "window"}, {2, "door"}, {5, "balcony"}});
  ASSERT_EQ (truth.instance_sets.size (), 1u); // no door, no balcony point; class 3 not listed
  EXPECT_EQ (truth.instance_sets[0].name, "window");
  EXPECT_EQ (truth.numInstances (), 2u);

  const SymmetrySet nothing = truthFromLabels (scan, "column_4", "column_5", {});
  EXPECT_TRUE (nothing.instance_sets.empty ());
  EXPECT_EQ (nothing.num_input_points, 5u);
}

TEST (TruthFromLabels, ZeroAndNegativeInstanceLabelsAreInstances)
{
  const Scan scan = labelledScan ({1, 1, 1, 1}, {0, -1, 0, 2});
  const SymmetrySet truth = truthFromLabels (scan, "column_4", "column_5", kWindowsAndDoors);
  ASSERT_EQ (truth.instance_sets.size (), 1u);
  ASSERT_EQ (truth.instance_sets[0].instances.size (), 3u); // -1, 0, 2
  EXPECT_EQ (instanceSizes (truth.instance_sets[0]), (std::vector<std::size_t>{1, 2, 1}));
  EXPECT_EQ (truth.instance_sets[0].instances[1].point_indices, (std::vector<int>{0, 2}));
}

TEST (TruthFromLabels, NonFinitePointsAreLeftOut)
{
  Scan scan = labelledScan ({1, 1, 1, 2}, {1, 1, 1, 1});
  (*scan.cloud)[1].y = std::numeric_limits<float>::quiet_NaN ();
  scan.cloud->is_dense = false;
  const SymmetrySet truth = truthFromLabels (scan, "column_4", "column_5", kWindowsAndDoors);
  ASSERT_EQ (truth.instance_sets.size (), 2u);
  EXPECT_EQ (truth.instance_sets[0].instances[0].point_indices, (std::vector<int>{0, 2}));
  EXPECT_EQ (truth.num_input_points, 4u); // indices still refer to the whole cloud
}

TEST (TruthFromLabels, KeepsTheScanOffset)
{
  Scan scan = labelledScan ({1, 1}, {4, 4});
  scan.offset = Eigen::Vector3d (1000.0, -420.0, 3.0);
  const SymmetrySet truth = truthFromLabels (scan, "column_4", "column_5", kWindowsAndDoors);
  EXPECT_TRUE (truth.offset.isApprox (scan.offset));
}

TEST (TruthFromLabels, ScoresAPerfectResultAsPerfectExceptTransforms)
{
  // Two windows 3 points each, 10 m apart in x. A detector that finds them with their true
  // relative translation gets recall = precision = purity = 1; the transform error compares
  // that translation with the identity of the labelled truth, so it is ~10 m (meaningless).
  Scan scan;
  scan.path = "two_windows.xyz";
  std::vector<double> classes, instances;
  for (int w = 0; w < 2; ++w)
    for (int i = 0; i < 3; ++i) {
      pcl::PointXYZRGBNormal p;
      p.x = static_cast<float> (10 * w + i);
      p.y = p.z = 0.0f;
      scan.cloud->push_back (p);
      classes.push_back (1);
      instances.push_back (w + 1);
    }
  scan.scalar_fields.emplace_back ("class", classes);
  scan.scalar_fields.emplace_back ("instance", instances);
  const SymmetrySet truth = truthFromLabels (scan, "class", "instance", kWindowsAndDoors);

  SymmetrySet predicted = truth;
  predicted.instance_sets[0].instances[1].transform (0, 3) = 10.0;
  pcl_symmetry::EvaluationOptions options;
  options.min_predicted_points = 0;
  const pcl_symmetry::EvaluationResult score =
      pcl_symmetry::evaluateSymmetry (truth, predicted, xyzOf (scan), options);
  EXPECT_DOUBLE_EQ (score.instance_recall, 1.0);
  EXPECT_DOUBLE_EQ (score.precision, 1.0);
  EXPECT_DOUBLE_EQ (score.set_purity, 1.0);
  ASSERT_TRUE (score.has_transform_error);
  EXPECT_NEAR (score.median_transform_error, 10.0, 1e-9);
}

TEST (TruthFromLabels, XyzColumnsAreNamedByTheirColumnNumber)
{
  // x y z intensity class instance, as the NUIST files.
  const Scan scan = pcl_symmetry::readScanFromMemory ("# x y z intensity class instance\n"
                                                      "0 0 0 100 0 1\n"
                                                      "1 0 0 110 1 1\n"
                                                      "2 0 0 120 1 2\n"
                                                      "3 0 0 130 2 1\n",
                                                      ".xyz", "nuist_like.xyz");
  const SymmetrySet truth = truthFromLabels (scan, "column_4", "column_5", kWindowsAndDoors);
  ASSERT_EQ (truth.instance_sets.size (), 2u);
  EXPECT_EQ (truth.instance_sets[0].instances.size (), 2u);
  EXPECT_EQ (truth.instance_sets[1].instances[0].point_indices, (std::vector<int>{3}));
}

TEST (TruthFromLabels, MissingFieldNamesTheFieldAndTheFile)
{
  const Scan scan = labelledScan ({1}, {1});
  expectInputError ([&] { truthFromLabels (scan, "class", "column_5", kWindowsAndDoors); },
                    {"synthetic.xyz", "\"class\"", "class field", "\"column_4\""});
  expectInputError ([&] { truthFromLabels (scan, "column_4", "column_6", kWindowsAndDoors); },
                    {"synthetic.xyz", "\"column_6\"", "instance field"});

  Scan bare;
  bare.path = "bare.pcd";
  bare.cloud->push_back (pcl::PointXYZRGBNormal ());
  expectInputError ([&] { truthFromLabels (bare, "label", "instance", kWindowsAndDoors); },
                    {"bare.pcd", "\"label\"", "has none"});

  Scan unnamed = labelledScan ({1}, {1});
  unnamed.path.clear ();
  expectInputError ([&] { truthFromLabels (unnamed, "x", "column_5", kWindowsAndDoors); },
                    {"<scan>", "\"x\""});
}

TEST (TruthFromLabels, FieldOfTheWrongLength)
{
  Scan scan = labelledScan ({1, 1, 2}, {1, 1, 1});
  scan.scalar_fields[2].second.pop_back ();
  expectInputError ([&] { truthFromLabels (scan, "column_4", "column_5", kWindowsAndDoors); },
                    {"synthetic.xyz", "\"column_5\"", "2 values for 3 points"});
}

TEST (TruthFromLabels, NonIntegerLabels)
{
  expectInputError (
      [] {
        truthFromLabels (labelledScan ({1, 1.5}, {1, 1}), "column_4", "column_5",
                         kWindowsAndDoors);
      },
      {"synthetic.xyz", "point 1", "\"column_4\"", "1.5", "not an integer"});
  expectInputError (
      [] {
        truthFromLabels (labelledScan ({1, std::nan ("")}, {1, 1}), "column_4", "column_5",
                         kWindowsAndDoors);
      },
      {"point 1", "nan"});
  expectInputError (
      [] {
        truthFromLabels (labelledScan ({2, 2}, {1, 0.25}), "column_4", "column_5",
                         kWindowsAndDoors);
      },
      {"point 1", "\"column_5\"", "0.25"});
  // The instance column of unlisted classes (a wall) is not looked at.
  const SymmetrySet truth = truthFromLabels (labelledScan ({0, 1}, {0.25, 3}), "column_4",
                                             "column_5", kWindowsAndDoors);
  EXPECT_EQ (truth.numInstances (), 1u);
}

/** The NUIST labelled facades: x y z intensity class instance (class 0 wall, 1 window, 2 door). */
struct NuistCase
{
  const char* file;
  std::vector<std::size_t> window_sizes;
  std::vector<std::size_t> door_sizes;
};

class TruthFromLabelsNuist : public ::testing::TestWithParam<NuistCase>
{};

TEST_P (TruthFromLabelsNuist, WindowsAndDoors)
{
  const NuistCase& expected = GetParam ();
  const std::string path = sharedFile (expected.file);
  if (path.empty ())
    GTEST_SKIP () << expected.file << " is not in " << PCL_SYMMETRY_SHARED_DATA_DIR
                  << ": skipped";
  const Scan scan = pcl_symmetry::readScan (path);
  const SymmetrySet truth = truthFromLabels (scan, "column_4", "column_5", kWindowsAndDoors);
  EXPECT_EQ (truth.validate (scan.cloud->size ()), "");
  ASSERT_EQ (truth.instance_sets.size (), 2u);
  EXPECT_EQ (truth.instance_sets[0].name, "window");
  EXPECT_EQ (truth.instance_sets[1].name, "door");
  EXPECT_EQ (instanceSizes (truth.instance_sets[0]), expected.window_sizes);
  EXPECT_EQ (instanceSizes (truth.instance_sets[1]), expected.door_sizes);
  std::cout << "[ info     ] " << expected.file << ": " << scan.cloud->size () << " points, "
            << truth.instance_sets[0].instances.size () << " windows, "
            << truth.instance_sets[1].instances.size () << " doors" << std::endl;
}

INSTANTIATE_TEST_SUITE_P (
    SharedData, TruthFromLabelsNuist,
    ::testing::Values (NuistCase{"facades/building_1_facade_1_labelled.xyz",
                                 {4743, 5403, 3402, 807},
                                 {3489, 3585, 3165, 4771}},
                       NuistCase{"facades/building_2_facade_1_labelled.xyz",
                                 {4581, 6319, 988, 753},
                                 {2972, 6324, 2389, 3978, 3085}}));
