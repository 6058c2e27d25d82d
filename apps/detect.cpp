/** \file detect.cpp  pcl_symmetry_detect: find repeated structure in a scan.
  *
  *   pcl_symmetry_detect INPUT [--output DIR] [--seed N] [--config FILE] [--threads N]
  *   pcl_symmetry_detect --demo facade|relief|parts|none [--points N] [--output DIR] ...
  *   pcl_symmetry_detect --print-config [--config FILE] [--seed N] [--threads N]
  *
  * reads INPUT (readScan: PCD, PLY, XYZ, OBJ, OFF, STL) or generates a demo scene, runs
  * SymmetryDetector and writes DIR/symmetry.json + DIR/labels.pcd (the detection output
  * contract), DIR/instances.ply (colour per instance) and DIR/residuals.ply (colour map of the
  * matching residual) and DIR/features.json (the keypoints and the feature graph, for the
  * viewer; docs/features_json.md). A demo also writes DIR/scan.pcd and its ground truth to
  * DIR/truth/, so that `pcl_symmetry_evaluate DIR/truth DIR` scores the run, and prints those
  * scores. --view then opens pcl_symmetry_viewer on the result.
  *
  * Every output file is written to a staging folder inside DIR once detection has succeeded
  * and committed into DIR when all are complete (commitStagedOutputs: one rename is the commit
  * point), so DIR holds the complete previous result or the complete new one, also when the
  * run is killed: a failure leaves no partial result, and a DIR the run created is removed
  * again. */

#include "common/app_main.h"
#include "common/output_staging.h"

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/detection/symmetry_detector.h>
#include <pcl_symmetry/evaluation/evaluate_symmetry.h>
#include <pcl_symmetry/graph/feature_graph.h>
#include <pcl_symmetry/generation/generate_scene.h>
#include <pcl_symmetry/io/atomic_file.h>
#include <pcl_symmetry/io/detection_config.h>
#include <pcl_symmetry/io/detection_output.h>
#include <pcl_symmetry/io/detection_visuals.h>
#include <pcl_symmetry/io/feature_graph_file.h>
#include <pcl_symmetry/io/scan_io.h>

#include <pcl/common/io.h>
#include <pcl/io/pcd_io.h>

#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <limits>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const char* const kAppName = "pcl_symmetry_detect";

/** The files a run writes, relative to DIR; the demo adds its scan and ground truth. */
std::vector<std::string>
outputNames (bool demo)
{
  std::vector<std::string> names = {"symmetry.json", "labels.pcd", "instances.ply",
                                     "residuals.ply", "features.json"};
  if (demo)
    for (const char* name : {"scan.pcd", "truth/symmetry.json", "truth/labels.pcd"})
      names.emplace_back (name);
  return names;
}

/** Replaces this process by pcl_symmetry_viewer (the binary next to this one) on \a scan and
  * \a symmetry. \throws pcl_symmetry::OutputError when it cannot be started (the result is
  * written all the same). */
void
openViewer (const std::string& scan, const std::string& symmetry)
{
  std::error_code error;
  const fs::path self = fs::read_symlink ("/proc/self/exe", error);
  const fs::path viewer = self.parent_path () / "pcl_symmetry_viewer";
  if (error || ::access (viewer.c_str (), X_OK) != 0)
    throw pcl_symmetry::OutputError ("--view: " + viewer.string () +
                                     " is missing (the result is written; build the viewer, or "
                                     "open the result with it by hand)");
  std::cout << "Opening " << viewer.string () << " " << scan << " --symmetry " << symmetry
            << std::endl;
  std::vector<std::string> arguments = {viewer.string (), scan, "--symmetry", symmetry};
  std::vector<char*> argv;
  for (auto& argument : arguments)
    argv.push_back (argument.data ());
  argv.push_back (nullptr);
  ::execv (viewer.c_str (), argv.data ());
  throw pcl_symmetry::OutputError ("--view: cannot start " + viewer.string () + " (" +
                                   std::strerror (errno) + ")");
}

/** A one-line progress bar on stderr, drawn only when stderr is a terminal. */
class ProgressBar
{
public:
  ProgressBar () : enabled_ (::isatty (STDERR_FILENO) == 1) {}
  ~ProgressBar () { clear (); }
  ProgressBar (const ProgressBar&) = delete;
  ProgressBar&
  operator= (const ProgressBar&) = delete;

