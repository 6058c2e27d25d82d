#pragma once

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/features/point_kdtree.h>
#include <pcl_symmetry/features/point_spacing.h>
#include <pcl_symmetry/filters/symmetry_compressor.h>
#include <pcl_symmetry/filters/urshape_builder.h>

#include <pcl/console/print.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace pcl_symmetry {

template <typename PointT>
SymmetryCompressor<PointT>::SymmetryCompressor () : store_color_ (pcl::traits::has_color_v<PointT>)
{}

template <typename PointT>
void
SymmetryCompressor<PointT>::setTolerance (double tolerance)
{
  if (!(std::isfinite (tolerance) && tolerance >= 0.0))
    throw ParameterError ("SymmetryCompressor::setTolerance: tolerance must be finite and >= 0 "
                          "(0 = automatic), got " + std::to_string (tolerance));
  tolerance_ = tolerance;
}

template <typename PointT>
void
SymmetryCompressor<PointT>::setMinSupport (double fraction)
{
  if (!(fraction >= 0.0 && fraction <= 1.0))
    throw ParameterError ("SymmetryCompressor::setMinSupport: fraction must be in [0, 1], got " +
                          std::to_string (fraction));
  min_support_ = fraction;
}

template <typename PointT>
void
SymmetryCompressor<PointT>::setUnitInMetres (double unit)
{
  if (!(std::isfinite (unit) && unit >= 0.0))
    throw ParameterError ("SymmetryCompressor::setUnitInMetres: unit must be finite and >= 0, "
                          "got " + std::to_string (unit));
  unit_in_metres_ = unit;
}

