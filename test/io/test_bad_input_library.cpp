/** \file test_bad_input_library.cpp  Issue #8's "bad input" table (docs/bad_input.md), the
  * library entry points: the readers throw InputError naming the file (and print nothing
  * themselves), setters given impossible values throw ParameterError naming the class and the
  * parameter, and compute () / extract () / match () / compress () / reconstruct () on empty
  * or NaN input never throw: they log a PCL_ERROR and return an empty or failed result. */

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/detection/symmetry_detector.h>
#include <pcl_symmetry/evaluation/evaluate_symmetry.h>
#include <pcl_symmetry/features/ring_curvature_histogram.h>
#include <pcl_symmetry/features/slippage_feature.h>
#include <pcl_symmetry/features/slippage_keypoint.h>
#include <pcl_symmetry/filters/psym_format.h>
#include <pcl_symmetry/filters/symmetric_reconstruction.h>
#include <pcl_symmetry/filters/symmetry_compressor.h>
#include <pcl_symmetry/generation/generate_scene.h>
#include <pcl_symmetry/graph/feature_graph.h>
#include <pcl_symmetry/io/detection_config.h>
#include <pcl_symmetry/io/detection_output.h>
#include <pcl_symmetry/io/scan_io.h>
#include <pcl_symmetry/io/symmetry_json.h>
#include <pcl_symmetry/matching/feature_graph_matcher.h>
#include <pcl_symmetry/matching/icp_candidate_verifier.h>
#include <pcl_symmetry/segmentation/symmetric_region_growing.h>

#include "support/app_run.h"
#include "support/temp_dir.h"

#include <gtest/gtest.h>

#include <pcl/point_types.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using pcl_symmetry::InputError;
using pcl_symmetry::ParameterError;
using pcl_symmetry::test::readBytes;
using pcl_symmetry::test::TempDir;

