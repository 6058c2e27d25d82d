/** \file bench_detect.cpp  Issue #5 benchmark: speed and memory of the whole detection pipeline
  * (SymmetryDetector::detect) on generated facades of growing size.
  *
  * Per size (--points): generateScene ("facade") with that many points (--seed); the baseline
  * is one pcl::NormalEstimationOMP pass (k = 20, kd-tree build included, --threads threads) on
  * its x y z; then SymmetryDetector::detect (default parameters, same threads and seed) on a
  * Scan of the same x y z WITHOUT the generator's true normals (has_normals = false), so the
  * detector estimates them as it would on a user's scan. Peak RSS is reset just before the
  * detect call (bench_common: malloc_trim + /proc/self/clear_refs) and read right after.
  * Quality: evaluateSymmetry against the generated truth. One markdown row per size; with
  * --repetitions R the baseline and detect run R times and the medians are shown (memory and
  * quality are those of the first run). Definitions: bench/README.md, "Detection (issue #5)".
  *
  *   bench_detect [--points 250000,1000000,2000000,4000000] [--threads 2] [--seed 1]
  *                [--repetitions 1]
  */

#include "bench_common.h"

#include <pcl_symmetry/detection/symmetry_detector.h>
#include <pcl_symmetry/evaluation/evaluate_symmetry.h>
#include <pcl_symmetry/generation/generate_scene.h>
#include <pcl_symmetry/io/scan.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iostream>
#include <limits>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace {

using pcl_symmetry::bench::splitCommas;

using namespace pcl_symmetry::bench;
using Clock = std::chrono::steady_clock;

const char* const kUsage =
    R"(usage: bench_detect [options]

Time, peak memory and quality of SymmetryDetector::detect (default parameters) on the generated
facade, against one pcl::NormalEstimationOMP pass (k = 20) on the same cloud and threads.

  --points LIST      comma-separated point counts (default 250000,1000000,2000000,4000000)
  --threads N        threads for the baseline and the detector (default 2)
  --seed S           seed of the generated facade and of the detector (default 1)
  --repetitions R    runs of the baseline and of detect per size; medians shown (default 1)
  --help             this text
)";

/** The stages SymmetryDetector reports, in pipeline order (DetectionResult::timings_ms). */
const std::vector<std::string> kStages{"normals", "keypoints", "descriptors",
                                       "graph",   "matching",  "growing"};

struct Options
{
  std::vector<std::size_t> points{250000, 1000000, 2000000, 4000000};
  int threads = 2;
  std::uint32_t seed = 1;
  int repetitions = 1;
};

Options
parse (int argc, char** argv)
{
  Options o;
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
    else if (arg == "--points") {
      o.points.clear ();
      for (const std::string& p : splitCommas (value ()))
        o.points.push_back (static_cast<std::size_t> (std::stoul (p)));
    }
    else if (arg == "--threads")
      o.threads = std::stoi (value ());
    else if (arg == "--seed")
      o.seed = static_cast<std::uint32_t> (std::stoul (value ()));
    else if (arg == "--repetitions")
      o.repetitions = std::stoi (value ());
    else
      throw std::invalid_argument ("unknown option " + arg + " (see --help)");
  }
  if (o.points.empty ())
    throw std::invalid_argument ("--points: no size given");
  if (o.threads < 1 || o.threads > 256)
    throw std::invalid_argument ("--threads: expected 1..256");
  if (o.repetitions < 1)
    throw std::invalid_argument ("--repetitions: expected >= 1");
  return o;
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

std::string
loadAverage ()
{
  std::ifstream in ("/proc/loadavg");
  std::string one, five, fifteen;
  if (!(in >> one >> five >> fifteen))
    return "unknown";
  return one + " " + five + " " + fifteen;
}

/** "1.23" or "-" for NaN. */
std::string
formatNumber (double value, int decimals)
{
  if (!std::isfinite (value))
    return "-";
  char buffer[64];
  std::snprintf (buffer, sizeof (buffer), "%.*f", decimals, value);
  return buffer;
}

