/** \file bench_detect_quality.cpp  Issue #5 benchmark: quality of SymmetryDetector with its
  * default parameters (no per-scene tuning) on generated scenes with a known answer and on the
  * real scans, each row checked against the goal of the issue (PASS / MISS).
  *
  * Scenes: generated facade 250k and 1M points, relief (50 glyphs, some mirrored), relief with
  * height noise 0.1 x the glyph amplitude, parts (3D objects under 3D rotations, mirrored
  * chairs), none (clutter without repetition), each for --seeds; the NUIST labelled facades
  * against truthFromLabels (class 1 window, 2 door); the CGAL building against the arched
  * upper windows of bench/data/cgal_building_arched_windows.json. Generated scenes are given
  * to the detector as x y z only (a user's scan; --true-normals gives it the generator's
  * normals); real scans as readScan () reads them. Definitions: bench/README.md, "Detection
  * (issue #5)".
  *
  *   bench_detect_quality [--scenes LIST] [--seeds 1,2] [--threads 2] [--data DIR]
  *                        [--annotation FILE] [--true-normals]
  */

#include "bench_common.h"

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/detection/symmetry_detector.h>
#include <pcl_symmetry/evaluation/evaluate_symmetry.h>
#include <pcl_symmetry/evaluation/labelled_truth.h>
#include <pcl_symmetry/generation/generate_scene.h>
#include <pcl_symmetry/io/detection_config.h>
#include <pcl_symmetry/io/scan.h>
#include <pcl_symmetry/io/scan_io.h>

#include <nlohmann/json.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace {

using pcl_symmetry::bench::splitCommas;

using namespace pcl_symmetry::bench;
using Clock = std::chrono::steady_clock;

const char* const kUsage =
    R"(usage: bench_detect_quality [options]

SymmetryDetector with default parameters on generated and real scenes; one markdown table per
scene with the goal of issue #5 each row is checked against (definitions: bench/README.md).

  --scenes LIST      comma-separated: facade_250k, facade_1m, relief, relief_noise, parts, none,
                     nuist_building_1, nuist_building_2, cgal_building; generated (the first
                     six), real (the last three), all (default)
  --seeds LIST       seeds of the generated scenes and of the detector (default 1,2; the real
                     scans use the first)
  --threads N        detector threads (default 2)
  --data DIR         directory of the real scans (default: <source>/../shared/data); a missing
                     file is reported and skipped
  --annotation FILE  the CGAL arched-window boxes (default:
                     <source>/bench/data/cgal_building_arched_windows.json)
  --true-normals     give generated scenes their true normals (default: x y z only)
  --config FILE      detector parameters from a pcl_symmetry_detect config file (default: the
                     library defaults); threads and seed still come from --threads and --seeds
  --help             this text
)";

const std::vector<std::string> kGenerated{"facade_250k", "facade_1m", "relief",
                                          "relief_noise", "parts", "none"};
const std::vector<std::string> kReal{"nuist_building_1", "nuist_building_2", "cgal_building"};

/** Thresholds of the checks that the issue states only in words. */
constexpr double kRotationToleranceDeg = 5.0;  // parts: "the right 3D rotation"
constexpr std::size_t kFewHundredPoints = 500; // none: "no set with more than a few hundred"

struct Options
{
  std::vector<std::string> scenes;
  std::vector<std::uint32_t> seeds{1, 2};
  int threads = 2;
  std::string data_dir = PCL_SYMMETRY_BENCH_DATA_DIR;
  std::string annotation = PCL_SYMMETRY_BENCH_ANNOTATION;
  bool true_normals = false;
  /** The detector's parameters: the defaults, or --config's. */
  pcl_symmetry::DetectionParameters parameters;
  std::string config;
};

