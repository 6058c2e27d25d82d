#pragma once

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/features/ring_curvature_histogram.h>

#include <pcl/common/point_tests.h>
#include <pcl/search/kdtree.h>
#include <pcl/search/organized.h>

#include <cmath>
#include <cstddef>
#include <limits>
#include <string>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace pcl_symmetry {

template <typename PointInT, typename PointNT, typename PointOutT>
RingCurvatureHistogram<PointInT, PointNT, PointOutT>::RingCurvatureHistogram ()
{
  feature_name_ = "RingCurvatureHistogram";
}

template <typename PointInT, typename PointNT, typename PointOutT>
void
RingCurvatureHistogram<PointInT, PointNT, PointOutT>::setScales (const std::vector<float>& scales)
{
  for (std::size_t i = 0; i < scales.size (); ++i)
    if (!std::isfinite (scales[i]) || scales[i] <= 0.0f)
      throw ParameterError ("RingCurvatureHistogram::setScales: scales[" + std::to_string (i) +
                            "] = " + std::to_string (scales[i]) +
                            " (metres) must be finite and > 0");
  scales_ = scales;
}

template <typename PointInT, typename PointNT, typename PointOutT>
void
RingCurvatureHistogram<PointInT, PointNT, PointOutT>::setScalesFromKeypoints (
    const pcl::PointCloud<PointKeypoint>& keypoints)
{
  std::vector<float> scales;
  scales.reserve (keypoints.size ());
  for (const PointKeypoint& keypoint : keypoints)
    scales.push_back (keypoint.scale);
  setScales (scales);
}

template <typename PointInT, typename PointNT, typename PointOutT>
void
RingCurvatureHistogram<PointInT, PointNT, PointOutT>::setMinNeighbors (int n)
{
  if (n < 3)
    throw ParameterError ("RingCurvatureHistogram::setMinNeighbors: min_neighbors = " +
                          std::to_string (n) + " must be >= 3");
  min_neighbors_ = n;
}

template <typename PointInT, typename PointNT, typename PointOutT>
void
RingCurvatureHistogram<PointInT, PointNT, PointOutT>::setCurvatureNeighbors (int k)
{
  if (k < 3)
    throw ParameterError ("RingCurvatureHistogram::setCurvatureNeighbors: k = " +
                          std::to_string (k) + " must be >= 3");
  curvature_neighbors_ = k;
}

template <typename PointInT, typename PointNT, typename PointOutT>
bool
RingCurvatureHistogram<PointInT, PointNT, PointOutT>::initCompute ()
{
  if (!input_) {
    PCL_ERROR ("[pcl_symmetry::RingCurvatureHistogram::compute] no input cloud "
               "(setInputCloud)\n");
    return false;
  }
  if (input_->empty ()) {
    PCL_ERROR ("[pcl_symmetry::RingCurvatureHistogram::compute] the input cloud is empty\n");
    return false;
  }
  const std::size_t surface_size = surface_ ? surface_->size () : input_->size ();
  if (!normals_) {
    PCL_ERROR ("[pcl_symmetry::RingCurvatureHistogram::compute] no normals "
               "(setInputNormals: the normals of the search surface)\n");
    return false;
  }
  if (normals_->size () != surface_size) {
    PCL_ERROR ("[pcl_symmetry::RingCurvatureHistogram::compute] %zu normals for a search "
               "surface of %zu points: give one normal per surface point\n",
               normals_->size (), surface_size);
    return false;
  }
  if (k_ != 0) {
    PCL_ERROR ("[pcl_symmetry::RingCurvatureHistogram::compute] a k-nearest search (k = %d) "
               "is set; the descriptor needs a radius: setKSearch (0), then setScales or "
               "setRadiusSearch\n",
               k_);
    return false;
  }
  if (scales_.empty () && !(search_radius_ > 0.0)) {
    PCL_ERROR ("[pcl_symmetry::RingCurvatureHistogram::compute] no scale: give per-query "
               "scales (setScales) or a radius (setRadiusSearch)\n");
    return false;
  }
  if (!pcl::PCLBase<PointInT>::initCompute ()) {
    PCL_ERROR ("[pcl_symmetry::RingCurvatureHistogram::compute] the input indices could not "
               "be set up\n");
    return false;
  }
  for (const auto index : *indices_)
    if (index < 0 || static_cast<std::size_t> (index) >= input_->size ()) {
      PCL_ERROR ("[pcl_symmetry::RingCurvatureHistogram::compute] index %d out of range for "
                 "an input cloud of %zu points\n",
                 static_cast<int> (index), input_->size ());
      return false;
    }
  if (!scales_.empty () && scales_.size () != indices_->size ()) {
    PCL_ERROR ("[pcl_symmetry::RingCurvatureHistogram::compute] %zu scales for %zu queries: "
               "give one scale per index (setScales), or none to use the search radius\n",
               scales_.size (), indices_->size ());
    return false;
  }

  // As pcl::Feature::initCompute: the input is its own search surface by default.
  if (!surface_) {
    fake_surface_ = true;
    surface_ = input_;
  }
  if (!tree_) {
    if (surface_->isOrganized () && input_->isOrganized ())
      tree_.reset (new pcl::search::OrganizedNeighbor<PointInT> ());
    else
      tree_.reset (new pcl::search::KdTree<PointInT> (false));
  }
  if (tree_->getInputCloud () != surface_)
    tree_->setInputCloud (surface_);
  return true;
}

