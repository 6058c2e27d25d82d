/** \file test_viewer_app.cpp  Runs the pcl_symmetry_viewer binary (first command line
  * argument) on a result of pcl_symmetry_detect (second argument), under xvfb-run: its
  * screenshots have the requested size, show the whole scan and are written atomically; the
  * overlays, the residual colour bar and a reconstructed cloud beside the scan are drawn;
  * shift + clicks sent through the window's interactor (--script pick-point) report the true
  * instance of the point; a paint stroke on one instance colours exactly the same region of
  * every instance of its set and undo takes it back; on the shared real scans (when present)
  * the instance colours cover the share of points the symmetry file covers. A result of
  * another cloud, a missing residuals.ply, no display and bad command lines give one-line
  * errors. The screenshot tests skip when xvfb-run is not installed. */

#include "support/app_run.h"
#include "support/temp_dir.h"

#include <pcl_symmetry/evaluation/labelled_truth.h>
#include <pcl_symmetry/io/detection_output.h>
#include <pcl_symmetry/io/scan_io.h>
#include <pcl_symmetry/io/symmetry_json.h>

#include <gtest/gtest.h>

#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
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
#include <map>
#include <memory>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace fs = std::filesystem;
using pcl_symmetry::test::AppRun;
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
  /** Pixels of a saturated colour (chroma max - min of r g b > 40): instance colours have
    * at least 70; the grey of uncovered points, the background and the blends of the two at
    * the points' multisampled edges have none. */
  std::size_t coloured_pixels = 0;
  /** Pixels of each colour. */
  std::map<std::uint32_t, std::size_t> histogram;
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
      ++content.histogram[c];
      if (c != content.background) {
        ++content.foreground_pixels;
        const int r = (c >> 16) & 0xff, g = (c >> 8) & 0xff, b = c & 0xff;
        content.coloured_pixels += std::max ({r, g, b}) - std::min ({r, g, b}) > 40;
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

  /** The result's scan with the symmetry file \a symmetry (a path) and the commands \a script,
    * run off-screen under xvfb-run at 960x540. */
  AppRun
  runScript (const std::string& symmetry, const std::string& script,
             const std::string& arguments = "") const
  {
    std::ofstream (path ("script.txt")) << script;
    return runOnXvfb (shellQuoted (result ("scan.pcd")) + " --symmetry " + shellQuoted (symmetry) +
                      " --size 960x540 --script " + shellQuoted (path ("script.txt")) + " " +
                      arguments);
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


/** The labels of a labels.pcd (one per point). */
std::vector<std::uint32_t>
readLabels (const std::string& path)
{
  pcl::PointCloud<pcl::PointXYZL> cloud;
  std::vector<std::uint32_t> labels;
  if (pcl::io::loadPCDFile (path, cloud) != 0)
    return labels;
  for (const auto& p : cloud)
    labels.push_back (p.label);
  return labels;
}

/** For each instance id of a labels.pcd, the point nearest the instance's centroid (a point
  * inside the instance, away from its border). */
std::map<std::uint32_t, int>
centralPoints (const std::string& labels_path)
{
  pcl::PointCloud<pcl::PointXYZL> cloud;
  std::map<std::uint32_t, int> central;
  if (pcl::io::loadPCDFile (labels_path, cloud) != 0)
    return central;
  std::map<std::uint32_t, std::pair<Eigen::Vector3d, int>> sums;
  for (const auto& p : cloud)
    if (p.label != 0) {
      auto& sum = sums.try_emplace (p.label, Eigen::Vector3d::Zero (), 0).first->second;
      sum.first += p.getVector3fMap ().cast<double> ();
      ++sum.second;
    }
  std::map<std::uint32_t, double> best;
  for (std::size_t i = 0; i < cloud.size (); ++i) {
    const auto& p = cloud[i];
    if (p.label == 0)
      continue;
    const auto& sum = sums[p.label];
    const double d = (p.getVector3fMap ().cast<double> () - sum.first / sum.second).norm ();
    if (!best.count (p.label) || d < best[p.label]) {
      best[p.label] = d;
      central[p.label] = static_cast<int> (i);
    }
  }
  return central;
}

/** What the viewer printed for one pick command: the picked point and its instance id (0
  * when in no instance). */
struct PickLine
{
  long point = -1;
  long instance_id = 0;
};

std::vector<PickLine>
parsePicks (const std::string& out)
{
  std::vector<PickLine> picks;
  std::istringstream lines (out);
  std::string line;
  const std::regex point_line ("^point ([0-9]+) at .*");
  const std::regex instance_line ("^set [0-9]+.*, instance [0-9]+ of [0-9]+ \\(id ([0-9]+).*");
  std::smatch match;
  while (std::getline (lines, line)) {
    if (line.rfind ("> pick", 0) == 0)
      picks.emplace_back ();
    else if (!picks.empty () && std::regex_match (line, match, point_line))
      picks.back ().point = std::stol (match[1]);
    else if (!picks.empty () && std::regex_match (line, match, instance_line))
      picks.back ().instance_id = std::stol (match[1]);
  }
  return picks;
}

/** The share of the points of a labels.pcd that carry an instance label. */
double
coveredShare (const std::string& labels_path)
{
  const auto labels = readLabels (labels_path);
  const auto covered = std::count_if (labels.begin (), labels.end (),
                                      [] (std::uint32_t l) { return l != 0; });
  return labels.empty () ? 0.0 : static_cast<double> (covered) / labels.size ();
}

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
  const AppRun fewer = runHeadless (shellQuoted (path ("small.pcd")) + " --result " +
                                    shellQuoted (result ()) + " --screenshot " +
                                    shellQuoted (path ("out.png")));
  expectError (fewer, 1,
               {result ("symmetry.json") + ": num_input_points is ",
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
               1, {path ("no_residuals/residuals.ply") + " is missing"});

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
  expectError (runHeadless (scan + " --layer instances"), 2, {"--layer instances", "--symmetry"});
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

TEST_F (ViewerApp, PickingAKnownPointReportsItsTrueInstance)
{
  if (!onPath ("xvfb-run"))
    GTEST_SKIP () << "xvfb-run is not installed (apt-get install xvfb xauth)";
  // The ground truth of the demo: every window and shop window is a known instance.
  const auto central = centralPoints (result ("truth/labels.pcd"));
  const auto truth = readLabels (result ("truth/labels.pcd"));
  ASSERT_GE (central.size (), 10u);
  std::string script;
  for (const auto& [id, point] : central)
    script += "pick-point " + std::to_string (point) + "\n";
  const AppRun run = runScript (result ("truth/symmetry.json"), script);
  ASSERT_EQ (run.exit_code, 0) << run.err << run.out;
  const auto picks = parsePicks (run.out);
  ASSERT_EQ (picks.size (), central.size ()) << run.out;
  std::size_t i = 0;
  for (const auto& [id, point] : central) {
    const PickLine& pick = picks[i++];
    ASSERT_GE (pick.point, 0) << run.out;
    // The pixel of the point picks it (or a neighbour drawn on the same pixel), and the
    // report names the instance the truth gives that point.
    EXPECT_EQ (truth[static_cast<std::size_t> (pick.point)], id)
        << "picked point " << pick.point << " for point " << point;
    EXPECT_EQ (pick.instance_id, static_cast<long> (id)) << "point " << point << ":\n" << run.out;
  }
  EXPECT_NE (run.out.find ("to the urshape (file coordinates):"), std::string::npos);

  // A click beside the scan picks nothing: a one-line error naming the script line.
  const AppRun beside = runScript (result ("truth/symmetry.json"), "layer raw\npick 1 1\n");
  expectError (beside, 1, {path ("script.txt") + ": line 2: pick: no point under pixel (1, 1)"});
}

TEST_F (ViewerApp, PaintStrokeOnOneInstanceColoursTheSameRegionOfEveryInstance)
{
  if (!onPath ("xvfb-run"))
    GTEST_SKIP () << "xvfb-run is not installed (apt-get install xvfb xauth)";
  const pcl_symmetry::SymmetrySet truth =
      pcl_symmetry::readSymmetryFile (result ("truth/symmetry.json"));
  const auto central = centralPoints (result ("truth/labels.pcd"));
  const auto labels = readLabels (result ("truth/labels.pcd"));
  pcl::PointCloud<pcl::PointXYZ> scan;
  ASSERT_EQ (pcl::io::loadPCDFile (result ("scan.pcd"), scan), 0);
  ASSERT_FALSE (truth.instance_sets.empty ());
  const auto& set = truth.instance_sets[0];
  ASSERT_GE (set.instances.size (), 4u);
  const auto& source = set.instances[1];
  const int stroke_point = central.at (static_cast<std::uint32_t> (source.id));
  constexpr double kBrush = 0.25;

  const AppRun run =
      runScript (result ("truth/symmetry.json"),
                 "brush 0.25\ncolour 255,0,255\npaint-point " + std::to_string (stroke_point) +
                     "\nsave " + path ("painted.pcd") + "\nundo\nsave " + path ("undone.ply") +
                     "\n");
  ASSERT_EQ (run.exit_code, 0) << run.err << run.out;
  pcl::PointCloud<pcl::PointXYZRGB> painted;
  ASSERT_EQ (pcl::io::loadPCDFile (path ("painted.pcd"), painted), 0);
  ASSERT_EQ (painted.size (), scan.size ()); // every input point is kept

  // The stroke was given on instance `source` around the point the viewer picked at the
  // stroke point's pixel; in the urshape that is c = f_source^-1 (p). Every instance j of the
  // set is painted exactly where its points lie within the brush of f_j (c).
  const auto picked = std::regex_search (run.out, std::regex ("at point ([0-9]+)\\)"));
  ASSERT_TRUE (picked) << run.out;
  std::smatch match;
  std::regex_search (run.out, match, std::regex ("at point ([0-9]+)\\)"));
  const std::size_t centre_point = std::stoul (match[1]);
  const Eigen::Vector4d centre = source.transform.inverse () *
                                 scan[centre_point].getVector4fMap ().cast<double> ();
  std::size_t painted_instances = 0, painted_points = 0;
  for (const auto& instance : set.instances) {
    const Eigen::Vector4d there = instance.transform * centre;
    std::size_t expected = 0, found = 0;
    for (std::size_t i = 0; i < scan.size (); ++i) {
      if (labels[i] != static_cast<std::uint32_t> (instance.id))
        continue;
      const bool inside =
          (scan[i].getVector3fMap ().cast<double> () - there.head<3> ()).norm () <= kBrush;
      const bool magenta = painted[i].r == 255 && painted[i].g == 0 && painted[i].b == 255;
      expected += inside;
      found += magenta;
      EXPECT_EQ (inside, magenta) << "instance " << instance.id << ", point " << i;
    }
    EXPECT_EQ (found, expected) << "instance " << instance.id;
    painted_instances += found > 0;
    painted_points += found;
  }
  // The tree hides parts of some windows; the others all got the stroke.
  EXPECT_GE (painted_instances, set.instances.size () - 2);
  EXPECT_GT (painted_points, 10 * set.instances.size ());
  // Nothing outside the set is painted.
  std::set<std::uint32_t> ids;
  for (const auto& instance : set.instances)
    ids.insert (static_cast<std::uint32_t> (instance.id));
  for (std::size_t i = 0; i < painted.size (); ++i) {
    if (painted[i].r == 255 && painted[i].g == 0 && painted[i].b == 255) {
      EXPECT_TRUE (ids.count (labels[i])) << "point " << i << " painted outside the set";
    }
  }

  // Undo takes the stroke back: the PLY saved after it has no paint left.
  pcl::PointCloud<pcl::PointXYZRGB> undone;
  ASSERT_EQ (pcl::io::loadPLYFile (path ("undone.ply"), undone), 0);
  ASSERT_EQ (undone.size (), scan.size ());
  for (const auto& p : undone)
    ASSERT_FALSE (p.r == 255 && p.g == 0 && p.b == 255);
  EXPECT_NE (run.out.find ("Undone: " + std::to_string (painted_points) + " points back"),
             std::string::npos)
      << run.out;
}

TEST_F (ViewerApp, OverlaysColourBarAndReconstructedCloudAreDrawn)
{
  if (!onPath ("xvfb-run"))
    GTEST_SKIP () << "xvfb-run is not installed (apt-get install xvfb xauth)";
  ASSERT_TRUE (fs::exists (result ("features.json")));
  const PictureContent raw =
      expectPicture (screenshot ("raw.png", "--layer raw --size 640x360"), "raw.png", 640, 360);
  const PictureContent overlays = expectPicture (
      screenshot ("overlays.png",
                  "--layer raw --size 640x360 --overlay keypoints --overlay graph --overlay matches"),
      "overlays.png", 640, 360);
  // The graph's edges are grey-blue (110, 110, 130), the circles of unmatched keypoints
  // near-black (20, 20, 20): neither colour is in the height colour map.
  EXPECT_EQ (raw.histogram.count (0x6e6e82u), 0u);
  EXPECT_GT (overlays.histogram.count (0x6e6e82u) ? overlays.histogram.at (0x6e6e82u) : 0u, 200u);
  EXPECT_GT (overlays.histogram.count (0x141414u) ? overlays.histogram.at (0x141414u) : 0u, 50u);

  // The residual layer has its colour bar at the right: many colours of the map there.
  const auto band_colours = [] (const std::string& png) {
    auto reader = vtkSmartPointer<vtkPNGReader>::New ();
    reader->SetFileName (png.c_str ());
    reader->Update ();
    vtkImageData* image = reader->GetOutput ();
    const int* size = image->GetDimensions ();
    const int components = image->GetNumberOfScalarComponents ();
    const auto* pixels = static_cast<const unsigned char*> (image->GetScalarPointer ());
    std::set<std::uint32_t> colours;
    for (int y = 0; y < size[1]; ++y)
      for (int x = size[0] * 90 / 100; x < size[0] * 99 / 100; ++x) {
        const unsigned char* p = pixels + (static_cast<std::size_t> (y) * size[0] + x) * components;
        colours.insert ((std::uint32_t (p[0]) << 16) | (std::uint32_t (p[1]) << 8) | p[2]);
      }
    return colours.size ();
  };
  expectPicture (screenshot ("residuals.png", "--layer residuals --size 640x360"),
                 "residuals.png", 640, 360);
  EXPECT_GT (band_colours (path ("residuals.png")), 40u);
  EXPECT_GT (band_colours (path ("residuals.png")), 4 * band_colours (path ("raw.png")));

  // A reconstructed cloud beside the scan (here the scan itself): the picture holds two
  // facades side by side, so what is drawn is about twice as wide for its height.
  const PictureContent beside = expectPicture (
      screenshot ("beside.png", "--layer raw --size 640x360 --reconstructed " +
                                    shellQuoted (result ("scan.pcd"))),
      "beside.png", 640, 360);
  const double raw_aspect = double (raw.max_x - raw.min_x) / (raw.max_y - raw.min_y);
  const double beside_aspect = double (beside.max_x - beside.min_x) / (beside.max_y - beside.min_y);
  EXPECT_GT (beside_aspect, 1.7 * raw_aspect);
}

/** The app on each shared real scan (skipped when ../shared/data is absent): with its
  * detection result, and for the labelled facades with their labelled ground truth, the
  * screenshot has the requested size, is not blank, and its instance-coloured pixels match the
  * share of points the symmetry file covers. */
TEST_F (ViewerApp, RealScansWithTheirDetectionAndLabelledTruth)
{
  if (!onPath ("xvfb-run"))
    GTEST_SKIP () << "xvfb-run is not installed (apt-get install xvfb xauth)";
  const fs::path data = fs::path (PCL_SYMMETRY_SHARED_DATA_DIR) / "facades";
  std::size_t scans = 0;
  for (const char* name :
       {"building_1_facade_1_labelled.xyz", "building_2_facade_1_labelled.xyz", "cgal_building.ply"}) {
    const fs::path scan = data / name;
    if (!fs::exists (scan))
      continue;
    ++scans;
    const std::string stem = scan.stem ().string ();
    std::vector<std::string> symmetry_dirs;
    const AppRun detect = runCommand (shellQuoted (detect_path) + " " + shellQuoted (scan) +
                                          " --threads 2 --output " + shellQuoted (path (stem)),
                                      dir_.path ("capture"));
    ASSERT_EQ (detect.exit_code, 0) << detect.err;
    symmetry_dirs.push_back (path (stem));
    if (std::string (name).find ("labelled") != std::string::npos) {
      // NUIST columns: x y z intensity class instance; classes 1 window, 2 door.
      const pcl_symmetry::Scan labelled = pcl_symmetry::readScan (scan.string ());
      const auto truth = pcl_symmetry::truthFromLabels (labelled, "column_4", "column_5",
                                                        {{1, "window"}, {2, "door"}});
      pcl_symmetry::writeDetectionOutput (path (stem + "_truth"), labelled, truth);
      symmetry_dirs.push_back (path (stem + "_truth"));
    }
    for (const std::string& dir : symmetry_dirs) {
      const std::string png = fs::path (dir).filename ().string () + ".png";
      const AppRun run = runOnXvfb (shellQuoted (scan) + " --symmetry " +
                                    shellQuoted (dir + "/symmetry.json") +
                                    " --layer instances --size 800x450 --screenshot " +
                                    shellQuoted (path (png)));
      const PictureContent picture = expectPicture (run, png, 800, 450);
      const double covered = coveredShare (dir + "/labels.pcd");
      const double coloured =
          static_cast<double> (picture.coloured_pixels) / std::max<std::size_t> (picture.foreground_pixels, 1);
      EXPECT_NEAR (coloured, covered, 0.05 + 0.25 * covered)
          << png << ": " << covered << " of the points are in instances";
      if (dir.find ("_truth") != std::string::npos) {
        EXPECT_GT (coloured, 0.02) << png;
      }
      std::cout << png << ": instance pixels " << coloured << ", covered points " << covered
                << "\n";
    }
  }
  if (scans == 0)
    GTEST_SKIP () << "no shared real scans in " << data;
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
