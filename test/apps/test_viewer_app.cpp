/** \file test_viewer_app.cpp  Runs the pcl_symmetry_viewer binary (first command line
  * argument) on a result of pcl_symmetry_detect (second argument): under xvfb-run, its
  * screenshots have the requested size, show the whole scan and are written atomically; a
  * result of another cloud, a missing residuals.ply, no display and bad command lines give
  * one-line errors. The screenshot tests skip when xvfb-run is not installed. */

#include "support/app_run.h"
#include "support/temp_dir.h"

#include <gtest/gtest.h>

#include <pcl/io/pcd_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <vtkImageData.h>
#include <vtkPNGReader.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace fs = std::filesystem;
using pcl_symmetry::test::AppRun;
using pcl_symmetry::test::pcdPoints;
using pcl_symmetry::test::readBytes;
using pcl_symmetry::test::runCommand;
using pcl_symmetry::test::shellQuoted;
using pcl_symmetry::test::TempDir;

namespace {

/** Paths of pcl_symmetry_viewer and pcl_symmetry_detect, from the command line. */
std::string viewer_path;
std::string detect_path;

/** The points of the demo facade the result is computed on. */
constexpr int kDemoPoints = 60000;

/** \return true when an executable \a name is on the PATH. */
bool
onPath (const std::string& name)
{
  const char* path = std::getenv ("PATH");
  std::istringstream folders (path ? path : "");
  std::string folder;
  while (std::getline (folders, folder, ':'))
    if (!folder.empty () && ::access ((fs::path (folder) / name).c_str (), X_OK) == 0)
      return true;
  return false;
}


/** Width and height from the IHDR chunk, which must follow the PNG signature. */
bool
pngSize (const std::string& path, std::uint32_t& width, std::uint32_t& height)
{
  const std::string bytes = readBytes (path);
  const std::string signature ("\x89PNG\r\n\x1a\n", 8);
  if (bytes.size () < 33 || bytes.compare (0, 8, signature) != 0 ||
      bytes.compare (12, 4, "IHDR") != 0)
    return false;
  const auto big_endian = [&bytes] (std::size_t at) {
    std::uint32_t value = 0;
    for (std::size_t i = 0; i < 4; ++i)
      value = (value << 8) | static_cast<unsigned char> (bytes[at + i]);
    return value;
  };
  width = big_endian (16);
  height = big_endian (20);
  return true;
}

/** What a picture shows: its distinct colours, and the pixels that differ from the
  * background (the colour of pixel (0, 0)). */
struct PictureContent
{
  bool decoded = false;
  int width = 0;
  int height = 0;
  std::uint32_t background = 0;
  std::size_t distinct_colours = 0;
  std::size_t foreground_pixels = 0;
  /** Bounding box of the foreground, in pixels. */
  int min_x = 0, max_x = -1, min_y = 0, max_y = -1;
};

PictureContent
readPicture (const std::string& path)
{
  PictureContent content;
  auto reader = vtkSmartPointer<vtkPNGReader>::New ();
  if (!reader->CanReadFile (path.c_str ()))
    return content;
  reader->SetFileName (path.c_str ());
  reader->Update ();
  vtkImageData* image = reader->GetOutput ();
  const int* dimensions = image->GetDimensions ();
  const int components = image->GetNumberOfScalarComponents ();
  if (image->GetScalarType () != VTK_UNSIGNED_CHAR || components < 3)
    return content;
  content.decoded = true;
  content.width = dimensions[0];
  content.height = dimensions[1];
  const auto* pixels = static_cast<const unsigned char*> (image->GetScalarPointer ());
  const auto colour = [&] (std::size_t pixel) {
    const unsigned char* p = pixels + pixel * static_cast<std::size_t> (components);
    return (std::uint32_t (p[0]) << 16) | (std::uint32_t (p[1]) << 8) | p[2];
  };
  content.background = colour (0);
  std::set<std::uint32_t> colours;
  content.min_x = content.width;
  content.min_y = content.height;
  for (int y = 0; y < content.height; ++y)
    for (int x = 0; x < content.width; ++x) {
      const std::uint32_t c = colour (static_cast<std::size_t> (y) * content.width + x);
      colours.insert (c);
      if (c != content.background) {
        ++content.foreground_pixels;
        content.min_x = std::min (content.min_x, x);
        content.max_x = std::max (content.max_x, x);
        content.min_y = std::min (content.min_y, y);
        content.max_y = std::max (content.max_y, y);
      }
    }
  content.distinct_colours = colours.size ();
  return content;
}

/** The detection result every test shows: the demo facade's scan and pcl_symmetry_detect's
  * output for it, made once. */
class ViewerApp : public ::testing::Test
{
protected:
  static void
  SetUpTestSuite ()
  {
    if (viewer_path.empty () || !fs::exists (viewer_path) || detect_path.empty () ||
        !fs::exists (detect_path))
      return;
    shared_ = std::make_unique<TempDir> ();
    fs::create_directories (shared_->path ("capture"));
    const AppRun detect =
        runCommand (shellQuoted (detect_path) + " --demo facade --points " +
                        std::to_string (kDemoPoints) + " --threads 2 --output " +
                        shellQuoted (shared_->path ("result")),
                    shared_->path ("capture"));
    if (detect.exit_code != 0)
      std::cerr << "pcl_symmetry_detect failed:\n" << detect.err << detect.out;
  }