  void
  update (const std::string& stage, double fraction)
  {
    if (!enabled_)
      return;
    const std::lock_guard<std::mutex> lock (mutex_);
    const int percent =
        std::isfinite (fraction) ? std::clamp (static_cast<int> (fraction * 100.0), 0, 100) : 0;
    if (stage == stage_ && percent == percent_)
      return;
    stage_ = stage;
    percent_ = percent;
    constexpr int kWidth = 30;
    const int filled = percent * kWidth / 100;
    std::string line = "\r" + stage;
    line.resize (std::max<std::size_t> (line.size (), 14), ' ');
    line += "[" + std::string (static_cast<std::size_t> (filled), '#') +
            std::string (static_cast<std::size_t> (kWidth - filled), '.') + "] " +
            std::to_string (percent) + " %";
    // Pad over a longer previous line.
    const std::size_t length = line.size ();
    if (length < drawn_)
      line += std::string (drawn_ - length, ' ');
    drawn_ = std::max (drawn_, length);
    std::fputs (line.c_str (), stderr);
    std::fflush (stderr);
  }

  void
  clear ()
  {
    if (!enabled_ || drawn_ == 0)
      return;
    std::fprintf (stderr, "\r%s\r", std::string (drawn_, ' ').c_str ());
    std::fflush (stderr);
    drawn_ = 0;
    stage_.clear ();
    percent_ = -1;
  }

private:
  bool enabled_;
  std::mutex mutex_;
  std::string stage_;
  int percent_ = -1;
  std::size_t drawn_ = 0;
};

/** A generated scene as the detector's input: x y z only, as in the scan.pcd it writes, so
  * that running the app on DIR/scan.pcd gives the same result. */
pcl_symmetry::Scan
sceneToScan (const pcl_symmetry::GeneratedScene& scene)
{
  pcl_symmetry::Scan scan;
  scan.cloud->resize (scene.cloud->size ());
  for (std::size_t i = 0; i < scene.cloud->size (); ++i) {
    pcl::PointXYZRGBNormal& p = (*scan.cloud)[i];
    p.x = (*scene.cloud)[i].x;
    p.y = (*scene.cloud)[i].y;
    p.z = (*scene.cloud)[i].z;
    p.normal_x = p.normal_y = p.normal_z = std::numeric_limits<float>::quiet_NaN ();
  }
  scan.cloud->width = static_cast<std::uint32_t> (scan.cloud->size ());
  scan.cloud->height = 1;
  scan.cloud->is_dense = scene.cloud->is_dense;
  scan.path = "demo " + scene.kind;
  return scan;
}

/** The top of the residual colour map: the growing's distance tolerance, else the 95th
  * percentile of the residuals, else 1 (all residuals are 0 or none exists). */
double
residualScale (const pcl_symmetry::DetectionResult& result)
{
  if (result.resolved.growing.distance_tolerance > 0.0)
    return result.resolved.growing.distance_tolerance;
  std::vector<float> finite;
  for (const float r : result.point_residuals)
    if (std::isfinite (r))
      finite.push_back (r);
  if (!finite.empty ()) {
    const auto at = finite.begin () + static_cast<std::ptrdiff_t> (0.95 * (finite.size () - 1));
    std::nth_element (finite.begin (), at, finite.end ());
    if (*at > 0.0f)
      return *at;
  }
  return 1.0;
}

/** Stages that work on the keypoints report the keypoint count; the others the points. */
std::size_t
stageSize (const std::string& stage, const pcl_symmetry::DetectionResult& result,
           std::size_t num_points)
{
  if (stage == "keypoints" || stage == "descriptors" || stage == "graph" || stage == "matching")
    return result.keypoints.size ();
  return num_points;
}

void
printSummary (const pcl_symmetry::DetectionResult& result, std::size_t num_points)
{
  for (const auto& [stage, ms] : result.timings_ms) {
    std::string label = "  " + stage;
    label.resize (std::max<std::size_t> (label.size (), 15), ' ');
    std::printf ("%s[done, %.1f ms : %zu points]\n", label.c_str (), ms,
                 stageSize (stage, result, num_points));
  }
  const pcl_symmetry::SymmetrySet& symmetry = result.symmetry;
  std::size_t mirrored_total = 0;
  for (const auto& set : symmetry.instance_sets)
    for (const auto& instance : set.instances)
      mirrored_total += instance.isReflection () ? 1 : 0;
  std::printf ("Found %zu instance sets, %zu instances (%zu mirrored), %zu keypoints\n",
               symmetry.instance_sets.size (), symmetry.numInstances (), mirrored_total,
               result.keypoints.size ());
  for (const auto& set : symmetry.instance_sets) {
    std::size_t mirrored = 0, points = 0;
    for (const auto& instance : set.instances) {
      mirrored += instance.isReflection () ? 1 : 0;
      points += instance.point_indices.size ();
    }
    std::printf ("  set %d%s%s: %zu instances (%zu mirrored), %zu points\n", set.id,
                 set.name.empty () ? "" : " ", set.name.c_str (), set.instances.size (),
                 mirrored, points);
  }
  const double share =
      num_points > 0 ? 100.0 * static_cast<double> (result.points_covered) / num_points : 0.0;
  std::printf ("Points covered: %zu of %zu (%.1f %%)\n", result.points_covered, num_points, share);
  std::fflush (stdout);
}

} // namespace

