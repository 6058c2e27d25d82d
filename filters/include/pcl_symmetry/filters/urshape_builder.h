#pragma once

/** \file urshape_builder.h  One instance set's urshape for compression (thesis ch. 2.9.2,
  * 2.9.3): the instances' points taken back into the urshape frame and merged. */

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
  /** Fraction of the instances that must support a merged cell, in [0, 1]. */
  double min_support = 0.0;
  UrshapeMode mode = UrshapeMode::merged;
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

} // namespace pcl_symmetry