Options
parse (int argc, char** argv)
{
  Options o;
  std::vector<std::string> asked{"all"};
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto value = [&] () -> std::string {
      if (i + 1 >= argc)
        throw std::invalid_argument (arg + " needs a value");
      return argv[++i];
    };
    if (arg == "--help" || arg == "-h") {
      std::cout << kUsage;
      std::exit (0);
    }
    else if (arg == "--scenes")
      asked = splitCommas (value ());
    else if (arg == "--seeds") {
      o.seeds.clear ();
      for (const std::string& s : splitCommas (value ()))
        o.seeds.push_back (static_cast<std::uint32_t> (std::stoul (s)));
    }
    else if (arg == "--threads")
      o.threads = std::stoi (value ());
    else if (arg == "--data")
      o.data_dir = value ();
    else if (arg == "--annotation")
      o.annotation = value ();
    else if (arg == "--true-normals")
      o.true_normals = true;
    else if (arg == "--config") {
      o.config = value ();
      o.parameters = pcl_symmetry::readDetectionConfig (o.config);
    }
    else
      throw std::invalid_argument ("unknown option " + arg + " (see --help)");
  }
  for (const std::string& name : asked) {
    std::vector<std::string> add;
    if (name == "all" || name == "generated")
      add.insert (add.end (), kGenerated.begin (), kGenerated.end ());
    if (name == "all" || name == "real")
      add.insert (add.end (), kReal.begin (), kReal.end ());
    if (add.empty ()) {
      if (std::find (kGenerated.begin (), kGenerated.end (), name) == kGenerated.end () &&
          std::find (kReal.begin (), kReal.end (), name) == kReal.end ())
        throw std::invalid_argument ("unknown scene " + name + " (see --help)");
      add.push_back (name);
    }
    for (const std::string& a : add)
      if (std::find (o.scenes.begin (), o.scenes.end (), a) == o.scenes.end ())
        o.scenes.push_back (a);
  }
  if (o.seeds.empty ())
    throw std::invalid_argument ("--seeds: no seed given");
  if (o.threads < 1 || o.threads > 256)
    throw std::invalid_argument ("--threads: expected 1..256");
  o.parameters.threads = o.threads;
  return o;
}

// ------------------------------------------------------------------------------ helpers

std::string
fixed (double value, int decimals)
{
  if (!std::isfinite (value))
    return "-";
  char buffer[64];
  std::snprintf (buffer, sizeof (buffer), "%.*f", decimals, value);
  return buffer;
}

std::string
ratio (std::size_t a, std::size_t b)
{
  return std::to_string (a) + " / " + std::to_string (b);
}

/** The x y z of a scan's cloud, every point kept (NaN ones too), in the local frame. */
Cloud
xyzOf (const pcl_symmetry::Scan::Cloud& cloud)
{
  Cloud xyz;
  xyz.reserve (cloud.size ());
  for (const auto& p : cloud)
    xyz.push_back (pcl::PointXYZ (p.x, p.y, p.z));
  xyz.is_dense = cloud.is_dense;
  return xyz;
}

/** A Scan of a generated cloud: x y z, with the true normals only when \a with_normals. */
pcl_symmetry::Scan
scanOfGenerated (const pcl_symmetry::GeneratedScene& scene, bool with_normals,
                 const std::string& name)
{
  pcl_symmetry::Scan scan;
  scan.path = name;
  scan.cloud->reserve (scene.cloud->size ());
  const float nan = std::numeric_limits<float>::quiet_NaN ();
  for (const pcl::PointNormal& p : *scene.cloud) {
    pcl::PointXYZRGBNormal q;
    q.x = p.x;
    q.y = p.y;
    q.z = p.z;
    q.normal_x = with_normals ? p.normal_x : nan;
    q.normal_y = with_normals ? p.normal_y : nan;
    q.normal_z = with_normals ? p.normal_z : nan;
    q.curvature = with_normals ? 0.0f : nan;
    q.r = q.g = q.b = 0;
    q.a = 255;
    scan.cloud->push_back (q);
  }
  scan.cloud->is_dense = scene.cloud->is_dense;
  scan.has_normals = with_normals;
  return scan;
}

