/** \file bench_compression.cpp  Issue #6 benchmark: SymmetryCompressor (thesis ch. 2.9.3),
  * size against binary PCD and reconstruction error, measured against ground truth.
  *
  * Generated facades (250k and 1M points, seed 1), with two symmetry sets: the generator's
  * true one (its windows only) and the detector's (SymmetryDetector, default parameters, on
  * x y z only). For each urshape tolerance (the automatic one, the median spacing of the
  * covered points, and multiples of it) the cloud is compressed, encoded (encodePsym: the
  * bytes of the .psym file), decoded and decompressed, and printed:
  *  - sizes: binary PCD (binaryPcdSize), .psym, ratio; covered share of the input;
  *  - lossless: the uncovered points come back bit-identical, in input order;
  *  - error against the truth: the exact distance (RayCaster::closest over facadeSurfaces, all
  *    labels) of every restored covered point to the true surface, RMS / 99th percentile /
  *    max, next to the same distance of the covered input points (the noise level: the
  *    scanner's range noise as it lands on the surface);
  *  - what the restored cloud keeps and adds: the share of covered input points without a
  *    restored point of their instance within 2 s0 (lost), and of restored points farther than
  *    2 s0 from every input point of their instance (new: filled from other instances);
  *  - goal: ratio >= 5 with the restored RMS within the noise level.
  * Real scans (NUIST facades, CGAL building; no true surface), with the detector's symmetry
  * set and, for the NUIST scans, their labelled windows and doors with ICP transforms
  * (labelledSymmetry ()): the same sizes, and the nearest-point distances between input and
  * restored instance points in both directions (measureReconstructionError).
  *
  *   bench_compression [--scenes facade_250k,facade_1m,nuist_building_1,nuist_building_2,
  *                      cgal_building] [--factors 0.5,1,2] [--data DIR] [--threads N]
  */

#include "bench_common.h"
#include "labelled_symmetry.h"

#include <pcl_symmetry/detection/symmetry_detector.h>
#include <pcl_symmetry/features/point_kdtree.h>
#include <pcl_symmetry/features/point_spacing.h>
#include <pcl_symmetry/filters/psym_format.h>
#include <pcl_symmetry/filters/reconstruction_error.h>
#include <pcl_symmetry/filters/symmetry_compressor.h>
#include <pcl_symmetry/generation/facade_generator.h>
#include <pcl_symmetry/generation/ray_caster.h>
#include <pcl_symmetry/io/scan_io.h>

#include <pcl/common/io.h>

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;
using Cloud = pcl::PointCloud<pcl::PointXYZ>;

double
msSince (Clock::time_point start)
{
  return std::chrono::duration<double, std::milli> (Clock::now () - start).count ();
}

/** Distances: RMS, quantiles, share above a limit. */
struct Distances
{
  std::vector<double> values;

  double
  rms () const
  {
    double sum = 0.0;
    for (const double v : values)
      sum += v * v;
    return values.empty () ? 0.0 : std::sqrt (sum / static_cast<double> (values.size ()));
  }

  double
  quantile (double q) const
  {
    if (values.empty ())
      return 0.0;
    std::vector<double> sorted = values;
    const std::size_t k = static_cast<std::size_t> (q * static_cast<double> (sorted.size () - 1));
    std::nth_element (sorted.begin (), sorted.begin () + static_cast<std::ptrdiff_t> (k),
                      sorted.end ());
    return sorted[k];
  }
};

std::vector<Eigen::Vector3f>
pointsOf (const Cloud& cloud, const std::vector<int>& indices)
{
  std::vector<Eigen::Vector3f> points;
  points.reserve (indices.size ());
  for (const int i : indices) {
    const Eigen::Vector3f p = cloud[static_cast<std::size_t> (i)].getVector3fMap ();
    if (p.allFinite ())
      points.push_back (p);
  }
  return points;
}

/** The exact distance of every covered point of \a cloud (per \a symmetry) to \a truth. */
Distances
surfaceDistances (const Cloud& cloud, const pcl_symmetry::SymmetrySet& symmetry,
                  const pcl_symmetry::RayCaster& truth)
{
  std::vector<int> covered;
  for (const auto& set : symmetry.instance_sets)
    for (const auto& instance : set.instances)
      covered.insert (covered.end (), instance.point_indices.begin (), instance.point_indices.end ());
  Distances distances;
  distances.values.assign (covered.size (), 0.0);
#pragma omp parallel for schedule(dynamic, 1024)
  for (std::ptrdiff_t k = 0; k < static_cast<std::ptrdiff_t> (covered.size ()); ++k) {
    const Eigen::Vector3f p = cloud[static_cast<std::size_t> (covered[static_cast<std::size_t> (k)])].getVector3fMap ();
    pcl_symmetry::RayCaster::Closest nearest;
    distances.values[static_cast<std::size_t> (k)] =
        p.allFinite () && truth.closest (p.cast<double> (), nearest) ? nearest.distance : 1e30;
  }
  return distances;
}

