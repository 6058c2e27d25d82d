/** \file bench_reconstruction.cpp  Issue #6 benchmark: SymmetricReconstruction (thesis ch. 2.9.2)
  * measured against ground truth, with its time.
  *
  * Generated facades (250k and 1M points, the true symmetry set): the true surface of a set is
  * the generator's own geometry (facadeSurfaces) of the set's reference instance, and a
  * point's distance to it is exact (RayCaster::closest), measured in the urshape frame: every
  * instance has the whole element, the parts only other windows see included. (A sampled
  * surface, the facade scanned with 4 x the points, missed the shop windows' horizontal faces
  * that the scanner sees at a grazing elevation of 0.5 .. 7 degrees: one scan line or two per
  * face, so the noise-free scan was up to 5.7 cm from it.) Printed:
  *  - sanity: the noise-free scan's instance points' distance to the true surface (~0);
  *  - denoise: RMS distance of the instance points, input and output, and the goal
  *    ratio >= sqrt (N) / 2 (N = instances of the set); also for pcl::MovingLeastSquares
  *    (order 2, same radius) on the same merged points, and for a plane instead of the
  *    quadratic;
  *  - fill: the true instance surface hidden by the occluders (samples of the facade scanned
  *    with 4 x the points, without noise, tree and car, with no input point of that instance
  *    within 2 s0) and the share of it that gets an output point within 2 s0; the new points'
  *    distance to the true surface against 3 x the noise, and where the far ones are;
  *  - superres: median spacing of the top-floor windows before and after, against the
  *    best-sampled instance's input spacing.
  * Real scans (NUIST facades, CGAL building; the detector's symmetry set and, for the NUIST
  * scans, their labelled windows and doors with ICP transforms): instances, density
  * (median spacing per instance before / after superres) and coverage (share of the
  * superres urshape of each instance with a point of that instance within 2 s0, before and
  * after fill), plus times.
  *
  *   bench_reconstruction [--scenes facade_250k,facade_1m,nuist_building_1,nuist_building_2,
  *                         cgal_building] [--data DIR] [--threads N]
  */

#include "bench_common.h"
#include "labelled_symmetry.h"

#define PCL_NO_PRECOMPILE
#include <pcl/surface/mls.h>
#undef PCL_NO_PRECOMPILE

#include <pcl_symmetry/detection/symmetry_detector.h>
#include <pcl_symmetry/features/point_kdtree.h>
#include <pcl_symmetry/features/point_spacing.h>
#include <pcl_symmetry/filters/symmetric_reconstruction.h>
#include <pcl_symmetry/generation/facade_generator.h>
#include <pcl_symmetry/generation/ray_caster.h>
#include <pcl_symmetry/io/scan.h>
#include <pcl_symmetry/io/scan_io.h>

#include <pcl/common/io.h>
#include <pcl/search/kdtree.h>

#include <omp.h>

#include <algorithm>
#include <memory>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;
using Cloud = pcl::PointCloud<pcl::PointXYZ>;

double
msSince (Clock::time_point start)
{
  return std::chrono::duration<double, std::milli> (Clock::now () - start).count ();
}

Eigen::Vector3d
toUrshape (const pcl_symmetry::Instance& instance, const Eigen::Vector3f& p)
{
  const Eigen::Matrix3d a = instance.transform.topLeftCorner<3, 3> ();
  return a.inverse () * (p.cast<double> () - instance.transform.topRightCorner<3, 1> ());
}

/** The true surface of one instance set, in its urshape frame: the generator's surfaces of
  * the set's reference instance (the urshape frame is the reference's placement). */
struct TrueSurface
{
  const pcl_symmetry::RayCaster* surfaces = nullptr;
  /** The reference instance's id, its surfaces' label. */
  int label = 0;

  /** \return the exact distance from \a u (urshape frame) to the surface. */
  double
  distance (const Eigen::Vector3d& u) const
  {
    pcl_symmetry::RayCaster::Closest nearest;
    return surfaces->closest (u, nearest, label) ? nearest.distance : 1e30;
  }

  /** \return the nearest surface point to \a u, in the urshape frame. */
  Eigen::Vector3d
  nearestPoint (const Eigen::Vector3d& u) const
  {
    pcl_symmetry::RayCaster::Closest nearest;
    surfaces->closest (u, nearest, label);
    return nearest.point;
  }
};