  static void
  TearDownTestSuite ()
  {
    shared_.reset ();
  }

  void
  SetUp () override
  {
    if (viewer_path.empty () || !fs::exists (viewer_path))
      GTEST_SKIP () << "pass the paths of pcl_symmetry_viewer and pcl_symmetry_detect";
    if (detect_path.empty () || !fs::exists (detect_path))
      GTEST_SKIP () << "pass the path of pcl_symmetry_detect as the second argument";
    ASSERT_TRUE (shared_);
    ASSERT_TRUE (fs::exists (result ("labels.pcd"))) << "pcl_symmetry_detect wrote no result";
    fs::create_directories (dir_.path ("capture"));
  }

  /** \a name in the shared result directory (the directory itself when empty). */
  static std::string
  result (const std::string& name = "")
  {
    return name.empty () ? shared_->path ("result") : shared_->path ("result/" + name);
  }

  std::string
  path (const std::string& name) const
  {
    return dir_.path (name);
  }

  /** Run the viewer with \a arguments (already quoted) without a display. */
  AppRun
  runHeadless (const std::string& arguments) const
  {
    return runCommand ("env -u DISPLAY " + shellQuoted (viewer_path) + " " + arguments,
                       dir_.path ("capture"));
  }

  /** Run the viewer with \a arguments under xvfb-run. */
  AppRun
  runOnXvfb (const std::string& arguments) const
  {
    return runCommand ("xvfb-run -a " + shellQuoted (viewer_path) + " " + arguments,
                       dir_.path ("capture"));
  }

  /** The result's scan with \a arguments, rendered to \a name in the scratch folder. */
  AppRun
  screenshot (const std::string& name, const std::string& arguments) const
  {
    return runOnXvfb (shellQuoted (result ("scan.pcd")) + " --result " + shellQuoted (result ()) +
                      " --screenshot " + shellQuoted (path (name)) + " " + arguments);
  }

  /** The contract of every failure: exit code \a code, one line on stderr starting with
    * "pcl_symmetry_viewer: error:" and containing every string of \a mentions. */
  static void
  expectError (const AppRun& run, int code, const std::vector<std::string>& mentions)
  {
    EXPECT_EQ (run.exit_code, code) << run.err;
    EXPECT_EQ (run.err.rfind ("pcl_symmetry_viewer: error: ", 0), 0u) << run.err;
    ASSERT_FALSE (run.err.empty ());
    EXPECT_EQ (run.err.back (), '\n');
    EXPECT_EQ (std::count (run.err.begin (), run.err.end (), '\n'), 1) << run.err;
    for (const std::string& mention : mentions)
      EXPECT_NE (run.err.find (mention), std::string::npos)
          << "expected \"" << mention << "\" in: " << run.err;
  }

