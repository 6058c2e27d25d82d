#pragma once

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/features/slippage_analysis.h>
#include <pcl_symmetry/features/slippage_feature.h>

#include <pcl/console/print.h>

#include <omp.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace pcl_symmetry {

template <typename PointInT, typename PointNT, typename PointOutT>
SlippageFeature<PointInT, PointNT, PointOutT>::SlippageFeature ()
{
  feature_name_ = "SlippageFeature";
}

template <typename PointInT, typename PointNT, typename PointOutT>
void
SlippageFeature<PointInT, PointNT, PointOutT>::setMinNeighbors (int n)
{
  if (n < 6)
    throw ParameterError ("SlippageFeature: min neighbors must be >= 6, got " +
                          std::to_string (n));
  min_neighbors_ = n;
}

template <typename PointInT, typename PointNT, typename PointOutT>
void
SlippageFeature<PointInT, PointNT, PointOutT>::setSlippableRatio (double r)
{
  if (!(r > 0.0 && r < 1.0))
    throw ParameterError ("SlippageFeature: slippable ratio must be in (0, 1), got " +
                          std::to_string (r));
  slippable_ratio_ = r;
}

template <typename PointInT, typename PointNT, typename PointOutT>
bool
SlippageFeature<PointInT, PointNT, PointOutT>::initCompute ()
{
  if (!input_) {
    PCL_ERROR ("[pcl_symmetry::SlippageFeature::compute] no input cloud set\n");
    return false;
  }
  if (input_->empty ()) {
    PCL_ERROR ("[pcl_symmetry::SlippageFeature::compute] the input cloud is empty\n");
    return false;
  }
  if (!normals_) {
    PCL_ERROR ("[pcl_symmetry::SlippageFeature::compute] no normals set (setInputNormals)\n");
    return false;
  }
  const std::size_t surface_size = surface_ ? surface_->size () : input_->size ();
  if (normals_->size () != surface_size) {
    PCL_ERROR ("[pcl_symmetry::SlippageFeature::compute] %zu normals for %zu surface points\n",
               static_cast<std::size_t> (normals_->size ()), surface_size);
    return false;
  }
  return pcl::FeatureFromNormals<PointInT, PointNT, PointOutT>::initCompute ();
}

template <typename PointInT, typename PointNT, typename PointOutT>
void
SlippageFeature<PointInT, PointNT, PointOutT>::computeFeature (PointCloudOut& output)
{
  const float nan = std::numeric_limits<float>::quiet_NaN ();
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t> (indices_->size ());
  std::vector<char> finite (indices_->size (), 0);
  const bool radius_mode = search_radius_ > 0.0;
  const int threads = num_threads_ > 0 ? static_cast<int> (num_threads_) : omp_get_max_threads ();

#pragma omp parallel num_threads(threads)
  {
    pcl::Indices neighbours;
    std::vector<float> sqr_distances;
#pragma omp for schedule(dynamic, 256)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      PointOutT& out = output[i];
      out.uniqueness = out.num_slippable = nan;
      for (float& value : out.eigenvalues)
        value = nan;
      const PointInT& query = (*input_)[(*indices_)[i]];
      if (!std::isfinite (query.x) || !std::isfinite (query.y) || !std::isfinite (query.z))
        continue;
      if (this->searchForNeighbors ((*indices_)[i], search_parameter_, neighbours,
                                    sqr_distances) < static_cast<int> (min_neighbors_))
        continue;
      const Eigen::Vector3d origin (query.x, query.y, query.z);
      SlippageMoments moments;
      float max_sqr_distance = 0.0f;
      for (std::size_t j = 0; j < neighbours.size (); ++j) {
        const PointInT& p = (*surface_)[neighbours[j]];
        const PointNT& normal = (*normals_)[neighbours[j]];
        const Eigen::Vector3d nj (normal.normal_x, normal.normal_y, normal.normal_z);
        const double norm = nj.norm ();
        if (!std::isfinite (p.x) || !std::isfinite (p.y) || !std::isfinite (p.z) ||
            !std::isfinite (norm) || !(norm > 0.0))
          continue;
        moments.add (Eigen::Vector3d (p.x, p.y, p.z) - origin, nj / norm);
        max_sqr_distance = std::max (max_sqr_distance, sqr_distances[j]);
      }
      if (moments.count < min_neighbors_)
        continue;
      const double scale = radius_mode ? search_radius_ : std::sqrt (max_sqr_distance);
      if (!(scale > 0.0))
        continue;
      const SlippageAnalysis analysis =
          analyseSlippage (slippageMatrix (moments, scale), slippable_ratio_);
      if (!std::isfinite (analysis.uniqueness))
        continue;
      const double lambda_max = analysis.eigenvalues[5];
      out.uniqueness = static_cast<float> (analysis.uniqueness);
      out.num_slippable = static_cast<float> (analysis.num_slippable);
      for (int e = 0; e < 6; ++e)
        out.eigenvalues[e] = static_cast<float> (analysis.eigenvalues[e] / lambda_max);
      finite[i] = 1;
    }
  }
  output.is_dense = true;
  for (const char f : finite)
    if (!f) {
      output.is_dense = false;
      break;
    }
}

} // namespace pcl_symmetry

#define PCL_SYMMETRY_INSTANTIATE_SlippageFeature(T, NT, OutT)                              \
  template class PCL_SYMMETRY_EXPORT pcl_symmetry::SlippageFeature<T, NT, OutT>;