struct Stats
{
  std::vector<double> values;
  void
  add (double v)
  {
    values.push_back (v);
  }
  double
  rms () const
  {
    double sum = 0.0;
    for (double v : values)
      sum += v * v;
    return values.empty () ? 0.0 : std::sqrt (sum / static_cast<double> (values.size ()));
  }
  double
  quantile (double q)
  {
    if (values.empty ())
      return 0.0;
    std::vector<double> sorted = values;
    std::sort (sorted.begin (), sorted.end ());
    return sorted[static_cast<std::size_t> (q * static_cast<double> (sorted.size () - 1))];
  }
  double
  fractionBelow (double limit) const
  {
    std::size_t count = 0;
    for (double v : values)
      count += v <= limit ? 1 : 0;
    return values.empty () ? 1.0 : static_cast<double> (count) / static_cast<double> (values.size ());
  }
};

double
medianSpacingOf (const std::vector<Eigen::Vector3f>& points)
{
  if (points.size () < 2)
    return 0.0;
  return pcl_symmetry::medianPointSpacing (pcl_symmetry::PointKdTree (points));
}

template <typename PointT>
std::vector<Eigen::Vector3f>
instancePoints (const pcl::PointCloud<PointT>& cloud, const std::vector<int>& indices)
{
  std::vector<Eigen::Vector3f> points;
  for (int i : indices) {
    const PointT& p = cloud[static_cast<std::size_t> (i)];
    if (std::isfinite (p.x) && std::isfinite (p.y) && std::isfinite (p.z))
      points.emplace_back (p.x, p.y, p.z);
  }
  return points;
}

/** RMS distance to the true surface of the instance points of \a cloud per \a symmetry. */
template <typename PointT>
Stats
surfaceDistances (const pcl::PointCloud<PointT>& cloud, const pcl_symmetry::SymmetrySet& symmetry,
                  const std::vector<TrueSurface>& truth, const std::vector<std::uint8_t>* is_new,
                  int want_new, int only_set = -1)
{
  Stats stats;
  for (std::size_t s = 0; s < symmetry.instance_sets.size (); ++s)
    if (only_set < 0 || static_cast<int> (s) == only_set)
    for (const auto& instance : symmetry.instance_sets[s].instances)
      for (int i : instance.point_indices) {
        if (is_new && want_new >= 0 && (*is_new)[static_cast<std::size_t> (i)] != want_new)
          continue;
        const PointT& p = cloud[static_cast<std::size_t> (i)];
        if (!std::isfinite (p.x))
          continue;
        stats.add (truth[s].distance (toUrshape (instance, Eigen::Vector3f (p.x, p.y, p.z))));
      }
  return stats;
}

/** pcl::MovingLeastSquares (order 2, radius h) on each set's merged urshape points, mapped back:
  * the RMS distance to the true surface of the projected instance points. */
double
pclMlsRms (const Cloud& cloud, const pcl_symmetry::SymmetrySet& symmetry,
           const std::vector<TrueSurface>& truth, double h, double& ms)
{
  const auto start = Clock::now ();
  Stats stats;
  for (std::size_t s = 0; s < symmetry.instance_sets.size (); ++s) {
    Cloud::Ptr merged (new Cloud);
    std::vector<const pcl_symmetry::Instance*> owner;
    for (const auto& instance : symmetry.instance_sets[s].instances)
      for (int i : instance.point_indices) {
        const Eigen::Vector3d u =
            toUrshape (instance, cloud[static_cast<std::size_t> (i)].getVector3fMap ());
        merged->push_back (pcl::PointXYZ (static_cast<float> (u.x ()), static_cast<float> (u.y ()),
                                          static_cast<float> (u.z ())));
        owner.push_back (&instance);
      }
    pcl::MovingLeastSquares<pcl::PointXYZ, pcl::PointXYZ> mls;
    mls.setInputCloud (merged);
    mls.setSearchMethod (pcl::search::KdTree<pcl::PointXYZ>::Ptr (new pcl::search::KdTree<pcl::PointXYZ>));
    mls.setSearchRadius (h);
    mls.setPolynomialOrder (2);
    mls.setComputeNormals (false);
    mls.setNumberOfThreads (static_cast<unsigned int> (omp_get_max_threads ()));
    Cloud projected;
    mls.process (projected);
    // The projected points are in the urshape frame already.
    for (const pcl::PointXYZ& p : projected)
      stats.add (truth[s].distance (p.getVector3fMap ().cast<double> ()));
  }
  ms = msSince (start);
  return stats.rms ();
}

