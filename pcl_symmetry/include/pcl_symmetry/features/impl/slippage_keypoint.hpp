#pragma once

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/features/slippage_keypoint.h>
#include <pcl_symmetry/features/slippage_keypoint_detection.h>

#include <pcl/console/print.h>
#include <pcl/for_each_type.h>
#include <pcl/type_traits.h>

#include <cmath>
#include <string>

namespace pcl_symmetry {

template <typename PointInT, typename PointNT, typename PointOutT>
SlippageKeypoint<PointInT, PointNT, PointOutT>::SlippageKeypoint ()
{
  name_ = "SlippageKeypoint";
}

template <typename PointInT, typename PointNT, typename PointOutT>
void
SlippageKeypoint<PointInT, PointNT, PointOutT>::setSmallestScale (double eps1)
{
  if (!(eps1 >= 0.0) || !std::isfinite (eps1))
    throw ParameterError ("SlippageKeypoint: smallest scale must be >= 0 (0 = derived), got " +
                          std::to_string (eps1));
  smallest_scale_ = eps1;
}

template <typename PointInT, typename PointNT, typename PointOutT>
void
SlippageKeypoint<PointInT, PointNT, PointOutT>::setNumberOfScales (int k)
{
  if (k < 1 || k > 16)
    throw ParameterError ("SlippageKeypoint: number of scales must be in [1, 16], got " +
                          std::to_string (k));
  num_scales_ = k;
}

template <typename PointInT, typename PointNT, typename PointOutT>
void
SlippageKeypoint<PointInT, PointNT, PointOutT>::setMinMeasure (float m)
{
  if (!(m >= 0.0f && m <= 1.0f))
    throw ParameterError ("SlippageKeypoint: min measure must be in [0, 1], got " +
                          std::to_string (m));
  min_measure_ = m;
}

template <typename PointInT, typename PointNT, typename PointOutT>
void
SlippageKeypoint<PointInT, PointNT, PointOutT>::setMinNeighbors (int n)
{
  if (n < 6)
    throw ParameterError ("SlippageKeypoint: min neighbors must be >= 6, got " +
                          std::to_string (n));
  min_neighbors_ = n;
}

template <typename PointInT, typename PointNT, typename PointOutT>
void
SlippageKeypoint<PointInT, PointNT, PointOutT>::compute (PointCloudOut& output)
{
  output.clear ();
  keypoints_indices_.reset (new pcl::PointIndices);
  scales_.clear ();
  pcl::Keypoint<PointInT, PointOutT>::compute (output);
}

template <typename PointInT, typename PointNT, typename PointOutT>
bool
SlippageKeypoint<PointInT, PointNT, PointOutT>::initCompute ()
{
  if (!input_) {
    PCL_ERROR ("[pcl_symmetry::SlippageKeypoint::compute] no input cloud set\n");
    return false;
  }
  if (!pcl::PCLBase<PointInT>::initCompute ())
    return false;
  keypoints_indices_.reset (new pcl::PointIndices);
  return true;
}

template <typename PointInT, typename PointNT, typename PointOutT>
void
SlippageKeypoint<PointInT, PointNT, PointOutT>::detectKeypoints (PointCloudOut& output)
{
  output.clear ();
  output.is_dense = true;
  keypoints_indices_->indices.clear ();
  scales_.clear ();
  if (input_->empty () || indices_->empty ()) {
    PCL_ERROR ("[pcl_symmetry::SlippageKeypoint::compute] the input cloud is empty\n");
    return;
  }
  if (!normals_) {
    PCL_ERROR ("[pcl_symmetry::SlippageKeypoint::compute] no normals set (setNormals)\n");
    return;
  }
  if (normals_->size () != input_->size ()) {
    PCL_ERROR ("[pcl_symmetry::SlippageKeypoint::compute] %zu normals for %zu input points\n",
               static_cast<std::size_t> (normals_->size ()),
               static_cast<std::size_t> (input_->size ()));
    return;
  }

  // Finite points with finite, non-zero normals, in indices_ order.
  std::vector<Eigen::Vector3f> points, normals;
  std::vector<int> original;
  points.reserve (indices_->size ());
  normals.reserve (indices_->size ());
  original.reserve (indices_->size ());
  for (const auto index : *indices_) {
    const PointInT& p = (*input_)[index];
    const PointNT& n = (*normals_)[index];
    const Eigen::Vector3f normal (n.normal_x, n.normal_y, n.normal_z);
    const float norm = normal.norm ();
    if (!std::isfinite (p.x) || !std::isfinite (p.y) || !std::isfinite (p.z) ||
        !std::isfinite (norm) || !(norm > 0.0f))
      continue;
    points.emplace_back (p.x, p.y, p.z);
    normals.push_back (normal / norm);
    original.push_back (static_cast<int> (index));
  }

  SlippageKeypointParameters parameters;
  parameters.smallest_scale = smallest_scale_;
  parameters.num_scales = num_scales_;
  parameters.min_measure = min_measure_;
  parameters.min_neighbors = min_neighbors_;
  parameters.num_threads = static_cast<int> (num_threads_);
  const SlippageKeypointResult result = detectSlippageKeypoints (points, normals, parameters);
  if (result.scales.empty ()) {
    PCL_ERROR ("[pcl_symmetry::SlippageKeypoint::compute] %s\n", result.error.c_str ());
    return;
  }
  scales_ = result.scales;

  // result.indices ascend, and so do original[] for the default indices.
  output.resize (result.indices.size ());
  keypoints_indices_->indices.resize (result.indices.size ());
  using FieldList = typename pcl::traits::fieldList<PointOutT>::type;
  for (std::size_t i = 0; i < result.indices.size (); ++i) {
    const int index = original[result.indices[i]];
    keypoints_indices_->indices[i] = index;
    const PointInT& p = (*input_)[index];
    const Eigen::Vector3f& n = normals[result.indices[i]];
    PointOutT& keypoint = output[i];
    keypoint = PointOutT ();
    keypoint.x = p.x;
    keypoint.y = p.y;
    keypoint.z = p.z;
    pcl::for_each_type<FieldList> (pcl::SetIfFieldExists<PointOutT, float> (keypoint, "normal_x", n.x ()));
    pcl::for_each_type<FieldList> (pcl::SetIfFieldExists<PointOutT, float> (keypoint, "normal_y", n.y ()));
    pcl::for_each_type<FieldList> (pcl::SetIfFieldExists<PointOutT, float> (keypoint, "normal_z", n.z ()));
    pcl::for_each_type<FieldList> (
        pcl::SetIfFieldExists<PointOutT, float> (keypoint, "scale", result.keypoint_scales[i]));
    pcl::for_each_type<FieldList> (
        pcl::SetIfFieldExists<PointOutT, float> (keypoint, "measure", result.measures[i]));
  }
  output.width = static_cast<std::uint32_t> (output.size ());
  output.height = 1;
  output.is_dense = true;
}

} // namespace pcl_symmetry

#define PCL_SYMMETRY_INSTANTIATE_SlippageKeypoint(T, NT, OutT)                             \
  template class PCL_SYMMETRY_EXPORT pcl_symmetry::SlippageKeypoint<T, NT, OutT>;