/** Share of the points of \a from (per instance) with no point of the same instance of \a to
  * within \a reach. */
double
shareWithoutNeighbour (const Cloud& from, const pcl_symmetry::SymmetrySet& from_symmetry,
                       const Cloud& to, const pcl_symmetry::SymmetrySet& to_symmetry, double reach)
{
  std::size_t total = 0, alone = 0;
  std::vector<pcl_symmetry::PointKdTree::Match> found;
  const float reach2 = static_cast<float> (reach * reach);
  for (const auto& set : from_symmetry.instance_sets)
    for (const auto& instance : set.instances) {
      const std::vector<Eigen::Vector3f> points = pointsOf (from, instance.point_indices);
      const pcl_symmetry::Instance* other = to_symmetry.findInstance (instance.id);
      const std::vector<Eigen::Vector3f> others =
          other ? pointsOf (to, other->point_indices) : std::vector<Eigen::Vector3f> ();
      total += points.size ();
      if (others.empty ()) {
        alone += points.size ();
        continue;
      }
      const pcl_symmetry::PointKdTree tree (others);
      for (const Eigen::Vector3f& p : points)
        alone += tree.nearestKSearch (p, 1, found) == 0 || found[0].second > reach2 ? 1 : 0;
    }
  return total == 0 ? 0.0 : static_cast<double> (alone) / static_cast<double> (total);
}

/** One compression of \a cloud by \a symmetry at \a tolerance (0: automatic). */
struct Outcome
{
  double tolerance = 0.0;
  std::size_t pcd_bytes = 0, psym_bytes = 0, covered = 0, unrepresented = 0, urshape_points = 0,
              restored = 0;
  bool lossless = false;
  double compress_ms = 0.0, decompress_ms = 0.0;
  Cloud::Ptr cloud;
  pcl_symmetry::SymmetrySet symmetry;
};

Outcome
compressOnce (const Cloud::Ptr& cloud, const pcl_symmetry::SymmetrySet& symmetry, double tolerance)
{
  Outcome outcome;
  pcl_symmetry::SymmetryCompressor<pcl::PointXYZ> compressor;
  compressor.setInputCloud (cloud);
  compressor.setSymmetrySet (symmetry);
  compressor.setTolerance (tolerance);
  auto start = Clock::now ();
  const pcl_symmetry::CompressionResult result = compressor.compress ();
  if (!result.success) {
    std::fprintf (stderr, "bench_compression: compression failed\n");
    std::exit (1);
  }
  const std::string bytes = pcl_symmetry::encodePsym (result.data);
  outcome.compress_ms = msSince (start);
  start = Clock::now ();
  const pcl_symmetry::DecompressionResult<pcl::PointXYZ> restored =
      pcl_symmetry::SymmetryCompressor<pcl::PointXYZ>::decompress (pcl_symmetry::decodePsym (bytes));
  outcome.decompress_ms = msSince (start);
  if (!restored.success) {
    std::fprintf (stderr, "bench_compression: decompression failed\n");
    std::exit (1);
  }
  outcome.tolerance = result.tolerance;
  outcome.pcd_bytes = pcl_symmetry::binaryPcdSize (*cloud);
  outcome.psym_bytes = bytes.size ();
  outcome.covered = result.num_covered + result.num_unrepresented;
  outcome.urshape_points = result.num_urshape_points;
  outcome.restored = restored.cloud->size () - restored.num_uncovered;
  outcome.cloud = restored.cloud;
  outcome.symmetry = restored.symmetry;

  // Lossless: the uncovered input points come back bit-identical, in input order, among the
  // verbatim points (which also hold the instance points the urshape does not represent).
  std::vector<char> is_covered (cloud->size (), 0);
  std::size_t num_uncovered = 0;
  for (const auto& set : symmetry.instance_sets)
    for (const auto& instance : set.instances)
      for (const int i : instance.point_indices)
        is_covered[static_cast<std::size_t> (i)] = 1;
  std::size_t next = 0;
  outcome.lossless = true;
  for (std::size_t i = 0; i < cloud->size () && outcome.lossless; ++i) {
    if (is_covered[i])
      continue;
    ++num_uncovered;
    while (next < restored.num_uncovered &&
           std::memcmp ((*cloud)[i].data, (*restored.cloud)[next].data, 3 * sizeof (float)) != 0)
      ++next;
    outcome.lossless = next < restored.num_uncovered;
    ++next;
  }
  outcome.lossless = outcome.lossless &&
                     restored.num_uncovered == num_uncovered + result.num_unrepresented;
  outcome.unrepresented = result.num_unrepresented;
  return outcome;
}

