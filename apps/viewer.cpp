/** \file viewer.cpp  pcl_symmetry_viewer: look at a scan and its symmetry, check it, paint on it.
  *
  *   pcl_symmetry_viewer INPUT [--symmetry symmetry.json | --result DIR]
  *                       [--reconstructed FILE] [--layer raw|instances|residuals|paint]
  *                       [--overlay keypoints|graph|matches ...] [--script FILE]
  *                       [--screenshot FILE.png] [--size WxH] [--point-size N]
  *                       [--background R,G,B] [--camera front|top|iso] [--paint-output FILE]
  *
  * Shows INPUT (anything readScan reads) in a PCLVisualizer window. Colour layers (keys 1-4):
  * raw (the scan's colours, else a height colour map), instances (a colour per instance of the
  * symmetry file), residuals (residuals.ply beside it, with a colour bar) and paint. Overlays
  * (keys k, n, m) from features.json beside the symmetry file: keypoints as circles of their
  * scale, the feature graph, the matched subgraphs; b shows a reconstructed cloud
  * (pcl_symmetry_reconstruct's output) over or beside the scan. Shift + click picks a point
  * (its set, instance, transform to the urshape and residual, and its set highlighted); in
  * paint mode (d) it paints a brush stroke on an instance that appears on every instance of
  * the set at once (SymmetryEditor), z undoes, a saves the painted cloud. h prints the help.
  * Nothing is recomputed: everything shown comes from pcl_symmetry_detect's files.
  *
  * --script runs the commands of a file (viewer/script.h) as a user would with keys and
  * clicks, and --screenshot renders a PNG; both work off-screen and exit. Rendering needs an X
  * display all the same: on a machine without one, run under xvfb-run. */

#include "common/app_main.h"
#include "viewer/scene.h"
#include "viewer/script.h"
#include "viewer/session.h"
#include "viewer/window_input.h"

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/io/atomic_file.h>

#include <pcl/visualization/pcl_visualizer.h>

#include <vtkRenderWindow.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace pcl_symmetry::viewer;

namespace {

const char* const kAppName = "pcl_symmetry_viewer";

/** Parses "WxH" (16..16384 each). */
bool
parseSize (const std::string& text, int& width, int& height)
{
  char x = 0;
  char rest = 0;
  if (std::sscanf (text.c_str (), "%d%c%d%c", &width, &x, &height, &rest) != 3 ||
      (x != 'x' && x != 'X'))
    return false;
  return width >= 16 && width <= 16384 && height >= 16 && height <= 16384;
}

/** Parses "R,G,B", each 0..255. */
bool
parseColour (const std::string& text, std::array<int, 3>& rgb)
{
  char rest = 0;
  if (std::sscanf (text.c_str (), "%d,%d,%d%c", &rgb[0], &rgb[1], &rgb[2], &rest) != 3)
    return false;
  return std::all_of (rgb.begin (), rgb.end (), [] (int c) { return c >= 0 && c <= 255; });
}

std::string
lowerCase (std::string text)
{
  for (char& c : text)
    c = static_cast<char> (std::tolower (static_cast<unsigned char> (c)));
  return text;
}

/** \throws pcl_symmetry::OutputError when there is no X display to render with. */
void
requireDisplay (const std::string& what)
{
  const char* display = std::getenv ("DISPLAY");
  if (!display || !*display)
    throw pcl_symmetry::OutputError (
        what + ": no X display to render with (DISPLAY is not set); run under xvfb-run");
}

std::string
readScriptFile (const std::string& path)
{
  std::error_code error;
  if (fs::is_directory (path, error))
    throw pcl_symmetry::InputError (path + ": is a directory, expected a viewer script");
  std::ifstream file (path, std::ios::binary);
  if (!file)
    throw pcl_symmetry::InputError (path + ": cannot open the viewer script");
  std::ostringstream text;
  text << file.rdbuf ();
  return text.str ();
}

void
writeScreenshot (Session& session, const std::string& path, const ViewOptions& options,
                 const Scene& scene, pcl_symmetry::apps::StageTimer& timer)
{
  session.screenshot (path);
  std::cout << "Wrote " << path << " (" << options.width << "x" << options.height << ", layer "
            << layerName (session.shownLayer ()) << ", camera " << options.camera << ") ";
  timer.done (scene.points->size ());
}

void
runInteractive (const ViewerInput& input, Scene& scene, const ViewOptions& options)
{
  requireDisplay ("the viewer window");
  pcl::visualization::PCLVisualizer viewer (kAppName);
  viewer.setSize (options.width, options.height);
  Session session (viewer, input, scene, options);
  connectWindowInput (viewer, session, scene);
  std::cout << "Showing layer " << layerName (session.shownLayer ())
            << "; press h for help, shift + click to pick, d to paint, q to quit" << std::endl;
  viewer.spin ();
}

} // namespace

