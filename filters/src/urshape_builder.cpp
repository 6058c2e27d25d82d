/** \file urshape_builder.cpp  buildUrshape (): an instance set's points back in the urshape
  * frame, merged on a voxel grid (or the first instance as it is), then snapped to the
  * encoding that will store them. */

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

std::vector<Sample>
mergedSamples (const InstanceSet& set, const std::vector<Eigen::Vector3f>& points,
               const std::vector<std::uint8_t>* rgb, const UrshapeOptions& options)
{
  const double voxel = options.voxel_size;
  std::unordered_map<VoxelKey, Cell, VoxelKeyHash> cells;
  for (std::size_t k = 0; k < set.instances.size (); ++k) {
    const Instance& instance = set.instances[k];
    const Eigen::Matrix4d inverse = instance.transform.inverse ();
    for (const int index : instance.point_indices) {
      const Eigen::Vector3f& p = points[static_cast<std::size_t> (index)];
      if (!p.allFinite ())
        continue;
      const Eigen::Vector3d q =
          inverse.topLeftCorner<3, 3> () * p.cast<double> () + inverse.topRightCorner<3, 1> ();
      const VoxelKey key{{static_cast<std::int64_t> (std::floor (q[0] / voxel)),
                          static_cast<std::int64_t> (std::floor (q[1] / voxel)),
                          static_cast<std::int64_t> (std::floor (q[2] / voxel))}};
      Cell& cell = cells[key];
      cell.sum += q;
      if (rgb)
        for (int c = 0; c < 3; ++c)
          cell.rgb[c] += (*rgb)[3 * static_cast<std::size_t> (index) + c];
      ++cell.count;
      if (cell.instances.empty () || cell.instances.back () != k)
        cell.instances.push_back (static_cast<std::uint32_t> (k));
    }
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

  const std::vector<Sample> samples = options.mode == UrshapeMode::merged && has_points
                                          ? mergedSamples (set, points, rgb, options)
                                          : firstInstanceSamples (set, points, rgb);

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
    urshape.step = options.voxel_size / 4.0;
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

} // namespace pcl_symmetry
