/** \file test_detect_app.cpp  Runs the pcl_symmetry_detect binary (its path is the first
  * command line argument) on bad and good input: errors are one line with a non-zero exit
  * and leave no output; a run writes the four files, keeps every point and leaves its input
  * untouched. */

#include <pcl_symmetry/evaluation/evaluate_symmetry.h>
#include <pcl_symmetry/generation/generate_scene.h>
#include <pcl_symmetry/io/detection_output.h>
#include <pcl_symmetry/io/scan_io.h>

#include "support/app_run.h"
#include "support/temp_dir.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <pcl/io/pcd_io.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using pcl_symmetry::test::AppRun;
using pcl_symmetry::test::pcdPoints;
using pcl_symmetry::test::readBytes;
using pcl_symmetry::test::runCommand;
using pcl_symmetry::test::shellQuoted;
using pcl_symmetry::test::TempDir;

namespace {

/** Path of pcl_symmetry_detect, from the command line. */
std::string app_path;

/** The points of the small successful runs (the relief then has about 160 points a glyph). */
constexpr std::size_t kDemoPoints = 30000;

void
writeBytes (const std::string& path, const std::string& contents)
{
  std::ofstream file (path, std::ios::binary);
  file << contents;
}

/** Run the app with \a arguments (already quoted), capturing its output in \a capture_dir. */
AppRun
runApp (const std::string& arguments, const std::string& capture_dir)
{
  return runCommand (shellQuoted (app_path) + " " + arguments, capture_dir);
}

/** Regular files under \a dir (recursively), relative, sorted; empty when it does not exist. */
std::vector<std::string>
filesUnder (const std::string& dir)
{
  std::vector<std::string> names;
  std::error_code error;
  if (!fs::is_directory (dir, error))
    return names;
  for (const auto& entry : fs::recursive_directory_iterator (dir))
    if (!entry.is_directory ())
      names.push_back (fs::relative (entry.path (), dir).string ());
  std::sort (names.begin (), names.end ());
  return names;
}


/** One scratch folder per test: capture/ for the app's output streams, the rest for input
  * and output. */
class DetectApp : public ::testing::Test
{
protected:
  void
  SetUp () override
  {
    if (app_path.empty () || !fs::exists (app_path))
      GTEST_SKIP () << "pass the path of pcl_symmetry_detect as the first argument";
    fs::create_directories (dir_.path ("capture"));
    // A small valid input for the cases that fail before reading it.
    writeBytes (dir_.path ("points.xyz"), "0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 0 1\n");
  }

  std::string
  path (const std::string& name) const
  {
    return dir_.path (name);
  }

  /** \return \a name in the scratch folder, quoted for the shell. */
  std::string
  arg (const std::string& name) const
  {
    return shellQuoted (dir_.path (name));
  }

  AppRun
  runDetect (const std::string& arguments) const
  {
    return runApp (arguments, dir_.path ("capture"));
  }

  /** The contract of every failure: exit code \a code, one line on stderr starting with
    * "pcl_symmetry_detect: error:" and containing \a mention, nothing on the output side. */
  void
  expectError (const AppRun& result, int code, const std::string& mention,
               const std::string& output_dir) const
  {
    EXPECT_EQ (result.exit_code, code) << result.err;
    EXPECT_EQ (result.err.rfind ("pcl_symmetry_detect: error: ", 0), 0u) << result.err;
    ASSERT_FALSE (result.err.empty ());
    EXPECT_EQ (result.err.back (), '\n');
    EXPECT_EQ (std::count (result.err.begin (), result.err.end (), '\n'), 1) << result.err;
    EXPECT_NE (result.err.find (mention), std::string::npos)
        << "expected \"" << mention << "\" in: " << result.err;
    EXPECT_TRUE (filesUnder (output_dir).empty ()) << output_dir << " holds files";
  }

  TempDir dir_;
};

} // namespace

TEST_F (DetectApp, MissingInputFile)
{
  const std::string missing = path ("no_such_scan.pcd");
  const AppRun result = runDetect (shellQuoted (missing) + " --output " + arg ("out"));
  expectError (result, 1, missing + ": ", path ("out"));
  EXPECT_FALSE (fs::exists (path ("out")));
}

TEST_F (DetectApp, DirectoryAsInput)
{
  fs::create_directory (path ("folder"));
  const AppRun result = runDetect (arg ("folder") + " --output " + arg ("out"));
  expectError (result, 1, path ("folder") + ": ", path ("out"));
  EXPECT_FALSE (fs::exists (path ("out")));
}

