/** \file urshape_builder.cpp  buildUrshape (): an instance set's points back in the urshape
  * frame, reconstructed (projected onto their common surface and resampled), merged on a voxel
  * grid, or the first instance as it is, then snapped to the encoding that will store them;
  * urshapeCoverage (): which urshape points each instance gets back. */

#include <pcl_symmetry/features/point_kdtree.h>
#include <pcl_symmetry/features/point_spacing.h>
#include <pcl_symmetry/filters/co_occurrence.h>
#include <pcl_symmetry/filters/surface_projection.h>
#include <pcl_symmetry/filters/urshape_builder.h>

#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace pcl_symmetry {

namespace {

using VoxelKey = std::array<std::int64_t, 3>;

struct VoxelKeyHash
{
  std::size_t
  operator() (const VoxelKey& key) const
  {
    std::uint64_t h = 1469598103934665603ull;
    for (const std::int64_t k : key) {
      h ^= static_cast<std::uint64_t> (k);
      h *= 1099511628211ull;
    }
    return static_cast<std::size_t> (h);
  }
};

struct Cell
{
  Eigen::Vector3d sum = Eigen::Vector3d::Zero ();
  std::array<double, 3> rgb{{0.0, 0.0, 0.0}};
  std::size_t count = 0;
  /** The instances (positions in the set) with a point in the cell, ascending, unique. */
  std::vector<std::uint32_t> instances;
};

/** A sample of the urshape before storing: position, colour. */
struct Sample
{
  Eigen::Vector3d position;
  std::array<std::uint8_t, 3> rgb;
};

/** The set's finite instance points in the urshape frame, with the instance (position in the
  * set) and the input index of each. */
struct FramedPoints
{
  std::vector<Eigen::Vector3f> positions;
  std::vector<int> instance_of;
  std::vector<int> source;
};

FramedPoints
pointsInUrshapeFrame (const InstanceSet& set, const std::vector<Eigen::Vector3f>& points)
{
  FramedPoints framed;
  for (std::size_t k = 0; k < set.instances.size (); ++k) {
    const Instance& instance = set.instances[k];
    const Eigen::Matrix4d inverse = instance.transform.inverse ();
    for (const int index : instance.point_indices) {
      const Eigen::Vector3f& p = points[static_cast<std::size_t> (index)];
      if (!p.allFinite ())
        continue;
      framed.positions.push_back (
          (inverse.topLeftCorner<3, 3> () * p.cast<double> () + inverse.topRightCorner<3, 1> ())
              .cast<float> ());
      framed.instance_of.push_back (static_cast<int> (k));
      framed.source.push_back (index);
    }
  }
  return framed;
}

std::vector<Sample>
mergedSamples (const InstanceSet& set, const std::vector<Eigen::Vector3f>& points,
               const std::vector<std::uint8_t>* rgb, const UrshapeOptions& options)
{
  const double voxel = options.voxel_size;
  std::unordered_map<VoxelKey, Cell, VoxelKeyHash> cells;
  const FramedPoints framed = pointsInUrshapeFrame (set, points);
  for (std::size_t i = 0; i < framed.positions.size (); ++i) {
    const std::size_t k = static_cast<std::size_t> (framed.instance_of[i]);
    const std::size_t index = static_cast<std::size_t> (framed.source[i]);
    const Eigen::Vector3d q = framed.positions[i].cast<double> ();
    const VoxelKey key{{static_cast<std::int64_t> (std::floor (q[0] / voxel)),
                        static_cast<std::int64_t> (std::floor (q[1] / voxel)),
                        static_cast<std::int64_t> (std::floor (q[2] / voxel))}};
    Cell& cell = cells[key];
    cell.sum += q;
    if (rgb)
      for (int c = 0; c < 3; ++c)
        cell.rgb[c] += (*rgb)[3 * index + c];
    ++cell.count;
    if (cell.instances.empty () || cell.instances.back () != k)
      cell.instances.push_back (static_cast<std::uint32_t> (k));
  }

  // Deterministic order: by voxel key.
  std::vector<VoxelKey> keys;
  keys.reserve (cells.size ());
  for (const auto& entry : cells)
    keys.push_back (entry.first);
  std::sort (keys.begin (), keys.end ());

  const std::size_t num_instances = set.instances.size ();
  const std::size_t required = std::max<std::size_t> (
      1, static_cast<std::size_t> (std::ceil (options.min_support * num_instances - 1e-9)));
  std::vector<std::size_t> stamp (num_instances, std::numeric_limits<std::size_t>::max ());
  std::vector<Sample> samples;
  samples.reserve (keys.size ());
  for (std::size_t c = 0; c < keys.size (); ++c) {
    const VoxelKey& key = keys[c];
    std::size_t support = 0;
    for (int dx = -1; dx <= 1 && support < required; ++dx)
      for (int dy = -1; dy <= 1 && support < required; ++dy)
        for (int dz = -1; dz <= 1 && support < required; ++dz) {
          const auto found = cells.find ({{key[0] + dx, key[1] + dy, key[2] + dz}});
          if (found == cells.end ())
            continue;
          for (const std::uint32_t k : found->second.instances)
            if (stamp[k] != c) {
              stamp[k] = c;
              ++support;
            }
        }
    if (support < required)
      continue;
    const Cell& cell = cells.at (key);
    Sample sample;
    sample.position = cell.sum / static_cast<double> (cell.count);
    for (int i = 0; i < 3; ++i)
      sample.rgb[i] = static_cast<std::uint8_t> (
          std::lround (cell.rgb[i] / static_cast<double> (cell.count)));
    samples.push_back (sample);
  }
  return samples;
}

std::vector<Sample>
reconstructedSamples (const InstanceSet& set, const std::vector<Eigen::Vector3f>& points,
                      const std::vector<std::uint8_t>* rgb, const UrshapeOptions& options,
                      double* noise_out)
{
  const FramedPoints framed = pointsInUrshapeFrame (set, points);
  // s0: the median spacing of the instance points as scanned.
  std::vector<Eigen::Vector3f> scanned;
  scanned.reserve (framed.source.size ());
  for (const int index : framed.source)
    scanned.push_back (points[static_cast<std::size_t> (index)]);
  double s0 = scanned.size () >= 2 ? medianPointSpacing (PointKdTree (std::move (scanned))) : 0.0;
  if (!(s0 > 0.0))
    s0 = options.voxel_size;

  // Co-occurrence (min support > 0): a point counts when enough instances see it.
  const int num_instances = static_cast<int> (set.instances.size ());
  std::vector<Eigen::Vector3f> kept;
  std::vector<int> kept_source;
  if (options.min_support > 0.0 && !framed.positions.empty ()) {
    const std::vector<int> counts =
        countCoOccurrence (framed.positions, framed.instance_of, num_instances, 2.0 * s0);
    const int needed = std::max (std::min (2, num_instances),
                                 static_cast<int> (std::ceil (options.min_support * num_instances - 1e-9)));
    for (std::size_t i = 0; i < counts.size (); ++i)
      if (counts[i] >= needed) {
        kept.push_back (framed.positions[i]);
        kept_source.push_back (framed.source[i]);
      }
  }
  else {
    kept = framed.positions;
    kept_source = framed.source;
  }
  if (kept.size () < 3)
    return {};

  const PointKdTree tree (kept);
  const double noise = estimateSurfaceNoise (tree);
  SurfaceProjectionOptions projection;
  projection.radius = 2.0 * s0;
  projection.residual_scale = std::max (2.5 * noise, 0.01 * s0);
  // The voxel centroids of the merged points, projected onto their surface: one projection per
  // urshape sample. Projecting every point first, as the reconstruction's denoising does, took
  // 4-5 x longer on the detector's 250k facade (its effect on the error was not measured
  // apart from the quantisation step, which changed with it).
  std::vector<SurfaceSample> merged (kept.size ());
  for (std::size_t i = 0; i < kept.size (); ++i) {
    merged[i].point = kept[i];
    merged[i].valid = true;
  }
  const std::vector<SurfaceSample> resampled = resampleSurface (
      tree, merged, options.voxel_size, 3.0 * std::max (noise, 0.003 * s0), projection);
  if (noise_out)
    *noise_out = noise;

  std::vector<Sample> samples;
  samples.reserve (resampled.size ());
  std::vector<PointKdTree::Match> found;
  for (const SurfaceSample& surface : resampled) {
    Sample sample;
    sample.position = surface.point.cast<double> ();
    sample.rgb = {{0, 0, 0}};
    if (rgb && tree.nearestKSearch (surface.point, 1, found) == 1) {
      const std::size_t index = static_cast<std::size_t> (kept_source[found[0].first]);
      for (int c = 0; c < 3; ++c)
        sample.rgb[c] = (*rgb)[3 * index + c];
    }
    samples.push_back (sample);
  }
  return samples;
}

std::vector<Sample>
firstInstanceSamples (const InstanceSet& set, const std::vector<Eigen::Vector3f>& points,
                      const std::vector<std::uint8_t>* rgb)
{
  std::vector<Sample> samples;
  if (set.instances.empty ())
    return samples;
  const Instance& first = set.instances.front ();
  const Eigen::Matrix4d inverse = first.transform.inverse ();
  for (const int index : first.point_indices) {
    const Eigen::Vector3f& p = points[static_cast<std::size_t> (index)];
    if (!p.allFinite ())
      continue;
    Sample sample;
    sample.position =
        inverse.topLeftCorner<3, 3> () * p.cast<double> () + inverse.topRightCorner<3, 1> ();
    for (int c = 0; c < 3; ++c)
      sample.rgb[c] = rgb ? (*rgb)[3 * static_cast<std::size_t> (index) + c] : 0;
    samples.push_back (sample);
  }
  return samples;
}

} // namespace

