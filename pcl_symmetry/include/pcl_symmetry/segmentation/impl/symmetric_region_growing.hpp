#pragma once

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/segmentation/symmetric_region_growing.h>

#include <pcl/console/print.h>

#include <cmath>
#include <exception>
#include <string>

namespace pcl_symmetry {

template <typename PointT, typename NormalT>
void
SymmetricRegionGrowing<PointT, NormalT>::setParameters (const RegionGrowingParameters& parameters)
{
  checkParameters (parameters);
  parameters_ = parameters;
}

template <typename PointT, typename NormalT>
void
SymmetricRegionGrowing<PointT, NormalT>::setNumberOfNeighbours (int k)
{
  RegionGrowingParameters p = parameters_;
  p.neighbours = k;
  setParameters (p);
}

template <typename PointT, typename NormalT>
void
SymmetricRegionGrowing<PointT, NormalT>::setDistanceTolerance (double tolerance)
{
  RegionGrowingParameters p = parameters_;
  p.distance_tolerance = tolerance;
  setParameters (p);
}

template <typename PointT, typename NormalT>
void
SymmetricRegionGrowing<PointT, NormalT>::setNormalTolerance (double degrees)
{
  RegionGrowingParameters p = parameters_;
  p.normal_tolerance_deg = degrees;
  setParameters (p);
}

template <typename PointT, typename NormalT>
void
SymmetricRegionGrowing<PointT, NormalT>::setPointNormalTolerance (double degrees)
{
  RegionGrowingParameters p = parameters_;
  p.point_normal_tolerance_deg = degrees;
  setParameters (p);
}

template <typename PointT, typename NormalT>
void
SymmetricRegionGrowing<PointT, NormalT>::setNumberOfThreads (int threads)
{
  if (threads < 0)
    throw ParameterError ("SymmetricRegionGrowing::setNumberOfThreads: must be >= 0, got " +
                          std::to_string (threads));
  threads_ = threads;
}

template <typename PointT, typename NormalT>
void
SymmetricRegionGrowing<PointT, NormalT>::setCellSize (double size)
{
  RegionGrowingParameters p = parameters_;
  p.cell_size = size;
  setParameters (p);
}

template <typename PointT, typename NormalT>
void
SymmetricRegionGrowing<PointT, NormalT>::extract (std::vector<pcl::PointIndices>& regions)
{
  regions.clear ();
  output_ = GrowingOutput ();
  if (!this->initCompute ()) {
    PCL_ERROR ("[pcl_symmetry::SymmetricRegionGrowing::extract] no input cloud, or indices "
               "outside it\n");
    return;
  }
  if (input_->empty ()) {
    PCL_ERROR ("[pcl_symmetry::SymmetricRegionGrowing::extract] the input cloud is empty\n");
    this->deinitCompute ();
    return;
  }
  if (normals_ && normals_->size () != input_->size ()) {
    PCL_ERROR ("[pcl_symmetry::SymmetricRegionGrowing::extract] %zu normals for %zu points\n",
               static_cast<std::size_t> (normals_->size ()), static_cast<std::size_t> (input_->size ()));
    this->deinitCompute ();
    return;
  }
  GrowingInput input;
  input.cloud_size = input_->size ();
  input.threads = threads_;
  input.tree = tree_;
  input.spacing = spacing_;
  input.feature_scales = feature_scales_;
  input.allow_reflections = allow_reflections_;
  input.points.reserve (indices_->size ());
  for (const auto index : *indices_) {
    const PointT& p = (*input_)[index];
    if (!std::isfinite (p.x) || !std::isfinite (p.y) || !std::isfinite (p.z))
      continue;
    input.points.emplace_back (p.x, p.y, p.z);
    input.cloud_indices.push_back (static_cast<int> (index));
    if (normals_) {
      const NormalT& n = (*normals_)[index];
      input.normals.emplace_back (n.normal_x, n.normal_y, n.normal_z);
    }
  }
  if (input.points.size () < 3) {
    PCL_ERROR ("[pcl_symmetry::SymmetricRegionGrowing::extract] %zu finite points; growing needs "
               "at least 3\n", input.points.size ());
    this->deinitCompute ();
    return;
  }
  try {
    output_ = growSymmetricRegions (input, seeds_, feature_points_, parameters_, progress_);
  }
  catch (const std::exception& e) {
    PCL_ERROR ("[pcl_symmetry::SymmetricRegionGrowing::extract] %s\n", e.what ());
    output_ = GrowingOutput ();
    this->deinitCompute ();
    return;
  }
  catch (...) {
    PCL_ERROR ("[pcl_symmetry::SymmetricRegionGrowing::extract] unknown failure\n");
    output_ = GrowingOutput ();
    this->deinitCompute ();
    return;
  }
  output_.symmetry.num_input_points = input_->size ();
  for (const auto& set : output_.symmetry.instance_sets)
    for (const auto& instance : set.instances) {
      pcl::PointIndices region;
      region.header = input_->header;
      region.indices.assign (instance.point_indices.begin (), instance.point_indices.end ());
      regions.push_back (std::move (region));
    }
  this->deinitCompute ();
}

} // namespace pcl_symmetry

#define PCL_SYMMETRY_INSTANTIATE_SymmetricRegionGrowing(T, NT)                              \
  template class PCL_SYMMETRY_EXPORT pcl_symmetry::SymmetricRegionGrowing<T, NT>;