TEST_F (DetectApp, UnknownConfigKey)
{
  writeBytes (path ("config.json"), R"({"matching": {"epsilonn": 0.8}})");
  const AppRun result = runDetect (arg ("points.xyz") + " --config " + arg ("config.json") +
                                   " --output " + arg ("out"));
  expectError (result, 1, path ("config.json") + ": unknown key \"matching.epsilonn\"",
               path ("out"));
  EXPECT_NE (result.err.find ("did you mean \"matching.epsilon\""), std::string::npos)
      << result.err;
}

TEST_F (DetectApp, ConfigValueOfTheWrongType)
{
  writeBytes (path ("config.json"), R"({"matching.epsilon": "abc"})");
  const AppRun result = runDetect (arg ("points.xyz") + " --config " + arg ("config.json") +
                                   " --output " + arg ("out"));
  expectError (result, 1,
               path ("config.json") + ": \"matching.epsilon\": expected a number >= 0, got \"abc\"",
               path ("out"));
}

TEST_F (DetectApp, OutputIsAnExistingFile)
{
  writeBytes (path ("taken"), "not a directory\n");
  const AppRun result = runDetect (arg ("points.xyz") + " --output " + arg ("taken"));
  expectError (result, 1, path ("taken") + ": ", path ("taken"));
  EXPECT_EQ (readBytes (path ("taken")), "not a directory\n");

  // A directory below a regular file cannot be created either; nothing is created.
  const AppRun below = runDetect (arg ("points.xyz") + " --output " + arg ("taken/out"));
  expectError (below, 1, path ("taken/out") + ": ", path ("taken/out"));
  EXPECT_EQ (readBytes (path ("taken")), "not a directory\n");

  // A folder where an output file goes: refused before detecting, nothing written.
  fs::create_directories (path ("out/instances.ply"));
  const AppRun blocked = runDetect (arg ("points.xyz") + " --output " + arg ("out"));
  expectError (blocked, 1, path ("out/instances.ply") + ": is a directory", path ("out"));
}

TEST_F (DetectApp, BadCommandLinesExitWith2)
{
  expectError (runDetect (""), 2, "INPUT", path ("out"));
  expectError (runDetect ("--demo castle --output " + arg ("out")), 2, "castle", path ("out"));
  expectError (runDetect (arg ("points.xyz") + " --demo relief --output " + arg ("out")), 2,
               "excludes", path ("out"));
  expectError (runDetect (arg ("points.xyz") + " --points 100 --output " + arg ("out")), 2,
               "--points", path ("out"));
  expectError (runDetect (arg ("points.xyz") + " --threads 0"), 2, "--threads", path ("out"));
}

TEST_F (DetectApp, PrintConfigGivesTheEffectiveParameters)
{
  writeBytes (path ("config.json"), R"({"matching.epsilon": 0.75, "seed": 5})");
  const AppRun result = runDetect ("--print-config --config " + arg ("config.json") +
                                   " --threads 3 --output " + arg ("out"));
  ASSERT_EQ (result.exit_code, 0) << result.err;
  EXPECT_TRUE (result.err.empty ()) << result.err;
  const nlohmann::json config = nlohmann::json::parse (result.out);
  ASSERT_TRUE (config.contains ("matching"));
  EXPECT_EQ (config["matching"]["epsilon"], 0.75);
  EXPECT_EQ (config["seed"], 5);   // from the file
  EXPECT_EQ (config["threads"], 3); // the command line wins
  ASSERT_TRUE (config.contains ("growing"));
  EXPECT_EQ (config["growing"]["method"], "automatic");

  // --seed overrides the file; the output reads back as a config.
  const AppRun overridden =
      runDetect ("--print-config --config " + arg ("config.json") + " --seed 9");
  ASSERT_EQ (overridden.exit_code, 0) << overridden.err;
  EXPECT_EQ (nlohmann::json::parse (overridden.out)["seed"], 9);
  writeBytes (path ("printed.json"), overridden.out);
  const AppRun again = runDetect ("--print-config --config " + arg ("printed.json"));
  ASSERT_EQ (again.exit_code, 0) << again.err;
  EXPECT_EQ (again.out, overridden.out);
  // --print-config detects nothing and writes nothing.
  EXPECT_FALSE (fs::exists (path ("out")));
}

