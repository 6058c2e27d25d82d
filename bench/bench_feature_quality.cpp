/** bench_feature_quality: keypoint repeatability and descriptor precision of the feature stage
  * (SlippageKeypoint + RingCurvatureHistogram) against PCL's ISS3D, Harris3D, FPFH and SHOT,
  * and the peak memory of the feature stage. The protocol is in bench/README.md. */

#include "bench_common.h"

#include <pcl_symmetry/features/ring_curvature_histogram.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <functional>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace {

using pcl_symmetry::bench::splitCommas;

using namespace pcl_symmetry::bench;

const char* const kUsage =
    R"(usage: bench_feature_quality [options]

Keypoint repeatability and descriptor precision of the feature stage against PCL's ISS3D,
Harris3D, FPFH and SHOT; one markdown table per cloud (definitions: bench/README.md).

  --clouds LIST      comma-separated: facade_250k, facade_1m, facade_<N>[k|m], nuist_building_1,
                     nuist_building_2, cgal_building, asian_dragon, real (the four scans), all
                     (default: facade_250k,real)
  --data DIR         directory of the real scans (default: <source>/../shared/data);
                     missing files are skipped with a message
  --threads N        threads for every method (default: all cores)
  --seed S           seed of the motion, noise and resampling (default 1)
  --noise SIGMA      Gaussian noise std per coordinate, metres (default 0.001)
  --model-noise F    the same for clouds in model units (the dragon), as a share of the
                     median spacing (default 0.03: 1 mm is 0.03 x the facades' ~33 mm)
  --resample MODE    subset (keep a random --keep share, default) or voxel (voxel grid at the
                     median spacing with a random grid offset)
  --keep F           share of points kept by --resample subset (default 0.8)
  --radius-rule R    FPFH / SHOT radius at our keypoints: scale (each keypoint's own scale,
                     default) or median (one radius, the median keypoint scale)
  --memory           only measure the peak RSS of normal estimation and of the feature stage
                     (run one cloud per process for clean numbers)
  --help             this text
)";

struct Options
{
  std::vector<std::string> clouds{"facade_250k", "real"};
  std::string data_dir = PCL_SYMMETRY_BENCH_DATA_DIR;
  int threads = 0;
  std::uint32_t seed = 1;
  PerturbOptions perturb;
  double model_noise = 0.03;
  RadiusRule radius_rule = RadiusRule::keypoint_scale;
  bool memory = false;
};

Options
parse (int argc, char** argv)
{
  Options o;
#ifdef _OPENMP
  o.threads = omp_get_num_procs ();
#else
  o.threads = 1;
#endif
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&] () -> std::string {
      if (i + 1 >= argc)
        throw std::invalid_argument (arg + " needs a value");
      return argv[++i];
    };
    if (arg == "--help" || arg == "-h") {
      std::cout << kUsage;
      std::exit (0);
    }
    else if (arg == "--clouds")
      o.clouds = splitCommas (value ());
    else if (arg == "--data")
      o.data_dir = value ();
    else if (arg == "--threads")
      o.threads = std::stoi (value ());
    else if (arg == "--seed")
      o.seed = static_cast<std::uint32_t> (std::stoul (value ()));
    else if (arg == "--noise")
      o.perturb.noise_sigma = std::stod (value ());
    else if (arg == "--model-noise")
      o.model_noise = std::stod (value ());
    else if (arg == "--keep")
      o.perturb.keep_fraction = std::stod (value ());
    else if (arg == "--resample") {
      const std::string m = value ();
      if (m == "subset")
        o.perturb.resampling = Resampling::random_subset;
      else if (m == "voxel")
        o.perturb.resampling = Resampling::voxel;
      else
        throw std::invalid_argument ("--resample: expected subset or voxel, got " + m);
    }
    else if (arg == "--radius-rule") {
      const std::string m = value ();
      if (m == "scale")
        o.radius_rule = RadiusRule::keypoint_scale;
      else if (m == "median")
        o.radius_rule = RadiusRule::common_median;
      else
        throw std::invalid_argument ("--radius-rule: expected scale or median, got " + m);
    }
    else if (arg == "--memory")
      o.memory = true;
    else
      throw std::invalid_argument ("unknown option " + arg + " (see --help)");
  }
  if (o.threads < 1 || o.threads > 256)
    throw std::invalid_argument ("--threads: expected 1..256");
  if (o.perturb.keep_fraction <= 0.0 || o.perturb.keep_fraction > 1.0)
    throw std::invalid_argument ("--keep: expected a share in (0, 1]");
  if (o.perturb.noise_sigma < 0.0 || o.model_noise < 0.0)
    throw std::invalid_argument ("--noise, --model-noise: expected >= 0");
  std::vector<std::string> expanded;
  for (const auto& c : o.clouds) {
    if (c == "real" || c == "all") {
      if (c == "all")
        expanded.insert (expanded.end (), {"facade_250k", "facade_1m"});
      for (const auto& f : realScanFiles ())
        expanded.push_back (f.name);
    }
    else
      expanded.push_back (c);
  }
  o.clouds = expanded;
  return o;
}

