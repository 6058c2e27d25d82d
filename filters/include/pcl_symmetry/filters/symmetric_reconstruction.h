#pragma once

/** \file symmetric_reconstruction.h  Symmetry-based reconstruction of a scan (thesis ch. 2.9.2):
  * the points of all instances of a set are merged in the urshape frame, outliers removed by
  * co-occurrence, the rest projected onto a common quadratic MLS surface and resampled, and the
  * improved urshape copied back into every instance: denoising, super-resolution and the
  * filling of holes and occlusion shadows. */

#include <pcl_symmetry/common/symmetry_set.h>
#include <pcl_symmetry/filters/exports.h>

#include <pcl/memory.h>
#include <pcl/pcl_macros.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace pcl_symmetry {

/** What SymmetricReconstruction puts in place of an instance's points. */
enum class ReconstructionMode
{
  /** Each instance point replaced by its projection onto the common surface (same points,
    * less noise; outliers dropped unless kept). */
  denoise,
  /** Each instance's points replaced by the whole resampled urshape at the target spacing:
    * denser where the instance was sparsely sampled, complete where it had holes. */
  superres,
  /** denoise, plus new points (from the resampled urshape) where the instance has no point
    * but the urshape has surface: holes and occlusion shadows filled from the other
    * instances. */
  fill
};

/** \return "denoise", "superres" or "fill". */
PCL_SYMMETRY_FILTERS_EXPORT std::string
toString (ReconstructionMode mode);

/** \brief What SymmetricReconstruction::reconstruct () produced. */
template <typename PointT>
struct ReconstructionResult
{
  /** false when a precondition failed (logged with PCL_ERROR); everything is then empty. */
  bool success = false;
  /** The output, local frame: first every input point in input order, except the instance
    * points a mode replaces or drops (points of no instance are copied bit for bit), then the
    * new points, set by set and instance by instance. Never null. */
  typename pcl::PointCloud<PointT>::Ptr cloud{new pcl::PointCloud<PointT>};
  /** Per output point: the global id of the instance it belongs to (0: no instance, copied
    * unchanged). */
  std::vector<std::uint32_t> instance_ids;
  /** Per output point: 1 when it is new surface for its instance (no input point of that
    * instance within the hole radius: a filled hole or shadow), else 0. */
  std::vector<std::uint8_t> is_new;
  /** Per output point: the input point it replaces or copies, -1 for resampled points. */
  std::vector<int> source_indices;
  /** The input symmetry set with point_indices (and num_points) into cloud. */
  SymmetrySet symmetry;

  /** Input points that belong to no instance (copied). */
  std::size_t num_untouched = 0;
  /** Instance points confirmed by fewer than the minimum support of their set's instances. */
  std::size_t num_outliers = 0;
  /** Output points with is_new = 1. */
  std::size_t num_new = 0;
  /** The parameters used (metres, local units): given or automatic. */
  double input_spacing = 0.0;
  double spacing = 0.0;
  double support_radius = 0.0;
  double search_radius = 0.0;
  /** The noise estimated per set (robust sigma of the merged points about their local planes,
    * metres), in set order. */
  std::vector<double> noise;
};

/** \brief Symmetry-based reconstruction (thesis ch. 2.9.2).
  *
  * For every instance set of the SymmetrySet:
  *  1. the points of all instances are mapped into the urshape frame with the inverse
  *     transforms (mirrored instances, det = -1, included);
  *  2. co-occurrence test (countCoOccurrence ()): a point is kept when at least
  *     ceil (min_support x M) of the set's M instances (its own included), and at least 2,
  *     have a point within the support radius of it; the others are outliers (min support 0
  *     keeps every point);
  *  3. the kept points are projected onto their common surface with a robust quadratic MLS
  *     (projectOntoSurface (): a height field of degree 2 over a plane fitted with residual
  *     reweighting so that edges stay sharp; near an edge or a step, the plane of the point's
  *     own face, not a bevel between the faces), radius = the search radius;
  *  4. superres and fill: the projected points are resampled on a voxel grid of the target
  *     spacing (one point per occupied cell: its centroid, projected again); cells whose fit
  *     residual exceeds 3 x the set's noise are left out;
  *  5. the improved urshape goes back into every instance through its transform (normals with
  *     its inverse transpose, so mirrored instances get the mirrored urshape).
  * See ReconstructionMode for what each instance receives. Points of no instance are copied
  * bit for bit. Fields other than x y z (and the normal, when PointT has one) are copied from
  * the input point, or for new points from the nearest kept input point of the set.
  *
  * Defaults, relative to the data: input spacing s0 = the median nearest-neighbour distance of
  * the instance points; target spacing = s0 (superres: the median spacing of the best-sampled
  * instance); support radius = 2 s0; search radius = 2 s0; min support 0.2; polynomial
  * order 2; hole radius of instance j = 1.5 max (spacing, s_j), s_j its own median spacing;
  * outliers dropped.
  *
  * Point types (explicitly instantiated): pcl::PointXYZ, pcl::PointXYZRGB, pcl::PointNormal,
  * pcl::PointXYZRGBNormal; others need PCL_SYMMETRY_NO_PRECOMPILE.
  *
  * \code
  * pcl_symmetry::SymmetricReconstruction<pcl::PointXYZ> reconstruction;
  * reconstruction.setInputCloud (cloud);                       // local frame
  * reconstruction.setSymmetrySet (symmetry);                   // point_indices into cloud
  * reconstruction.setMode (pcl_symmetry::ReconstructionMode::fill);
  * const pcl_symmetry::ReconstructionResult<pcl::PointXYZ> result = reconstruction.reconstruct ();
  * if (result.success)
  *   pcl::io::savePCDFileBinary ("filled.pcd", *result.cloud); // result.is_new marks new points
  * \endcode
  *
  * Errors: reconstruct () never throws; it logs PCL_ERROR and returns success == false for no
  * or an empty input cloud, a symmetry set without instances ("no symmetry"), an invalid
  * symmetry set (validate () against the cloud: indices beyond the cloud, duplicate ids,
  * non-similarity transforms) or instances without a single finite point. Setters throw
  * ParameterError for impossible values (spacing or radii <= 0, support outside [0, 1],
  * polynomial order other than 1 or 2).
  */