namespace {

const float kNaN = std::numeric_limits<float>::quiet_NaN ();

void
writeBytes (const std::string& path, const std::string& contents)
{
  fs::create_directories (fs::path (path).parent_path ());
  std::ofstream file (path, std::ios::binary);
  file << contents;
}

std::string
pcdHeader (std::size_t points, const std::string& data = "ascii")
{
  const std::string n = std::to_string (points);
  return "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH " +
         n + "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + n + "\nDATA " + data + "\n";
}

/** Runs \a call, which must throw \a Error; \return the message ("" and a failure if not). */
template <typename Error>
std::string
messageOf (const std::function<void ()>& call)
{
  try {
    call ();
  }
  catch (const Error& e) {
    return e.what ();
  }
  catch (const std::exception& e) {
    ADD_FAILURE () << "threw another exception: " << e.what ();
    return "";
  }
  ADD_FAILURE () << "did not throw";
  return "";
}

/** \a call runs without throwing and prints nothing; \return what it printed on stderr. */
std::string
stderrOf (const std::function<void ()>& call)
{
  ::testing::internal::CaptureStderr ();
  try {
    call ();
  }
  catch (const std::exception& e) {
    ::testing::internal::GetCapturedStderr ();
    ADD_FAILURE () << "threw: " << e.what ();
    return "";
  }
  return ::testing::internal::GetCapturedStderr ();
}

pcl::PointCloud<pcl::PointXYZ>::Ptr
cloudOf (std::size_t n, float value)
{
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud (new pcl::PointCloud<pcl::PointXYZ>);
  for (std::size_t i = 0; i < n; ++i)
    cloud->push_back (pcl::PointXYZ (value, value, value));
  cloud->is_dense = std::isfinite (value);
  return cloud;
}

pcl::PointCloud<pcl::Normal>::Ptr
normalsOf (std::size_t n, float value)
{
  pcl::PointCloud<pcl::Normal>::Ptr normals (new pcl::PointCloud<pcl::Normal>);
  for (std::size_t i = 0; i < n; ++i)
    normals->push_back (pcl::Normal (value, value, value));
  return normals;
}

// ---------------------------------------------------------------------------------------
// readScan: one row a file.

struct ScanFile
{
  std::string name;
  std::string file;
  std::string contents;
  /** Text the message must contain besides the path. */
  std::string mention;
};

std::ostream&
operator<< (std::ostream& out, const ScanFile& f)
{
  return out << f.name;
}

std::vector<ScanFile>
malformedScans ()
{
  return {
      {"EmptyPcd", "in.pcd", "", "empty"},
      {"EmptyXyz", "in.xyz", "", "empty"},
      {"PcdBadHeader", "in.pcd",
       "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 3\nHEIGHT "
       "1\nPOINTS 3\nDATA ascii\n0 0 0\n1 0 0\n0 1 0\n",
       "SIZE"},
      {"PcdWhiteSpaceLine", "in.pcd", "VERSION 0.7\n \r\n" + pcdHeader (1).substr (12) + "0 0 0\n",
       "line 2: a line of only white space"},
      {"PcdNotANumber", "in.pcd", pcdHeader (3) + "0 0 0\n1 zz 0\n0 1 0\n", "zz"},
      {"PcdTruncatedBinary", "in.pcd", pcdHeader (100, "binary") + std::string (400, '\x01'),
       "truncated"},
      {"PcdTruncatedAscii", "in.pcd", pcdHeader (100) + "0 0 0\n1 0 0\n", "truncated"},
      {"PlyNotPly", "in.ply", "plx\nformat ascii 1.0\nend_header\n", "not a PLY file"},
      {"PlyNotANumber", "in.ply",
       "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty "
       "float z\nend_header\n0 0 0\n1 q 0\n0 1 0\n",
       "line 9"},
      {"PlyTruncatedBinary", "in.ply",
       "ply\nformat binary_little_endian 1.0\nelement vertex 100\nproperty float x\nproperty "
       "float y\nproperty float z\nend_header\n" +
           std::string (100, '\0'),
       "truncated"},
      {"XyzTwoColumns", "in.xyz", "0 0 0\n1 0\n0 1 0\n", "line 2"},
      {"XyzInfinity", "in.xyz", "0 0 0\ninf 0 0\n0 1 0\n", "line 2"},
      {"XyzCommentsOnly", "in.xyz", "# nothing\n", "no points"},
      {"ObjFaceIndexOutOfRange", "in.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n", "line 4"},
      {"OffTruncated", "in.off", "OFF\n30 1 0\n0 0 0\n1 0 0\n0 1 0\n", "3 of 30"},
      {"StlTooShort", "in.stl", std::string (40, '\0'), "STL"},
      {"StlTruncatedBinary", "in.stl",
       std::string (80, '\0') + std::string ("\x0a\x00\x00\x00", 4) + std::string (100, '\0'),
       "10 triangles"},
      {"UnknownExtension", "in.abc", "0 0 0\n", "unknown extension"},
  };
}

class ReadScanBadFile : public ::testing::TestWithParam<ScanFile>
{
protected:
  TempDir dir_;
};

TEST_P (ReadScanBadFile, ThrowsInputErrorNamingTheFileAndPrintsNothing)
{
  const ScanFile& f = GetParam ();
  const std::string path = dir_.path (f.file);
  writeBytes (path, f.contents);
  std::string message;
  ::testing::internal::CaptureStderr ();
  try {
    pcl_symmetry::readScan (path);
    ADD_FAILURE () << "did not throw";
  }
  catch (const InputError& e) {
    message = e.what ();
  }
  const std::string printed = ::testing::internal::GetCapturedStderr ();
  EXPECT_EQ (printed, "") << "a reader reports through its exception only";
  EXPECT_EQ (message.rfind (path + ": ", 0), 0u) << message;
  EXPECT_NE (message.find (f.mention), std::string::npos) << message;
  EXPECT_EQ (message.find ('\n'), std::string::npos) << "one line: " << message;
  EXPECT_EQ (readBytes (path), f.contents) << "the file is left as it was";
}

INSTANTIATE_TEST_SUITE_P (Table, ReadScanBadFile, ::testing::ValuesIn (malformedScans ()),
                          [] (const ::testing::TestParamInfo<ScanFile>& info) {
                            return info.param.name;
                          });

TEST (ReadScan, MissingFileAndDirectoryThrowInputError)
{
  TempDir dir;
  const std::string missing = dir.path ("missing.pcd");
  EXPECT_EQ (messageOf<InputError> ([&] { pcl_symmetry::readScan (missing); }).rfind (missing, 0),
             0u);
  fs::create_directories (dir.path ("folder.pcd"));
  const std::string folder = dir.path ("folder.pcd");
  EXPECT_EQ (messageOf<InputError> ([&] { pcl_symmetry::readScan (folder); }).rfind (folder, 0),
             0u);
}

TEST (ReadScan, ZeroPointPcdIsAnEmptyScan)
{
  TempDir dir;
  writeBytes (dir.path ("zero.pcd"), pcdHeader (0));
  const pcl_symmetry::Scan scan = pcl_symmetry::readScan (dir.path ("zero.pcd"));
  EXPECT_EQ (scan.cloud->size (), 0u);
}

TEST (ReadScan, NaNAndInfinityInPcdAreKeptAsNonFinitePoints)
{
  TempDir dir;
  writeBytes (dir.path ("nan.pcd"), pcdHeader (3) + "0 0 0\nnan nan nan\ninf 0 0\n");
  const pcl_symmetry::Scan scan = pcl_symmetry::readScan (dir.path ("nan.pcd"));
  ASSERT_EQ (scan.cloud->size (), 3u);
  EXPECT_FALSE (scan.cloud->is_dense);
  EXPECT_FALSE (std::isfinite ((*scan.cloud)[1].x));
  EXPECT_FALSE (std::isfinite ((*scan.cloud)[2].x));
}

TEST (ReadScan, GeoreferencedCoordinatesAreRecentredAndExact)
{
  TempDir dir;
  writeBytes (dir.path ("geo.xyz"), "612345.25 5412345.5 312\n612346.25 5412345.5 312\n"
                                    "612345.25 5412346.5 312.5\n");
  const pcl_symmetry::Scan scan = pcl_symmetry::readScan (dir.path ("geo.xyz"));
  EXPECT_FALSE (scan.offset.isZero ());
  EXPECT_EQ (scan.filePoint (1).x (), 612346.25);
  EXPECT_EQ (scan.filePoint (2).y (), 5412346.5);
  EXPECT_LT (std::abs ((*scan.cloud)[0].x), 10.0f);
}

// ---------------------------------------------------------------------------------------
// symmetry.json, detection output folders, .psym files, --config files.

/** A valid symmetry.json text of two instances of 2 points in a cloud of 4. */
std::string
validSymmetryJson ()
{
  pcl_symmetry::SymmetrySet symmetry;
  symmetry.num_input_points = 4;
  pcl_symmetry::InstanceSet set;
  set.id = 1;
  pcl_symmetry::Instance a, b;
  a.id = 1;
  a.point_indices = {0, 1};
  a.num_points = 2;
  b.id = 2;
  b.point_indices = {2, 3};
  b.num_points = 2;
  b.transform (0, 3) = 1.0;
  set.instances = {a, b};
  symmetry.instance_sets.push_back (set);
  return pcl_symmetry::symmetryToJson (symmetry, true);
}

std::string
replaced (std::string text, const std::string& from, const std::string& to)
{
  const std::size_t at = text.find (from);
  EXPECT_NE (at, std::string::npos) << "test set-up: \"" << from << "\" not in the text";
  if (at != std::string::npos)
    text.replace (at, from.size (), to);
  return text;
}

TEST (ReadSymmetryFile, BadFilesThrowInputErrorNamingTheFileAndTheField)
{
  TempDir dir;
  const std::string good = validSymmetryJson ();
  struct Bad
  {
    std::string contents;
    std::string mention;
  };
  const std::vector<Bad> cases = {
      {"", "empty"},
      {good.substr (0, good.size () / 2), "not valid JSON"},
      {"[1, 2, 3]", "expected an object"},
      {replaced (good, "\"pcl_symmetry/1\"", "\"pcl_symmetry/2\""), "format"},
      {replaced (good, "\"format\"", "\"formats\""), "format: missing"},
      {replaced (good, "\"transform\"", "\"transformation\""), "transform: missing"},
      {replaced (good, "\"id\": 1,", "\"id\": \"one\","), "instance_sets[0].id"},
      {replaced (good, "\"reflection\": false", "\"reflection\": 0"), "reflection"},
      {replaced (good, "\"num_input_points\": 4", "\"num_input_points\": 3"), "point"},
  };
  for (std::size_t i = 0; i < cases.size (); ++i) {
    const std::string path = dir.path ("case" + std::to_string (i) + "/symmetry.json");
    writeBytes (path, cases[i].contents);
    const std::string message =
        messageOf<InputError> ([&] { pcl_symmetry::readSymmetryFile (path); });
    EXPECT_EQ (message.rfind (path + ": ", 0), 0u) << message;
    EXPECT_NE (message.find (cases[i].mention), std::string::npos)
        << "case " << i << ": " << message;
    EXPECT_EQ (readBytes (path), cases[i].contents);
  }
  const std::string missing = dir.path ("missing.json");
  EXPECT_EQ (messageOf<InputError> ([&] { pcl_symmetry::readSymmetryFile (missing); })
                 .rfind (missing, 0),
             0u);
}

TEST (ReadSymmetryFile, IndicesBeyondTheCloudAreRefusedByValidate)
{
  pcl_symmetry::SymmetrySet symmetry = pcl_symmetry::symmetryFromJson (validSymmetryJson ());
  EXPECT_EQ (symmetry.validate (4), "");
  EXPECT_NE (symmetry.validate (3).find ("3"), std::string::npos) << symmetry.validate (3);
}

TEST (ReadDetectionOutput, BadLabelsThrowInputErrorAndPrintNothing)
{
  TempDir dir;
  pcl::PointCloud<pcl::PointXYZ> points;
  for (int i = 0; i < 4; ++i)
    points.push_back (pcl::PointXYZ (static_cast<float> (i), 0.0f, 0.0f));
  const pcl_symmetry::SymmetrySet symmetry = pcl_symmetry::symmetryFromJson (validSymmetryJson ());
  pcl_symmetry::writeDetectionOutput (dir.path ("good"), points, symmetry);
  EXPECT_NO_THROW (pcl_symmetry::readDetectionOutput (dir.path ("good")));
  const std::string labels = readBytes (dir.path ("good/labels.pcd"));

  const std::vector<std::string> bad = {labels.substr (0, labels.size () - 20), "hello\n", ""};
  for (std::size_t i = 0; i < bad.size (); ++i) {
    const std::string folder = dir.path ("bad" + std::to_string (i));
    fs::create_directories (folder);
    fs::copy (dir.path ("good/symmetry.json"), folder + "/symmetry.json");
    writeBytes (folder + "/labels.pcd", bad[i]);
    std::string message;
    ::testing::internal::CaptureStderr ();
    try {
      pcl_symmetry::readDetectionOutput (folder);
      ADD_FAILURE () << "case " << i << ": did not throw";
    }
    catch (const InputError& e) {
      message = e.what ();
    }
    EXPECT_EQ (::testing::internal::GetCapturedStderr (), "") << "case " << i;
    EXPECT_EQ (message.rfind (folder + "/labels.pcd: ", 0), 0u) << message;
  }
  EXPECT_EQ (messageOf<InputError> ([&] { pcl_symmetry::readDetectionOutput (dir.path ("none")); })
                 .rfind (dir.path ("none"), 0),
             0u);
}

TEST (ReadPsymFile, CorruptFilesThrowInputErrorNamingTheFile)
{
  TempDir dir;
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud (new pcl::PointCloud<pcl::PointXYZ>);
  for (int i = 0; i < 40; ++i)
    cloud->push_back (pcl::PointXYZ (0.1f * static_cast<float> (i % 10),
                                     0.1f * static_cast<float> (i / 10), 0.0f));
  pcl_symmetry::SymmetryCompressor<pcl::PointXYZ> compressor;
  compressor.setInputCloud (cloud);
  compressor.setSymmetrySet (pcl_symmetry::SymmetrySet ());
  const pcl_symmetry::CompressionResult result = compressor.compress ();
  ASSERT_TRUE (result.success);
  pcl_symmetry::writePsymFile (dir.path ("good.psym"), result.data);
  const std::string good = readBytes (dir.path ("good.psym"));
  ASSERT_FALSE (good.empty ());
  std::string flipped = good;
  flipped[flipped.size () / 2] = static_cast<char> (flipped[flipped.size () / 2] ^ 0x5a);
  const std::vector<std::string> bad = {"", "hello", good.substr (0, 20),
                                        good.substr (0, good.size () - 3), flipped};
  for (std::size_t i = 0; i < bad.size (); ++i) {
    const std::string path = dir.path ("bad" + std::to_string (i) + ".psym");
    writeBytes (path, bad[i]);
    const std::string message = messageOf<InputError> ([&] { pcl_symmetry::readPsymFile (path); });
    EXPECT_EQ (message.rfind (path + ": ", 0), 0u) << "case " << i << ": " << message;
  }
}

TEST (ReadDetectionConfig, ImpossibleValuesThrowInputErrorNamingTheKey)
{
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"({"keypoints": {"smallest_scale": -0.5}})", "keypoints.smallest_scale"},
      {R"({"graph.neighbours": 0})", "graph.neighbours"},
      {R"({"normals.neighbours": 0})", "normals.neighbours"},
      {R"({"growing.distance_tolerance": -1})", "growing.distance_tolerance"},
      {R"({"threads": 1000})", "threads"},
      {R"({"matching.epsilon": "x"})", "matching.epsilon"},
      {R"({"matching": )", "not valid JSON"},
  };
  for (const auto& [text, key] : cases) {
    const std::string message = messageOf<InputError> (
        [&] { pcl_symmetry::detectionConfigFromJson (text, "config.json"); });
    EXPECT_EQ (message.rfind ("config.json: ", 0), 0u) << message;
    EXPECT_NE (message.find (key), std::string::npos) << message;
  }
}

