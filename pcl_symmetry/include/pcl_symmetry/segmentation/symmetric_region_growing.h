#pragma once

#include <pcl_symmetry/common/symmetry_set.h>
#include <pcl_symmetry/exports.h>
#include <pcl_symmetry/features/point_kdtree.h>
#include <pcl_symmetry/segmentation/region_growing_parameters.h>

#include <pcl/PointIndices.h>
#include <pcl/pcl_base.h>
#include <pcl/point_cloud.h>

#include <Eigen/Core>

#include <functional>
#include <memory>
#include <vector>

namespace pcl_symmetry {

/** \brief The plain-array input of the growing core (what SymmetricRegionGrowing hands over). */
struct PCL_SYMMETRY_EXPORT GrowingInput
{
  /** Finite points (metres) and, parallel to them, their indices in the user's cloud. */
  std::vector<Eigen::Vector3f> points;
  std::vector<int> cloud_indices;
  /** Normals parallel to points (unit or NaN); empty = estimate them. */
  std::vector<Eigen::Vector3f> normals;
  /** Size of the user's cloud (for per-point outputs). */
  std::size_t cloud_size = 0;
  /** OpenMP threads (0 = OpenMP's default). The result does not depend on it. */
  int threads = 0;
  /** Optional: a kd-tree over exactly \a points (in their order) and their median spacing
    * (0 = compute it), when the caller has them already; ignored when the size differs. */
  std::shared_ptr<const PointKdTree> tree;
  double spacing = 0.0;
  /** Optional, parallel to the feature_points of growSymmetricRegions (): the scale of each
    * feature (metres, the radius of the neighbourhood it describes). The seed alignment
    * compares instances within this radius of their seeds; empty = 8 point spacings. */
  std::vector<float> feature_scales;
  /** Whether the seed alignment may give an instance the mirror image of its transform (when
    * its seeds cannot tell the two apart). The matcher's setAllowReflections () says the same. */
  bool allow_reflections = true;
};

/** \brief The output of the growing core. */
struct PCL_SYMMETRY_EXPORT GrowingOutput
{
  /** The input symmetry set with point_indices, residuals and (refined) transforms filled;
    * instances and sets that grew too little removed when min_instance_points asks for it. */
  SymmetrySet symmetry;
  /** Per point of the user's cloud: matching residual (metres) of labelled points, NaN
    * elsewhere. */
  std::vector<float> point_residuals;
  GrowingStatistics statistics;
};

/** Progress in [0, 1]; return false to cancel (the growing then stops with what it has). */
using GrowingProgress = std::function<bool (double)>;

/** \brief The non-template core of SymmetricRegionGrowing.
  * \param[in] seeds transforms (urshape -> instance) and seed points: feature_indices of every
  *   instance map through \a feature_points to indices into \a input.cloud_indices' cloud
  *   (-1 entries are skipped); feature_points empty means feature_indices are cloud indices.
  * \throws ParameterError for impossible parameters (naming the parameter). */
PCL_SYMMETRY_EXPORT GrowingOutput
growSymmetricRegions (const GrowingInput& input, const SymmetrySet& seeds,
                      const std::vector<int>& feature_points,
                      const RegionGrowingParameters& parameters,
                      const GrowingProgress& progress = GrowingProgress ());

/** \brief Simultaneous ICP-based region growing (thesis ch. 2.5, 2.6): turns the discrete
  * feature matches of FeatureGraphMatcher into dense, disjoint regions of the point cloud, one
  * per instance, with refined transforms and per-point residuals.
  *
  * Every instance grows from its own features at once, all instance sets simultaneously,
  * nearest-to-a-feature first. A point (point-wise growing) or a grid cell on the urshape (grid
  * growing) joins instance i when its geometry, mapped by T_j T_i^-1 into every other instance
  * j of the set, meets the surface there: position within the distance tolerance and normals
  * within the normal tolerance. Up to outlier_share of the other instances may disagree and up
  * to hole_share may have no data there (occlusion shadows, acquisition holes). A point
  * belongs to at most one instance (the first to reach it), so the result is disjoint. When
  * regions are large enough ICP refines each transform and the regions are grown again.
  *
  * Point-wise growing projects points with an MLS-style fit (PCA tangent frame, bivariate
  * quadratic, Gaussian window exp(-|x|^2 / sigma^2)); grid growing fits planes in spheres of
  * radius r_comp = 2 x the cell diagonal. The default, GrowingMethod::automatic, picks by
  * cloud size.
  *
  * \code
  * pcl_symmetry::SymmetricRegionGrowing<pcl::PointXYZ, pcl::Normal> growing;
  * growing.setInputCloud (cloud);
  * growing.setInputNormals (normals);                    // optional
  * growing.setSymmetry (matched, keypoint_indices);      // matcher result, keypoint -> point
  * std::vector<pcl::PointIndices> regions;               // one per instance
  * growing.extract (regions);
  * const pcl_symmetry::SymmetrySet& result = growing.getResult ();
  * \endcode
  *
  * extract () never throws: no input, an empty cloud, a normals size mismatch or seeds beyond
  * the cloud log a PCL_ERROR and give empty regions. Setters throw ParameterError for
  * impossible values.
  */
template <typename PointT, typename NormalT>
class SymmetricRegionGrowing : public pcl::PCLBase<PointT>
{
public:
  using Ptr = std::shared_ptr<SymmetricRegionGrowing<PointT, NormalT>>;
  using ConstPtr = std::shared_ptr<const SymmetricRegionGrowing<PointT, NormalT>>;
  using Normals = pcl::PointCloud<NormalT>;
  using NormalsConstPtr = typename Normals::ConstPtr;

