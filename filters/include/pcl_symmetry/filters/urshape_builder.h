#pragma once

/** \file urshape_builder.h  One instance set's urshape for compression (thesis ch. 2.9.2,
  * 2.9.3): the instances' points taken back into the urshape frame and merged, or
  * reconstructed; and which of its points each instance gets back. */

#include <pcl_symmetry/common/symmetry_set.h>
#include <pcl_symmetry/filters/exports.h>
#include <pcl_symmetry/filters/psym_format.h>

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace pcl_symmetry {

/** How an instance set's urshape is built (see SymmetryCompressor). */
enum class UrshapeMode
{
  /** The symmetry-based reconstruction of the set (thesis ch. 2.9.3: "after our symmetry-based
    * reconstruction, we copy the improved urshape ... to all instances"): the points of all
    * instances in the urshape frame, projected onto their common surface (projectOntoSurface
    * (), quadratic, radius 2 s0, s0 the median spacing of the set's instance points) and
    * resampled with one point per voxel of the tolerance (resampleSurface ()); with
    * min_support > 0 only the points that co-occur (countCoOccurrence (), radius 2 s0) in that
    * share of the instances take part. Colour: that of the nearest merged point. */
  reconstructed,
  /** The points of all instances mapped into the urshape frame with the inverse transforms,
    * merged on a voxel grid (one centroid, and mean colour, per cell), keeping the cells whose
    * 3 x 3 x 3 neighbourhood holds points of at least min_support of the instances. */
  merged,
  /** The first instance's points, mapped into the urshape frame, as they are. */
  first_instance
};

/** Parameters of buildUrshape (). */
struct PCL_SYMMETRY_FILTERS_EXPORT UrshapeOptions
{
  /** Voxel edge of the merged urshape (metres, local units, > 0 unless the set has no
    * points); the quantisation step is a quarter of it. */
  double voxel_size = 0.0;
  /** Fraction of the instances that must support a merged cell (or, reconstructed, a point),
    * in [0, 1]. */
  double min_support = 0.0;
  UrshapeMode mode = UrshapeMode::reconstructed;
  /** The encoding wanted; int16 becomes int32, and int32 float64, when the set's extent does
    * not fit it. */
  PsymEncoding encoding = PsymEncoding::int16;
};

/** \brief The urshape of \a set, ready to store (points snapped to their encoding).
  *
  * \param[in] set the instance set: transforms urshape -> instance (invertible), point_indices
  *            into \a points
  * \param[in] points the cloud's points, local frame (non-finite points are skipped)
  * \param[in] rgb 3 bytes a point (r g b), parallel to \a points, or nullptr for no colour
  * \param[in] options see UrshapeOptions
  * \return set_id, name, encoding, origin (centre of the points' bounding box), step and the
  *         points (urshape frame), with rgb when \a rgb is given; deterministic.
  * \throws std::invalid_argument when an index is out of range or voxel_size is not positive
  *         while the set has points. */
PCL_SYMMETRY_FILTERS_EXPORT PsymUrshape
buildUrshape (const InstanceSet& set, const std::vector<Eigen::Vector3f>& points,
              const std::vector<std::uint8_t>* rgb, const UrshapeOptions& options);

/** Which urshape points each instance of a set gets back, and which of its points the urshape
  * does not represent (urshapeCoverage ()). */
struct PCL_SYMMETRY_FILTERS_EXPORT UrshapeCoverage
{
  /** Per instance of the set (set order), per urshape point: 1 when the point is restored
    * into that instance. */
  std::vector<std::vector<std::uint8_t>> restore;
  /** Input indices of instance points that no restored urshape point of their instance is
    * near: they are stored verbatim. Ascending. */
  std::vector<int> unrepresented;
};

/** \brief Where each instance of \a set has surface of \a urshape.
  *
  * Urshape point u is restored into instance j when j has an input point (mapped into the
  * urshape frame) within r_j of u, r_j = 1.5 max (spacing, s_j), s_j the median spacing of j's
  * own points (the hole radius of SymmetricReconstruction); an input point of j with no
  * restored point within \a spacing is unrepresented. So every restored point lies on surface
  * the instance had, every input point has a restored point within the spacing or is kept,
  * and an instance whose shape differs from the urshape somewhere (a grown region on which up
  * to a fifth of the instances may disagree) keeps its own points there.
  *
  * \param[in] set transforms urshape -> instance, point_indices into \a points
  * \param[in] points the cloud, local frame (non-finite points are never unrepresented)
  * \param[in] urshape the set's urshape (urshape frame)
  * \param[in] spacing the urshape's sample spacing (metres, > 0)
  * \throws std::invalid_argument when \a spacing is not positive. */
PCL_SYMMETRY_FILTERS_EXPORT UrshapeCoverage
urshapeCoverage (const InstanceSet& set, const std::vector<Eigen::Vector3f>& points,
                 const PsymUrshape& urshape, double spacing);

} // namespace pcl_symmetry