TEST (EvaluateDirectories, MissingFoldersThrowInputError)
{
  TempDir dir;
  const std::string missing = dir.path ("missing");
  EXPECT_EQ (messageOf<InputError> ([&] { pcl_symmetry::evaluateDirectories (missing, missing); })
                 .rfind (missing, 0),
             0u);
}

// ---------------------------------------------------------------------------------------
// Setters given impossible values throw ParameterError naming the class and the parameter.

struct Setter
{
  std::string name;
  std::function<void ()> call;
  /** Text the message must contain (the class, the parameter). */
  std::vector<std::string> mentions;
};

std::ostream&
operator<< (std::ostream& out, const Setter& s)
{
  return out << s.name;
}

std::vector<Setter>
impossibleSetters ()
{
  using Keypoint = pcl_symmetry::SlippageKeypoint<pcl::PointXYZ, pcl::Normal>;
  using Feature = pcl_symmetry::SlippageFeature<pcl::PointXYZ, pcl::Normal>;
  using Histogram = pcl_symmetry::RingCurvatureHistogram<pcl::PointXYZ, pcl::Normal>;
  using Growing = pcl_symmetry::SymmetricRegionGrowing<pcl::PointXYZ, pcl::Normal>;
  using Verifier = pcl_symmetry::IcpCandidateVerifier<pcl::PointXYZ>;
  using Compressor = pcl_symmetry::SymmetryCompressor<pcl::PointXYZ>;
  using Reconstruction = pcl_symmetry::SymmetricReconstruction<pcl::PointXYZ>;
  const double nan = std::numeric_limits<double>::quiet_NaN ();
  return {
      {"SlippageKeypointNegativeScale", [] { Keypoint ().setSmallestScale (-1.0); },
       {"SlippageKeypoint", "scale"}},
      {"SlippageKeypointNaNScale", [nan] { Keypoint ().setSmallestScale (nan); },
       {"SlippageKeypoint", "scale"}},
      {"SlippageKeypointZeroScales", [] { Keypoint ().setNumberOfScales (0); },
       {"SlippageKeypoint"}},
      {"SlippageKeypointMeasureAboveOne", [] { Keypoint ().setMinMeasure (2.0f); },
       {"SlippageKeypoint"}},
      {"SlippageKeypointZeroNeighbours", [] { Keypoint ().setMinNeighbors (0); },
       {"SlippageKeypoint"}},
      {"SlippageFeatureZeroNeighbours", [] { Feature ().setMinNeighbors (0); },
       {"SlippageFeature"}},
      {"SlippageFeatureZeroRatio", [] { Feature ().setSlippableRatio (0.0); },
       {"SlippageFeature"}},
      {"RingCurvatureHistogramNegativeScale", [] { Histogram ().setScales ({-1.0f}); },
       {"RingCurvatureHistogram"}},
      {"RingCurvatureHistogramZeroNeighbours", [] { Histogram ().setMinNeighbors (0); },
       {"RingCurvatureHistogram"}},
      {"RingCurvatureHistogramZeroK", [] { Histogram ().setCurvatureNeighbors (0); },
       {"RingCurvatureHistogram"}},
      {"FeatureGraphZeroK",
       [] {
         pcl_symmetry::FeatureGraph graph;
         std::vector<pcl_symmetry::FeatureNode> nodes (3);
         for (std::size_t i = 0; i < nodes.size (); ++i)
           nodes[i].position.x () = static_cast<float> (i);
         graph.buildKnn (nodes, 0);
       },
       {"FeatureGraph"}},
      {"FeatureGraphNaNPosition",
       [] {
         pcl_symmetry::FeatureGraph graph;
         std::vector<pcl_symmetry::FeatureNode> nodes (3);
         nodes[1].position.x () = kNaN;
         graph.buildKnn (nodes, 2);
       },
       {"FeatureGraph"}},
      {"FeatureGraphMatcherZeroEpsilon", [] { pcl_symmetry::FeatureGraphMatcher ().setEpsilon (0.0); },
       {"FeatureGraphMatcher"}},
      {"FeatureGraphMatcherNegativeDescriptorTolerance",
       [] { pcl_symmetry::FeatureGraphMatcher ().setDescriptorTolerance (-1.0); },
       {"FeatureGraphMatcher"}},
      {"FeatureGraphMatcherNormalToleranceAbove180",
       [] { pcl_symmetry::FeatureGraphMatcher ().setNormalTolerance (200.0); },
       {"FeatureGraphMatcher"}},
      {"FeatureGraphMatcherZeroIterations",
       [] { pcl_symmetry::FeatureGraphMatcher ().setNumberOfIterations (0); },
       {"FeatureGraphMatcher"}},
      {"IcpCandidateVerifierNegativeRadius", [] { Verifier ().setPatchRadius (-1.0); },
       {"IcpCandidateVerifier"}},
      {"IcpCandidateVerifierZeroIterations", [] { Verifier ().setMaximumIterations (0); },
       {"IcpCandidateVerifier"}},
      {"IcpCandidateVerifierOverlapAboveOne", [] { Verifier ().setMinOverlap (2.0); },
       {"IcpCandidateVerifier"}},
      {"SymmetricRegionGrowingZeroK", [] { Growing ().setNumberOfNeighbours (0); },
       {"neighbours"}},
      {"SymmetricRegionGrowingNegativeTolerance", [] { Growing ().setDistanceTolerance (-1.0); },
       {"tolerance"}},
      {"SymmetricRegionGrowingNegativeCellSize", [] { Growing ().setCellSize (-1.0); },
       {"cell"}},
      {"SymmetricRegionGrowingNegativeThreads", [] { Growing ().setNumberOfThreads (-1); },
       {"Threads"}},
      {"SymmetryDetectorZeroGraphNeighbours",
       [] {
         pcl_symmetry::DetectionParameters parameters;
         parameters.graph.neighbours = 0;
         pcl_symmetry::SymmetryDetector ().setParameters (parameters);
       },
       {"graph.neighbours"}},
      {"SymmetryDetectorNegativeSmallestScale",
       [] {
         pcl_symmetry::DetectionParameters parameters;
         parameters.keypoints.smallest_scale = -1.0;
         pcl_symmetry::SymmetryDetector ().setParameters (parameters);
       },
       {"keypoints.smallest_scale"}},
      {"SymmetryDetectorThousandThreads",
       [] {
         pcl_symmetry::DetectionParameters parameters;
         parameters.threads = 1000;
         pcl_symmetry::SymmetryDetector ().setParameters (parameters);
       },
       {"threads"}},
      {"SymmetryCompressorNegativeTolerance", [] { Compressor ().setTolerance (-1.0); },
       {"SymmetryCompressor", "tolerance"}},
      {"SymmetryCompressorNaNTolerance", [nan] { Compressor ().setTolerance (nan); },
       {"SymmetryCompressor", "tolerance"}},
      {"SymmetricReconstructionNegativeSpacing", [] { Reconstruction ().setSpacing (-1.0); },
       {"SymmetricReconstruction", "spacing"}},
      {"SymmetricReconstructionZeroSupportRadius",
       [] { Reconstruction ().setSupportRadius (-1.0); }, {"SymmetricReconstruction"}},
      {"GenerateSceneZeroPoints",
       [] {
         pcl_symmetry::GenerateOptions options;
         options.num_points = 0;
         pcl_symmetry::generateScene ("parts", options);
       },
       {"num_points"}},
  };
}