/** facade_250k -> 250000; 0 when \a name is not a facade name. */
std::size_t
facadePoints (const std::string& name)
{
  if (name.rfind ("facade_", 0) != 0)
    return 0;
  std::string n = name.substr (7);
  double factor = 1.0;
  if (!n.empty () && (n.back () == 'k' || n.back () == 'm')) {
    factor = n.back () == 'k' ? 1e3 : 1e6;
    n.pop_back ();
  }
  std::size_t used = 0;
  const double v = std::stod (n, &used);
  if (used != n.size () || v <= 0.0)
    throw std::invalid_argument ("bad facade size in " + name);
  return static_cast<std::size_t> (std::llround (v * factor));
}

/** \return the cloud, or an empty pointer (with a message) when its file is absent. */
Cloud::Ptr
loadCloud (const std::string& name, const Options& o, std::string& source, bool& metres)
{
  metres = true;
  if (const std::size_t n = facadePoints (name)) {
    source = "generateScene (\"facade\"), seed 1, " + std::to_string (n) + " points wanted";
    return generatedFacade (n, 1);
  }
  for (const auto& f : realScanFiles ())
    if (f.name == name) {
      metres = f.metres;
      source = o.data_dir + "/" + f.path;
      if (!std::ifstream (source)) {
        std::cout << "skipping " << name << ": " << source << " not found (--data DIR)\n\n";
        return nullptr;
      }
      return loadScan (source);
    }
  throw std::invalid_argument ("unknown cloud " + name + " (see --help)");
}

