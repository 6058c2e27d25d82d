#pragma once

#include <pcl_symmetry/exports.h>
#include <pcl_symmetry/point_types.h>

#include <pcl/keypoints/keypoint.h>
#include <pcl/memory.h>
#include <pcl/pcl_macros.h>
#include <pcl/point_cloud.h>

#include <vector>

namespace pcl_symmetry {

/** \brief Multi-scale slippage keypoints (Bokeloh et al. 2008; thesis ch. 2.3.1): points whose
  * neighbourhood registers uniquely with itself, each with its own scale eps(k_i).
  *
  * The slippage uniqueness lambda_min / lambda_max (see SlippageFeature) is evaluated at the
  * scales eps_1 .. eps_k, eps_{i+1} = 2 eps_i, and the keypoints are the modes of a mean shift
  * in scale space (position x log2 scale) over that measure, snapped to input points.
  *
  * - eps_1: setSmallestScale (), or by default 8 x the median point spacing (an eps_1 ball then
  *   holds ~200 points); k = 4 by default (eps_1 .. 8 eps_1).
  * - Scale i is analysed on surfels, the means of the points and normals in the cells of a
  *   grid of edge eps_i / 4 (~50 surfels per ball at every scale): density-normalised, so that
  *   a varying LiDAR density does not bias the measure, and the coarse scales cost 4x less each.
  * - Seeds: local maxima of the measure within eps_i / 2 at each scale; mean shift with an
  *   Epanechnikov kernel of radius eps in space and 1.5 octaves in scale, samples weighted by
  *   measure (so a scale-invariant structure such as a corner settles at the finest scale
  *   where it exists); modes within eps / 2 and 1 octave merge (the denser survives).
  * - A keypoint needs uniqueness >= setMinMeasure () (default 0.01: no slippable motion
  *   at SlippageFeature's default slippable ratio) at its own scale.
  *
  * Output points carry x y z and normal of the snapped input point, scale = eps(k_i)
  * (metres, continuous in [eps_1, eps_k]) and measure = uniqueness at that scale, in input
  * index order; getKeypointsIndices () holds their indices into the input cloud. Input points
  * or normals that are not finite are ignored. Deterministic at any thread count.
  *
  * compute () never throws: an empty input, missing normals or a size mismatch log a
  * PCL_ERROR and give an empty output.
  *
  * \code
  * pcl_symmetry::SlippageKeypoint<pcl::PointXYZ, pcl::Normal> detector;
  * detector.setInputCloud (cloud);
  * detector.setNormals (normals);
  * pcl::PointCloud<pcl_symmetry::PointKeypoint> keypoints;
  * detector.compute (keypoints);
  * for (const double eps : detector.getScales ())
  *   std::cout << eps << " ";
  * \endcode
  */
template <typename PointInT, typename PointNT, typename PointOutT = PointKeypoint>
class SlippageKeypoint : public pcl::Keypoint<PointInT, PointOutT>
{
public:
  using Ptr = pcl::shared_ptr<SlippageKeypoint<PointInT, PointNT, PointOutT>>;
  using ConstPtr = pcl::shared_ptr<const SlippageKeypoint<PointInT, PointNT, PointOutT>>;
  using PointCloudIn = pcl::PointCloud<PointInT>;
  using PointCloudN = pcl::PointCloud<PointNT>;
  using PointCloudNConstPtr = typename PointCloudN::ConstPtr;
  using PointCloudOut = pcl::PointCloud<PointOutT>;

  /** name_ "SlippageKeypoint"; smallest scale 0 (derived), 4 scales, min measure 0.01,
    * 10 surfels per ball at least, automatic thread count. */
  SlippageKeypoint ();

  /** The normals of the input cloud (one per input point). */
  void
  setNormals (const PointCloudNConstPtr& normals)
  {
    normals_ = normals;
  }
  PointCloudNConstPtr
  getNormals () const
  {
    return normals_;
  }

  /** eps_1 (metres, >= 0; 0 = 8 x the median point spacing). \throws ParameterError when
    * negative or not finite. */
  void
  setSmallestScale (double eps1);
  double
  getSmallestScale () const
  {
    return smallest_scale_;
  }

  /** k >= 1 scales eps_1 .. 2^(k-1) eps_1 (default 4). \throws ParameterError when < 1 or
    * > 16. */
  void
  setNumberOfScales (int k);
  int
  getNumberOfScales () const
  {
    return num_scales_;
  }

  /** Keypoints need uniqueness >= m at their own scale (default 0.01, in [0, 1]; a cube
    * corner has ~0.1, an edge or a plane ~0). \throws ParameterError outside [0, 1]. */
  void
  setMinMeasure (float m);
  float
  getMinMeasure () const
  {
    return min_measure_;
  }

  /** Fewer surfels than n in a ball make the measure NaN there (default 10, >= 6).
    * \throws ParameterError when < 6. */
  void
  setMinNeighbors (int n);
  int
  getMinNeighbors () const
  {
    return min_neighbors_;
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

  /** The eps_i used by the last compute () (metres; empty after a failed compute ()). */
  std::vector<double>
  getScales () const
  {
    return scales_;
  }

  /** As pcl::Keypoint::compute (), but the output and the keypoint indices are emptied first,
    * so that a failed precondition leaves them empty. */
  void
  compute (PointCloudOut& output);

protected:
  using pcl::Keypoint<PointInT, PointOutT>::name_;
  using pcl::Keypoint<PointInT, PointOutT>::input_;
  using pcl::Keypoint<PointInT, PointOutT>::indices_;
  using pcl::Keypoint<PointInT, PointOutT>::keypoints_indices_;

  /** Only checks the input: the detector builds its own search structures (no pcl::KdTree
    * over the full cloud, and no search radius or k needed). */
  bool
  initCompute () override;

  void
  detectKeypoints (PointCloudOut& output) override;

private:
  PointCloudNConstPtr normals_;
  double smallest_scale_ = 0.0;
  int num_scales_ = 4;
  float min_measure_ = 0.01f;
  int min_neighbors_ = 10;
  unsigned int num_threads_ = 0;
  std::vector<double> scales_;

public:
  PCL_MAKE_ALIGNED_OPERATOR_NEW
};

} // namespace pcl_symmetry

#if defined(PCL_NO_PRECOMPILE) || defined(PCL_SYMMETRY_NO_PRECOMPILE)
#include <pcl_symmetry/features/impl/slippage_keypoint.hpp>
#endif