class ImpossibleSetter : public ::testing::TestWithParam<Setter>
{
};

TEST_P (ImpossibleSetter, ThrowsParameterErrorNamingTheClassAndParameter)
{
  const Setter& setter = GetParam ();
  const std::string message = messageOf<ParameterError> (setter.call);
  for (const std::string& mention : setter.mentions)
    EXPECT_NE (message.find (mention), std::string::npos)
        << "expected \"" << mention << "\" in: " << message;
}

INSTANTIATE_TEST_SUITE_P (Table, ImpossibleSetter, ::testing::ValuesIn (impossibleSetters ()),
                          [] (const ::testing::TestParamInfo<Setter>& info) {
                            return info.param.name;
                          });

// ---------------------------------------------------------------------------------------
// compute () and friends on empty or NaN input: no throw, a PCL_ERROR, an empty result.

TEST (ComputeOnBadInput, SlippageKeypointOnEmptyAndAllNaNClouds)
{
  for (const auto& [n, value] : {std::pair<std::size_t, float> (0, 0.0f), {20, kNaN}}) {
    pcl_symmetry::SlippageKeypoint<pcl::PointXYZ, pcl::Normal> keypoints;
    keypoints.setInputCloud (cloudOf (n, value));
    keypoints.setNormals (normalsOf (n, value));
    pcl::PointCloud<pcl_symmetry::PointKeypoint> output;
    const std::string log = stderrOf ([&] { keypoints.compute (output); });
    EXPECT_TRUE (output.empty ()) << n << " points";
    EXPECT_NE (log.find ("[pcl_symmetry::SlippageKeypoint"), std::string::npos)
        << "never fail silently: " << log;
  }
}