pcl_symmetry::ReconstructionResult<pcl::PointXYZ>
run (const Cloud::Ptr& cloud, const pcl_symmetry::SymmetrySet& symmetry,
     pcl_symmetry::ReconstructionMode mode, double& ms, int order = 2, double radius = 0.0)
{
  pcl_symmetry::SymmetricReconstruction<pcl::PointXYZ> reconstruction;
  reconstruction.setInputCloud (cloud);
  reconstruction.setSymmetrySet (symmetry);
  reconstruction.setMode (mode);
  reconstruction.setPolynomialOrder (order);
  if (radius > 0.0)
    reconstruction.setSearchRadius (radius);
  const auto start = Clock::now ();
  pcl_symmetry::ReconstructionResult<pcl::PointXYZ> result = reconstruction.reconstruct ();
  ms = msSince (start);
  if (!result.success) {
    std::fprintf (stderr, "bench_reconstruction: reconstruction failed\n");
    std::exit (1);
  }
  return result;
}

void
generatedScene (std::size_t num_points, bool variants)
{
  std::printf ("\n## facade, %zu points requested, true symmetry set\n\n", num_points);
  auto start = Clock::now ();
  pcl_symmetry::FacadeParameters parameters; // the defaults of generateScene ("facade")
  parameters.num_points = num_points;
  const pcl_symmetry::GeneratedScene scene = pcl_symmetry::generateFacade (parameters);
  // The true surface; the same scan without noise (its check); the facade scanned with 4 x
  // the points, without noise and occluders (the samples of the hidden surface).
  const pcl_symmetry::RayCaster surfaces = pcl_symmetry::facadeSurfaces (parameters);
  pcl_symmetry::FacadeParameters noise_free_parameters = parameters;
  noise_free_parameters.range_noise = 0.0;
  const pcl_symmetry::GeneratedScene noise_free = pcl_symmetry::generateFacade (noise_free_parameters);
  pcl_symmetry::FacadeParameters clean_parameters = noise_free_parameters;
  clean_parameters.num_points = 4 * num_points;
  clean_parameters.tree = false;
  clean_parameters.car = false;
  const pcl_symmetry::GeneratedScene clean = pcl_symmetry::generateFacade (clean_parameters);
  const double noise_sigma = parameters.range_noise;
  Cloud::Ptr cloud (new Cloud);
  pcl::copyPointCloud (*scene.cloud, *cloud);
  const pcl_symmetry::SymmetrySet& symmetry = scene.truth;

  std::vector<TrueSurface> truth (symmetry.instance_sets.size ());
  for (std::size_t s = 0; s < symmetry.instance_sets.size (); ++s) {
    truth[s].surfaces = &surfaces;
    truth[s].label = symmetry.instance_sets[s].instances.front ().id;
  }
  std::printf ("scan: %zu points, %zu sets (", cloud->size (), symmetry.instance_sets.size ());
  for (const auto& set : symmetry.instance_sets)
    std::printf (" %s: %zu instances", set.name.c_str (), set.instances.size ());
  std::printf (" ); setup (generation of scan and true surface) %.0f ms\n\n", msSince (start));

  // Denoise.
  double ms = 0.0;
  const auto denoised = run (cloud, symmetry, pcl_symmetry::ReconstructionMode::denoise, ms);
  Stats input_distances = surfaceDistances (*cloud, symmetry, truth, nullptr, -1);
  const double input_rms = input_distances.rms ();
  const double output_rms =
      surfaceDistances (*denoised.cloud, denoised.symmetry, truth, nullptr, -1).rms ();
  std::size_t smallest_set = 1000000;
  for (const auto& set : symmetry.instance_sets)
    smallest_set = std::min (smallest_set, set.instances.size ());
  const double goal = std::sqrt (static_cast<double> (smallest_set)) / 2.0;
  std::printf ("input spacing s0 %.4f m, support radius %.4f m, MLS radius %.4f m, noise "
               "estimate per set:", denoised.input_spacing, denoised.support_radius,
               denoised.search_radius);
  for (double noise : denoised.noise)
    std::printf (" %.4f", noise);
  std::printf (" m (true range noise %.4f)\n\n", noise_sigma);
  std::printf ("| step | result | goal | check | time |\n|---|---|---|---|---|\n");
  // Sanity: the noise-free scan is on the true surface (up to float rounding).
  Stats noise_free_distances = surfaceDistances (*noise_free.cloud, noise_free.truth, truth, nullptr, -1);
  constexpr double kOnSurface = 1e-5;
  std::printf ("| sanity: noise-free scan's instance points to the true surface | %zu points: RMS "
               "%.1e, max %.1e m | max <= %.0e m (float rounding) | %s | |\n",
               noise_free_distances.values.size (), noise_free_distances.rms (),
               noise_free_distances.quantile (1.0), kOnSurface,
               noise_free_distances.quantile (1.0) <= kOnSurface ? "PASS" : "MISS");
  std::printf ("| denoise, quadratic (ours) | RMS to true surface %.5f -> %.5f m, %.2fx better, "
               "%zu outliers dropped | >= %.2fx (sqrt(%zu)/2) | %s | %.0f ms |\n",
               input_rms, output_rms, input_rms / output_rms, denoised.num_outliers, goal,
               smallest_set, input_rms / output_rms >= goal ? "PASS" : "MISS", ms);
  for (std::size_t s = 0; s < symmetry.instance_sets.size (); ++s) {
    const double in = surfaceDistances (*cloud, symmetry, truth, nullptr, -1, static_cast<int> (s)).rms ();
    const double out = surfaceDistances (*denoised.cloud, denoised.symmetry, truth, nullptr, -1,
                                         static_cast<int> (s)).rms ();
    const std::size_t m = symmetry.instance_sets[s].instances.size ();
    const double set_goal = std::sqrt (static_cast<double> (m)) / 2.0;
    std::printf ("| denoise, set %s (%zu instances) | RMS %.5f -> %.5f m, %.2fx | >= %.2fx | %s | |\n",
                 symmetry.instance_sets[s].name.c_str (), m, in, out, in / out, set_goal,
                 in / out >= set_goal ? "PASS" : "MISS");
  }
  if (variants) {
    double plane_ms = 0.0;
    const auto plane = run (cloud, symmetry, pcl_symmetry::ReconstructionMode::denoise, plane_ms, 1);
    const double plane_rms =
        surfaceDistances (*plane.cloud, plane.symmetry, truth, nullptr, -1).rms ();
    std::printf ("| denoise, plane (ours, order 1) | RMS %.5f m, %.2fx | | | %.0f ms |\n",
                 plane_rms, input_rms / plane_rms, plane_ms);
    for (double factor : {1.5, 3.0}) {
      double radius_ms = 0.0;
      const auto other = run (cloud, symmetry, pcl_symmetry::ReconstructionMode::denoise,
                              radius_ms, 2, factor * denoised.input_spacing);
      const double other_rms =
          surfaceDistances (*other.cloud, other.symmetry, truth, nullptr, -1).rms ();
      std::printf ("| denoise, quadratic (ours), radius %.1f s0 | RMS %.5f m, %.2fx | | | %.0f "
                   "ms |\n", factor, other_rms, input_rms / other_rms, radius_ms);
    }
    double mls_ms = 0.0;
    const double mls_rms = pclMlsRms (*cloud, symmetry, truth, denoised.search_radius, mls_ms);
    std::printf ("| denoise, pcl::MovingLeastSquares order 2 (no outlier test) | RMS %.5f m, "
                 "%.2fx | | | %.0f ms |\n", mls_rms, input_rms / mls_rms, mls_ms);
  }

  // Fill: the hidden true surface and its coverage; the new points' accuracy.
  const auto filled = run (cloud, symmetry, pcl_symmetry::ReconstructionMode::fill, ms);
  const double s0 = denoised.input_spacing;
  const float reach2 = static_cast<float> (4.0 * s0 * s0);
  std::size_t hidden = 0, recovered = 0;
  // Of the hidden samples not recovered: how many the input of too few instances sees (fewer
  // than the co-occurrence threshold within 2 s0 at the same urshape location).
  const double min_support = pcl_symmetry::SymmetricReconstruction<pcl::PointXYZ> ().getMinSupport ();
  std::size_t missed_unseen = 0;
  std::vector<pcl_symmetry::PointKdTree::Match> found;
  for (std::size_t s = 0; s < symmetry.instance_sets.size (); ++s) {
    const auto& instances = symmetry.instance_sets[s].instances;
    std::vector<std::unique_ptr<pcl_symmetry::PointKdTree>> input_trees;
    for (const auto& instance : instances)
      input_trees.emplace_back (new pcl_symmetry::PointKdTree (instancePoints (*cloud, instance.point_indices)));
    const std::size_t needed = std::max (std::min<std::size_t> (2, instances.size ()),
                                         static_cast<std::size_t> (std::ceil (min_support * static_cast<double> (instances.size ()) - 1e-9)));
    for (std::size_t j = 0; j < instances.size (); ++j) {
      const auto& clean_instance = clean.truth.instance_sets[s].instances[j];
      const pcl_symmetry::PointKdTree& input_tree = *input_trees[j];
      const pcl_symmetry::PointKdTree output_tree (
          instancePoints (*filled.cloud, filled.symmetry.instance_sets[s].instances[j].point_indices));
      const Eigen::Matrix4d to_urshape = instances[j].transform.inverse ();
      for (int i : clean_instance.point_indices) {
        const Eigen::Vector3f p = (*clean.cloud)[static_cast<std::size_t> (i)].getVector3fMap ();
        if (input_tree.nearestKSearch (p, 1, found) == 1 && found[0].second <= reach2)
          continue;
        ++hidden;
        if (output_tree.nearestKSearch (p, 1, found) == 1 && found[0].second <= reach2) {
          ++recovered;
          continue;
        }
        const Eigen::Vector4d u = to_urshape * Eigen::Vector4d (p.x (), p.y (), p.z (), 1.0);
        std::size_t seen = 0;
        for (std::size_t k = 0; k < instances.size (); ++k) {
          const Eigen::Vector4d q = instances[k].transform * u;
          seen += input_trees[k]->nearestKSearch (q.head<3> ().cast<float> (), 1, found) == 1 &&
                  found[0].second <= reach2;
        }
        missed_unseen += seen < needed;
      }
    }
  }
  Stats fresh = surfaceDistances (*filled.cloud, filled.symmetry, truth, &filled.is_new, 1);
  const double coverage = hidden ? static_cast<double> (recovered) / static_cast<double> (hidden) : 1.0;
  std::printf ("| fill: hidden true instance surface covered again (within 2 s0) | %zu of %zu "
               "true samples, %.1f %% | >= 90 %% | %s | %.0f ms |\n",
               recovered, hidden, 100.0 * coverage, coverage >= 0.9 ? "PASS" : "MISS", ms);
  std::printf ("| fill: hidden samples not covered, seen by fewer instances than the co-occurrence "
               "threshold max (2, ceil (%.2f M)) | %zu of %zu | | | |\n", min_support, missed_unseen,
               hidden - recovered);
  std::printf ("| fill: new points' distance to the true surface | %zu new points: RMS %.5f, "
               "p99 %.5f, p99.9 %.5f, max %.5f m; %.2f %% within 3 x noise | max <= %.4f m | %s | |\n",
               fresh.values.size (), fresh.rms (), fresh.quantile (0.99), fresh.quantile (0.999),
               fresh.quantile (1.0),
               100.0 * fresh.fractionBelow (3.0 * noise_sigma), 3.0 * noise_sigma,
               fresh.quantile (1.0) <= 3.0 * noise_sigma ? "PASS" : "MISS");
  // The far new points: how many, from how many urshape locations (the fill adds one point to
  // every instance that misses it), and the farthest locations' nearest true surface points.
  for (std::size_t s = 0; s < filled.symmetry.instance_sets.size (); ++s) {
    std::size_t far = 0;
    std::set<std::tuple<long, long, long>> locations; // 1 mm cells
    std::vector<std::pair<double, Eigen::Vector3d>> farthest;
    for (const auto& instance : filled.symmetry.instance_sets[s].instances)
      for (int i : instance.point_indices) {
        if (!filled.is_new[static_cast<std::size_t> (i)])
          continue;
        const Eigen::Vector3d u =
            toUrshape (instance, (*filled.cloud)[static_cast<std::size_t> (i)].getVector3fMap ());
        const double d = truth[s].distance (u);
        if (d <= 3.0 * noise_sigma)
          continue;
        ++far;
        const auto cell = std::make_tuple (std::lround (1e3 * u.x ()), std::lround (1e3 * u.y ()),
                                           std::lround (1e3 * u.z ()));
        if (locations.insert (cell).second)
          farthest.emplace_back (d, truth[s].nearestPoint (u));
      }
    std::sort (farthest.begin (), farthest.end (),
               [] (const auto& a, const auto& b) { return a.first > b.first; });
    std::printf ("| fill, set %s: new points beyond 3 x noise | %zu, at %zu urshape locations",
                 symmetry.instance_sets[s].name.c_str (), far, locations.size ());
    for (std::size_t k = 0; k < std::min<std::size_t> (farthest.size (), 5); ++k)
      std::printf ("%s %.4f m from (%.3f %.3f %.3f)",
                   k == 0 ? "; nearest true surface points (on the reference window, m):" : ",",
                   farthest[k].first, farthest[k].second.x (), farthest[k].second.y (),
                   farthest[k].second.z ());
    std::printf (" | | | |\n");
  }

  // Superres: the top-floor windows' spacing against the best-sampled instance's.
  const auto dense = run (cloud, symmetry, pcl_symmetry::ReconstructionMode::superres, ms);
  const auto& windows = symmetry.instance_sets[0];
  double best = 1e30;
  for (const auto& instance : windows.instances)
    best = std::min (best, medianSpacingOf (instancePoints (*cloud, instance.point_indices)));
  const std::size_t columns = 5; // FacadeParameters::columns default: the last row is the top floor
  double before = 0.0, after = 0.0, worst_after = 0.0;
  std::size_t points_before = 0, points_after = 0;
  for (std::size_t j = windows.instances.size () - columns; j < windows.instances.size (); ++j) {
    const auto input_points = instancePoints (*cloud, windows.instances[j].point_indices);
    const auto output_points =
        instancePoints (*dense.cloud, dense.symmetry.instance_sets[0].instances[j].point_indices);
    before += medianSpacingOf (input_points) / columns;
    const double spacing_after = medianSpacingOf (output_points);
    after += spacing_after / columns;
    worst_after = std::max (worst_after, spacing_after);
    points_before += input_points.size ();
    points_after += output_points.size ();
  }
  const double superres_rms =
      surfaceDistances (*dense.cloud, dense.symmetry, truth, nullptr, -1).rms ();
  std::printf ("| superres: top-floor %s median spacing | %.4f -> %.4f m (worst %.4f), %zu -> "
               "%zu points; target spacing %.4f; RMS to true surface %.5f m | <= best-sampled "
               "instance's %.4f m | %s | %.0f ms |\n",
               windows.name.c_str (), before, after, worst_after, points_before, points_after,
               dense.spacing, superres_rms, best, worst_after <= 1.05 * best ? "PASS" : "MISS", ms);
}