TEST_F (DetectApp, NeverOverwritesItsInput)
{
  // A result folder used as both input and output: labels.pcd would be replaced.
  pcl::PointCloud<pcl::PointXYZL> cloud;
  for (int i = 0; i < 20; ++i)
    cloud.push_back (pcl::PointXYZL (0.1f * static_cast<float> (i), 0.0f, 0.0f, 0));
  fs::create_directory (path ("result"));
  ASSERT_EQ (pcl::io::savePCDFileBinary (path ("result/labels.pcd"), cloud), 0);
  const std::string before = readBytes (path ("result/labels.pcd"));
  const AppRun result = runDetect (arg ("result/labels.pcd") + " --output " + arg ("result"));
  EXPECT_EQ (result.exit_code, 1) << result.err;
  EXPECT_EQ (result.err.rfind ("pcl_symmetry_detect: error: ", 0), 0u) << result.err;
  EXPECT_NE (result.err.find ("would overwrite the input"), std::string::npos) << result.err;
  EXPECT_EQ (readBytes (path ("result/labels.pcd")), before);
  EXPECT_EQ (filesUnder (path ("result")), std::vector<std::string>{"labels.pcd"});
}

TEST_F (DetectApp, DemoWritesTheResultTheScanAndTheTruth)
{
  const AppRun demo = runDetect ("--demo relief --points " + std::to_string (kDemoPoints) +
                                 " --output " + arg ("out"));
  ASSERT_EQ (demo.exit_code, 0) << demo.err << demo.out;
  EXPECT_TRUE (demo.err.empty ()) << demo.err; // not a terminal: no progress bar
  EXPECT_EQ (filesUnder (path ("out")),
             (std::vector<std::string>{"features.json", "instances.ply", "labels.pcd",
                                       "residuals.ply", "scan.pcd", "symmetry.json",
                                       "truth/labels.pcd", "truth/symmetry.json"}));
  // Every point of the scan is labelled, in the result and in the truth.
  const std::size_t points = pcdPoints (path ("out/scan.pcd"));
  EXPECT_GE (points, kDemoPoints * 9 / 10);
  EXPECT_EQ (pcdPoints (path ("out/labels.pcd")), points);
  EXPECT_EQ (pcdPoints (path ("out/truth/labels.pcd")), points);
  // The truth is the generator's, and pcl_symmetry_evaluate out/truth out can score the run.
  pcl_symmetry::GenerateOptions options;
  options.num_points = kDemoPoints;
  const pcl_symmetry::GeneratedScene scene = pcl_symmetry::generateScene ("relief", options);
  EXPECT_EQ (points, scene.cloud->size ());
  const pcl_symmetry::DetectionOutput truth =
      pcl_symmetry::readDetectionOutput (path ("out/truth"));
  EXPECT_EQ (truth.symmetry.numInstances (), scene.truth.numInstances ());
  const pcl_symmetry::EvaluationResult scores =
      pcl_symmetry::evaluateDirectories (path ("out/truth"), path ("out"));
  EXPECT_EQ (scores.true_instances, scene.truth.numInstances ());
  // ... and the app printed the same scores.
  EXPECT_NE (demo.out.find (pcl_symmetry::toJson (scores)), std::string::npos) << demo.out;
  for (const char* expected : {"[done, ", "Points covered: ", "  growing", "instances.ply"})
    EXPECT_NE (demo.out.find (expected), std::string::npos) << expected << " in\n" << demo.out;
}