TEST (ComputeOnBadInput, SlippageKeypointWithoutNormals)
{
  pcl_symmetry::SlippageKeypoint<pcl::PointXYZ, pcl::Normal> keypoints;
  keypoints.setInputCloud (cloudOf (20, 1.0f));
  pcl::PointCloud<pcl_symmetry::PointKeypoint> output;
  const std::string log = stderrOf ([&] { keypoints.compute (output); });
  EXPECT_TRUE (output.empty ());
  EXPECT_NE (log.find ("normals"), std::string::npos) << log;
}

TEST (ComputeOnBadInput, SlippageFeatureOnAllNaNCloudGivesNaNPerPoint)
{
  pcl_symmetry::SlippageFeature<pcl::PointXYZ, pcl::Normal> feature;
  feature.setInputCloud (cloudOf (10, kNaN));
  feature.setInputNormals (normalsOf (10, kNaN));
  feature.setRadiusSearch (0.5);
  pcl::PointCloud<pcl_symmetry::SlippageSignature> output;
  stderrOf ([&] { feature.compute (output); });
  // PCL's Feature contract: one entry per point (NaN, is_dense false), or nothing on failure.
  if (!output.empty ()) {
    EXPECT_EQ (output.size (), 10u);
    EXPECT_FALSE (output.is_dense);
  }
}