template <typename PointInT, typename PointNT, typename PointOutT>
void
RingCurvatureHistogram<PointInT, PointNT, PointOutT>::computeFeature (PointCloudOut& output)
{
  const std::ptrdiff_t num_queries = static_cast<std::ptrdiff_t> (indices_->size ());
  const bool per_query_scale = !scales_.empty ();
  const bool check_queries = !input_->is_dense;
  const float nan = std::numeric_limits<float>::quiet_NaN ();
  bool all_valid = true;

#ifdef _OPENMP
  const int threads = threads_ > 0 ? static_cast<int> (threads_) : omp_get_max_threads ();
#endif

#pragma omp parallel num_threads(threads) reduction(&& : all_valid)
  {
    pcl::Indices neighbours, curvature_neighbours;
    std::vector<float> squared_distances, curvature_squared_distances;
    RingCurvatureAccumulator accumulator;

    // Every query is independent and writes only its own output: the result does not depend
    // on the schedule or the thread count.
#pragma omp for schedule(dynamic, 4)
    for (std::ptrdiff_t q = 0; q < num_queries; ++q) {
      float* const histogram = output[q].histogram;
      const PointInT& query = (*input_)[(*indices_)[q]];
      const float eps = per_query_scale ? scales_[q] : static_cast<float> (search_radius_);
      bool valid = !check_queries || pcl::isXYZFinite (query);

      if (valid)
        valid = tree_->radiusSearch (query, eps, neighbours, squared_distances) > 0;

      if (valid) {
        const float inverse_squared_eps = 1.0f / (eps * eps);
        accumulator.reset ();
        for (std::size_t j = 0; j < neighbours.size (); ++j) {
          const auto index = neighbours[j];
          const PointNT& normal = (*normals_)[index];
          if (!pcl::isNormalFinite (normal))
            continue;
          // The principal curvatures of p_j from its own nearest neighbours: they do not
          // depend on the keypoint, its normal or eps.
          const Eigen::Vector3f p_j = (*surface_)[index].getVector3fMap ();
          ShapeOperatorFit fit (normal.getNormalVector3fMap ());
          if (tree_->nearestKSearch ((*surface_)[index], curvature_neighbors_ + 1,
                                     curvature_neighbours, curvature_squared_distances) <= 0)
            continue;
          for (const auto other : curvature_neighbours) {
            const PointNT& other_normal = (*normals_)[other];
            if (other == index || !pcl::isNormalFinite (other_normal))
              continue;
            fit.add ((*surface_)[other].getVector3fMap () - p_j,
                     other_normal.getNormalVector3fMap ());
          }
          float kappa_max, kappa_min;
          if (fit.solve (kappa_max, kappa_min))
            accumulator.add (squared_distances[j] * inverse_squared_eps, eps * kappa_max,
                             eps * kappa_min);
        }
        valid = accumulator.count () >= min_neighbors_;
      }

      if (valid) {
        RingCurvatureSignature56 signature;
        accumulator.finish (signature);
        for (int i = 0; i < RingCurvatureSignature56::descriptorSize (); ++i)
          histogram[i] = signature.histogram[i];
      }
      else {
        for (int i = 0; i < RingCurvatureSignature56::descriptorSize (); ++i)
          histogram[i] = nan;
        all_valid = false;
      }
    }
  }
  output.is_dense = all_valid;
}

} // namespace pcl_symmetry

#define PCL_SYMMETRY_INSTANTIATE_RingCurvatureHistogram(T, NT, OutT)                         \
  template class PCL_SYMMETRY_EXPORT pcl_symmetry::RingCurvatureHistogram<T, NT, OutT>;