template <typename PointT>
class SymmetricReconstruction
{
public:
  using Ptr = pcl::shared_ptr<SymmetricReconstruction<PointT>>;
  using ConstPtr = pcl::shared_ptr<const SymmetricReconstruction<PointT>>;
  using PointCloud = pcl::PointCloud<PointT>;
  using PointCloudConstPtr = typename PointCloud::ConstPtr;

  /** Defaults: mode denoise, every length automatic (see the class documentation), min
    * support 0.2, polynomial order 2, outliers dropped. */
  SymmetricReconstruction () = default;

  /** The scan, in the local frame of the SymmetrySet. */
  void
  setInputCloud (const PointCloudConstPtr& cloud)
  {
    input_ = cloud;
  }

  const PointCloudConstPtr&
  getInputCloud () const
  {
    return input_;
  }

  /** Its symmetry: instances with point_indices into the cloud, transforms urshape ->
    * instance. */
  void
  setSymmetrySet (const SymmetrySet& symmetry)
  {
    symmetry_ = symmetry;
  }

  const SymmetrySet&
  getSymmetrySet () const
  {
    return symmetry_;
  }

  void
  setMode (ReconstructionMode mode)
  {
    mode_ = mode;
  }

  ReconstructionMode
  getMode () const
  {
    return mode_;
  }

  /** \brief Target sample spacing of the resampled urshape (metres; superres and fill).
    * \throws ParameterError unless finite and > 0. */
  void
  setSpacing (double spacing);

  /** Back to the automatic spacing. */
  void
  setAutomaticSpacing ()
  {
    spacing_ = 0.0;
  }

  /** The spacing set, 0 = automatic. */
  double
  getSpacing () const
  {
    return spacing_;
  }

  /** \brief Radius of the co-occurrence test (metres). \throws ParameterError unless > 0. */
  void
  setSupportRadius (double radius);

  double
  getSupportRadius () const
  {
    return support_radius_;
  }

  /** \brief MLS support radius (metres). \throws ParameterError unless > 0. */
  void
  setSearchRadius (double radius);

  double
  getSearchRadius () const
  {
    return search_radius_;
  }

  /** \brief Radius within which an instance counts as having surface (metres): urshape points
    * farther than this from all of an instance's points are new for it.
    * \throws ParameterError unless > 0. */
  void
  setHoleRadius (double radius);

  double
  getHoleRadius () const
  {
    return hole_radius_;
  }

  /** \brief Fraction of a set's instances that must confirm a point (default 0.2; with 0.3
    * hole filling on the generated facade at 1M points covers 87 % of the hidden surface
    * instead of 94 %: the missed part is surface few instances see; bench/README.md).
    * \throws ParameterError unless 0 <= \a fraction <= 1. */
  void
  setMinSupport (double fraction);

  double
  getMinSupport () const
  {
    return min_support_;
  }

  /** \brief Height field degree of the MLS: 1 (plane) or 2 (quadratic, default).
    * \throws ParameterError otherwise. */
  void
  setPolynomialOrder (int order);

  int
  getPolynomialOrder () const
  {
    return polynomial_order_;
  }

  /** Keep outliers in the output, unchanged, instead of dropping them (default false). */
  void
  setKeepOutliers (bool keep)
  {
    keep_outliers_ = keep;
  }

  bool
  getKeepOutliers () const
  {
    return keep_outliers_;
  }

  /** \brief Run the reconstruction. Never throws (see the class documentation). */
  ReconstructionResult<PointT>
  reconstruct () const;

private:
  PointCloudConstPtr input_;
  SymmetrySet symmetry_;
  ReconstructionMode mode_ = ReconstructionMode::denoise;
  double spacing_ = 0.0;
  double support_radius_ = 0.0;
  double search_radius_ = 0.0;
  double hole_radius_ = 0.0;
  double min_support_ = 0.2;
  int polynomial_order_ = 2;
  bool keep_outliers_ = false;

public:
  PCL_MAKE_ALIGNED_OPERATOR_NEW
};

} // namespace pcl_symmetry

#if defined(PCL_NO_PRECOMPILE) || defined(PCL_SYMMETRY_NO_PRECOMPILE)
#include <pcl_symmetry/filters/impl/symmetric_reconstruction.hpp>
#endif