TEST (ComputeOnBadInput, RingCurvatureHistogramOnEmptyCloud)
{
  pcl_symmetry::RingCurvatureHistogram<pcl::PointXYZ, pcl::Normal> histogram;
  histogram.setInputCloud (cloudOf (0, 0.0f));
  histogram.setInputNormals (normalsOf (0, 0.0f));
  histogram.setScales ({0.1f});
  pcl::PointCloud<pcl_symmetry::RingCurvatureSignature56> output;
  const std::string log = stderrOf ([&] { histogram.compute (output); });
  EXPECT_TRUE (output.empty ());
  EXPECT_FALSE (log.empty ()) << "never fail silently";
}

TEST (ComputeOnBadInput, FeatureGraphMatcherWithoutAGraphOrOnAnEmptyOne)
{
  pcl_symmetry::SymmetrySet symmetry;
  {
    pcl_symmetry::FeatureGraphMatcher matcher;
    const std::string log = stderrOf ([&] { matcher.match (symmetry); });
    EXPECT_TRUE (symmetry.instance_sets.empty ());
    EXPECT_FALSE (matcher.getResult ().converged);
    EXPECT_FALSE (log.empty ()) << "never fail silently";
  }
  {
    pcl_symmetry::FeatureGraphMatcher matcher;
    matcher.setInputGraph (std::make_shared<pcl_symmetry::FeatureGraph> ());
    stderrOf ([&] { matcher.match (symmetry); });
    EXPECT_TRUE (symmetry.instance_sets.empty ());
  }
}