/** Linear part of a similarity divided by its scale: a rotation, proper or improper. */
Eigen::Matrix3d
unitLinear (const Eigen::Matrix4d& transform)
{
  const Eigen::Matrix3d m = transform.topLeftCorner<3, 3> ();
  const double scale = std::cbrt (std::abs (m.determinant ()));
  return scale > 0.0 ? Eigen::Matrix3d (m / scale) : m;
}

/** Angle (degrees) between the rotations of two relative transforms; 180 when one mirrors
  * and the other does not. */
double
rotationErrorDeg (const Eigen::Matrix4d& truth, const Eigen::Matrix4d& predicted)
{
  const Eigen::Matrix3d a = unitLinear (truth);
  const Eigen::Matrix3d b = unitLinear (predicted);
  if (a.determinant () * b.determinant () < 0.0)
    return 180.0;
  const Eigen::Matrix3d e = a.transpose () * b;
  const double c = std::clamp ((e.trace () - 1.0) / 2.0, -1.0, 1.0);
  return std::acos (c) * 180.0 / M_PI;
}

/** Per found true instance: the other found instances of its true set whose predictions lie
  * in the same predicted set ("partners"), with the true and predicted relative transforms
  * partner -> instance. */
struct RelativeCheck
{
  int true_id = 0;
  bool true_mirrored = false;
  /** Per partner: rotation error (degrees, 180 for a handedness error) and whether the
    * predicted relative transform mirrors exactly when the true one does. */
  std::vector<double> rotation_error_deg;
  std::vector<bool> same_handedness;
};

std::vector<RelativeCheck>
relativeChecks (const pcl_symmetry::SymmetrySet& truth, const pcl_symmetry::SymmetrySet& predicted,
                const pcl_symmetry::EvaluationResult& score)
{
  std::vector<RelativeCheck> checks;
  for (const pcl_symmetry::InstanceMatch& a : score.matches) {
    RelativeCheck check;
    check.true_id = a.true_id;
    const pcl_symmetry::Instance* ta = truth.findInstance (a.true_id);
    const pcl_symmetry::Instance* pa = predicted.findInstance (a.predicted_id);
    check.true_mirrored = ta->isReflection ();
    for (const pcl_symmetry::InstanceMatch& b : score.matches) {
      if (b.true_id == a.true_id || b.true_set_id != a.true_set_id ||
          b.predicted_set_id != a.predicted_set_id)
        continue;
      const pcl_symmetry::Instance* tb = truth.findInstance (b.true_id);
      const pcl_symmetry::Instance* pb = predicted.findInstance (b.predicted_id);
      const Eigen::Matrix4d true_relative = ta->transform * tb->transform.inverse ();
      const Eigen::Matrix4d predicted_relative = pa->transform * pb->transform.inverse ();
      check.rotation_error_deg.push_back (rotationErrorDeg (true_relative, predicted_relative));
      check.same_handedness.push_back ((true_relative.topLeftCorner<3, 3> ().determinant () < 0.0) ==
                                       (predicted_relative.topLeftCorner<3, 3> ().determinant () < 0.0));
    }
    checks.push_back (std::move (check));
  }
  return checks;
}