PsymUrshape
buildUrshape (const InstanceSet& set, const std::vector<Eigen::Vector3f>& points,
              const std::vector<std::uint8_t>* rgb, const UrshapeOptions& options)
{
  bool has_points = false;
  for (const Instance& instance : set.instances)
    for (const int index : instance.point_indices) {
      if (index < 0 || static_cast<std::size_t> (index) >= points.size ())
        throw std::invalid_argument ("instance " + std::to_string (instance.id) +
                                     ": point index " + std::to_string (index) +
                                     " is outside the cloud of " +
                                     std::to_string (points.size ()) + " points");
      has_points = true;
    }
  if (has_points && !(std::isfinite (options.voxel_size) && options.voxel_size > 0.0))
    throw std::invalid_argument ("set " + std::to_string (set.id) +
                                 ": the urshape voxel size must be > 0, got " +
                                 std::to_string (options.voxel_size));

  std::vector<Sample> samples;
  double noise = 0.0; // the set's noise, when reconstructed
  if (!has_points || options.mode == UrshapeMode::first_instance)
    samples = firstInstanceSamples (set, points, rgb);
  else if (options.mode == UrshapeMode::merged)
    samples = mergedSamples (set, points, rgb, options);
  else
    samples = reconstructedSamples (set, points, rgb, options, &noise);

  PsymUrshape urshape;
  urshape.set_id = static_cast<std::uint32_t> (set.id);
  urshape.name = set.name;
  Eigen::Vector3d low = Eigen::Vector3d::Constant (std::numeric_limits<double>::infinity ());
  Eigen::Vector3d high = -low;
  for (const Sample& sample : samples) {
    low = low.cwiseMin (sample.position);
    high = high.cwiseMax (sample.position);
  }
  urshape.origin = samples.empty () ? Eigen::Vector3d::Zero () : Eigen::Vector3d ((low + high) / 2.0);

  // The encoding: the one wanted, widened when the extent does not fit it.
  urshape.encoding = options.encoding;
  const bool integer =
      options.encoding == PsymEncoding::int16 || options.encoding == PsymEncoding::int32;
  if (integer) {
    // A quarter of the spacing; reconstructed, at most half the noise (quantisation RMS
    // step / sqrt (12) per axis: a seventh of the noise), so the denoised surface keeps its
    // accuracy.
    urshape.step = options.voxel_size / 4.0;
    if (noise > 0.0)
      urshape.step = std::min (urshape.step, noise / 2.0);
    if (!(urshape.step > 0.0))
      urshape.encoding = PsymEncoding::float32;
    else {
      const double reach =
          samples.empty () ? 0.0 : ((high - low) / 2.0).maxCoeff () / urshape.step + 1.0;
      if (urshape.encoding == PsymEncoding::int16 && reach > 32767.0)
        urshape.encoding = PsymEncoding::int32;
      if (urshape.encoding == PsymEncoding::int32 &&
          reach > static_cast<double> (std::numeric_limits<std::int32_t>::max ()))
        urshape.encoding = PsymEncoding::float64;
    }
  }
  if (urshape.encoding == PsymEncoding::float32 || urshape.encoding == PsymEncoding::float64)
    urshape.step = 0.0;

  urshape.points.reserve (samples.size ());
  for (const Sample& sample : samples) {
    urshape.points.push_back (sample.position);
    if (rgb)
      urshape.rgb.insert (urshape.rgb.end (), sample.rgb.begin (), sample.rgb.end ());
  }
  snapToEncoding (urshape);
  return urshape;
}

