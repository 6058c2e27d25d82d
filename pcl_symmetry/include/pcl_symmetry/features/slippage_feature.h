#pragma once

#include <pcl_symmetry/exports.h>
#include <pcl_symmetry/point_types.h>

#include <pcl/features/feature.h>
#include <pcl/memory.h>
#include <pcl/pcl_macros.h>
#include <pcl/point_cloud.h>

namespace pcl_symmetry {

/** \brief Slippage analysis of each query point's neighbourhood (Gelfand and Guibas 2004):
  * how uniquely the patch registers with itself under rigid motions.
  *
  * For the neighbours p_j (with unit normals n_j) of a query point, the 6x6 slippage matrix
  *   C = 1/m sum_j [((p_j - c) / r) x n_j ; n_j] [((p_j - c) / r) x n_j ; n_j]^T
  * is built in a frame centred on the neighbourhood's centroid c and scaled by its radius r
  * (the search radius, or with setKSearch () the distance to the farthest neighbour), so that
  * rotations and translations are comparable and the result is scale-free (a shape scaled by
  * 2 analysed at twice the radius gives the same signature). Its eigenvectors with small
  * eigenvalues are the slippable motions: a plane has 3, a sphere 3, a cylinder 2, a screw
  * surface 1, a generic corner 0.
  *
  * Output per query point (SlippageSignature): uniqueness lambda_min / lambda_max, the number
  * of eigenvalues below getSlippableRatio () x lambda_max, and the eigenvalues (ascending,
  * divided by the largest). Query points that are not finite, or have fewer than
  * getMinNeighbors () neighbours with finite normals, get NaN in every field and make
  * output.is_dense false. compute () never throws: no input, an empty cloud, missing normals
  * or a normal count other than the surface's log a PCL_ERROR and give an empty output.
  *
  * \code
  * pcl_symmetry::SlippageFeature<pcl::PointXYZ, pcl::Normal> slippage;
  * slippage.setInputCloud (cloud);
  * slippage.setInputNormals (normals);
  * slippage.setRadiusSearch (0.1);           // eps, metres
  * pcl::PointCloud<pcl_symmetry::SlippageSignature> signatures;
  * slippage.compute (signatures);
  * std::cout << signatures[0].num_slippable << " slippable motions\n";
  * \endcode
  */
template <typename PointInT, typename PointNT, typename PointOutT = SlippageSignature>
class SlippageFeature : public pcl::FeatureFromNormals<PointInT, PointNT, PointOutT>
{
public:
  using Ptr = pcl::shared_ptr<SlippageFeature<PointInT, PointNT, PointOutT>>;
  using ConstPtr = pcl::shared_ptr<const SlippageFeature<PointInT, PointNT, PointOutT>>;
  using PointCloudOut = typename pcl::Feature<PointInT, PointOutT>::PointCloudOut;

  /** feature_name_ "SlippageFeature"; min neighbours 10, slippable ratio 0.01, automatic
    * thread count. Set the radius (eps, metres) with setRadiusSearch (). */
  SlippageFeature ();

  /** Fewer neighbours (with finite normals, the query point included) give NaN (default 10).
    * \throws ParameterError when n < 6 (the matrix has 6 degrees of freedom). */
  void
  setMinNeighbors (int n);
  int
  getMinNeighbors () const
  {
    return min_neighbors_;
  }

  /** An eigenvalue below r x lambda_max counts as a slippable motion (default 0.01).
    * \throws ParameterError unless 0 < r < 1. */
  void
  setSlippableRatio (double r);
  double
  getSlippableRatio () const
  {
    return slippable_ratio_;
  }

  /** OpenMP threads (0 = OpenMP's default); the output does not depend on it. */
  void
  setNumberOfThreads (unsigned int n)
  {
    num_threads_ = n;
  }
  unsigned int
  getNumberOfThreads () const
  {
    return num_threads_;
  }

protected:
  using pcl::Feature<PointInT, PointOutT>::feature_name_;
  using pcl::Feature<PointInT, PointOutT>::input_;
  using pcl::Feature<PointInT, PointOutT>::indices_;
  using pcl::Feature<PointInT, PointOutT>::surface_;
  using pcl::Feature<PointInT, PointOutT>::search_radius_;
  using pcl::Feature<PointInT, PointOutT>::search_parameter_;
  using pcl::FeatureFromNormals<PointInT, PointNT, PointOutT>::normals_;

  /** Checks input and normals with pcl_symmetry's messages, then PCL's checks. */
  bool
  initCompute () override;

  void
  computeFeature (PointCloudOut& output) override;

private:
  int min_neighbors_ = 10;
  double slippable_ratio_ = 0.01;
  unsigned int num_threads_ = 0;

public:
  PCL_MAKE_ALIGNED_OPERATOR_NEW
};

} // namespace pcl_symmetry

#if defined(PCL_NO_PRECOMPILE) || defined(PCL_SYMMETRY_NO_PRECOMPILE)
#include <pcl_symmetry/features/impl/slippage_feature.hpp>
#endif