  /** A successful screenshot: exit 0, a PNG of \a width x \a height that shows the whole
    * scan inside the picture, and nothing else left in the folder (no temporary file). */
  PictureContent
  expectPicture (const AppRun& run, const std::string& name, std::uint32_t width,
                 std::uint32_t height) const
  {
    EXPECT_EQ (run.exit_code, 0) << run.err << run.out;
    EXPECT_NE (run.out.find ("Wrote " + path (name)), std::string::npos) << run.out;
    std::uint32_t png_width = 0, png_height = 0;
    EXPECT_TRUE (pngSize (path (name), png_width, png_height)) << name << " is not a PNG";
    EXPECT_EQ (png_width, width);
    EXPECT_EQ (png_height, height);
    // The temporary file of the atomic write is a hidden file next to the picture.
    for (const auto& entry : fs::directory_iterator (dir_.path ()))
      EXPECT_NE (entry.path ().filename ().string ().rfind (".", 0), 0u)
          << "left behind: " << entry.path ();

    const PictureContent content = readPicture (path (name));
    EXPECT_TRUE (content.decoded) << name;
    // The scan covers a good part of the picture, fits in it and is not cut off at an edge.
    EXPECT_GT (content.foreground_pixels, static_cast<std::size_t> (width) * height / 20) << name;
    EXPECT_GT (content.min_x, 0) << name;
    EXPECT_LT (content.max_x, static_cast<int> (width) - 1) << name;
    EXPECT_GT (content.min_y, 0) << name;
    EXPECT_LT (content.max_y, static_cast<int> (height) - 1) << name;
    EXPECT_TRUE (content.max_x - content.min_x > static_cast<int> (width) / 2 ||
                 content.max_y - content.min_y > static_cast<int> (height) / 2)
        << name << ": the scan spans only x " << content.min_x << ".." << content.max_x
        << ", y " << content.min_y << ".." << content.max_y;
    return content;
  }

  static std::unique_ptr<TempDir> shared_;
  TempDir dir_;
};

std::unique_ptr<TempDir> ViewerApp::shared_;

} // namespace

TEST_F (ViewerApp, ScreenshotsOfEveryLayerHaveTheRequestedSizeAndShowTheScan)
{
  if (!onPath ("xvfb-run"))
    GTEST_SKIP () << "xvfb-run is not installed (apt-get install xvfb xauth)";
  const PictureContent raw =
      expectPicture (screenshot ("raw.png", "--layer raw --size 640x360"), "raw.png", 640, 360);
  // No colour in scan.pcd: the height colour map, many colours on a white background.
  EXPECT_GT (raw.distinct_colours, 50u);
  EXPECT_EQ (raw.background, 0xffffffu);

  const PictureContent instances = expectPicture (
      screenshot ("instances.png", "--layer instances --size 640x360"), "instances.png", 640, 360);
  EXPECT_GE (instances.distinct_colours, 2u);
  const PictureContent residuals = expectPicture (
      screenshot ("residuals.png", "--layer residuals --size 640x360"), "residuals.png", 640, 360);
  EXPECT_GE (residuals.distinct_colours, 2u);
  // The same points in the same place, in other colours.
  EXPECT_NE (readBytes (path ("raw.png")), readBytes (path ("instances.png")));
  EXPECT_NEAR (instances.min_x, raw.min_x, 2);
  EXPECT_NEAR (instances.max_y, raw.max_y, 2);
}

TEST_F (ViewerApp, DefaultSizeBackgroundAndCameras)
{
  if (!onPath ("xvfb-run"))
    GTEST_SKIP () << "xvfb-run is not installed (apt-get install xvfb xauth)";
  // Default size 1600x900; the default layer with --result is instances.
  const AppRun default_size = screenshot ("default.png", "--background 0,0,0 --point-size 3");
  const PictureContent dark = expectPicture (default_size, "default.png", 1600, 900);
  EXPECT_EQ (dark.background, 0x000000u);
  EXPECT_NE (default_size.out.find ("layer instances"), std::string::npos) << default_size.out;

  for (const std::string camera : {"top", "iso"}) {
    const std::string name = camera + ".png";
    expectPicture (screenshot (name, "--camera " + camera + " --size 480x320 --layer raw"), name,
                   480, 320);
  }
  EXPECT_NE (readBytes (path ("top.png")), readBytes (path ("iso.png")));
}