UrshapeCoverage
urshapeCoverage (const InstanceSet& set, const std::vector<Eigen::Vector3f>& points,
                 const PsymUrshape& urshape, double spacing)
{
  if (!(std::isfinite (spacing) && spacing > 0.0))
    throw std::invalid_argument ("set " + std::to_string (set.id) +
                                 ": the urshape spacing must be > 0, got " + std::to_string (spacing));
  const FramedPoints framed = pointsInUrshapeFrame (set, points);
  std::vector<Eigen::Vector3f> shape;
  shape.reserve (urshape.points.size ());
  for (const Eigen::Vector3d& u : urshape.points)
    shape.push_back (u.cast<float> ());

  UrshapeCoverage coverage;
  coverage.restore.assign (set.instances.size (), std::vector<std::uint8_t> (shape.size (), 0));
  std::vector<PointKdTree::Match> found;
  for (std::size_t k = 0; k < set.instances.size (); ++k) {
    std::vector<Eigen::Vector3f> own;
    std::vector<int> own_source;
    for (std::size_t i = 0; i < framed.positions.size (); ++i)
      if (framed.instance_of[i] == static_cast<int> (k)) {
        own.push_back (framed.positions[i]);
        own_source.push_back (framed.source[i]);
      }
    if (own.empty ())
      continue;
    const PointKdTree own_tree (own);
    const double own_spacing = own.size () >= 2 ? medianPointSpacing (own_tree) : 0.0;
    const double radius = 1.5 * std::max (spacing, own_spacing);
    const float squared_radius = static_cast<float> (radius * radius);
    std::vector<Eigen::Vector3f> restored;
    for (std::size_t u = 0; u < shape.size (); ++u)
      if (own_tree.nearestKSearch (shape[u], 1, found) == 1 && found[0].second <= squared_radius) {
        coverage.restore[k][u] = 1;
        restored.push_back (shape[u]);
      }
    if (restored.empty ()) {
      coverage.unrepresented.insert (coverage.unrepresented.end (), own_source.begin (),
                                     own_source.end ());
      continue;
    }
    const PointKdTree restored_tree (restored);
    const float squared_spacing = static_cast<float> (spacing * spacing);
    for (std::size_t i = 0; i < own.size (); ++i)
      if (restored_tree.nearestKSearch (own[i], 1, found) == 0 || found[0].second > squared_spacing)
        coverage.unrepresented.push_back (own_source[i]);
  }
  std::sort (coverage.unrepresented.begin (), coverage.unrepresented.end ());
  coverage.unrepresented.erase (
      std::unique (coverage.unrepresented.begin (), coverage.unrepresented.end ()),
      coverage.unrepresented.end ());
  return coverage;
}

} // namespace pcl_symmetry