template <typename PointT>
CompressionResult
SymmetryCompressor<PointT>::compress () const
{
  CompressionResult result;
  const char* const where = "[pcl_symmetry::SymmetryCompressor::compress]";
  if (!input_ || input_->empty ()) {
    PCL_ERROR ("%s no input cloud, or it is empty\n", where);
    return result;
  }
  const std::size_t n = input_->size ();
  const std::string problem = symmetry_.validate (n);
  if (!problem.empty ()) {
    PCL_ERROR ("%s invalid symmetry set: %s\n", where, problem.c_str ());
    return result;
  }
  const bool color = store_color_ && pcl::traits::has_color_v<PointT>;

  // Which points are covered, and the input as plain arrays.
  std::vector<bool> covered (n, false);
  std::vector<Eigen::Vector3f> positions (n);
  std::vector<std::uint8_t> rgb (color ? 3 * n : 0);
  for (std::size_t i = 0; i < n; ++i) {
    const PointT& p = (*input_)[i];
    positions[i] = Eigen::Vector3f (p.x, p.y, p.z);
    if constexpr (pcl::traits::has_color_v<PointT>)
      if (color) {
        rgb[3 * i] = p.r;
        rgb[3 * i + 1] = p.g;
        rgb[3 * i + 2] = p.b;
      }
  }
  std::vector<Eigen::Vector3f> covered_points;
  for (std::size_t s = 0; s < symmetry_.instance_sets.size (); ++s)
    for (std::size_t k = 0; k < symmetry_.instance_sets[s].instances.size (); ++k) {
      const Instance& instance = symmetry_.instance_sets[s].instances[k];
      if (instance.point_indices.empty () && instance.num_points > 0) {
        PCL_ERROR ("%s instance %d has %zu points but no point indices (load its labels)\n",
                   where, instance.id, instance.num_points);
        return result;
      }
      if (std::abs (instance.transform.topLeftCorner<3, 3> ().determinant ()) <
          std::numeric_limits<double>::epsilon ()) {
        PCL_ERROR ("%s instance %d: the transform is not invertible\n", where, instance.id);
        return result;
      }
      for (const int index : instance.point_indices) {
        covered[static_cast<std::size_t> (index)] = true;
        if (positions[static_cast<std::size_t> (index)].allFinite ())
          covered_points.push_back (positions[static_cast<std::size_t> (index)]);
      }
    }

  double tolerance = tolerance_;
  if (tolerance == 0.0 && covered_points.size () >= 2)
    tolerance = medianPointSpacing (PointKdTree (covered_points));
  if (!(tolerance > 0.0) && !covered_points.empty ()) {
    PCL_ERROR ("%s cannot choose a tolerance: the covered points have no spacing; set one\n",
               where);
    return result;
  }
  result.tolerance = tolerance;

  PsymData& data = result.data;
  data.offset = symmetry_.offset;
  data.unit_in_metres = unit_in_metres_;
  data.num_input_points = n;
  data.has_color = color;
  std::vector<int> unrepresented; // input indices, set by set
  try {
    UrshapeOptions options;
    options.voxel_size = tolerance;
    options.min_support = min_support_;
    options.mode = mode_;
    options.encoding = encoding_;
    for (const InstanceSet& set : symmetry_.instance_sets) {
      data.urshapes.push_back (
          buildUrshape (set, positions, color ? &rgb : nullptr, options));
      const PsymUrshape& urshape = data.urshapes.back ();
      result.num_urshape_points += urshape.points.size ();
      // Each instance gets back the urshape surface it had; its points the urshape does not
      // represent stay verbatim.
      UrshapeCoverage coverage;
      const bool has_points = std::any_of (set.instances.begin (), set.instances.end (),
                                           [] (const Instance& i) { return !i.point_indices.empty (); });
      if (has_points)
        coverage = urshapeCoverage (set, positions, urshape, tolerance);
      for (const int index : coverage.unrepresented)
        covered[static_cast<std::size_t> (index)] = false;
      result.num_unrepresented += coverage.unrepresented.size ();
      unrepresented.insert (unrepresented.end (), coverage.unrepresented.begin (),
                            coverage.unrepresented.end ());
      for (std::size_t k = 0; k < set.instances.size (); ++k) {
        const Instance& instance = set.instances[k];
        PsymInstance record;
        record.set_id = static_cast<std::uint32_t> (set.id);
        record.instance_id = static_cast<std::uint32_t> (instance.id);
        record.score = instance.score;
        record.transform = instance.transform;
        record.restore = has_points ? coverage.restore[k]
                                    : std::vector<std::uint8_t> (urshape.points.size (), 0);
        data.instances.push_back (record);
      }
    }
  }
  catch (const std::exception& e) {
    PCL_ERROR ("%s %s\n", where, e.what ());
    result.data = PsymData ();
    return result;
  }

  // Uncovered points in input order; an unrepresented instance point is listed with its
  // instance (record) by its place among them. Instances are disjoint, so each unrepresented
  // point gets the one record whose points hold it.
  std::vector<std::int64_t> verbatim_record (unrepresented.empty () ? 0 : n, -1);
  if (!unrepresented.empty ()) {
    for (const int index : unrepresented)
      verbatim_record[static_cast<std::size_t> (index)] = 0;
    std::int64_t r = 0;
    for (const InstanceSet& set : symmetry_.instance_sets)
      for (const Instance& instance : set.instances) {
        for (const int index : instance.point_indices)
          if (verbatim_record[static_cast<std::size_t> (index)] >= 0)
            verbatim_record[static_cast<std::size_t> (index)] = r;
        ++r;
      }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (covered[i]) {
      ++result.num_covered;
      continue;
    }
    if (!verbatim_record.empty () && verbatim_record[i] >= 0)
      data.instances[static_cast<std::size_t> (verbatim_record[i])].verbatim.push_back (
          data.numUncovered ());
    const PointT& p = (*input_)[i];
    data.uncovered_xyz.insert (data.uncovered_xyz.end (), {p.x, p.y, p.z});
    if (color)
      data.uncovered_rgb.insert (data.uncovered_rgb.end (), rgb.begin () + 3 * i,
                                 rgb.begin () + 3 * i + 3);
  }
  result.success = true;
  return result;
}