TEST_F (ViewerApp, ResultOfAnotherCloudIsAOneLineError)
{
  // Fewer points than the result's labels.
  pcl::PointCloud<pcl::PointXYZ> small;
  for (int i = 0; i < 1000; ++i)
    small.push_back (pcl::PointXYZ (0.01f * static_cast<float> (i), 0.0f, 1.0f));
  ASSERT_EQ (pcl::io::savePCDFileBinary (path ("small.pcd"), small), 0);
  const std::size_t labelled = pcdPoints (result ("labels.pcd"));
  const AppRun fewer = runHeadless (shellQuoted (path ("small.pcd")) + " --result " +
                                    shellQuoted (result ()) + " --screenshot " +
                                    shellQuoted (path ("out.png")));
  expectError (fewer, 1,
               {result ("labels.pcd") + ": has " + std::to_string (labelled) + " points",
                path ("small.pcd") + " has 1000 points"});
  EXPECT_FALSE (fs::exists (path ("out.png")));

  // As many points, elsewhere.
  pcl::PointCloud<pcl::PointXYZ> moved;
  ASSERT_EQ (pcl::io::loadPCDFile (result ("scan.pcd"), moved), 0);
  for (auto& p : moved)
    p.x += 5.0f;
  ASSERT_EQ (pcl::io::savePCDFileBinary (path ("moved.pcd"), moved), 0);
  const AppRun elsewhere = runHeadless (shellQuoted (path ("moved.pcd")) + " --result " +
                                        shellQuoted (result ()) + " --screenshot " +
                                        shellQuoted (path ("out.png")));
  expectError (elsewhere, 1, {result ("labels.pcd") + ": point 0 ", path ("moved.pcd")});
  EXPECT_FALSE (fs::exists (path ("out.png")));
}

TEST_F (ViewerApp, MissingResidualsInputOrDisplayIsAOneLineError)
{
  fs::create_directory (path ("no_residuals"));
  for (const char* name : {"symmetry.json", "labels.pcd"})
    fs::copy_file (result (name), path ("no_residuals") + "/" + name);
  const std::string scan = shellQuoted (result ("scan.pcd"));
  expectError (runHeadless (scan + " --result " + shellQuoted (path ("no_residuals")) +
                            " --layer residuals --screenshot " + shellQuoted (path ("out.png"))),
               1, {path ("no_residuals/residuals.ply") + ": missing"});

  const std::string missing = path ("no_such_scan.pcd");
  expectError (runHeadless (shellQuoted (missing) + " --screenshot " +
                            shellQuoted (path ("out.png"))),
               1, {missing + ": "});
  expectError (runHeadless (scan + " --result " + shellQuoted (path ("no_such_dir"))), 1,
               {path ("no_such_dir")});
  // Everything is checked, then rendering needs an X display.
  expectError (runHeadless (scan + " --result " + shellQuoted (result ()) + " --screenshot " +
                            shellQuoted (path ("out.png"))),
               1, {path ("out.png") + ": no X display", "xvfb-run"});
  EXPECT_FALSE (fs::exists (path ("out.png")));
}

TEST_F (ViewerApp, BadCommandLinesExitWith2)
{
  const std::string scan = shellQuoted (result ("scan.pcd"));
  expectError (runHeadless (""), 2, {"INPUT"});
  expectError (runHeadless (scan + " --layer instances"), 2, {"--layer instances", "--result"});
  expectError (runHeadless (scan + " --layer depth"), 2, {"--layer", "depth"});
  expectError (runHeadless (scan + " --size 800"), 2, {"--size", "WxH"});
  expectError (runHeadless (scan + " --size 8x8"), 2, {"--size"});
  expectError (runHeadless (scan + " --background 1,2"), 2, {"--background"});
  expectError (runHeadless (scan + " --background 0,0,256"), 2, {"--background"});
  expectError (runHeadless (scan + " --point-size 0"), 2, {"--point-size"});
  expectError (runHeadless (scan + " --camera side"), 2, {"--camera", "side"});
  expectError (runHeadless (scan + " --screenshot " + shellQuoted (path ("out.jpg"))), 2,
               {"--screenshot", ".png"});
  EXPECT_FALSE (fs::exists (path ("out.jpg")));
}

int
main (int argc, char** argv)
{
  ::testing::InitGoogleTest (&argc, argv);
  if (argc > 2) {
    viewer_path = argv[1];
    detect_path = argv[2];
  }
  else
    std::cerr << "usage: test_viewer_app PATH_OF_pcl_symmetry_viewer PATH_OF_pcl_symmetry_detect "
                 "(tests are skipped)\n";
  return RUN_ALL_TESTS ();
}