  SymmetricRegionGrowing () = default;

  /** Normals of the input cloud (optional: estimated when not given). */
  void
  setInputNormals (const NormalsConstPtr& normals)
  {
    normals_ = normals;
  }
  NormalsConstPtr
  getInputNormals () const
  {
    return normals_;
  }

  /** \brief The discrete symmetry to grow: instance sets with transforms and feature indices.
    * \param[in] feature_points feature index -> index into the input cloud (for the matcher's
    *   result: the keypoint indices of SlippageKeypoint); empty = feature indices are cloud
    *   indices.
    * \param[in] feature_scales feature index -> its scale (metres: PointKeypoint::scale), the
    *   radius within which the seed alignment compares the instances; empty = 8 spacings. */
  void
  setSymmetry (const SymmetrySet& symmetry, const std::vector<int>& feature_points = {},
               const std::vector<float>& feature_scales = {})
  {
    seeds_ = symmetry;
    feature_points_ = feature_points;
    feature_scales_ = feature_scales;
  }

  /** \brief May the seed alignment mirror a transform (default true)? Set it as the matcher's
    * setAllowReflections (). */
  void
  setAllowReflections (bool allow)
  {
    allow_reflections_ = allow;
  }

  /** All parameters at once. \throws ParameterError for an impossible value. */
  void
  setParameters (const RegionGrowingParameters& parameters);
  const RegionGrowingParameters&
  getParameters () const
  {
    return parameters_;
  }

  void
  setMethod (GrowingMethod method)
  {
    parameters_.method = method;
  }
  /** Neighbours of the kNN graph (in [1, 100]). */
  void
  setNumberOfNeighbours (int k);
  /** Distance tolerance (metres, >= 0; 0 = derived). */
  void
  setDistanceTolerance (double tolerance);
  /** Grid growing's normal tolerance between fitted planes (degrees, in (0, 90]). */
  void
  setNormalTolerance (double degrees);
  /** Point-wise growing's normal tolerance between MLS normals (degrees, in (0, 90]). */
  void
  setPointNormalTolerance (double degrees);
  /** Grid cell edge (metres, >= 0; 0 = derived). */
  void
  setCellSize (double size);

  /** \brief A kd-tree the caller already has over the finite points of the input, in index
    * order (of the indices when setIndices was used), and their median spacing (metres; 0 =
    * compute it): saves building both again. A tree of another size is ignored. */
  void
  setSearchTree (std::shared_ptr<const PointKdTree> tree, double spacing = 0.0)
  {
    tree_ = std::move (tree);
    spacing_ = spacing;
  }

  /** OpenMP threads (>= 0; 0 = OpenMP's default). Results do not depend on it. */
  void
  setNumberOfThreads (int threads);

  void
  setProgressCallback (GrowingProgress progress)
  {
    progress_ = std::move (progress);
  }

  /** \brief Grow. \a regions gets one PointIndices per instance, in the order of the result's
    * sets and instances (getResult ()); empty on failure. */
  void
  extract (std::vector<pcl::PointIndices>& regions);

  /** The grown symmetry set (point_indices, residuals, refined transforms). */
  const SymmetrySet&
  getResult () const
  {
    return output_.symmetry;
  }
  /** Per input point: residual (metres) of labelled points, NaN elsewhere. */
  const std::vector<float>&
  getPointResiduals () const
  {
    return output_.point_residuals;
  }
  const GrowingStatistics&
  getStatistics () const
  {
    return output_.statistics;
  }

  PCL_MAKE_ALIGNED_OPERATOR_NEW

private:
  using pcl::PCLBase<PointT>::input_;
  using pcl::PCLBase<PointT>::indices_;

  NormalsConstPtr normals_;
  SymmetrySet seeds_;
  std::vector<int> feature_points_;
  std::vector<float> feature_scales_;
  bool allow_reflections_ = true;
  RegionGrowingParameters parameters_;
  GrowingProgress progress_;
  int threads_ = 0;
  std::shared_ptr<const PointKdTree> tree_;
  double spacing_ = 0.0;
  GrowingOutput output_;
};

} // namespace pcl_symmetry

#if defined(PCL_NO_PRECOMPILE) || defined(PCL_SYMMETRY_NO_PRECOMPILE)
#include <pcl_symmetry/segmentation/impl/symmetric_region_growing.hpp>
#endif