double
medianOf (std::vector<double> values)
{
  if (values.empty ())
    return std::nan ("");
  std::sort (values.begin (), values.end ());
  const std::size_t n = values.size ();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

/** Found / true instances of the true set called \a name. */
std::pair<std::size_t, std::size_t>
setRecall (const pcl_symmetry::SymmetrySet& truth, const pcl_symmetry::EvaluationResult& score,
           const std::string& name)
{
  std::size_t found = 0, total = 0;
  for (const pcl_symmetry::InstanceSet& set : truth.instance_sets) {
    if (set.name != name)
      continue;
    for (const pcl_symmetry::Instance& instance : set.instances)
      if (!instance.point_indices.empty ())
        ++total;
    for (const pcl_symmetry::InstanceMatch& m : score.matches)
      if (m.true_set_id == set.id)
        ++found;
  }
  return {found, total};
}

/** Points of the largest predicted set (all its instances). */
std::size_t
largestSetPoints (const pcl_symmetry::SymmetrySet& symmetry)
{
  std::size_t largest = 0;
  for (const pcl_symmetry::InstanceSet& set : symmetry.instance_sets) {
    std::size_t points = 0;
    for (const pcl_symmetry::Instance& instance : set.instances)
      points += instance.point_indices.size ();
    largest = std::max (largest, points);
  }
  return largest;
}

// ----------------------------------------------------------------------------- one row

struct Row
{
  std::string scene;
  std::string seed;
  std::size_t points = 0;
  std::string recall = "-", precision = "-", purity = "-", transform_error = "-";
  std::string sets = "-", instances = "-", mirrored = "-";
  std::string coverage = "-", time_ms = "-";
  std::string details;
  std::string goal;
  bool pass = false;
  std::string error;
};

void
printTableHead (const std::string& title)
{
  std::printf ("\n### %s\n\n", title.c_str ());
  std::printf ("| seed | points | recall | precision | set purity | median transform error m | "
               "sets found / true | instances found / true | mirrored found with reflection / "
               "true | coverage | time ms | details | goal | result |\n"
               "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---|---|\n");
}

void
printRow (const Row& row)
{
  if (!row.error.empty ()) {
    std::printf ("| %s | %zu | ERROR: %s | | | | | | | | | | %s | **MISS** |\n", row.seed.c_str (),
                 row.points, row.error.c_str (), row.goal.c_str ());
  }
  else
    std::printf ("| %s | %zu | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n",
                 row.seed.c_str (), row.points, row.recall.c_str (), row.precision.c_str (),
                 row.purity.c_str (), row.transform_error.c_str (), row.sets.c_str (),
                 row.instances.c_str (), row.mirrored.c_str (), row.coverage.c_str (),
                 row.time_ms.c_str (), row.details.c_str (), row.goal.c_str (),
                 row.pass ? "PASS" : "**MISS**");
  std::fflush (stdout);
}

/** Run the detector (\a parameters with \a seed) and fill the common columns. */
pcl_symmetry::DetectionResult
detect (const pcl_symmetry::Scan& scan, pcl_symmetry::DetectionParameters parameters,
        std::uint32_t seed, Row& row)
{
  parameters.seed = seed;
  pcl_symmetry::SymmetryDetector detector;
  detector.setParameters (parameters);
  const auto start = Clock::now ();
  pcl_symmetry::DetectionResult result = detector.detect (scan);
  row.time_ms = fixed (millisecondsSince (start), 0);
  row.points = scan.cloud->size ();
  row.coverage = fixed (100.0 * static_cast<double> (result.points_covered) /
                            static_cast<double> (std::max<std::size_t> (1, result.finite_points)),
                        1) + " %";
  std::fprintf (stderr, "%s (detector seed %u): %zu points, spacing %.4f, %zu keypoints, %zu sets, %zu instances, %zu covered;",
                scan.path.c_str (), seed, scan.cloud->size (), result.resolved.spacing,
                result.keypoints.size (), result.symmetry.instance_sets.size (),
                result.symmetry.numInstances (), result.points_covered);
  for (const auto& t : result.timings_ms)
    std::fprintf (stderr, " %s %.0f", t.first.c_str (), t.second);
  std::fprintf (stderr, " ms\n");
  return result;
}

void
fillScores (const pcl_symmetry::EvaluationResult& score, Row& row, bool transforms_known)
{
  row.recall = fixed (score.instance_recall, 3);
  row.precision = fixed (score.precision, 3);
  row.purity = fixed (score.set_purity, 3);
  row.transform_error = !transforms_known         ? "n/a (no true transforms)"
                        : score.has_transform_error ? fixed (score.median_transform_error, 4)
                                                    : "-";
  row.sets = ratio (score.predicted_sets, score.true_sets);
  row.instances = ratio (score.predicted_instances, score.true_instances);
}

// ---------------------------------------------------------------------- generated scenes

Row
runGenerated (const std::string& name, std::uint32_t seed, const Options& o)
{
  Row row;
  row.scene = name;
  row.seed = std::to_string (seed);
  pcl_symmetry::GenerateOptions generate;
  generate.seed = seed;
  std::string kind = name;
  if (name == "facade_250k") {
    kind = "facade";
    generate.num_points = 250000;
  }
  else if (name == "facade_1m") {
    kind = "facade";
    generate.num_points = 1000000;
  }
  else if (name == "relief_noise") {
    kind = "relief";
    generate.noise = 0.1;
  }

  if (kind == "facade")
    row.goal = "recall, precision, purity >= 0.9; median transform error <= 0.02 m";
  else if (name == "relief")
    row.goal = "recall, precision >= 0.9; every mirrored glyph found with a reflection";
  else if (name == "relief_noise")
    row.goal = "recall, precision >= 0.8";
  else if (name == "parts")
    row.goal = "every object found, rotation within " + fixed (kRotationToleranceDeg, 0) +
               " deg (reflection for mirrored)";
  else
    row.goal = "no set with more than " + std::to_string (kFewHundredPoints) + " points";

  try {
    const pcl_symmetry::GeneratedScene scene = pcl_symmetry::generateScene (kind, generate);
    const pcl_symmetry::Scan scan =
        scanOfGenerated (scene, o.true_normals, "generated " + name + " seed " + row.seed);
    const pcl_symmetry::DetectionResult result = detect (scan, o.parameters, seed, row);
    const Cloud xyz = xyzOf (*scan.cloud);
    const pcl_symmetry::EvaluationResult score =
        pcl_symmetry::evaluateSymmetry (scene.truth, result.symmetry, xyz);
    fillScores (score, row, true);
    const std::vector<RelativeCheck> checks = relativeChecks (scene.truth, result.symmetry, score);

    // Mirrored instances: found with the right handedness against most of their partners.
    std::size_t mirrored_true = 0, mirrored_ok = 0;
    for (const pcl_symmetry::InstanceSet& set : scene.truth.instance_sets)
      for (const pcl_symmetry::Instance& instance : set.instances)
        if (instance.isReflection () && !instance.point_indices.empty ())
          ++mirrored_true;
    for (const RelativeCheck& check : checks) {
      if (!check.true_mirrored || check.same_handedness.empty ())
        continue;
      const auto agree = static_cast<std::size_t> (
          std::count (check.same_handedness.begin (), check.same_handedness.end (), true));
      if (2 * agree > check.same_handedness.size ())
        ++mirrored_ok;
    }
    if (mirrored_true > 0)
      row.mirrored = ratio (mirrored_ok, mirrored_true);

    const std::size_t largest = largestSetPoints (result.symmetry);
    if (kind == "facade") {
      row.pass = score.instance_recall >= 0.9 && score.precision >= 0.9 &&
                 score.set_purity >= 0.9 && score.has_transform_error &&
                 score.median_transform_error <= 0.02;
    }
    else if (name == "relief") {
      row.pass = score.instance_recall >= 0.9 && score.precision >= 0.9 &&
                 mirrored_ok == mirrored_true;
    }
    else if (name == "relief_noise") {
      row.pass = score.instance_recall >= 0.8 && score.precision >= 0.8;
    }
    else if (name == "parts") {
      // An object's rotation is right when the median error over its partners is within
      // the tolerance; an object without a partner has no checkable rotation.
      std::size_t rotation_ok = 0;
      double worst = 0.0;
      for (const RelativeCheck& check : checks) {
        if (check.rotation_error_deg.empty ())
          continue;
        const double error = medianOf (check.rotation_error_deg);
        worst = std::max (worst, error);
        if (error <= kRotationToleranceDeg)
          ++rotation_ok;
      }
      row.details = "objects found with the right rotation: " +
                    ratio (rotation_ok, score.true_instances) + " (worst median error " +
                    fixed (worst, 1) + " deg)";
      row.pass = score.found == score.true_instances && rotation_ok == score.true_instances;
    }
    else {
      row.pass = largest <= kFewHundredPoints;
    }
    if (name != "parts")
      row.details = "largest set " + std::to_string (largest) + " points";
  }
  catch (const std::exception& e) {
    row.error = e.what ();
  }
  return row;
}

// ------------------------------------------------------------------------------- NUIST

Row
runNuist (const std::string& name, const std::string& path, std::uint32_t seed, const Options& o)
{
  Row row;
  row.scene = name;
  row.seed = std::to_string (seed);
  row.goal = "recall >= 0.6 on windows and on doors";
  try {
    const pcl_symmetry::Scan scan = pcl_symmetry::readScan (path);
    // x y z intensity class instance: class is column_4, instance column_5.
    const pcl_symmetry::SymmetrySet truth =
        pcl_symmetry::truthFromLabels (scan, "column_4", "column_5", {{1, "window"}, {2, "door"}});
    const pcl_symmetry::DetectionResult result = detect (scan, o.parameters, seed, row);
    const pcl_symmetry::EvaluationResult score =
        pcl_symmetry::evaluateSymmetry (truth, result.symmetry, xyzOf (*scan.cloud));
    fillScores (score, row, false);
    const auto windows = setRecall (truth, score, "window");
    const auto doors = setRecall (truth, score, "door");
    const auto share = [] (std::pair<std::size_t, std::size_t> r) {
      return r.second > 0 ? static_cast<double> (r.first) / static_cast<double> (r.second) : 1.0;
    };
    row.details = "windows " + ratio (windows.first, windows.second) + " (" +
                  fixed (share (windows), 2) + "), doors " + ratio (doors.first, doors.second) +
                  " (" + fixed (share (doors), 2) + "); largest set " +
                  std::to_string (largestSetPoints (result.symmetry)) + " points";
    row.pass = share (windows) >= 0.6 && share (doors) >= 0.6;
  }
  catch (const std::exception& e) {
    row.error = e.what ();
  }
  return row;
}

// -------------------------------------------------------------------------------- CGAL

struct WindowBox
{
  std::string id;
  std::string facade;
  Eigen::Vector3d min, max;
};

struct Annotation
{
  std::vector<WindowBox> windows;
  double min_coverage = 0.5;
  std::size_t min_points = 50;
};

Annotation
readAnnotation (const std::string& path)
{
  std::ifstream in (path);
  if (!in)
    throw pcl_symmetry::InputError (path + ": cannot be opened");
  nlohmann::json doc;
  try {
    in >> doc;
    Annotation a;
    a.min_coverage = doc.at ("min_coverage").get<double> ();
    a.min_points = doc.at ("min_points").get<std::size_t> ();
    for (const auto& w : doc.at ("windows")) {
      WindowBox box;
      box.id = w.at ("id").get<std::string> ();
      box.facade = w.at ("facade").get<std::string> ();
      for (int k = 0; k < 3; ++k) {
        box.min[k] = w.at ("min").at (k).get<double> ();
        box.max[k] = w.at ("max").at (k).get<double> ();
      }
      a.windows.push_back (box);
    }
    return a;
  }
  catch (const nlohmann::json::exception& e) {
    throw pcl_symmetry::InputError (path + ": " + e.what ());
  }
}

Row
runCgal (const std::string& name, const std::string& path, std::uint32_t seed, const Options& o,
         std::vector<std::string>& window_lines)
{
  Row row;
  row.scene = name;
  row.seed = std::to_string (seed);
  row.goal = "issue: >= 12 of 16 arched upper windows per long facade in one set; the scan has "
             "10 (west) and 4 (east): checked as >= 75 % of the judged windows of each facade";
  try {
    const Annotation annotation = readAnnotation (o.annotation);
    const pcl_symmetry::Scan scan = pcl_symmetry::readScan (path);
    const pcl_symmetry::DetectionResult result = detect (scan, o.parameters, seed, row);
    const std::size_t n = scan.cloud->size ();
    row.sets = std::to_string (result.symmetry.instance_sets.size ()) + " / -";
    row.instances = std::to_string (result.symmetry.numInstances ()) + " / -";

    // Per point: global instance id (0 none), and per instance its set id.
    const std::vector<std::uint32_t> labels = result.symmetry.labels (n);
    std::map<std::uint32_t, int> set_of;
    for (const pcl_symmetry::InstanceSet& set : result.symmetry.instance_sets)
      for (const pcl_symmetry::Instance& instance : set.instances)
        set_of[static_cast<std::uint32_t> (instance.id)] = set.id;

    // Per window: its box points, and per set / per instance how many of them it labels.
    struct WindowCount
    {
      std::size_t points = 0;
      std::map<int, std::size_t> per_set;
      std::map<std::uint32_t, std::size_t> per_instance;
    };
    std::vector<WindowCount> counts (annotation.windows.size ());
    for (std::size_t i = 0; i < n; ++i) {
      const auto& q = (*scan.cloud)[i];
      if (!std::isfinite (q.x) || !std::isfinite (q.y) || !std::isfinite (q.z))
        continue;
      const Eigen::Vector3d p = scan.filePoint (i);
      for (std::size_t w = 0; w < annotation.windows.size (); ++w) {
        const WindowBox& box = annotation.windows[w];
        if ((p.array () < box.min.array ()).any () || (p.array () > box.max.array ()).any ())
          continue;
        ++counts[w].points;
        if (labels[i] != 0) {
          ++counts[w].per_set[set_of[labels[i]]];
          ++counts[w].per_instance[labels[i]];
        }
      }
    }

    std::vector<std::string> facades;
    for (const WindowBox& box : annotation.windows)
      if (std::find (facades.begin (), facades.end (), box.facade) == facades.end ())
        facades.push_back (box.facade);
    bool all_pass = !facades.empty ();
    std::string details;
    for (const std::string& facade : facades) {
      std::size_t judged = 0, total = 0;
      std::map<int, std::size_t> found_per_set;
      for (std::size_t w = 0; w < annotation.windows.size (); ++w) {
        if (annotation.windows[w].facade != facade)
          continue;
        ++total;
        if (counts[w].points < annotation.min_points)
          continue;
        ++judged;
        for (const auto& s : counts[w].per_set)
          if (static_cast<double> (s.second) >=
              annotation.min_coverage * static_cast<double> (counts[w].points))
            ++found_per_set[s.first];
      }
      int best_set = 0;
      std::size_t best = 0;
      for (const auto& s : found_per_set)
        if (s.second > best) {
          best = s.second;
          best_set = s.first;
        }
      // Distinct instances among the best set's windows: the instance holding most points.
      std::set<std::uint32_t> distinct;
      std::string per_window;
      for (std::size_t w = 0; w < annotation.windows.size (); ++w) {
        const WindowBox& box = annotation.windows[w];
        if (box.facade != facade)
          continue;
        const WindowCount& c = counts[w];
        std::size_t in_best = c.per_set.count (best_set) ? c.per_set.at (best_set) : 0;
        std::uint32_t top = 0;
        std::size_t top_points = 0;
        for (const auto& i : c.per_instance)
          if (set_of[i.first] == best_set && i.second > top_points) {
            top = i.first;
            top_points = i.second;
          }
        const bool judged_window = c.points >= annotation.min_points;
        const bool found = judged_window && best_set != 0 &&
                           static_cast<double> (in_best) >=
                               annotation.min_coverage * static_cast<double> (c.points);
        if (found)
          distinct.insert (top);
        per_window += " " + box.id + " " + std::to_string (in_best) + "/" +
                      std::to_string (c.points) +
                      (judged_window ? (found ? " found" : " missed") : " not judged");
      }
      const bool pass = judged > 0 && 4 * best >= 3 * judged;
      all_pass = all_pass && pass;
      const std::string set_name = best_set != 0 ? "set " + std::to_string (best_set) : "no set";
      details += (details.empty () ? "" : "; ") + facade + ": " + ratio (best, judged) +
                 " judged windows in " + set_name + " (" +
                 std::to_string (distinct.size ()) + " distinct instances; " +
                 std::to_string (total - judged) + " without data)";
      window_lines.push_back (facade + " (box points in " + set_name + " / box points):" +
                              per_window);
    }
    row.details = details;
    row.pass = all_pass;
  }
  catch (const std::exception& e) {
    row.error = e.what ();
  }
  return row;
}

std::string
loadAverage ()
{
  std::ifstream in ("/proc/loadavg");
  std::string one, five, fifteen;
  if (!(in >> one >> five >> fifteen))
    return "unknown";
  return one + " " + five + " " + fifteen;
}

} // namespace