int
main (int argc, char** argv)
{
  CLI::App cli{"Detect repeated structure (rigid and mirrored instances) in a 3D scan. Writes "
               "DIR/symmetry.json and DIR/labels.pcd (docs/symmetry_json.md), DIR/instances.ply "
               "(a colour per instance) and DIR/residuals.ply (the matching residual, blue to "
               "red).",
               kAppName};
  std::string input;
  std::string output = "detect_output";
  std::string config_path;
  std::string demo;
  std::uint32_t seed = 1;
  int threads = 0;
  bool print_config = false;
  bool view = false;
  std::size_t points = pcl_symmetry::GenerateOptions ().num_points;

  std::string kinds;
  for (const std::string& name : pcl_symmetry::sceneKinds ())
    kinds += (kinds.empty () ? "" : ", ") + name;
  CLI::Option* input_option = cli.add_option (
      "INPUT", input, "Scan or mesh to search: .pcd, .ply, .xyz/.txt/.asc/.pts, .obj, .off, .stl");
  cli.add_option ("-o,--output", output,
                  "Output directory, created when missing (default: ./detect_output)");
  CLI::Option* seed_option = cli.add_option (
      "--seed", seed,
      "Random seed of the detection and of the --demo scene (default: the config's \"seed\", 1)");
  cli.add_option ("-c,--config", config_path,
                  "JSON file of detection parameters (see --print-config)");
  pcl_symmetry::apps::addThreadsOption (cli, threads);
  cli.add_flag ("--print-config", print_config,
                "Print the effective parameters as JSON (defaults, then --config, then --seed and "
                "--threads) and exit");
  CLI::Option* demo_option =
      cli.add_option ("--demo", demo,
                      "Detect on a generated scene instead of INPUT, and score the result "
                      "against its ground truth: " + kinds)
          ->check (CLI::IsMember (pcl_symmetry::sceneKinds ()));
  cli.add_option ("--points", points, "Points of the --demo scene (default: " +
                                          std::to_string (points) + ")")
      ->check (pcl_symmetry::apps::wholeNumber ())
      ->needs (demo_option);
  cli.add_flag ("--view", view,
                "Open pcl_symmetry_viewer (installed next to this app) on the result when it is "
                "written");
  input_option->excludes (demo_option);
  cli.footer ("A --config file is a JSON object of parameters, nested by stage or with dotted "
              "keys, e.g. {\"matching\": {\"epsilon\": 0.8}, \"growing.method\": \"grid\"}; "
              "--print-config lists every key with its value.");

  return pcl_symmetry::apps::runApp (kAppName, cli, argc, argv, [&] () {
    // Parameters: defaults, then the config file, then the command line.
    pcl_symmetry::DetectionParameters parameters;
    if (!config_path.empty ())
      parameters = pcl_symmetry::readDetectionConfig (config_path, parameters);
    if (seed_option->count () > 0)
      parameters.seed = seed;
    if (cli.get_option ("--threads")->count () > 0)
      parameters.threads = threads;
    if (print_config) {
      std::cout << pcl_symmetry::detectionConfigToJson (parameters) << std::flush;
      return 0;
    }
    if (input.empty () && demo.empty ()) {
      std::cerr << kAppName << ": error: give an INPUT file or --demo KIND (see --help)\n";
      return 2;
    }
    pcl_symmetry::SymmetryDetector detector;
    detector.setParameters (parameters);
    if (parameters.threads > 0)
      pcl_symmetry::apps::applyThreads (parameters.threads);

    // Fail on an unusable output directory before the work, without creating anything yet.
    const fs::path created_root = pcl_symmetry::apps::checkOutputDirectory (output);
    const std::vector<std::string> names = outputNames (!demo.empty ());
    pcl_symmetry::apps::checkOutputTargets (output, names);

    // Each stage line is printed once the stage has succeeded, so that an error message is
    // never glued to a half-printed line.
    pcl_symmetry::apps::StageTimer timer;
    pcl_symmetry::Scan scan;
    std::optional<pcl_symmetry::GeneratedScene> scene;
    if (!demo.empty ()) {
      pcl_symmetry::GenerateOptions options;
      options.seed = parameters.seed;
      options.num_points = points;
      try {
        scene = pcl_symmetry::generateScene (demo, options);
      }
      catch (const pcl_symmetry::ParameterError& e) {
        throw pcl_symmetry::apps::UsageError ("--demo " + demo + " --points " +
                                              std::to_string (points) + ": " + e.what ());
      }
      scan = sceneToScan (*scene);
      std::cout << "Input: demo scene " << demo << " (seed " << options.seed << ", " << points
                << " points wanted)\nGenerated ";
    }
    else {
      scan = pcl_symmetry::readScan (input);
      // Never write over the input, whatever the output directory is.
      pcl_symmetry::checkNotSameFile (input, output);
      for (const std::string& name : names)
        pcl_symmetry::checkNotSameFile (input, (fs::path (output) / name).string ());
      std::cout << "Input: " << input << "\nRead ";
    }
    timer.done (scan.cloud->size ());
    std::size_t finite = 0;
    for (const auto& p : *scan.cloud)
      finite += (std::isfinite (p.x) && std::isfinite (p.y) && std::isfinite (p.z)) ? 1 : 0;
    std::cout << "Points: " << scan.cloud->size () << " (" << finite << " finite"
              << (scan.has_normals ? ", with normals" : "") << ")\n";

    std::cout << "Detecting (seed " << parameters.seed << ", "
              << (parameters.threads > 0 ? parameters.threads : omp_get_max_threads ())
              << " threads)" << std::endl;
    pcl_symmetry::DetectionResult result;
    pcl_symmetry::apps::stopGentlyOnInterrupt ();
    detector.setCancelCallback (pcl_symmetry::apps::interrupted);
    {
      ProgressBar progress;
      detector.setProgressCallback (
          [&progress] (const std::string& stage, double fraction) {
            progress.update (stage, fraction);
          });
      result = detector.detect (scan);
      detector.setProgressCallback (nullptr);
    }
    if (result.cancelled || pcl_symmetry::apps::interrupted ())
      return pcl_symmetry::apps::reportInterrupted (kAppName, output);
    printSummary (result, scan.cloud->size ());

    // Everything is computed: write it all, or nothing.
    pcl_symmetry::apps::StageTimer write_timer;
    pcl::PointCloud<pcl::PointXYZ> points_local;
    pcl::copyPointCloud (*scan.cloud, points_local);
    pcl_symmetry::apps::OutputStaging staging (output, created_root, kAppName);
    staging.write ([&] () {
      pcl_symmetry::writeDetectionOutput (staging.path (""), scan, result.symmetry);
      pcl_symmetry::writeInstancesPly (staging.path ("instances.ply"), points_local,
                                       result.symmetry);
      pcl_symmetry::writeResidualsPly (staging.path ("residuals.ply"), points_local,
                                       result.symmetry, result.point_residuals,
                                       residualScale (result));
      const pcl_symmetry::FeatureGraph empty_graph;
      pcl_symmetry::writeFeaturesFile (
          staging.path ("features.json"),
          pcl_symmetry::makeFeatureGraphFile (result.keypoints,
                                              result.graph ? *result.graph : empty_graph,
                                              scan.offset));
      if (scene) {
        pcl_symmetry::writeDetectionOutput (staging.path ("truth"), points_local, scene->truth);
        pcl_symmetry::writeFileAtomically (staging.path ("scan.pcd"),
                                           [&] (const std::string& temporary) {
                                             return pcl::io::savePCDFileBinary (
                                                        temporary, points_local) == 0;
                                           });
      }
    });
    // The last moment to stop without a trace; once committed, the new result stands.
    if (pcl_symmetry::apps::interrupted ())
      return pcl_symmetry::apps::reportInterrupted (kAppName, output);
    staging.commit (names);
    std::cout << "Wrote " << output << " ";
    write_timer.done (scan.cloud->size ());

    const auto in_dir = [&output] (const char* name) {
      return (fs::path (output) / name).string ();
    };
    std::cout << "  " << in_dir ("symmetry.json") << ", " << in_dir ("labels.pcd")
              << ": the instance sets and a label per point\n"
              << "  " << in_dir ("instances.ply") << ": a colour per instance\n"
              << "  " << in_dir ("residuals.ply") << ": the residual, 0 (blue) to "
              << residualScale (result) << " m (red)\n"
              << "  " << in_dir ("features.json") << ": the keypoints and the feature graph\n";
    if (scene) {
      std::cout << "  " << in_dir ("scan.pcd") << ", " << in_dir ("truth")
                << ": the demo scan and its ground truth (" << scene->truth.instance_sets.size ()
                << " instance sets, " << scene->truth.numInstances () << " instances)\n";
      const pcl_symmetry::EvaluationResult scores =
          pcl_symmetry::evaluateDirectories (in_dir ("truth"), output);
      std::cout << "Scores (pcl_symmetry_evaluate " << in_dir ("truth") << " " << output
                << "):\n"
                << pcl_symmetry::toJson (scores) << std::endl;
    }
    if (view)
      openViewer (scene ? in_dir ("scan.pcd") : input, in_dir ("symmetry.json"));
    return 0;
  });
}
