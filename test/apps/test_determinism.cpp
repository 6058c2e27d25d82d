/** \file test_determinism.cpp  Issue #8: the same input, seed and parameters give the same
  * result at any thread count and from run to run. Generates small scenes with
  * pcl_symmetry_generate, runs pcl_symmetry_detect on each at --threads 1, at --threads 2 and
  * at --threads 2 again, and compares every file the runs write: symmetry.json field for
  * field once its timings (`timings_ms`, the only part docs/symmetry_json.md allows to
  * differ) are removed, the others (labels.pcd, instances.ply, residuals.ply,
  * features.json, ...) byte for byte.
  *
  *   test_determinism PATH_OF_pcl_symmetry_detect PATH_OF_pcl_symmetry_generate */

#include "support/app_run.h"
#include "support/temp_dir.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using pcl_symmetry::test::AppRun;
using pcl_symmetry::test::readBytes;
using pcl_symmetry::test::runCommand;
using pcl_symmetry::test::shellQuoted;
using pcl_symmetry::test::TempDir;

namespace {

std::string detect_path;
std::string generate_path;

/** One generated scene and the detection parameters to run on it. */
struct Case
{
  const char* name;   ///< test name suffix
  const char* kind;   ///< pcl_symmetry_generate kind
  unsigned seed;      ///< scene and detection seed
  const char* config; ///< --config contents, empty for the defaults
};

std::ostream&
operator<< (std::ostream& out, const Case& c)
{
  return out << c.name;
}

/** Small scenes (20000 points, one to three seconds a run on 2 busy cores) that still find
  * several instances, through both region growing methods. */
const Case kCases[] = {
    {"facade", "facade", 3, ""},
    {"parts", "parts", 1, ""},
    {"facade_grid_growing", "facade", 2, R"({"growing": {"method": "grid"}})"},
};

constexpr unsigned kPoints = 20000;

/** symmetry.json of \a dir without its timings. */
nlohmann::json
resultWithoutTimings (const std::string& dir)
{
  nlohmann::json result =
      nlohmann::json::parse (readBytes ((fs::path (dir) / "symmetry.json").string ()));
  result.erase ("timings_ms");
  return result;
}

/** The files of \a dir (relative paths, recursively), sorted. */
std::vector<std::string>
filesUnder (const std::string& dir)
{
  std::vector<std::string> names;
  for (const auto& entry : fs::recursive_directory_iterator (dir))
    if (entry.is_regular_file ())
      names.push_back (fs::relative (entry.path (), dir).string ());
  std::sort (names.begin (), names.end ());
  return names;
}

class Determinism : public ::testing::TestWithParam<Case>
{
protected:
  void
  SetUp () override
  {
    if (detect_path.empty () || generate_path.empty () || !fs::exists (detect_path) ||
        !fs::exists (generate_path))
      GTEST_SKIP () << "pass the paths of pcl_symmetry_detect and pcl_symmetry_generate";
    fs::create_directories (dir_.path ("capture"));
  }

  /** Run \a app with \a arguments (quoted); fails the test on a non-zero exit. */
  void
  run (const std::string& app, const std::string& arguments) const
  {
    const AppRun result = runCommand (shellQuoted (app) + " " + arguments, dir_.path ("capture"));
    ASSERT_EQ (result.exit_code, 0) << arguments << "\n" << result.err;
  }

  /** Detection on the scene into \a output with \a threads worker threads. */
  void
  detect (const std::string& output, int threads) const
  {
    const Case& c = GetParam ();
    std::string arguments = shellQuoted (dir_.path ("scene/scan.pcd")) + " --output " +
                            shellQuoted (dir_.path (output)) + " --seed " +
                            std::to_string (c.seed) + " --threads " + std::to_string (threads);
    if (*c.config)
      arguments += " --config " + shellQuoted (dir_.path ("config.json"));
    run (detect_path, arguments);
  }

  TempDir dir_;
};

} // namespace

TEST_P (Determinism, SameResultAtAnyThreadCountAndFromRunToRun)
{
  const Case& c = GetParam ();
  ASSERT_NO_FATAL_FAILURE (run (generate_path, std::string (c.kind) + " --output " +
                                                   shellQuoted (dir_.path ("scene")) +
                                                   " --points " + std::to_string (kPoints) +
                                                   " --seed " + std::to_string (c.seed)));
  if (*c.config) {
    std::ofstream config (dir_.path ("config.json"));
    config << c.config;
  }
  ASSERT_NO_FATAL_FAILURE (detect ("threads1", 1));
  ASSERT_NO_FATAL_FAILURE (detect ("threads2", 2));
  ASSERT_NO_FATAL_FAILURE (detect ("threads2_again", 2));

  const nlohmann::json reference = resultWithoutTimings (dir_.path ("threads1"));
  // A run that finds nothing would compare equal trivially.
  ASSERT_FALSE (reference.at ("instance_sets").empty ()) << c.name << ": nothing detected";
  const std::vector<std::string> names = filesUnder (dir_.path ("threads1"));
  for (const char* name : {"symmetry.json", "labels.pcd", "instances.ply", "residuals.ply"})
    EXPECT_NE (std::find (names.begin (), names.end (), name), names.end ()) << name;
  for (const char* other : {"threads2", "threads2_again"}) {
    SCOPED_TRACE (std::string ("threads1 vs ") + other);
    ASSERT_EQ (filesUnder (dir_.path (other)), names);
    const nlohmann::json result = resultWithoutTimings (dir_.path (other));
    EXPECT_TRUE (result == reference) << "symmetry.json differs beyond timings_ms:\n"
                                      << reference.dump (1) << "\n---\n" << result.dump (1);
    for (const std::string& name : names) {
      if (name == "symmetry.json")
        continue;
      const std::string expected = readBytes ((fs::path (dir_.path ("threads1")) / name).string ());
      EXPECT_FALSE (expected.empty ()) << name;
      EXPECT_TRUE (readBytes ((fs::path (dir_.path (other)) / name).string ()) == expected)
          << name << " differs";
    }
  }
}

INSTANTIATE_TEST_SUITE_P (Scenes, Determinism, ::testing::ValuesIn (kCases),
                          [] (const ::testing::TestParamInfo<Case>& info) {
                            return std::string (info.param.name);
                          });

int
main (int argc, char** argv)
{
  ::testing::InitGoogleTest (&argc, argv);
  if (argc > 2) {
    detect_path = argv[1];
    generate_path = argv[2];
  }
  else
    std::cerr << "usage: test_determinism PATH_OF_pcl_symmetry_detect "
                 "PATH_OF_pcl_symmetry_generate (tests are skipped)\n";
  return RUN_ALL_TESTS ();
}