int
main (int argc, char** argv)
{
  CLI::App cli{"Show a scan and its symmetry in 3D (PCLVisualizer): colour layers raw, "
               "instances, residuals and paint; keypoints, the feature graph and the matched "
               "subgraphs; a reconstructed cloud. Pick points, paint on every instance of a set "
               "at once, save the painted cloud. Or render a PNG, or run a script of key and "
               "click commands, without a window.",
               kAppName};
  std::string input;
  std::string symmetry_path;
  std::string result_dir;
  std::string reconstructed_path;
  std::string layer_name;
  std::vector<std::string> overlays;
  std::string script_path;
  std::string screenshot;
  std::string size_text = "1600x900";
  std::string background_text = "255,255,255";
  ViewOptions options;

  const CLI::Validator size_check (
      [] (std::string& text) {
        int w = 0, h = 0;
        return parseSize (text, w, h) ? std::string ()
                                      : "expected WxH, W and H in 16..16384, got " + text;
      },
      "WxH");
  const CLI::Validator colour_check (
      [] (std::string& text) {
        std::array<int, 3> rgb{};
        return parseColour (text, rgb) ? std::string ()
                                       : "expected R,G,B, each in 0..255, got " + text;
      },
      "R,G,B");
  const CLI::Validator png_check (
      [] (std::string& text) {
        const std::string extension = lowerCase (fs::path (text).extension ().string ());
        return extension == ".png" ? std::string () : "expected a .png file name, got " + text;
      },
      "FILE.png");
  const CLI::Validator painted_check (
      [] (std::string& text) {
        const std::string extension = lowerCase (fs::path (text).extension ().string ());
        return extension == ".pcd" || extension == ".ply"
                   ? std::string ()
                   : "expected a .pcd or .ply file name, got " + text;
      },
      "FILE.pcd|FILE.ply");

  cli.add_option ("INPUT", input,
                  "Scan or mesh to show: .pcd, .ply, .xyz/.txt/.asc/.pts, .obj, .off, .stl")
      ->required ();
  auto* symmetry_option = cli.add_option (
      "--symmetry", symmetry_path,
      "The symmetry.json of INPUT (labels.pcd, residuals.ply and features.json beside it, as "
      "pcl_symmetry_detect writes them, give the residual layer and the overlays)");
  cli.add_option ("-r,--result", result_dir,
                  "Detection output directory of INPUT: the same as --symmetry DIR/symmetry.json")
      ->excludes (symmetry_option);
  cli.add_option ("--reconstructed", reconstructed_path,
                  "A reconstructed cloud of INPUT (pcl_symmetry_reconstruct's output) to show "
                  "over or beside the scan (key b)");
  cli.add_option ("-l,--layer", layer_name,
                  "Colour layer shown first: raw, instances, residuals, paint (default: "
                  "instances with a symmetry file, else raw)")
      ->check (CLI::IsMember ({"raw", "instances", "residuals", "paint"}));
  cli.add_option ("--overlay", overlays,
                  "Overlays shown from the start: keypoints, graph, matches (repeatable)")
      ->check (CLI::IsMember ({"keypoints", "graph", "matches"}));
  cli.add_option ("--show-reconstructed", options.reconstructed,
                  "How the --reconstructed cloud starts: off, over, beside (default: beside "
                  "with --reconstructed)")
      ->check (CLI::IsMember ({"off", "over", "beside"}));
  cli.add_option ("--script", script_path,
                  "Run the commands of this file (layer, overlay, pick X Y, pick-point I, "
                  "paint-point I, brush R, undo, save FILE, screenshot FILE, key C, ...: see "
                  "apps/viewer/script.h) off-screen, as keys and clicks, then exit");
  cli.add_option ("-s,--screenshot", screenshot,
                  "Render off-screen to this PNG (after the --script, if any) and exit, without "
                  "a window (needs an X display all the same: use xvfb-run on a headless "
                  "machine)")
      ->check (png_check);
  cli.add_option ("--size", size_text, "Picture or window size in pixels (default: 1600x900)")
      ->check (size_check);
  cli.add_option ("--point-size", options.point_size, "Point size in pixels (default: 2)")
      ->check (CLI::Range (1.0, 64.0));
  cli.add_option ("--background", background_text,
                  "Background colour, 0..255 each (default: 255,255,255, white)")
      ->check (colour_check);
  cli.add_option ("--camera", options.camera,
                  "front: along the cloud's axis of least variance (a facade from the front); "
                  "top: from above; iso: from the front, right and above (default: front)")
      ->check (CLI::IsMember ({"front", "top", "iso"}));
  cli.add_option ("--paint-output", options.paint_output,
                  "Where the key a saves the painted cloud (.pcd or .ply, x y z r g b, every "
                  "input point; default: INPUT's name + _painted.ply in the current folder)")
      ->check (painted_check);
  cli.footer ("Keys in the window: 1-4 colour layers, k keypoints, n graph, m matched "
              "subgraphs, b reconstructed cloud, shift + click pick, d paint mode, [ ] brush, "
              "t paint colour, z undo, a save, h help; pcl_viewer's keys work too (r reset "
              "camera, +/- point size, o perspective/parallel, j screenshot, q quit).");

  return pcl_symmetry::apps::runApp (kAppName, cli, argc, argv, [&] () {
    parseSize (size_text, options.width, options.height);
    parseColour (background_text, options.background);
    if (!result_dir.empty ())
      symmetry_path = (fs::path (result_dir) / "symmetry.json").string ();
    if (layer_name.empty ())
      layer_name = symmetry_path.empty () ? "raw" : "instances";
    options.layer = layerByName (layer_name);
    if (options.layer != kRaw && symmetry_path.empty ()) {
      std::cerr << kAppName << ": error: --layer " << layer_name
                << ": needs --symmetry FILE (see --help)\n";
      return 2;
    }
    if (!overlays.empty () && symmetry_path.empty ()) {
      std::cerr << kAppName << ": error: --overlay " << overlays.front ()
                << ": needs --symmetry FILE (see --help)\n";
      return 2;
    }
    if (!reconstructed_path.empty () && cli.count ("--show-reconstructed") == 0)
      options.reconstructed = "beside";
    else if (reconstructed_path.empty () && options.reconstructed != "off") {
      std::cerr << kAppName << ": error: --show-reconstructed " << options.reconstructed
                << ": needs --reconstructed FILE (see --help)\n";
      return 2;
    }
    for (const auto& overlay : overlays) {
      options.keypoints = options.keypoints || overlay == "keypoints";
      options.graph = options.graph || overlay == "graph";
      options.matches = options.matches || overlay == "matches";
    }
    if (options.paint_output.empty ())
      options.paint_output = fs::path (input).stem ().string () + "_painted.ply";

    // A bad script fails before any reading or rendering.
    std::vector<ScriptCommand> script;
    if (!script_path.empty ())
      script = parseScript (readScriptFile (script_path), script_path);

    pcl_symmetry::apps::StageTimer timer;
    const ViewerInput view = readViewerInput (input, symmetry_path, reconstructed_path);
    std::cout << "Input: " << input << "\nRead ";
    timer.done (view.scan.cloud->size ());
    Scene scene = makeScene (view);
    if (view.symmetry)
      std::cout << "Symmetry: " << symmetry_path << ": " << scene.legend[kInstances] << "\n";
    if (scene.available (kResiduals))
      std::cout << "Residuals: " << view.residuals_path << ": " << scene.legend[kResiduals]
                << "\n";
    if (view.features)
      std::cout << "Features: " << view.features_path << ": " << view.features->keypoints.size ()
                << " keypoints, " << view.features->edges.size () << " graph edges\n";
    if (options.layer == kResiduals && !scene.available (kResiduals))
      throw pcl_symmetry::InputError (view.missing_residuals +
                                      " (the residuals layer shows the residuals.ply that "
                                      "pcl_symmetry_detect writes)");
    if ((options.keypoints || options.graph || options.matches) && !view.features)
      throw pcl_symmetry::InputError (view.missing_features);
    for (const std::string& output : {screenshot, options.paint_output})
      if (!output.empty ()) {
        pcl_symmetry::checkNotSameFile (input, output);
        if (!symmetry_path.empty ())
          pcl_symmetry::checkNotSameFile (symmetry_path, output);
      }

    if (screenshot.empty () && script.empty ()) {
      runInteractive (view, scene, options);
      return 0;
    }
    requireDisplay (screenshot.empty () ? script_path : screenshot);
    if (script.empty ()) {
      // A screenshot alone: off-screen, no window.
      pcl::visualization::PCLVisualizer viewer (kAppName, false);
      viewer.getRenderWindow ()->SetOffScreenRendering (1);
      viewer.setShowFPS (false);
      viewer.setSize (options.width, options.height);
      Session session (viewer, view, scene, options);
      writeScreenshot (session, screenshot, options, scene, timer);
      return 0;
    }
    // A script: a window with its interactor (never started), whose callbacks get the
    // script's clicks and keys as they get a user's.
    pcl::visualization::PCLVisualizer viewer (kAppName);
    viewer.setShowFPS (false);
    viewer.setSize (options.width, options.height);
    Session session (viewer, view, scene, options);
    connectWindowInput (viewer, session, scene);
    runScript (script, script_path, session, viewer);
    if (!screenshot.empty ())
      writeScreenshot (session, screenshot, options, scene, timer);
    return 0;
  });
}
