#pragma once

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/features/point_kdtree.h>
#include <pcl_symmetry/features/point_spacing.h>
#include <pcl_symmetry/filters/co_occurrence.h>
#include <pcl_symmetry/filters/surface_projection.h>
#include <pcl_symmetry/filters/symmetric_reconstruction.h>

#include <pcl/console/print.h>
#include <pcl/point_types.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <exception>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace pcl_symmetry {

template <typename PointT>
void
SymmetricReconstruction<PointT>::setSpacing (double spacing)
{
  if (!(std::isfinite (spacing) && spacing > 0.0))
    throw ParameterError ("SymmetricReconstruction::setSpacing: spacing must be finite and > 0, "
                          "got " + std::to_string (spacing));
  spacing_ = spacing;
}

template <typename PointT>
void
SymmetricReconstruction<PointT>::setSupportRadius (double radius)
{
  if (!(std::isfinite (radius) && radius > 0.0))
    throw ParameterError ("SymmetricReconstruction::setSupportRadius: radius must be finite and "
                          "> 0, got " + std::to_string (radius));
  support_radius_ = radius;
}

template <typename PointT>
void
SymmetricReconstruction<PointT>::setSearchRadius (double radius)
{
  if (!(std::isfinite (radius) && radius > 0.0))
    throw ParameterError ("SymmetricReconstruction::setSearchRadius: radius must be finite and "
                          "> 0, got " + std::to_string (radius));
  search_radius_ = radius;
}

template <typename PointT>
void
SymmetricReconstruction<PointT>::setHoleRadius (double radius)
{
  if (!(std::isfinite (radius) && radius > 0.0))
    throw ParameterError ("SymmetricReconstruction::setHoleRadius: radius must be finite and > "
                          "0, got " + std::to_string (radius));
  hole_radius_ = radius;
}

template <typename PointT>
void
SymmetricReconstruction<PointT>::setMinSupport (double fraction)
{
  if (!(fraction >= 0.0 && fraction <= 1.0))
    throw ParameterError ("SymmetricReconstruction::setMinSupport: fraction must be in [0, 1], "
                          "got " + std::to_string (fraction));
  min_support_ = fraction;
}

template <typename PointT>
void
SymmetricReconstruction<PointT>::setPolynomialOrder (int order)
{
  if (order != 1 && order != 2)
    throw ParameterError ("SymmetricReconstruction::setPolynomialOrder: order must be 1 or 2, "
                          "got " + std::to_string (order));
  polynomial_order_ = order;
}

namespace detail {

/** Set the normal of \a p (when PointT has one) to \a n. */
template <typename PointT>
inline void
setNormal (PointT& p, const Eigen::Vector3f& n)
{
  if constexpr (pcl::traits::has_normal_v<PointT>) {
    p.normal_x = n.x ();
    p.normal_y = n.y ();
    p.normal_z = n.z ();
  }
  else
    (void) p, (void) n;
}

/** The normal of \a p, or NaN when PointT has none. */
template <typename PointT>
inline Eigen::Vector3f
getNormal (const PointT& p)
{
  if constexpr (pcl::traits::has_normal_v<PointT>)
    return Eigen::Vector3f (p.normal_x, p.normal_y, p.normal_z);
  else {
    (void) p;
    return Eigen::Vector3f::Constant (std::numeric_limits<float>::quiet_NaN ());
  }
}

} // namespace detail