/** Density and coverage of a real scan reconstructed by \a symmetry (no true surface). */
void
realMeasures (const Cloud::Ptr& cloud, const pcl_symmetry::SymmetrySet& symmetry)
{
  double denoise_ms = 0.0, fill_ms = 0.0, superres_ms = 0.0;
  const auto denoised = run (cloud, symmetry, pcl_symmetry::ReconstructionMode::denoise, denoise_ms);
  const auto filled = run (cloud, symmetry, pcl_symmetry::ReconstructionMode::fill, fill_ms);
  const auto dense = run (cloud, symmetry, pcl_symmetry::ReconstructionMode::superres, superres_ms);
  const double s0 = denoised.input_spacing;
  const float reach2 = static_cast<float> (4.0 * s0 * s0);
  std::vector<pcl_symmetry::PointKdTree::Match> found;
  Stats spacing_before, spacing_after, coverage_before, coverage_after;
  for (std::size_t s = 0; s < symmetry.instance_sets.size (); ++s)
    for (std::size_t j = 0; j < symmetry.instance_sets[s].instances.size (); ++j) {
      const auto input_points = instancePoints (*cloud, symmetry.instance_sets[s].instances[j].point_indices);
      const auto fill_points =
          instancePoints (*filled.cloud, filled.symmetry.instance_sets[s].instances[j].point_indices);
      const auto dense_points =
          instancePoints (*dense.cloud, dense.symmetry.instance_sets[s].instances[j].point_indices);
      spacing_before.add (medianSpacingOf (input_points));
      spacing_after.add (medianSpacingOf (dense_points));
      if (dense_points.empty () || input_points.empty () || fill_points.empty ())
        continue;
      const pcl_symmetry::PointKdTree input_tree (input_points), fill_tree (fill_points);
      std::size_t covered_before = 0, covered_after = 0;
      for (const auto& p : dense_points) {
        covered_before += input_tree.nearestKSearch (p, 1, found) == 1 && found[0].second <= reach2;
        covered_after += fill_tree.nearestKSearch (p, 1, found) == 1 && found[0].second <= reach2;
      }
      coverage_before.add (static_cast<double> (covered_before) / static_cast<double> (dense_points.size ()));
      coverage_after.add (static_cast<double> (covered_after) / static_cast<double> (dense_points.size ()));
    }
  std::printf ("s0 %.4f m; noise estimate per set:", s0);
  for (double noise : denoised.noise)
    std::printf (" %.4f", noise);
  std::printf (" m\n\n| measure | before | after | time |\n|---|---|---|---|\n");
  std::printf ("| denoise: outliers dropped | | %zu of %zu instance points | %.0f ms |\n",
               denoised.num_outliers, cloud->size () - denoised.num_untouched, denoise_ms);
  std::printf ("| superres: median spacing per instance (median / worst) | %.4f / %.4f m | %.4f "
               "/ %.4f m (target %.4f) | %.0f ms |\n",
               spacing_before.quantile (0.5), spacing_before.quantile (1.0),
               spacing_after.quantile (0.5), spacing_after.quantile (1.0), dense.spacing,
               superres_ms);
  std::printf ("| fill: coverage of the urshape per instance (mean / worst) | %.1f / %.1f %% | "
               "%.1f / %.1f %% (%zu new points) | %.0f ms |\n",
               100.0 * std::accumulate (coverage_before.values.begin (), coverage_before.values.end (), 0.0) /
                   std::max<std::size_t> (1, coverage_before.values.size ()),
               100.0 * coverage_before.quantile (0.0),
               100.0 * std::accumulate (coverage_after.values.begin (), coverage_after.values.end (), 0.0) /
                   std::max<std::size_t> (1, coverage_after.values.size ()),
               100.0 * coverage_after.quantile (0.0), filled.num_new, fill_ms);
}


} // namespace