int
main (int argc, char** argv)
{
  Options o;
  try {
    o = parse (argc, argv);
  }
  catch (const std::exception& e) {
    std::cerr << "bench_detect_quality: error: " << e.what () << "\n";
    return 2;
  }
  setThreads (o.threads);

  std::printf ("```\n");
  for (int i = 0; i < argc; ++i)
    std::printf ("%s%s", i > 0 ? " " : "", argv[i]);
  std::printf ("\n```\n\n");
  std::printf ("SymmetryDetector, %s; threads %d (machine: %u hardware threads, "
               "load average %s); generated scenes %s.\n",
               o.config.empty () ? "default parameters" : ("parameters of " + o.config).c_str (),
               o.threads, std::thread::hardware_concurrency (), loadAverage ().c_str (),
               o.true_normals ? "with their true normals" : "as x y z only (normals estimated)");

  std::vector<Row> summary;
  std::vector<std::string> window_lines;
  for (const std::string& scene : o.scenes) {
    printTableHead (scene);
    const bool generated =
        std::find (kGenerated.begin (), kGenerated.end (), scene) != kGenerated.end ();
    if (generated) {
      for (const std::uint32_t seed : o.seeds) {
        summary.push_back (runGenerated (scene, seed, o));
        printRow (summary.back ());
      }
      continue;
    }
    const std::string file = scene == "nuist_building_1" ? "facades/building_1_facade_1_labelled.xyz"
                             : scene == "nuist_building_2" ? "facades/building_2_facade_1_labelled.xyz"
                                                           : "facades/cgal_building.ply";
    const std::string path = (std::filesystem::path (o.data_dir) / file).string ();
    if (!std::filesystem::is_regular_file (path)) {
      std::printf ("(%s is absent: skipped)\n", path.c_str ());
      continue;
    }
    summary.push_back (scene == "cgal_building" ? runCgal (scene, path, o.seeds.front (), o, window_lines)
                                                : runNuist (scene, path, o.seeds.front (), o));
    printRow (summary.back ());
    for (const std::string& line : window_lines)
      std::printf ("\n- %s\n", line.c_str ());
    window_lines.clear ();
  }

  std::printf ("\n### Summary\n\n| scene | seed | goal | result |\n|---|---:|---|---|\n");
  std::size_t missed = 0;
  for (const Row& row : summary) {
    const bool pass = row.pass && row.error.empty ();
    missed += pass ? 0 : 1;
    std::printf ("| %s | %s | %s | %s |\n", row.scene.c_str (), row.seed.c_str (),
                 row.goal.c_str (), pass ? "PASS" : (row.error.empty () ? "**MISS**" : "**ERROR**"));
  }
  std::printf ("\n%zu of %zu rows PASS\n", summary.size () - missed, summary.size ());
  return 0;
}