TEST (ComputeOnBadInput, SymmetricRegionGrowingOnEmptyAndAllNaNClouds)
{
  pcl_symmetry::SymmetrySet seeds = pcl_symmetry::symmetryFromJson (validSymmetryJson ());
  for (const auto& [n, value] : {std::pair<std::size_t, float> (0, 0.0f), {4, kNaN}}) {
    pcl_symmetry::SymmetricRegionGrowing<pcl::PointXYZ, pcl::Normal> growing;
    growing.setInputCloud (cloudOf (n, value));
    growing.setSymmetry (seeds);
    std::vector<pcl::PointIndices> regions;
    const std::string log = stderrOf ([&] { growing.extract (regions); });
    EXPECT_TRUE (regions.empty ()) << n << " points";
    EXPECT_FALSE (log.empty ()) << "never fail silently";
  }
}

TEST (ComputeOnBadInput, SymmetryDetectorRefusesTooFewAndHugePointsAndIsQuietOnDuplicates)
{
  pcl_symmetry::SymmetryDetector detector;
  const auto scanOf = [] (std::size_t n, float value) {
    pcl_symmetry::Scan scan;
    scan.path = "scan.xyz";
    for (std::size_t i = 0; i < n; ++i) {
      pcl::PointXYZRGBNormal p;
      p.x = p.y = p.z = value;
      p.normal_x = p.normal_y = p.normal_z = kNaN;
      scan.cloud->push_back (p);
    }
    return scan;
  };
  // Documented: InputError for fewer than 3 finite points, naming the scan.
  for (const auto& [n, value] : {std::pair<std::size_t, float> (0, 0.0f), {2, 1.0f}, {10, kNaN}})
    EXPECT_EQ (messageOf<InputError> ([&] { detector.detect (scanOf (n, value)); })
                   .rfind ("scan.xyz: ", 0),
               0u);
  // Coordinates too large for float arithmetic.
  pcl_symmetry::Scan huge = scanOf (50, 0.0f);
  for (std::size_t i = 0; i < huge.cloud->size (); ++i)
    (*huge.cloud)[i].x = 1e30f * static_cast<float> (i);
  const std::string message = messageOf<InputError> ([&] { detector.detect (huge); });
  EXPECT_EQ (message.rfind ("scan.xyz: ", 0), 0u) << message;
  EXPECT_NE (message.find ("too large"), std::string::npos) << message;
  // Exact duplicates: nothing repeats, an empty result, nothing logged.
  pcl_symmetry::DetectionResult result;
  const std::string log = stderrOf ([&] { result = detector.detect (scanOf (200, 1.5f)); });
  EXPECT_TRUE (result.symmetry.instance_sets.empty ());
  EXPECT_EQ (log, "");
}

