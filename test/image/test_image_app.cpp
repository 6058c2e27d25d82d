/** pcl_symmetry_image as a user runs it (issue #9): the built-in circuit diagram with its
  * score against the truth, the outputs' formats, its written input.png read back as INPUT,
  * and clear errors on bad inputs (test_image_io covers the JPEG and PNG variants). The app's
  * path is the first command line argument. */

#include "support/app_run.h"
#include "support/temp_dir.h"

#include <pcl_symmetry/image/image_io.h>
#include <pcl_symmetry/io/symmetry_json.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <set>

namespace fs = std::filesystem;
using namespace pcl_symmetry;

namespace {

std::string app_path;

test::AppRun
runImage (const test::TempDir& dir, const std::string& arguments)
{
  return test::runCommand (test::shellQuoted (app_path) + " " + arguments, dir.path ());
}

/** The number after \a label in \a text ("recall 0.967" -> 0.967), -1 when absent. */
double
numberAfter (const std::string& text, const std::string& label)
{
  std::smatch match;
  if (!std::regex_search (text, match, std::regex (label + " ([0-9.]+)")))
    return -1.0;
  return std::stod (match[1]);
}

} // namespace

TEST (ImageApp, DemoCircuitIsFoundAndTheOutputsAgree)
{
  test::TempDir dir;
  const std::string out = dir.path ("out");
  const test::AppRun run = runImage (dir, "--demo circuit --output " + test::shellQuoted (out));
  ASSERT_EQ (run.exit_code, 0) << run.out << run.err;
  std::cout << run.out;
  EXPECT_EQ (run.err, "");
  EXPECT_GE (numberAfter (run.out, "Against the truth: recall"), 0.9) << run.out;
  EXPECT_GE (numberAfter (run.out, "precision"), 0.9) << run.out;

  const RgbImage input = readImage (out + "/input.png");
  const Grey16Image labels = readGrey16Png (out + "/labels.png");
  ASSERT_EQ (labels.width, input.width);
  ASSERT_EQ (labels.height, input.height);
  const SymmetrySet symmetry = readSymmetryFile (out + "/symmetry.json");
  EXPECT_EQ (symmetry.num_input_points, input.size ());
  ASSERT_GE (symmetry.instance_sets.size (), 3u);
  // labels.png holds exactly the instances of symmetry.json, with their point counts.
  std::map<std::uint32_t, std::size_t> counts;
  for (const std::uint16_t label : labels.pixels)
    if (label != 0)
      ++counts[label];
  std::size_t instances = 0;
  for (const InstanceSet& set : symmetry.instance_sets)
    for (const Instance& instance : set.instances) {
      ++instances;
      EXPECT_EQ (counts[static_cast<std::uint32_t> (instance.id)], instance.num_points);
      EXPECT_TRUE (isSimilarityTransform (instance.transform));
    }
  EXPECT_EQ (counts.size (), instances);
  // The pictures have the input's size; instances.png shows instance colours.
  for (const char* name : {"instances.png", "overlay.png"}) {
    const RgbImage picture = readImage (out + "/" + name);
    EXPECT_EQ (picture.width, input.width) << name;
    EXPECT_EQ (picture.height, input.height) << name;
  }
  const RgbImage instances_png = readImage (out + "/instances.png");
  std::size_t coloured = 0;
  for (const pcl::RGB& c : instances_png)
    coloured += !(c.r == c.g && c.g == c.b);
  EXPECT_EQ (coloured, labels.pixels.size () -
                           static_cast<std::size_t> (std::count (labels.pixels.begin (),
                                                                 labels.pixels.end (), 0)));

  // The written input image, given as INPUT, gives the same labels.
  const test::AppRun again = runImage (dir, test::shellQuoted (out + "/input.png") +
                                                " --output " + test::shellQuoted (dir.path ("again")));
  ASSERT_EQ (again.exit_code, 0) << again.out << again.err;
  EXPECT_EQ (readGrey16Png (dir.path ("again/labels.png")).pixels, labels.pixels);
}

TEST (ImageApp, BadInputsGiveOneLineNamingTheFile)
{
  test::TempDir dir;
  {
    std::ofstream text (dir.path ("text.png"));
    text << "not a png\n";
    std::ofstream empty (dir.path ("empty.png"));
  }
  fs::create_directories (dir.path ("folder.png"));
  // A truncated PNG: the first half of a real one.
  ASSERT_EQ (runImage (dir, "--demo circuit --output " + test::shellQuoted (dir.path ("demo"))).exit_code, 0);
  const std::string png = test::readBytes (dir.path ("demo/input.png"));
  {
    std::ofstream cut (dir.path ("cut.png"), std::ios::binary);
    cut << png.substr (0, png.size () / 2);
  }
  const auto expectError = [&] (const std::string& arguments, int code, const std::string& text) {
    const test::AppRun run = runImage (dir, arguments);
    EXPECT_EQ (run.exit_code, code) << arguments << "\n" << run.out << run.err;
    EXPECT_NE (run.err.find (text), std::string::npos) << arguments << ": " << run.err;
    EXPECT_EQ (std::count (run.err.begin (), run.err.end (), '\n'), 1) << run.err;
  };
  const std::string out = " --output " + test::shellQuoted (dir.path ("out"));
  for (const char* name : {"text.png", "empty.png", "folder.png", "cut.png", "missing.png"})
    expectError (test::shellQuoted (dir.path (name)) + out, 1, name);
  expectError (out, 2, "INPUT is required");
  expectError (test::shellQuoted (dir.path ("cut.png")) + " --rings 0", 2, "rings");
  const std::string overlay = test::readBytes (dir.path ("demo/overlay.png"));
  expectError (test::shellQuoted (dir.path ("demo/overlay.png")) + " --output " +
                   test::shellQuoted (dir.path ("demo")),
               1, "would overwrite the input");
  EXPECT_FALSE (fs::exists (dir.path ("out")));
  EXPECT_EQ (test::readBytes (dir.path ("demo/overlay.png")), overlay) << "the input is unchanged";
}

TEST (ImageApp, CtrlCStopsTheRunAndWritesNothing)
{
  // 300 RANSAC iterations take seconds: the interrupt comes during the matching.
  test::TempDir dir;
  fs::create_directories (dir.path ("out"));
  std::ofstream (dir.path ("out/notes.txt")) << "mine\n";
  const test::AppRun run = test::interruptOnceItPrints (
      {app_path, "--demo", "circuit", "--iterations", "300", "--output", dir.path ("out"),
       "--threads", "2"},
      dir.path (), "Image:", 500);
  ASSERT_EQ (run.exit_code, 130) << "not stopped by Ctrl-C: " << run.out << run.err;
  EXPECT_EQ (run.err.rfind ("pcl_symmetry_image: interrupted: nothing written", 0), 0u) << run.err;
  EXPECT_EQ (std::count (run.err.begin (), run.err.end (), '\n'), 1) << run.err;
  EXPECT_EQ (test::entriesOf (dir.path ("out")), std::vector<std::string>{"notes.txt"});
}

int
main (int argc, char** argv)
{
  ::testing::InitGoogleTest (&argc, argv);
  if (argc < 2) {
    std::cerr << "usage: test_image_app PATH_TO_pcl_symmetry_image\n";
    return 2;
  }
  app_path = argv[1];
  return RUN_ALL_TESTS ();
}