void
runSize (std::size_t wanted, const Options& o)
{
  pcl_symmetry::GenerateOptions generate;
  generate.seed = o.seed;
  generate.num_points = wanted;
  const pcl_symmetry::GeneratedScene scene = pcl_symmetry::generateScene ("facade", generate);
  Cloud::Ptr xyz (new Cloud (pcl_symmetry::toXYZ (*scene.cloud)));
  const std::size_t n = xyz->size ();

  // Baseline: one normal estimation pass, as bench_features times it (kd-tree included).
  std::vector<double> baseline_ms;
  const Eigen::Vector3f viewpoint = viewpointOf (*xyz);
  for (int r = 0; r < o.repetitions; ++r) {
    const auto start = Clock::now ();
    Normals::Ptr normals = estimateNormals (xyz, 20, o.threads, viewpoint);
    baseline_ms.push_back (millisecondsSince (start));
  }

  const pcl_symmetry::Scan scan = scanWithoutNormals (*xyz, "generated facade");
  pcl_symmetry::DetectionParameters parameters;
  parameters.threads = o.threads;
  parameters.seed = o.seed;
  pcl_symmetry::SymmetryDetector detector;
  detector.setParameters (parameters);

  std::vector<double> total_ms;
  std::vector<std::vector<double>> stage_ms (kStages.size ());
  std::string other_stages;
  pcl_symmetry::DetectionResult first;
  std::size_t rss_before = 0, rss_peak = 0;
  bool reset_ok = false;
  for (int r = 0; r < o.repetitions; ++r) {
    if (r == 0) {
      reset_ok = resetPeakRss ();
      rss_before = currentRssBytes ();
    }
    const auto start = Clock::now ();
    pcl_symmetry::DetectionResult result = detector.detect (scan);
    total_ms.push_back (millisecondsSince (start));
    if (r == 0)
      rss_peak = peakRssBytes ();
    for (std::size_t s = 0; s < kStages.size (); ++s) {
      double ms = std::nan ("");
      for (const auto& t : result.timings_ms)
        if (t.first == kStages[s])
          ms = t.second;
      stage_ms[s].push_back (ms);
    }
    if (r == 0) {
      for (const auto& t : result.timings_ms)
        if (std::find (kStages.begin (), kStages.end (), t.first) == kStages.end ())
          other_stages += (other_stages.empty () ? "" : ", ") + t.first + " " +
                          formatNumber (t.second, 0);
      first = std::move (result);
    }
  }

  const pcl_symmetry::EvaluationResult score =
      pcl_symmetry::evaluateSymmetry (scene.truth, first.symmetry, *xyz);
  const double baseline = medianOf (baseline_ms);
  const double total = medianOf (total_ms);
  const double per_point = 1.0 / static_cast<double> (n);

  std::printf ("| %zu | %.0f |", n, baseline);
  for (std::size_t s = 0; s < kStages.size (); ++s)
    std::printf (" %s |", formatNumber (medianOf (stage_ms[s]), 0).c_str ());
  std::printf (" %.0f | %.0f | **%.2f x** | %s | %.0f | %.3f | %.3f | %.3f | %s | %zu / %zu | %zu / %zu | %.1f %% | %s |\n",
               total, total * 1e6 * per_point, total / baseline,
               reset_ok ? formatNumber (static_cast<double> (rss_peak - std::min (rss_peak, rss_before)) * per_point, 0).c_str ()
                        : "n/a",
               static_cast<double> (rss_peak) * per_point,
               score.instance_recall, score.precision, score.set_purity,
               score.has_transform_error ? formatNumber (score.median_transform_error, 4).c_str () : "-",
               score.predicted_sets, score.true_sets, score.predicted_instances,
               score.true_instances,
               100.0 * static_cast<double> (first.points_covered) /
                   static_cast<double> (std::max<std::size_t> (1, first.finite_points)),
               other_stages.empty () ? "" : other_stages.c_str ());
  std::fflush (stdout);
  std::fprintf (stderr,
                "facade %zu: spacing %.4f m, %zu keypoints, growing %s, %zu of %zu points covered\n",
                n, first.resolved.spacing, first.keypoints.size (),
                pcl_symmetry::toString (first.resolved.growing.method).c_str (),
                first.points_covered, first.finite_points);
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
    std::cerr << "bench_detect: error: " << e.what () << "\n";
    return 2;
  }
  setThreads (o.threads);

  std::printf ("```\n");
  for (int i = 0; i < argc; ++i)
    std::printf ("%s%s", i > 0 ? " " : "", argv[i]);
  std::printf ("\n```\n\n");
  std::printf ("Generated facade (seed %u), x y z only; threads %d (machine: %u hardware threads, "
               "load average %s); repetitions %d (medians). Times in ms; \"B/pt\" = bytes per "
               "input point.\n\n",
               o.seed, o.threads, std::thread::hardware_concurrency (), loadAverage ().c_str (),
               o.repetitions);
  std::printf ("| points | NormalEstimationOMP k=20 (baseline) |");
  for (const std::string& stage : kStages)
    std::printf (" %s |", stage.c_str ());
  std::printf (" total | total per 1M points | total / baseline | detect peak - before, B/pt | "
               "process peak, B/pt | recall | precision | set purity | median transform error m | "
               "sets (found / true) | instances (found / true) | points covered | other stages |\n");
  std::printf ("|---:|---:|");
  for (std::size_t s = 0; s < kStages.size (); ++s)
    std::printf ("---:|");
  std::printf ("---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n");
  std::fflush (stdout);

  int status = 0;
  for (const std::size_t points : o.points) {
    try {
      runSize (points, o);
    }
    catch (const std::exception& e) {
      std::printf ("| %zu | ERROR: %s |\n", points, e.what ());
      std::fflush (stdout);
      status = 1;
    }
  }
  return status;
}