std::vector<double>
tolerancesOf (const Cloud::Ptr& cloud, const pcl_symmetry::SymmetrySet& symmetry,
              const std::vector<double>& factors)
{
  // The automatic tolerance first; the factors scale it.
  const double automatic = compressOnce (cloud, symmetry, 0.0).tolerance;
  std::vector<double> tolerances;
  for (const double factor : factors)
    tolerances.push_back (factor * automatic);
  return tolerances;
}

void
generatedScene (std::size_t num_points, const std::vector<double>& factors)
{
  std::printf ("\n## facade, %zu points requested, seed 1\n\n", num_points);
  pcl_symmetry::FacadeParameters parameters; // the defaults of generateScene ("facade")
  parameters.num_points = num_points;
  const pcl_symmetry::GeneratedScene scene = pcl_symmetry::generateFacade (parameters);
  const pcl_symmetry::RayCaster truth = pcl_symmetry::facadeSurfaces (parameters);
  Cloud::Ptr cloud (new Cloud (pcl_symmetry::toXYZ (*scene.cloud)));
  const double s0 = pcl_symmetry::bench::medianSpacing (*cloud);

  auto start = Clock::now ();
  const pcl_symmetry::DetectionResult detection = pcl_symmetry::SymmetryDetector ().detect (
      pcl_symmetry::bench::scanWithoutNormals (*cloud, "generated facade"));
  const double detect_ms = msSince (start);
  std::printf ("%zu points, median spacing s0 %.4f m, range noise %.4f m; detection %.0f ms: "
               "%zu sets, %zu instances\n\n", cloud->size (), s0, parameters.range_noise,
               detect_ms, detection.symmetry.instance_sets.size (),
               detection.symmetry.numInstances ());

  std::printf ("| symmetry | tolerance m | covered %% | .psym bytes | ratio (PCD %s) | urshape "
               "points | kept verbatim of covered %% | uncovered lossless | noise level: input RMS m | restored RMS / p99 / "
               "max m | lost %% | new %% | compress / decompress ms | goal (ratio >= 5, RMS <= "
               "noise) |\n|---|---:|---:|---:|---:|---:|---:|---|---:|---|---:|---:|---|---|\n",
               "bytes");
  const std::pair<const char*, const pcl_symmetry::SymmetrySet*> sources[] = {
      {"true", &scene.truth}, {"detected", &detection.symmetry}};
  for (const auto& [name, symmetry] : sources) {
    if (symmetry->numInstances () == 0) {
      std::printf ("| %s | no instance | | | | | | | | | | | | |\n", name);
      continue;
    }
    const double noise_rms = surfaceDistances (*cloud, *symmetry, truth).rms ();
    for (const double tolerance : tolerancesOf (cloud, *symmetry, factors)) {
      const Outcome o = compressOnce (cloud, *symmetry, tolerance);
      const Distances restored = surfaceDistances (*o.cloud, o.symmetry, truth);
      const double lost = shareWithoutNeighbour (*cloud, *symmetry, *o.cloud, o.symmetry, 2.0 * s0);
      const double added = shareWithoutNeighbour (*o.cloud, o.symmetry, *cloud, *symmetry, 2.0 * s0);
      const double ratio = static_cast<double> (o.pcd_bytes) / static_cast<double> (o.psym_bytes);
      const bool pass = ratio >= 5.0 && restored.rms () <= noise_rms && o.lossless;
      std::printf ("| %s | %.4f | %.1f | %zu | %.2f (%zu) | %zu | %.1f | %s | %.5f | %.5f / %.4f / "
                   "%.3f | %.1f | %.1f | %.0f / %.0f | %s |\n",
                   name, o.tolerance,
                   100.0 * static_cast<double> (o.covered) / static_cast<double> (cloud->size ()),
                   o.psym_bytes, ratio, o.pcd_bytes, o.urshape_points,
                   100.0 * static_cast<double> (o.unrepresented) / static_cast<double> (std::max<std::size_t> (1, o.covered)),
                   o.lossless ? "yes" : "NO",
                   noise_rms, restored.rms (), restored.quantile (0.99), restored.quantile (1.0),
                   100.0 * lost, 100.0 * added, o.compress_ms, o.decompress_ms,
                   pass ? "PASS" : "MISS");
      std::fflush (stdout);
    }
  }
}