template <typename PointT>
DecompressionResult<PointT>
SymmetryCompressor<PointT>::decompress (const PsymData& data)
{
  DecompressionResult<PointT> result;
  const char* const where = "[pcl_symmetry::SymmetryCompressor::decompress]";
  if (data.uncovered_xyz.size () % 3 != 0 ||
      (data.has_color && data.uncovered_rgb.size () != data.uncovered_xyz.size ())) {
    PCL_ERROR ("%s uncovered points and colours do not match in size\n", where);
    return result;
  }
  std::map<std::uint32_t, std::size_t> set_of_id;
  for (std::size_t s = 0; s < data.urshapes.size (); ++s) {
    const PsymUrshape& urshape = data.urshapes[s];
    if (data.has_color && urshape.rgb.size () != 3 * urshape.points.size ()) {
      PCL_ERROR ("%s set %u: colours do not match the points\n", where, urshape.set_id);
      return result;
    }
    if (!set_of_id.emplace (urshape.set_id, s).second) {
      PCL_ERROR ("%s set id %u is used twice\n", where, urshape.set_id);
      return result;
    }
  }
  std::size_t total = data.numUncovered ();
  for (const PsymInstance& instance : data.instances) {
    const auto found = set_of_id.find (instance.set_id);
    if (found == set_of_id.end ()) {
      PCL_ERROR ("%s instance %u names set %u, which has no urshape\n", where,
                 instance.instance_id, instance.set_id);
      return result;
    }
    const std::size_t size = data.urshapes[found->second].points.size ();
    if (!instance.restore.empty () && instance.restore.size () != size) {
      PCL_ERROR ("%s instance %u: %zu restore flags for an urshape of %zu points\n", where,
                 instance.instance_id, instance.restore.size (), size);
      return result;
    }
    total += instance.restore.empty ()
                 ? size
                 : static_cast<std::size_t> (std::count_if (instance.restore.begin (),
                                                            instance.restore.end (),
                                                            [] (std::uint8_t r) { return r != 0; }));
  }

  PointCloud& cloud = *result.cloud;
  cloud.reserve (total);
  result.instance_ids.reserve (total);
  const auto append = [&] (const Eigen::Vector3f& xyz, const std::uint8_t* rgb,
                           std::uint32_t id) {
    PointT p;
    p.x = xyz[0];
    p.y = xyz[1];
    p.z = xyz[2];
    if constexpr (pcl::traits::has_color_v<PointT>) {
      p.r = rgb ? rgb[0] : 0;
      p.g = rgb ? rgb[1] : 0;
      p.b = rgb ? rgb[2] : 0;
      p.a = 255;
    }
    if constexpr (pcl::traits::has_label_v<PointT>)
      p.label = id;
    cloud.push_back (p);
    result.instance_ids.push_back (id);
  };

  bool dense = true;
  const std::size_t num_uncovered = data.numUncovered ();
  for (std::size_t i = 0; i < num_uncovered; ++i) {
    const Eigen::Vector3f xyz (data.uncovered_xyz[3 * i], data.uncovered_xyz[3 * i + 1],
                               data.uncovered_xyz[3 * i + 2]);
    dense = dense && xyz.allFinite ();
    append (xyz, data.has_color ? &data.uncovered_rgb[3 * i] : nullptr, 0);
  }
  result.num_uncovered = num_uncovered;

  // Verbatim instance points: checked, then labelled with their instance.
  std::vector<std::uint32_t> verbatim_id (num_uncovered, 0);
  for (const PsymInstance& record : data.instances)
    for (const std::uint64_t v : record.verbatim) {
      if (v >= num_uncovered || verbatim_id[v] != 0) {
        PCL_ERROR ("%s instance %u: verbatim point %llu is %s\n", where, record.instance_id,
                   static_cast<unsigned long long> (v),
                   v >= num_uncovered ? "not an uncovered point" : "listed twice");
        return DecompressionResult<PointT> ();
      }
      verbatim_id[v] = record.instance_id;
    }
  for (std::size_t v = 0; v < num_uncovered; ++v)
    if (verbatim_id[v] != 0) {
      result.instance_ids[v] = verbatim_id[v];
      if constexpr (pcl::traits::has_label_v<PointT>)
        cloud[v].label = verbatim_id[v];
    }

  SymmetrySet& symmetry = result.symmetry;
  symmetry.offset = data.offset;
  symmetry.producer = "pcl_symmetry::SymmetryCompressor::decompress";
  for (const PsymUrshape& urshape : data.urshapes) {
    InstanceSet set;
    set.id = static_cast<int> (urshape.set_id);
    set.name = urshape.name;
    symmetry.instance_sets.push_back (set);
  }
  for (const PsymInstance& record : data.instances) {
    const std::size_t s = set_of_id.at (record.set_id);
    const PsymUrshape& urshape = data.urshapes[s];
    Instance instance;
    instance.id = static_cast<int> (record.instance_id);
    instance.transform = record.transform;
    instance.score = record.score;
    instance.point_indices.reserve (urshape.points.size () + record.verbatim.size ());
    for (const std::uint64_t v : record.verbatim)
      instance.point_indices.push_back (static_cast<int> (v));
    for (std::size_t j = 0; j < urshape.points.size (); ++j) {
      if (!record.restore.empty () && record.restore[j] == 0)
        continue;
      const Eigen::Vector3d q = record.transform.topLeftCorner<3, 3> () * urshape.points[j] +
                                record.transform.topRightCorner<3, 1> ();
      instance.point_indices.push_back (static_cast<int> (cloud.size ()));
      append (q.cast<float> (), data.has_color ? &urshape.rgb[3 * j] : nullptr,
              record.instance_id);
    }
    instance.num_points = instance.point_indices.size ();
    symmetry.instance_sets[s].instances.push_back (std::move (instance));
  }
  cloud.width = static_cast<std::uint32_t> (cloud.size ());
  cloud.height = 1;
  cloud.is_dense = dense;
  symmetry.num_input_points = cloud.size ();
  result.success = true;
  return result;
}

} // namespace pcl_symmetry

#define PCL_SYMMETRY_INSTANTIATE_SymmetryCompressor(T)                                        \
  template class PCL_SYMMETRY_FILTERS_EXPORT pcl_symmetry::SymmetryCompressor<T>;