std::string
fmt (double v, int digits = 1)
{
  if (!std::isfinite (v))
    return "n/a";
  char buf[64];
  std::snprintf (buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string
share (double v)
{
  return std::isfinite (v) ? fmt (100.0 * v, 1) + " %" : "n/a";
}

std::string
precisionText (const PrecisionResult& p)
{
  if (p.matches == 0)
    return "n/a";
  return share (p.precision) + " (" + std::to_string (p.correct) + "/" +
         std::to_string (p.matches) + ")";
}

std::string
counts (const RepeatabilityResult& r)
{
  return std::to_string (r.count_a) + " / " + std::to_string (r.count_b);
}

std::string
repeatText (const RepeatabilityResult& r)
{
  return share (r.share) + " (" + std::to_string (r.repeated) + ")";
}

struct Row
{
  std::string method, keypoints, time, repeatability, precision;
};

void
printTable (const std::vector<Row>& rows)
{
  std::cout << "| method | keypoints A / B | time ms (A) | repeatability | descriptor precision |\n"
            << "|---|---:|---:|---:|---:|\n";
  for (const auto& r : rows)
    std::cout << "| " << r.method << " | " << r.keypoints << " | " << r.time << " | "
              << r.repeatability << " | " << r.precision << " |\n";
  std::cout << "\n";
}

/** log distance of a count from the target, for tuning the baselines' counts. */
double
countGap (std::size_t count, std::size_t target)
{
  return std::abs (std::log ((count + 1.0) / (target + 1.0)));
}

void
runMemory (const std::string& name, const Cloud::Ptr& a, const Options& o)
{
  const std::size_t n = a->size ();
  const Eigen::Vector3f view = viewpointOf (*a);
  const bool reset_ok = resetPeakRss ();
  const std::size_t rss0 = currentRssBytes ();
  const Normals::Ptr normals = estimateNormals (a, 20, o.threads, view);
  const std::size_t peak_normals = peakRssBytes ();
  std::cout << "| " << name << " | " << n << " | NormalEstimationOMP k=20 | "
            << fmt (rss0 / 1048576.0) << " | " << fmt (peak_normals / 1048576.0) << " | "
            << fmt ((static_cast<double> (peak_normals) - rss0) / n) << " | "
            << fmt (static_cast<double> (peak_normals) / n) << " |\n";
  OurParameters ours_parameters;
  ours_parameters.threads = static_cast<unsigned> (o.threads);
  resetPeakRss ();
  const std::size_t rss1 = currentRssBytes ();
  const Keypoints k = detectOurs (a, normals, ours_parameters);
  const auto descriptors = describeOurs (a, normals, k, ours_parameters.threads);
  const std::size_t peak_stage = peakRssBytes ();
  std::cout << "| " << name << " | " << n << " | feature stage (" << k.size ()
            << " keypoints + descriptors) | " << fmt (rss1 / 1048576.0) << " | "
            << fmt (peak_stage / 1048576.0) << " | "
            << fmt ((static_cast<double> (peak_stage) - rss1) / n) << " | "
            << fmt (static_cast<double> (peak_stage) / n) << " |\n";
  (void) descriptors;
  if (!reset_ok)
    std::cout << "(note: /proc/self/clear_refs refused; peaks are process peaks)\n";
}

void
runQuality (const std::string& name, const std::string& source, bool metres,
            const Cloud::Ptr& a, const Options& o)
{
  const double spacing = medianSpacing (*a);
  const double diagonal = boundingBoxDiagonal (*a);
  // Lengths as mm for clouds in metres, else in the model's units.
  const auto length = [metres] (double v) {
    return metres ? fmt (1000.0 * v, 1) + " mm" : fmt (v, 3) + " units";
  };
  std::mt19937 rng (o.seed);
  const Eigen::Isometry3f motion = randomRigidMotion (rng, diagonal);
  PerturbOptions perturb_options = o.perturb;
  perturb_options.seed = o.seed + 1000;
  perturb_options.voxel_leaf = spacing;
  if (!metres)
    perturb_options.noise_sigma = o.model_noise * spacing;
  const Cloud::Ptr b = perturb (*a, motion, perturb_options);

  const Eigen::Vector3f view_a = viewpointOf (*a);
  const Eigen::Vector3f view_b = motion * view_a;
  // Normal estimation on A, twice (the first run also starts OpenMP's threads): the faster.
  double normals_ms = 1e300;
  Normals::Ptr normals_a;
  for (int run = 0; run < 2; ++run) {
    const auto start = std::chrono::steady_clock::now ();
    normals_a = estimateNormals (a, 20, o.threads, view_a);
    normals_ms = std::min (normals_ms, millisecondsSince (start));
  }
  const Normals::Ptr normals_b = estimateNormals (b, 20, o.threads, view_b);

  std::cout << "### " << name << "\n\n"
            << "source: " << source << "\n"
            << "A: " << a->size () << " points, B: " << b->size ()
            << " points; median spacing " << length (spacing) << ", bbox diagonal "
            << (metres ? fmt (diagonal, 2) + " m" : length (diagonal)) << "; noise sigma "
            << length (perturb_options.noise_sigma)
            << "; resampling "
            << (o.perturb.resampling == Resampling::random_subset
                    ? "random " + fmt (100.0 * o.perturb.keep_fraction, 0) + " % subset"
                    : "voxel grid, leaf = median spacing, random offset")
            << "; threads " << o.threads << "; seed " << o.seed << "\n";

  std::vector<Row> rows;
  rows.push_back ({"NormalEstimationOMP k=20 (reference)", "", fmt (normals_ms), "", ""});

  // ---- ours
  std::size_t target = std::max<std::size_t> (50, a->size () / 500);
  double common_scale = 8.0 * spacing;
  OurParameters ours_parameters;
  ours_parameters.threads = static_cast<unsigned> (o.threads);
  const Keypoints ours_a = detectOurs (a, normals_a, ours_parameters);
  const Keypoints ours_b = detectOurs (b, normals_b, ours_parameters);
  double ours_desc_ms = 0.0;
  const DescriptorSet ring_a = toDescriptorSet (
      describeOurs (a, normals_a, ours_a, ours_parameters.threads, &ours_desc_ms), 0.0);
  const DescriptorSet ring_b =
      toDescriptorSet (describeOurs (b, normals_b, ours_b, ours_parameters.threads), 0.0);
  const RepeatabilityResult ours_rep = repeatability (ours_a, ours_b, motion);
  if (ours_a.size () > 0) {
    target = ours_a.size ();
    common_scale = median (ours_a.scales);
  }
  const PrecisionResult ring_l2 = descriptorPrecision (ours_a, ring_a, ours_b, ring_b, motion,
                                                       ours_rep.is_repeated, euclideanDistance);
  const PrecisionResult ring_own = descriptorPrecision (
      ours_a, ring_a, ours_b, ring_b, motion, ours_rep.is_repeated,
      [] (const float* x, const float* y, int) {
        constexpr int size = pcl_symmetry::RingCurvatureSignature56::descriptorSize ();
        pcl_symmetry::RingCurvatureSignature56 p, q;
        std::copy (x, x + size, p.histogram);
        std::copy (y, y + size, q.histogram);
        return pcl_symmetry::ringCurvatureDistance (p, q);
      });
  const DescriptorSet fpfh_a = describeFpfh (a, normals_a, ours_a, o.radius_rule, o.threads);
  const DescriptorSet fpfh_b = describeFpfh (b, normals_b, ours_b, o.radius_rule, o.threads);
  const DescriptorSet shot_a = describeShot (a, normals_a, ours_a, o.radius_rule, o.threads);
  const DescriptorSet shot_b = describeShot (b, normals_b, ours_b, o.radius_rule, o.threads);
  const PrecisionResult fpfh_p = descriptorPrecision (ours_a, fpfh_a, ours_b, fpfh_b, motion,
                                                      ours_rep.is_repeated, euclideanDistance);
  const PrecisionResult shot_p = descriptorPrecision (ours_a, shot_a, ours_b, shot_b, motion,
                                                      ours_rep.is_repeated, euclideanDistance);
  std::vector<float> distinct = ours_a.scales;
  std::sort (distinct.begin (), distinct.end ());
  distinct.erase (std::unique (distinct.begin (), distinct.end ()), distinct.end ());
  std::cout << "ours: SlippageKeypoint defaults (smallest scale from spacing, 4 scales); "
            << distinct.size () << " distinct keypoint scales, median " << length (common_scale)
            << "\n";
  rows.push_back ({"SlippageKeypoint (ours)", counts (ours_rep), fmt (ours_a.milliseconds),
                   repeatText (ours_rep), ""});
  std::string ring_text = precisionText (ring_l2) + " L2";
  if (ring_own.correct != ring_l2.correct || ring_own.matches != ring_l2.matches)
    ring_text += "; " + precisionText (ring_own) + " ringCurvatureDistance";
  rows.push_back ({"+ RingCurvatureHistogram (ours)", "", fmt (ours_desc_ms), "", ring_text});
  const std::string radius_note =
      o.radius_rule == RadiusRule::keypoint_scale ? "r = keypoint scale" : "r = median scale";
  rows.push_back ({"+ FPFH at our keypoints (" + radius_note + ")", "", fmt (fpfh_a.milliseconds),
                   "", precisionText (fpfh_p)});
  rows.push_back ({"+ SHOT at our keypoints (" + radius_note + ")", "", fmt (shot_a.milliseconds),
                   "", precisionText (shot_p)});

  // ---- ISS3D: salient radius = our median scale; non-max radius and thresholds tuned so that
  // the count on A is closest to ours.
  IssParameters best_iss;
  Keypoints iss_a;
  double best_gap = 1e300;
  int iss_trials = 0;
  for (double gamma : {0.975, 0.8, 0.6}) {
    for (double nm : {0.5, 1.0, 2.0, 4.0}) {
      IssParameters p;
      p.salient_radius = common_scale;
      p.non_max_radius = nm * common_scale;
      p.gamma_21 = p.gamma_32 = gamma;
      Keypoints k = detectIss (a, p, o.threads);
      ++iss_trials;
      const std::size_t count = k.size ();
      const double gap = countGap (count, target);
      if (gap < best_gap) {
        best_gap = gap;
        best_iss = p;
        iss_a = std::move (k);
      }
      if (count <= target)
        break;  // a larger non-max radius only gives fewer
    }
    if (best_gap < std::log (1.25))
      break;  // within 25 % of the target
  }
  const Keypoints iss_b = detectIss (b, best_iss, o.threads);
  const RepeatabilityResult iss_rep = repeatability (iss_a, iss_b, motion);
  std::cout << "ISS3D: salient radius " << length (best_iss.salient_radius)
            << ", non-max radius " << length (best_iss.non_max_radius)
            << ", gamma21 = gamma32 = " << best_iss.gamma_21 << ", min neighbours "
            << best_iss.min_neighbors << " (best of " << iss_trials << " settings tuned on A for "
            << target << " keypoints)\n";
  rows.push_back ({"ISS3D", counts (iss_rep), fmt (iss_a.milliseconds), repeatText (iss_rep),
                   ""});
  {
    // ISS keypoints all have the salient radius as scale: the median rule gives that radius.
    const RadiusRule r = RadiusRule::common_median;
    const DescriptorSet fa = describeFpfh (a, normals_a, iss_a, r, o.threads);
    const DescriptorSet fb = describeFpfh (b, normals_b, iss_b, r, o.threads);
    const DescriptorSet sa = describeShot (a, normals_a, iss_a, r, o.threads);
    const DescriptorSet sb = describeShot (b, normals_b, iss_b, r, o.threads);
    rows.push_back ({"+ FPFH at ISS keypoints (r = salient radius)", "", fmt (fa.milliseconds), "",
                     precisionText (descriptorPrecision (iss_a, fa, iss_b, fb, motion,
                                                         iss_rep.is_repeated, euclideanDistance))});
    rows.push_back ({"+ SHOT at ISS keypoints (r = salient radius)", "", fmt (sa.milliseconds), "",
                     precisionText (descriptorPrecision (iss_a, sa, iss_b, sb, motion,
                                                         iss_rep.is_repeated, euclideanDistance))});
  }

  // ---- Harris3D: radius = our median scale; threshold = the response of the target-th
  // strongest local maximum on A (the maxima do not depend on the threshold).
  HarrisParameters harris;
  harris.radius = common_scale;
  harris.threshold = std::numeric_limits<float>::lowest ();
  std::vector<float> responses;
  detectHarris (a, normals_a, harris, o.threads, &responses);
  std::sort (responses.begin (), responses.end (), std::greater<float> ());
  if (!responses.empty ())
    harris.threshold = responses[std::min (target, responses.size ()) - 1];
  const Keypoints harris_a = detectHarris (a, normals_a, harris, o.threads);
  const Keypoints harris_b = detectHarris (b, normals_b, harris, o.threads);
  const RepeatabilityResult harris_rep = repeatability (harris_a, harris_b, motion);
  std::cout << "Harris3D: HARRIS response, radius (support and non-max) "
            << length (harris.radius) << ", threshold " << harris.threshold << " ("
            << responses.size () << " local maxima on A)\n\n";
  rows.push_back ({"Harris3D", counts (harris_rep), fmt (harris_a.milliseconds),
                   repeatText (harris_rep), ""});

  const double stage_ms = ours_a.milliseconds + ours_desc_ms;
  rows.push_back ({"**whole feature stage (ours)**", std::to_string (ours_a.size ()),
                   fmt (stage_ms), "", fmt (stage_ms / normals_ms, 2) + " x normals"});
  printTable (rows);
}

} // namespace

int
main (int argc, char** argv)
{
  try {
    const Options o = parse (argc, argv);
    setThreads (o.threads);
    if (o.memory)
      std::cout << "| cloud | points | stage | RSS before MiB | peak RSS MiB | peak - before, "
                   "bytes/point | peak, bytes/point |\n|---|---:|---|---:|---:|---:|---:|\n";
    for (const auto& name : o.clouds) {
      std::string source;
      bool metres = true;
      const Cloud::Ptr a = loadCloud (name, o, source, metres);
      if (!a)
        continue;
      if (a->size () < 100) {
        std::cout << "skipping " << name << ": only " << a->size () << " points\n\n";
        continue;
      }
      if (o.memory)
        runMemory (name, a, o);
      else
        runQuality (name, source, metres, a, o);
      std::cout.flush ();
    }
  }
  catch (const std::invalid_argument& e) {
    std::cerr << "bench_feature_quality: error: " << e.what () << "\n";
    return 2;
  }
  catch (const std::exception& e) {
    std::cerr << "bench_feature_quality: error: " << e.what () << "\n";
    return 1;
  }
  return 0;
}