/** The table of a real scan compressed by \a symmetry at each tolerance. */
void
realTable (const Cloud::Ptr& cloud, const pcl_symmetry::SymmetrySet& symmetry,
           const std::vector<double>& factors)
{
  std::vector<Eigen::Vector3f> input_points;
  for (const auto& p : *cloud)
    input_points.emplace_back (p.x, p.y, p.z);
  std::printf ("| tolerance m | covered %% | .psym bytes | ratio (PCD bytes) | uncovered lossless "
               "| input -> restored RMS / max m | restored -> input RMS / max m |\n"
               "|---:|---:|---:|---:|---|---|---|\n");
  for (const double tolerance : tolerancesOf (cloud, symmetry, factors)) {
    const Outcome o = compressOnce (cloud, symmetry, tolerance);
    std::vector<Eigen::Vector3f> output_points;
    for (const auto& p : *o.cloud)
      output_points.emplace_back (p.x, p.y, p.z);
    const pcl_symmetry::ReconstructionError error = pcl_symmetry::measureReconstructionError (
        input_points, symmetry, output_points, o.symmetry);
    std::printf ("| %.4f | %.1f | %zu | %.2f (%zu) | %s | %.4f / %.3f | %.4f / %.3f |\n",
                 o.tolerance,
                 100.0 * static_cast<double> (o.covered) / static_cast<double> (cloud->size ()),
                 o.psym_bytes, static_cast<double> (o.pcd_bytes) / static_cast<double> (o.psym_bytes),
                 o.pcd_bytes, o.lossless ? "yes" : "NO", error.input_to_output.rms,
                 error.input_to_output.max, error.output_to_input.rms, error.output_to_input.max);
    std::fflush (stdout);
  }
}

} // namespace

int
main (int argc, char** argv)
{
  std::string scenes = "facade_250k,facade_1m,nuist_building_1,nuist_building_2,cgal_building";
  std::string data = PCL_SYMMETRY_BENCH_DATA_DIR;
  std::string factor_list = "0.5,1,2";
  std::string threads_text = "2";
  const int exit_code = pcl_symmetry::bench::parseOptions (
      argc, argv, "bench_compression",
      "usage: bench_compression [--scenes LIST] [--factors LIST] [--data DIR] [--threads N]\n"
      "  --factors: urshape tolerances as multiples of the automatic one (default 0.5,1,2)\n",
      {{"--scenes", &scenes}, {"--factors", &factor_list}, {"--data", &data}, {"--threads", &threads_text}});
  if (exit_code >= 0)
    return exit_code;
  const int threads = std::atoi (threads_text.c_str ());
  std::vector<double> factors;
  for (const std::string& factor : pcl_symmetry::bench::splitCommas (factor_list)) {
    const double value = std::atof (factor.c_str ());
    if (!(value > 0.0)) {
      std::fprintf (stderr, "bench_compression: --factors: %s is not a positive number\n",
                    factor.c_str ());
      return 2;
    }
    factors.push_back (value);
  }
  omp_set_num_threads (std::max (1, threads));
  std::printf ("bench_compression --scenes %s --factors %s --threads %d\n", scenes.c_str (),
               factor_list.c_str (), threads);
  const auto table = [&factors] (const Cloud::Ptr& cloud, const pcl_symmetry::SymmetrySet& symmetry) {
    realTable (cloud, symmetry, factors);
  };
  for (const std::string& scene : pcl_symmetry::bench::splitCommas (scenes)) {
    if (scene == "facade_250k")
      generatedScene (250000, factors);
    else if (scene == "facade_1m")
      generatedScene (1000000, factors);
    else if (scene == "nuist_building_1")
      pcl_symmetry::bench::measureRealScene (scene, data + "/facades/building_1_facade_1_labelled.xyz", true, table);
    else if (scene == "nuist_building_2")
      pcl_symmetry::bench::measureRealScene (scene, data + "/facades/building_2_facade_1_labelled.xyz", true, table);
    else if (scene == "cgal_building")
      pcl_symmetry::bench::measureRealScene (scene, data + "/facades/cgal_building.ply", false, table);
    else
      std::fprintf (stderr, "bench_compression: unknown scene %s, skipped\n", scene.c_str ());
    std::fflush (stdout);
  }
  return 0;
}