TEST (ComputeOnBadInput, SymmetryCompressorOnEmptyAndAllNaNClouds)
{
  pcl_symmetry::SymmetrySet halves = pcl_symmetry::symmetryFromJson (validSymmetryJson ());
  {
    pcl_symmetry::SymmetryCompressor<pcl::PointXYZ> compressor;
    compressor.setInputCloud (cloudOf (0, 0.0f));
    pcl_symmetry::CompressionResult result;
    const std::string log = stderrOf ([&] { result = compressor.compress (); });
    EXPECT_FALSE (result.success);
    EXPECT_FALSE (log.empty ()) << "never fail silently";
  }
  {
    pcl_symmetry::SymmetryCompressor<pcl::PointXYZ> compressor;
    compressor.setInputCloud (cloudOf (4, kNaN));
    compressor.setSymmetrySet (halves);
    pcl_symmetry::CompressionResult result;
    const std::string log = stderrOf ([&] { result = compressor.compress (); });
    EXPECT_FALSE (result.success);
    EXPECT_FALSE (log.empty ()) << "never fail silently";
  }
  {
    // Data that does not fit together: an instance of an urshape the file does not hold.
    pcl_symmetry::PsymData data;
    data.instances.resize (1);
    data.instances[0].set_id = 7;
    pcl_symmetry::DecompressionResult<pcl::PointXYZ> restored;
    const std::string log = stderrOf (
        [&] { restored = pcl_symmetry::SymmetryCompressor<pcl::PointXYZ>::decompress (data); });
    EXPECT_FALSE (restored.success);
    EXPECT_FALSE (log.empty ()) << "never fail silently";
  }
}

TEST (ComputeOnBadInput, SymmetricReconstructionOnEmptyAndAllNaNClouds)
{
  pcl_symmetry::SymmetrySet halves = pcl_symmetry::symmetryFromJson (validSymmetryJson ());
  for (const auto& [n, value] : {std::pair<std::size_t, float> (0, 0.0f), {4, kNaN}}) {
    pcl_symmetry::SymmetricReconstruction<pcl::PointXYZ> reconstruction;
    reconstruction.setInputCloud (cloudOf (n, value));
    reconstruction.setSymmetrySet (halves);
    pcl_symmetry::ReconstructionResult<pcl::PointXYZ> result;
    const std::string log = stderrOf ([&] { result = reconstruction.reconstruct (); });
    EXPECT_FALSE (result.success) << n << " points";
    EXPECT_FALSE (log.empty ()) << "never fail silently";
  }
}

} // namespace