int
main (int argc, char** argv)
{
  std::string scenes = "facade_250k,facade_1m,nuist_building_1,nuist_building_2,cgal_building";
  std::string data = PCL_SYMMETRY_BENCH_DATA_DIR;
  std::string threads_text = "2";
  const int exit_code = pcl_symmetry::bench::parseOptions (
      argc, argv, "bench_reconstruction",
      "usage: bench_reconstruction [--scenes LIST] [--data DIR] [--threads N]\n",
      {{"--scenes", &scenes}, {"--data", &data}, {"--threads", &threads_text}});
  if (exit_code >= 0)
    return exit_code;
  const int threads = std::atoi (threads_text.c_str ());
  omp_set_num_threads (std::max (1, threads));
  std::stringstream list (scenes);
  std::string scene;
  while (std::getline (list, scene, ',')) {
    if (scene == "facade_250k")
      generatedScene (250000, true);
    else if (scene == "facade_1m")
      generatedScene (1000000, false);
    else if (scene == "nuist_building_1")
      pcl_symmetry::bench::measureRealScene (scene, data + "/facades/building_1_facade_1_labelled.xyz", true, realMeasures);
    else if (scene == "nuist_building_2")
      pcl_symmetry::bench::measureRealScene (scene, data + "/facades/building_2_facade_1_labelled.xyz", true, realMeasures);
    else if (scene == "cgal_building")
      pcl_symmetry::bench::measureRealScene (scene, data + "/facades/cgal_building.ply", false, realMeasures);
    else
      std::fprintf (stderr, "bench_reconstruction: unknown scene %s, skipped\n", scene.c_str ());
    std::fflush (stdout);
  }
  return 0;
}
