#pragma once

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/features/point_kdtree.h>
#include <pcl_symmetry/filters/symmetry_editor.h>

#include <pcl/console/print.h>
#include <pcl/point_types.h>
#include <pcl/type_traits.h>

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace pcl_symmetry {

namespace symmetry_editor_detail {

/** Sort \a indices ascending and drop duplicates. */
inline void
sortUnique (std::vector<int>& indices)
{
  std::sort (indices.begin (), indices.end ());
  indices.erase (std::unique (indices.begin (), indices.end ()), indices.end ());
}

/** \a transform (4x4, metres) applied to \a p. */
inline Eigen::Vector3f
applyTransform (const Eigen::Matrix4d& transform, const Eigen::Vector3f& p)
{
  const Eigen::Vector3d q =
      transform.topLeftCorner<3, 3> () * p.cast<double> () + transform.topRightCorner<3, 1> ();
  return q.cast<float> ();
}

} // namespace symmetry_editor_detail

template <typename PointT>
void
SymmetryEditor<PointT>::setInputCloud (const PointCloudPtr& cloud)
{
  cloud_ = cloud;
  prepared_ = false;
  tree_stale_ = true;
  tree_.reset ();
  tree_index_.clear ();
  deleted_.clear ();
  history_.clear ();
}

template <typename PointT>
void
SymmetryEditor<PointT>::setSymmetrySet (const SymmetrySet& symmetry)
{
  symmetry_ = symmetry;
  prepared_ = false;
  deleted_.clear ();
  history_.clear ();
}

template <typename PointT>
void
SymmetryEditor<PointT>::setMatchRadius (double radius)
{
  if (!(std::isfinite (radius) && radius >= 0.0))
    throw ParameterError ("SymmetryEditor::setMatchRadius: radius must be finite and >= 0 "
                          "(0 = automatic), got " + std::to_string (radius));
  match_radius_ = radius;
}

template <typename PointT>
void
SymmetryEditor<PointT>::setCloudInFileFrame (bool file_frame)
{
  if (file_frame != file_frame_)
    prepared_ = false;
  file_frame_ = file_frame;
}

template <typename PointT>
void
SymmetryEditor<PointT>::setHistoryLimit (std::size_t limit)
{
  history_limit_ = limit;
  while (history_limit_ > 0 && history_.size () > history_limit_)
    history_.pop_front ();
}

template <typename PointT>
bool
SymmetryEditor<PointT>::initCompute (const char* where)
{
  if (!cloud_ || cloud_->empty ()) {
    PCL_ERROR ("%s no input cloud, or it is empty\n", where);
    return false;
  }
  const std::size_t n = cloud_->size ();
  if (prepared_ && slot_of_point_.size () != n) {
    PCL_ERROR ("%s the cloud changed size since the editor last saw it (%zu -> %zu points); "
               "call setInputCloud () again\n", where, slot_of_point_.size (), n);
    return false;
  }
  if (!prepared_) {
    if (symmetry_.instance_sets.empty () || symmetry_.numInstances () == 0) {
      PCL_ERROR ("%s the symmetry set has no instances: there is nothing to edit "
                 "simultaneously\n", where);
      return false;
    }
    const std::string problem = symmetry_.validate (n);
    if (!problem.empty ()) {
      PCL_ERROR ("%s invalid symmetry set: %s\n", where, problem.c_str ());
      return false;
    }
    std::vector<InstanceInfo, Eigen::aligned_allocator<InstanceInfo>> instances;
    std::vector<std::vector<std::size_t>> set_slots (symmetry_.instance_sets.size ());
    std::vector<int> slot_of_point (n, -1);
    for (std::size_t s = 0; s < symmetry_.instance_sets.size (); ++s)
      for (const Instance& instance : symmetry_.instance_sets[s].instances) {
        if (instance.point_indices.empty () && instance.num_points > 0) {
          PCL_ERROR ("%s instance %d has %zu points but no point indices (load its labels)\n",
                     where, instance.id, instance.num_points);
          return false;
        }
        const double det = instance.transform.topLeftCorner<3, 3> ().determinant ();
        if (!std::isfinite (det) || std::abs (det) < 1e-12) {
          PCL_ERROR ("%s instance %d: the transform is not invertible (det %g)\n", where,
                     instance.id, det);
          return false;
        }
        InstanceInfo info;
        info.id = instance.id;
        info.set = s;
        info.transform =
            file_frame_ ? symmetry_.toFileFrame (instance.transform) : instance.transform;
        info.scale = instance.scale ();
        const int slot = static_cast<int> (instances.size ());
        for (const int index : instance.point_indices)
          slot_of_point[static_cast<std::size_t> (index)] = slot;
        set_slots[s].push_back (instances.size ());
        instances.push_back (info);
      }
    instances_ = std::move (instances);
    set_slots_ = std::move (set_slots);
    slot_of_point_ = std::move (slot_of_point);
    if (deleted_.size () != n)
      deleted_.assign (n, 0);
    prepared_ = true;
    tree_stale_ = true;
  }
  if (tree_stale_ || !tree_) {
    std::vector<Eigen::Vector3f> points;
    points.reserve (n);
    tree_index_.clear ();
    tree_index_.reserve (n);
    for (std::size_t i = 0; i < n; ++i) {
      const PointT& p = (*cloud_)[i];
      if (std::isfinite (p.x) && std::isfinite (p.y) && std::isfinite (p.z)) {
        points.emplace_back (p.x, p.y, p.z);
        tree_index_.push_back (static_cast<int> (i));
      }
    }
    tree_ = std::make_unique<PointKdTree> (std::move (points));
    tree_stale_ = false;

    // Median spacing per instance, from at most 256 of its points taken at a fixed stride.
    std::vector<PointKdTree::Match> found;
    for (std::size_t s = 0; s < symmetry_.instance_sets.size (); ++s)
      for (std::size_t k = 0; k < set_slots_[s].size (); ++k) {
        const std::vector<int>& indices = symmetry_.instance_sets[s].instances[k].point_indices;
        InstanceInfo& info = instances_[set_slots_[s][k]];
        std::vector<float> distances;
        const std::size_t stride = std::max<std::size_t> (1, indices.size () / 256);
        for (std::size_t q = 0; q < indices.size (); q += stride) {
          const PointT& p = (*cloud_)[static_cast<std::size_t> (indices[q])];
          if (!(std::isfinite (p.x) && std::isfinite (p.y) && std::isfinite (p.z)))
            continue;
          tree_->nearestKSearch (Eigen::Vector3f (p.x, p.y, p.z), 8, found);
          for (const PointKdTree::Match& match : found)
            if (match.second > 0.0f) {
              distances.push_back (std::sqrt (match.second));
              break;
            }
        }
        info.spacing = 0.0;
        if (!distances.empty ()) {
          std::nth_element (distances.begin (), distances.begin () + distances.size () / 2,
                            distances.end ());
          info.spacing = distances[distances.size () / 2];
        }
      }
  }
  return true;
}

template <typename PointT>
bool
SymmetryEditor<PointT>::checkEdit (const char* where, const EditSource& source,
                                   const EditRegion* region, int& source_slot,
                                   std::size_t& set) const
{
  source_slot = -1;
  if (source.on_urshape) {
    bool found = false;
    for (std::size_t s = 0; s < symmetry_.instance_sets.size () && !found; ++s)
      if (symmetry_.instance_sets[s].id == source.id) {
        set = s;
        found = true;
      }
    if (!found) {
      PCL_ERROR ("%s the symmetry set has no instance set with id %d\n", where, source.id);
      return false;
    }
  }
  else {
    for (std::size_t slot = 0; slot < instances_.size (); ++slot)
      if (instances_[slot].id == source.id) {
        source_slot = static_cast<int> (slot);
        set = instances_[slot].set;
      }
    if (source_slot < 0) {
      PCL_ERROR ("%s the symmetry set has no instance with id %d\n", where, source.id);
      return false;
    }
  }
  if (!region)
    return true;
  if (region->is_brush) {
    if (!(std::isfinite (region->radius) && region->radius > 0.0f)) {
      PCL_ERROR ("%s the brush radius must be finite and > 0, got %g\n", where,
                 static_cast<double> (region->radius));
      return false;
    }
    if (!region->centre.allFinite ()) {
      PCL_ERROR ("%s the brush centre is not finite\n", where);
      return false;
    }
    return true;
  }
  if (source.on_urshape) {
    PCL_ERROR ("%s a point set cannot be given on the urshape of set %d (it has no points); "
               "give it on an instance, or use a brush\n", where, source.id);
    return false;
  }
  for (const int index : region->indices) {
    if (index < 0 || static_cast<std::size_t> (index) >= slot_of_point_.size ()) {
      PCL_ERROR ("%s point index %d is outside the cloud (%zu points)\n", where, index,
                 slot_of_point_.size ());
      return false;
    }
    if (slot_of_point_[static_cast<std::size_t> (index)] != source_slot) {
      PCL_ERROR ("%s point %d is not a point of the source instance %d\n", where, index,
                 source.id);
      return false;
    }
  }
  return true;
}

template <typename PointT>
Eigen::Matrix4d
SymmetryEditor<PointT>::sourceToTarget (int source_slot, std::size_t target) const
{
  const Eigen::Matrix4d& to_target = instances_[target].transform;
  if (source_slot < 0)
    return to_target;
  if (static_cast<std::size_t> (source_slot) == target)
    return Eigen::Matrix4d::Identity ();
  return to_target * instances_[static_cast<std::size_t> (source_slot)].transform.inverse ();
}

template <typename PointT>
double
SymmetryEditor<PointT>::sourceScale (int source_slot) const
{
  return source_slot < 0 ? 1.0 : instances_[static_cast<std::size_t> (source_slot)].scale;
}

template <typename PointT>
double
SymmetryEditor<PointT>::matchRadius (int source_slot, std::size_t target) const
{
  const double ratio = instances_[target].scale / sourceScale (source_slot);
  if (match_radius_ > 0.0)
    return match_radius_ * ratio;
  const double source_spacing =
      source_slot < 0 ? 0.0 : instances_[static_cast<std::size_t> (source_slot)].spacing;
  return std::max (instances_[target].spacing, source_spacing * ratio);
}

template <typename PointT>
void
SymmetryEditor<PointT>::collectBall (const Eigen::Vector3f& centre, float radius,
                                     std::size_t target, std::vector<int>& out) const
{
  std::vector<PointKdTree::Match> found;
  tree_->radiusSearch (centre, radius, found);
  for (const PointKdTree::Match& match : found) {
    const int index = tree_index_[match.first];
    const std::size_t i = static_cast<std::size_t> (index);
    if (slot_of_point_[i] == static_cast<int> (target) && !deleted_[i])
      out.push_back (index);
  }
}

template <typename PointT>
void
SymmetryEditor<PointT>::correspondingRegions (int source_slot, std::size_t set,
                                              const EditRegion& region,
                                              std::vector<std::vector<int>>& per_instance) const
{
  const std::vector<std::size_t>& slots = set_slots_[set];
  per_instance.assign (slots.size (), std::vector<int> ());
  for (std::size_t k = 0; k < slots.size (); ++k) {
    const std::size_t target = slots[k];
    std::vector<int>& out = per_instance[k];
    const Eigen::Matrix4d to_target = sourceToTarget (source_slot, target);
    if (region.is_brush) {
      const double ratio = instances_[target].scale / sourceScale (source_slot);
      collectBall (symmetry_editor_detail::applyTransform (to_target, region.centre),
                   static_cast<float> (region.radius * ratio), target, out);
    }
    else if (static_cast<int> (target) == source_slot) {
      for (const int index : region.indices)
        if (!deleted_[static_cast<std::size_t> (index)])
          out.push_back (index);
    }
    else {
      const float radius = static_cast<float> (matchRadius (source_slot, target));
      for (const int index : region.indices) {
        const PointT& p = (*cloud_)[static_cast<std::size_t> (index)];
        if (deleted_[static_cast<std::size_t> (index)] ||
            !(std::isfinite (p.x) && std::isfinite (p.y) && std::isfinite (p.z)))
          continue;
        collectBall (symmetry_editor_detail::applyTransform (to_target,
                                                             Eigen::Vector3f (p.x, p.y, p.z)),
                     radius, target, out);
      }
    }
    symmetry_editor_detail::sortUnique (out);
  }
}

template <typename PointT>
void
SymmetryEditor<PointT>::pushHistory (HistoryEntry entry)
{
  history_.push_back (std::move (entry));
  while (history_limit_ > 0 && history_.size () > history_limit_)
    history_.pop_front ();
}

template <typename PointT>
template <typename Change>
EditResult
SymmetryEditor<PointT>::applyPointEdit (EditKind kind, std::size_t set,
                                        std::vector<std::vector<int>>& per_instance,
                                        bool geometry, const Change& change)
{
  HistoryEntry entry;
  entry.geometry = geometry;
  EditResult& result = entry.result;
  result.success = true;
  result.kind = kind;
  const std::vector<std::size_t>& slots = set_slots_[set];
  for (std::size_t k = 0; k < slots.size (); ++k)
    result.num_changed += per_instance[k].size ();
  entry.indices.reserve (result.num_changed);
  entry.previous.reserve (result.num_changed);
  for (std::size_t k = 0; k < slots.size (); ++k) {
    for (std::size_t pos = 0; pos < per_instance[k].size (); ++pos) {
      const int index = per_instance[k][pos];
      PointT& point = (*cloud_)[static_cast<std::size_t> (index)];
      entry.indices.push_back (index);
      entry.previous.push_back (point);
      change (k, pos, point);
    }
    InstanceEdit edit;
    edit.instance_id = instances_[slots[k]].id;
    edit.indices = std::move (per_instance[k]);
    result.instances.push_back (std::move (edit));
  }
  if (geometry && result.num_changed > 0)
    tree_stale_ = true;
  EditResult returned = result;
  pushHistory (std::move (entry));
  return returned;
}

template <typename PointT>
EditResult
SymmetryEditor<PointT>::findCorrespondingRegions (const EditSource& source,
                                                  const EditRegion& region)
{
  const char* const where = "[pcl_symmetry::SymmetryEditor::findCorrespondingRegions]";
  EditResult result;
  int source_slot = -1;
  std::size_t set = 0;
  if (!initCompute (where) || !checkEdit (where, source, &region, source_slot, set))
    return result;
  std::vector<std::vector<int>> per_instance;
  correspondingRegions (source_slot, set, region, per_instance);
  for (std::size_t k = 0; k < per_instance.size (); ++k) {
    InstanceEdit edit;
    edit.instance_id = instances_[set_slots_[set][k]].id;
    edit.indices = std::move (per_instance[k]);
    result.num_changed += edit.indices.size ();
    result.instances.push_back (std::move (edit));
  }
  result.success = true;
  return result;
}

template <typename PointT>
EditResult
SymmetryEditor<PointT>::paint (const EditSource& source, const EditRegion& region,
                               std::uint8_t r, std::uint8_t g, std::uint8_t b)
{
  const char* const where = "[pcl_symmetry::SymmetryEditor::paint]";
  if constexpr (pcl::traits::has_color_v<PointT>) {
    int source_slot = -1;
    std::size_t set = 0;
    if (!initCompute (where) || !checkEdit (where, source, &region, source_slot, set))
      return EditResult ();
    std::vector<std::vector<int>> per_instance;
    correspondingRegions (source_slot, set, region, per_instance);
    return applyPointEdit (EditKind::color, set, per_instance, false,
                           [r, g, b] (std::size_t, std::size_t, PointT& p) {
                             p.r = r;
                             p.g = g;
                             p.b = b;
                           });
  }
  else {
    (void) source;
    (void) region;
    (void) r;
    (void) g;
    (void) b;
    PCL_ERROR ("%s the point type has no r g b fields: use a point type with colour\n", where);
    return EditResult ();
  }
}

template <typename PointT>
EditResult
SymmetryEditor<PointT>::setLabel (const EditSource& source, const EditRegion& region,
                                  std::uint32_t label)
{
  const char* const where = "[pcl_symmetry::SymmetryEditor::setLabel]";
  if constexpr (pcl::traits::has_label_v<PointT>) {
    int source_slot = -1;
    std::size_t set = 0;
    if (!initCompute (where) || !checkEdit (where, source, &region, source_slot, set))
      return EditResult ();
    std::vector<std::vector<int>> per_instance;
    correspondingRegions (source_slot, set, region, per_instance);
    EditResult result = applyPointEdit (EditKind::label, set, per_instance, false,
                                        [label] (std::size_t, std::size_t, PointT& p) {
                                          p.label = label;
                                        });
    return result;
  }
  else {
    (void) source;
    (void) region;
    (void) label;
    PCL_ERROR ("%s the point type has no label field: use a point type with a label\n", where);
    return EditResult ();
  }
}

template <typename PointT>
EditResult
SymmetryEditor<PointT>::translate (const EditSource& source, const EditRegion& region,
                                   const Eigen::Vector3f& offset)
{
  const char* const where = "[pcl_symmetry::SymmetryEditor::translate]";
  int source_slot = -1;
  std::size_t set = 0;
  if (!initCompute (where) || !checkEdit (where, source, &region, source_slot, set))
    return EditResult ();
  if (!offset.allFinite ()) {
    PCL_ERROR ("%s the offset is not finite\n", where);
    return EditResult ();
  }
  std::vector<std::vector<int>> per_instance;
  correspondingRegions (source_slot, set, region, per_instance);
  std::vector<Eigen::Vector3f> moves;
  for (const std::size_t target : set_slots_[set]) {
    const Eigen::Matrix4d to_target = sourceToTarget (source_slot, target);
    const Eigen::Vector3d move = to_target.topLeftCorner<3, 3> () * offset.cast<double> ();
    moves.push_back (move.cast<float> ());
  }
  return applyPointEdit (EditKind::displacement, set, per_instance, true,
                         [&moves] (std::size_t k, std::size_t, PointT& p) {
                           p.x += moves[k][0];
                           p.y += moves[k][1];
                           p.z += moves[k][2];
                         });
}

template <typename PointT>
EditResult
SymmetryEditor<PointT>::displace (const EditSource& source, const std::vector<int>& indices,
                                  const std::vector<Eigen::Vector3f>& displacements)
{
  const char* const where = "[pcl_symmetry::SymmetryEditor::displace]";
  int source_slot = -1;
  std::size_t set = 0;
  const EditRegion region = EditRegion::points (indices);
  if (!initCompute (where) || !checkEdit (where, source, &region, source_slot, set))
    return EditResult ();
  if (displacements.size () != indices.size ()) {
    PCL_ERROR ("%s %zu displacements for %zu points: give one per point\n", where,
               displacements.size (), indices.size ());
    return EditResult ();
  }
  for (std::size_t k = 0; k < displacements.size (); ++k)
    if (!displacements[k].allFinite ()) {
      PCL_ERROR ("%s the displacement of point %d is not finite\n", where, indices[k]);
      return EditResult ();
    }
  {
    std::vector<int> sorted = indices;
    std::sort (sorted.begin (), sorted.end ());
    const auto twice = std::adjacent_find (sorted.begin (), sorted.end ());
    if (twice != sorted.end ()) {
      PCL_ERROR ("%s point %d is given twice\n", where, *twice);
      return EditResult ();
    }
  }

  // Per instance: (target index, displacement), ascending by index.
  const std::vector<std::size_t>& slots = set_slots_[set];
  std::vector<std::vector<int>> per_instance (slots.size ());
  std::vector<std::vector<Eigen::Vector3f>> moves (slots.size ());
  std::vector<PointKdTree::Match> found;
  for (std::size_t k = 0; k < slots.size (); ++k) {
    const std::size_t target = slots[k];
    if (static_cast<int> (target) == source_slot) {
      std::vector<std::pair<int, Eigen::Vector3f>> own;
      for (std::size_t q = 0; q < indices.size (); ++q)
        if (!deleted_[static_cast<std::size_t> (indices[q])])
          own.emplace_back (indices[q], displacements[q]);
      std::sort (own.begin (), own.end (),
                 [] (const auto& a, const auto& b) { return a.first < b.first; });
      for (const auto& item : own) {
        per_instance[k].push_back (item.first);
        moves[k].push_back (item.second);
      }
      continue;
    }
    const Eigen::Matrix4d to_target = sourceToTarget (source_slot, target);
    const Eigen::Matrix3d linear = to_target.topLeftCorner<3, 3> ();
    const float radius = static_cast<float> (matchRadius (source_slot, target));
    // (target index, squared distance, source position q): nearest mapped source point wins.
    std::vector<std::tuple<int, float, std::size_t>> candidates;
    for (std::size_t q = 0; q < indices.size (); ++q) {
      const std::size_t index = static_cast<std::size_t> (indices[q]);
      const PointT& p = (*cloud_)[index];
      if (deleted_[index] || !(std::isfinite (p.x) && std::isfinite (p.y) && std::isfinite (p.z)))
        continue;
      tree_->radiusSearch (
          symmetry_editor_detail::applyTransform (to_target, Eigen::Vector3f (p.x, p.y, p.z)),
          radius, found);
      for (const PointKdTree::Match& match : found) {
        const int hit = tree_index_[match.first];
        if (slot_of_point_[static_cast<std::size_t> (hit)] == static_cast<int> (target) &&
            !deleted_[static_cast<std::size_t> (hit)])
          candidates.emplace_back (hit, match.second, q);
      }
    }
    std::sort (candidates.begin (), candidates.end ());
    for (std::size_t c = 0; c < candidates.size (); ++c) {
      if (c > 0 && std::get<0> (candidates[c]) == std::get<0> (candidates[c - 1]))
        continue;
      per_instance[k].push_back (std::get<0> (candidates[c]));
      moves[k].push_back (
          (linear * displacements[std::get<2> (candidates[c])].cast<double> ()).cast<float> ());
    }
  }
  return applyPointEdit (EditKind::displacement, set, per_instance, true,
                         [&moves] (std::size_t k, std::size_t pos, PointT& p) {
                           p.x += moves[k][pos][0];
                           p.y += moves[k][pos][1];
                           p.z += moves[k][pos][2];
                         });
}

template <typename PointT>
EditResult
SymmetryEditor<PointT>::remove (const EditSource& source, const EditRegion& region)
{
  const char* const where = "[pcl_symmetry::SymmetryEditor::remove]";
  int source_slot = -1;
  std::size_t set = 0;
  if (!initCompute (where) || !checkEdit (where, source, &region, source_slot, set))
    return EditResult ();
  std::vector<std::vector<int>> per_instance;
  correspondingRegions (source_slot, set, region, per_instance);
  HistoryEntry entry;
  EditResult& result = entry.result;
  result.success = true;
  result.kind = EditKind::deletion;
  const std::vector<std::size_t>& slots = set_slots_[set];
  for (std::size_t k = 0; k < slots.size (); ++k) {
    for (const int index : per_instance[k]) {
      deleted_[static_cast<std::size_t> (index)] = 1;
      entry.indices.push_back (index);
    }
    result.num_changed += per_instance[k].size ();
    InstanceEdit edit;
    edit.instance_id = instances_[slots[k]].id;
    edit.indices = std::move (per_instance[k]);
    result.instances.push_back (std::move (edit));
  }
  EditResult returned = result;
  returned.kept_indices = getKeptIndices ();
  pushHistory (std::move (entry));
  return returned;
}

template <typename PointT>
EditResult
SymmetryEditor<PointT>::undo ()
{
  const char* const where = "[pcl_symmetry::SymmetryEditor::undo]";
  if (history_.empty ())
    return EditResult ();
  if (!cloud_ || cloud_->size () != slot_of_point_.size ()) {
    PCL_ERROR ("%s the cloud changed since the edit (%zu points, was %zu); cannot undo\n",
               where, cloud_ ? cloud_->size () : std::size_t (0), slot_of_point_.size ());
    return EditResult ();
  }
  HistoryEntry entry = std::move (history_.back ());
  history_.pop_back ();
  if (entry.result.kind == EditKind::deletion) {
    for (const int index : entry.indices)
      deleted_[static_cast<std::size_t> (index)] = 0;
  }
  else {
    for (std::size_t k = 0; k < entry.indices.size (); ++k)
      (*cloud_)[static_cast<std::size_t> (entry.indices[k])] = entry.previous[k];
    if (entry.geometry && !entry.indices.empty ())
      tree_stale_ = true;
  }
  EditResult result = std::move (entry.result);
  if (result.kind == EditKind::deletion)
    result.kept_indices = getKeptIndices ();
  return result;
}

template <typename PointT>
std::vector<int>
SymmetryEditor<PointT>::getKeptIndices () const
{
  const std::size_t n = cloud_ ? cloud_->size () : 0;
  std::vector<int> kept;
  kept.reserve (n);
  for (std::size_t i = 0; i < n; ++i)
    if (i >= deleted_.size () || !deleted_[i])
      kept.push_back (static_cast<int> (i));
  return kept;
}

template <typename PointT>
bool
SymmetryEditor<PointT>::isDeleted (int index) const
{
  return index >= 0 && static_cast<std::size_t> (index) < deleted_.size () &&
         deleted_[static_cast<std::size_t> (index)] != 0;
}

} // namespace pcl_symmetry

#define PCL_SYMMETRY_INSTANTIATE_SymmetryEditor(T)                                            \
  template class PCL_SYMMETRY_FILTERS_EXPORT pcl_symmetry::SymmetryEditor<T>;