TEST_F (DetectApp, RunOnAFileKeepsItAndAgreesWithTheDemo)
{
  // The facade scene as a scan file, run from a copy whose bytes must not change. (The facade
  // rather than the relief: at this size the detector finds instances in it, so the
  // comparisons below compare labels, not only empty results.)
  pcl_symmetry::GenerateOptions options;
  options.num_points = kDemoPoints;
  const pcl_symmetry::GeneratedScene scene = pcl_symmetry::generateScene ("facade", options);
  pcl_symmetry::writeGeneratedScene (path ("scene"), scene);
  fs::create_directory (path ("input"));
  fs::copy_file (path ("scene/scan.pcd"), path ("input/scan.pcd"));
  const std::string input_bytes = readBytes (path ("input/scan.pcd"));

  const AppRun on_file =
      runDetect (arg ("input/scan.pcd") + " --output " + arg ("out_file") + " --threads 2");
  ASSERT_EQ (on_file.exit_code, 0) << on_file.err << on_file.out;
  EXPECT_TRUE (on_file.err.empty ()) << on_file.err;
  EXPECT_EQ (readBytes (path ("input/scan.pcd")), input_bytes);
  EXPECT_EQ (filesUnder (path ("input")), std::vector<std::string>{"scan.pcd"});
  EXPECT_EQ (filesUnder (path ("out_file")),
             (std::vector<std::string>{"features.json", "instances.ply", "labels.pcd",
                                       "residuals.ply", "symmetry.json"}));
  EXPECT_EQ (pcdPoints (path ("out_file/labels.pcd")), scene.cloud->size ());

  // instances.ply holds every point with the instance id of labels.pcd.
  const pcl_symmetry::DetectionOutput detected =
      pcl_symmetry::readDetectionOutput (path ("out_file"));
  ASSERT_EQ (detected.labels.size (), scene.cloud->size ());
  const pcl_symmetry::Scan instances = pcl_symmetry::readScan (path ("out_file/instances.ply"));
  ASSERT_EQ (instances.cloud->size (), scene.cloud->size ());
  const std::vector<double>* instance_ids = instances.findScalarField ("instance_id");
  const std::vector<double>* set_ids = instances.findScalarField ("set_id");
  ASSERT_NE (instance_ids, nullptr);
  ASSERT_NE (set_ids, nullptr);
  std::size_t mismatches = 0, covered = 0;
  for (std::size_t i = 0; i < detected.labels.size (); ++i) {
    const std::uint32_t label = detected.labels[i].label;
    mismatches += (*instance_ids)[i] != static_cast<double> (label) ? 1 : 0;
    covered += label != 0 ? 1 : 0;
    if (label == 0)
      mismatches += (*set_ids)[i] != 0.0 ? 1 : 0;
  }
  EXPECT_EQ (mismatches, 0u);
  EXPECT_NE (on_file.out.find ("Points covered: " + std::to_string (covered) + " of "),
             std::string::npos)
      << on_file.out;
  const pcl_symmetry::Scan residuals = pcl_symmetry::readScan (path ("out_file/residuals.ply"));
  EXPECT_EQ (residuals.cloud->size (), scene.cloud->size ());
  EXPECT_NE (residuals.findScalarField ("residual"), nullptr);

  // --demo facade: the same scene and seed, another thread count: the same bytes.
  const AppRun demo = runDetect ("--demo facade --points " + std::to_string (kDemoPoints) +
                                 " --output " + arg ("out_demo") + " --threads 1");
  ASSERT_EQ (demo.exit_code, 0) << demo.err << demo.out;
  EXPECT_EQ (readBytes (path ("out_demo/scan.pcd")), input_bytes);
  EXPECT_EQ (readBytes (path ("out_demo/truth/labels.pcd")), readBytes (path ("scene/labels.pcd")));
  EXPECT_EQ (readBytes (path ("out_demo/labels.pcd")), readBytes (path ("out_file/labels.pcd")));
  EXPECT_EQ (readBytes (path ("out_demo/instances.ply")),
             readBytes (path ("out_file/instances.ply")));
}

TEST_F (DetectApp, CtrlCStopsTheRunAndWritesNothing)
{
  // A folder with a file of the user's; a 200k-point demo takes seconds, the interrupt
  // comes after its first stage has begun.
  fs::create_directories (path ("out"));
  writeBytes (path ("out/notes.txt"), "mine\n");
  const AppRun run = pcl_symmetry::test::interruptOnceItPrints (
      {app_path, "--demo", "facade", "--output", path ("out")}, path ("capture"), "Detecting", 300);
  ASSERT_NE (run.exit_code, -1) << "killed by a signal instead of stopping: " << run.err;
  EXPECT_EQ (run.exit_code, 130) << run.err;
  const std::string& message = run.err;
  EXPECT_EQ (message.rfind ("pcl_symmetry_detect: interrupted: nothing written", 0), 0u) << message;
  EXPECT_EQ (std::count (message.begin (), message.end (), '\n'), 1) << message;
  // Nothing but the user's file: no output, no staging folder.
  EXPECT_EQ (filesUnder (path ("out")), std::vector<std::string>{"notes.txt"});
  EXPECT_EQ (pcl_symmetry::test::entriesOf (path ("out")), std::vector<std::string>{"notes.txt"});
}

int
main (int argc, char** argv)
{
  ::testing::InitGoogleTest (&argc, argv);
  if (argc > 1)
    app_path = argv[1];
  else
    std::cerr << "usage: test_detect_app PATH_OF_pcl_symmetry_detect (tests are skipped)\n";
  return RUN_ALL_TESTS ();
}