template <typename PointT>
ReconstructionResult<PointT>
SymmetricReconstruction<PointT>::reconstruct () const
{
  ReconstructionResult<PointT> result;
  const char* const where = "[pcl_symmetry::SymmetricReconstruction::reconstruct]";
  if (!input_ || input_->empty ()) {
    PCL_ERROR ("%s no input cloud, or it is empty\n", where);
    return result;
  }
  const std::size_t n = input_->size ();
  if (symmetry_.numInstances () == 0) {
    PCL_ERROR ("%s no symmetry: the symmetry set has no instances\n", where);
    return result;
  }
  const std::string problem = symmetry_.validate (n);
  if (!problem.empty ()) {
    PCL_ERROR ("%s invalid symmetry set: %s\n", where, problem.c_str ());
    return result;
  }
  const auto finite = [] (const PointT& p) {
    return std::isfinite (p.x) && std::isfinite (p.y) && std::isfinite (p.z);
  };
  const auto position = [] (const PointT& p) { return Eigen::Vector3f (p.x, p.y, p.z); };

  // Per instance: linear part, its inverse, translation; instance points' spacing.
  struct InstanceFrame
  {
    Eigen::Matrix3d linear, inverse, normal_to_instance;
    Eigen::Vector3d translation;
  };
  std::vector<std::vector<InstanceFrame>> frames (symmetry_.instance_sets.size ());
  std::vector<Eigen::Vector3f> covered_points;
  for (std::size_t s = 0; s < symmetry_.instance_sets.size (); ++s) {
    const InstanceSet& set = symmetry_.instance_sets[s];
    for (const Instance& instance : set.instances) {
      InstanceFrame frame;
      frame.linear = instance.transform.topLeftCorner<3, 3> ();
      frame.translation = instance.transform.topRightCorner<3, 1> ();
      const double det = frame.linear.determinant ();
      if (!(std::abs (det) > 1e-12)) {
        PCL_ERROR ("%s instance %d: transform is not invertible\n", where, instance.id);
        return result;
      }
      frame.inverse = frame.linear.inverse ();
      frame.normal_to_instance = frame.inverse.transpose ();
      frames[s].push_back (frame);
      std::size_t finite_points = 0;
      for (int index : instance.point_indices)
        if (finite ((*input_)[static_cast<std::size_t> (index)])) {
          covered_points.push_back (position ((*input_)[static_cast<std::size_t> (index)]));
          ++finite_points;
        }
      if (finite_points == 0) {
        PCL_ERROR ("%s instance %d has no finite point\n", where, instance.id);
        return result;
      }
    }
  }

  // Automatic lengths.
  const double s0 = medianPointSpacing (PointKdTree (covered_points));
  covered_points = std::vector<Eigen::Vector3f> ();
  if (!(s0 > 0.0)) {
    PCL_ERROR ("%s the instance points have no spacing (all points coincide)\n", where);
    return result;
  }
  result.input_spacing = s0;
  result.support_radius = support_radius_ > 0.0 ? support_radius_ : 2.0 * s0;
  result.search_radius = search_radius_ > 0.0 ? search_radius_ : 2.0 * s0;
  double spacing = spacing_;
  if (!(spacing > 0.0)) {
    spacing = s0;
    if (mode_ == ReconstructionMode::superres) {
      // The best-sampled instance's spacing.
      for (const InstanceSet& set : symmetry_.instance_sets)
        for (const Instance& instance : set.instances) {
          std::vector<Eigen::Vector3f> points;
          for (int index : instance.point_indices)
            if (finite ((*input_)[static_cast<std::size_t> (index)]))
              points.push_back (position ((*input_)[static_cast<std::size_t> (index)]));
          if (points.size () >= 10) {
            const double own = medianPointSpacing (PointKdTree (std::move (points)));
            if (own > 0.0)
              spacing = std::min (spacing, own);
          }
        }
    }
  }
  result.spacing = spacing;

  // What happens to every input point: -1 untouched, else a slot of the covered arrays.
  std::vector<int> slot (n, -1);
  std::vector<Eigen::Vector3f> new_position;  // per slot: the reconstructed position
  std::vector<Eigen::Vector3f> new_normal;    // per slot: the reconstructed normal
  std::vector<std::uint8_t> valid;            // per slot: 1 projected, 0 keep as it is
  std::vector<std::uint8_t> outlier;          // per slot
  std::vector<std::uint32_t> slot_instance;   // per slot
  // New points: position, normal, instance id, is_new, the input point to copy fields from.
  struct NewPoint
  {
    Eigen::Vector3f position, normal;
    std::uint32_t instance_id;
    std::uint8_t is_new;
    int source;
  };
  std::vector<NewPoint> added;

  try {
    for (std::size_t s = 0; s < symmetry_.instance_sets.size (); ++s) {
      const InstanceSet& set = symmetry_.instance_sets[s];
      const int num_instances = static_cast<int> (set.instances.size ());
      // 1. All instance points in the urshape frame.
      std::vector<Eigen::Vector3f> urshape;
      std::vector<int> instance_of, source;
      for (int j = 0; j < num_instances; ++j) {
        const InstanceFrame& frame = frames[s][static_cast<std::size_t> (j)];
        for (int index : set.instances[static_cast<std::size_t> (j)].point_indices) {
          const PointT& p = (*input_)[static_cast<std::size_t> (index)];
          if (!finite (p))
            continue;
          const Eigen::Vector3d u =
              frame.inverse * (position (p).template cast<double> () - frame.translation);
          urshape.push_back (u.template cast<float> ());
          instance_of.push_back (j);
          source.push_back (index);
        }
      }
      // 2. Co-occurrence.
      const std::vector<int> counts =
          countCoOccurrence (urshape, instance_of, num_instances, result.support_radius);
      // Co-occurring means seen by another instance as well (unless min support is 0).
      const int needed = min_support_ > 0.0
                             ? std::max (std::min (2, num_instances),
                                         static_cast<int> (std::ceil (min_support_ * num_instances - 1e-9)))
                             : 1;
      std::vector<Eigen::Vector3f> kept;
      std::vector<int> kept_of;  // index into urshape
      for (std::size_t i = 0; i < urshape.size (); ++i)
        if (counts[i] >= needed) {
          kept.push_back (urshape[i]);
          kept_of.push_back (static_cast<int> (i));
        }
      const std::size_t base = new_position.size ();
      new_position.resize (base + urshape.size ());
      new_normal.resize (base + urshape.size (), Eigen::Vector3f::Zero ());
      valid.resize (base + urshape.size (), 0);
      outlier.resize (base + urshape.size (), 1);
      slot_instance.resize (base + urshape.size (), 0);
      for (std::size_t i = 0; i < urshape.size (); ++i) {
        slot[static_cast<std::size_t> (source[i])] = static_cast<int> (base + i);
        new_position[base + i] = urshape[i];
        slot_instance[base + i] =
            static_cast<std::uint32_t> (set.instances[static_cast<std::size_t> (instance_of[i])].id);
      }
      if (kept.size () < 3) {
        result.noise.push_back (0.0);
        continue;
      }
      // 3. Project the kept points onto the common surface.
      const PointKdTree kept_tree (kept);
      const double noise = estimateSurfaceNoise (kept_tree);
      result.noise.push_back (noise);
      SurfaceProjectionOptions options;
      options.radius = result.search_radius;
      options.polynomial_order = polynomial_order_;
      options.residual_scale = std::max (2.5 * noise, 0.01 * s0);
      const std::vector<SurfaceSample> projected = projectOntoSurface (kept_tree, kept, options);
      // Normal orientation reference: the input normal of the source point, in the urshape.
      const auto urshape_input_normal = [&] (int urshape_index) {
        const PointT& p = (*input_)[static_cast<std::size_t> (source[urshape_index])];
        const Eigen::Vector3f normal = detail::getNormal (p);
        if (!normal.allFinite ())
          return Eigen::Vector3f (Eigen::Vector3f::Zero ());
        const InstanceFrame& frame = frames[s][static_cast<std::size_t> (instance_of[urshape_index])];
        return Eigen::Vector3f ((frame.linear.transpose () * normal.template cast<double> ()).template cast<float> ());
      };
      for (std::size_t k = 0; k < kept.size (); ++k) {
        const std::size_t i = static_cast<std::size_t> (kept_of[k]);
        outlier[base + i] = 0;
        if (!projected[k].valid)
          continue;
        const InstanceFrame& frame = frames[s][static_cast<std::size_t> (instance_of[i])];
        Eigen::Vector3f normal_u = projected[k].normal;
        if (normal_u.dot (urshape_input_normal (static_cast<int> (i))) < 0.0f)
          normal_u = -normal_u;
        new_position[base + i] =
            (frame.linear * projected[k].point.template cast<double> () + frame.translation).template cast<float> ();
        new_normal[base + i] =
            (frame.normal_to_instance * normal_u.template cast<double> ()).normalized ().template cast<float> ();
        valid[base + i] = 1;
      }
      if (mode_ == ReconstructionMode::denoise)
        continue;

      // 4. Resample: one point per occupied voxel of the target spacing.
      const std::vector<SurfaceSample> resampled = resampleSurface (
          kept_tree, projected, spacing, 3.0 * std::max (noise, 0.003 * s0), options);
      std::vector<Eigen::Vector3f> surface, surface_normal;
      std::vector<int> surface_source;  // index into urshape
      std::vector<PointKdTree::Match> found;
      for (const SurfaceSample& sample : resampled) {
        // Fields and normal orientation from the nearest kept point.
        if (kept_tree.nearestKSearch (sample.point, 1, found) == 0)
          continue;
        const int nearest = static_cast<int> (found[0].first);
        const int urshape_index = kept_of[static_cast<std::size_t> (nearest)];
        Eigen::Vector3f normal_u = sample.normal;
        const Eigen::Vector3f reference = urshape_input_normal (urshape_index);
        const Eigen::Vector3f fallback = projected[static_cast<std::size_t> (nearest)].normal;
        if (normal_u.dot (reference.squaredNorm () > 0.0f ? reference : fallback) < 0.0f)
          normal_u = -normal_u;
        surface.push_back (sample.point);
        surface_normal.push_back (normal_u);
        surface_source.push_back (urshape_index);
      }

      // 5. Into every instance.
      for (int j = 0; j < num_instances; ++j) {
        const Instance& instance = set.instances[static_cast<std::size_t> (j)];
        const InstanceFrame& frame = frames[s][static_cast<std::size_t> (j)];
        std::vector<Eigen::Vector3f> own;
        for (std::size_t i = 0; i < urshape.size (); ++i)
          if (instance_of[i] == j)
            own.push_back (urshape[i]);
        const PointKdTree own_tree (own);
        double radius = hole_radius_;
        if (!(radius > 0.0)) {
          const double own_spacing = own.size () >= 2 ? medianPointSpacing (own_tree) : 0.0;
          radius = 1.5 * std::max (spacing, own_spacing);
        }
        const float squared_radius = static_cast<float> (radius * radius);
        for (std::size_t r = 0; r < surface.size (); ++r) {
          const bool has_own = own_tree.nearestKSearch (surface[r], 1, found) == 1 &&
                               found[0].second <= squared_radius;
          if (has_own && mode_ == ReconstructionMode::fill)
            continue;
          NewPoint point;
          point.position =
              (frame.linear * surface[r].template cast<double> () + frame.translation).template cast<float> ();
          point.normal = (frame.normal_to_instance * surface_normal[r].template cast<double> ())
                             .normalized ()
                             .template cast<float> ();
          point.instance_id = static_cast<std::uint32_t> (instance.id);
          point.is_new = has_own ? 0 : 1;
          point.source = source[static_cast<std::size_t> (surface_source[r])];
          added.push_back (point);
        }
      }
    }
  }
  catch (const std::exception& error) {
    PCL_ERROR ("%s %s\n", where, error.what ());
    return ReconstructionResult<PointT> ();
  }

  // Assemble the output.
  PointCloud& cloud = *result.cloud;
  cloud.reserve (n + added.size ());
  result.symmetry = symmetry_;
  std::map<std::uint32_t, std::vector<int>> indices_of;
  bool dense = true;
  const auto append = [&] (const PointT& p, std::uint32_t id, std::uint8_t is_new, int source) {
    if (id != 0)
      indices_of[id].push_back (static_cast<int> (cloud.size ()));
    dense = dense && finite (p);
    cloud.push_back (p);
    result.instance_ids.push_back (id);
    result.is_new.push_back (is_new);
    result.source_indices.push_back (source);
    result.num_new += is_new;
  };
  for (std::size_t i = 0; i < n; ++i) {
    const PointT& p = (*input_)[i];
    const int at = slot[i];
    if (at < 0) {
      append (p, 0, 0, static_cast<int> (i));
      ++result.num_untouched;
      continue;
    }
    const std::size_t k = static_cast<std::size_t> (at);
    if (outlier[k]) {
      ++result.num_outliers;
      if (keep_outliers_)
        append (p, slot_instance[k], 0, static_cast<int> (i));
      continue;
    }
    if (mode_ == ReconstructionMode::superres)
      continue;
    PointT q = p;
    if (valid[k]) {
      q.x = new_position[k].x ();
      q.y = new_position[k].y ();
      q.z = new_position[k].z ();
      detail::setNormal (q, new_normal[k]);
    }
    append (q, slot_instance[k], 0, static_cast<int> (i));
  }
  // Non-finite instance points are never mapped: they pass through with label 0.
  for (const NewPoint& point : added) {
    PointT q = (*input_)[static_cast<std::size_t> (point.source)];
    q.x = point.position.x ();
    q.y = point.position.y ();
    q.z = point.position.z ();
    detail::setNormal (q, point.normal);
    append (q, point.instance_id, point.is_new, -1);
  }
  cloud.width = static_cast<std::uint32_t> (cloud.size ());
  cloud.height = 1;
  cloud.is_dense = dense;
  for (auto& set : result.symmetry.instance_sets)
    for (auto& instance : set.instances) {
      instance.point_indices = indices_of[static_cast<std::uint32_t> (instance.id)];
      instance.num_points = instance.point_indices.size ();
      instance.residuals.clear ();
      instance.feature_indices.clear ();
    }
  result.symmetry.num_input_points = cloud.size ();
  result.success = true;
  return result;
}

} // namespace pcl_symmetry

#define PCL_SYMMETRY_INSTANTIATE_SymmetricReconstruction(T)                                   \
  template class PCL_SYMMETRY_FILTERS_EXPORT pcl_symmetry::SymmetricReconstruction<T>;
