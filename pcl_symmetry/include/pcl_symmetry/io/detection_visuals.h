#pragma once

/** \file detection_visuals.h  Coloured PLY views of a detection result, to open in a viewer
  * (CloudCompare, MeshLab, pcl_viewer): instances.ply (one colour per instance) and
  * residuals.ply (the matching residual as a colour map).
  *
  * Both files are binary little-endian PLY with one vertex per input point, in input order,
  * NaN points included: x y z in file coordinates (local + symmetry.offset), as double when the
  * offset is non-zero so that georeferenced coordinates keep their precision, else as float;
  * then uchar red green blue. Uncovered points are grey (160, 160, 160).
  *
  * \code
  * pcl::PointCloud<pcl::PointXYZ> points;
  * pcl::copyPointCloud (*scan.cloud, points);
  * pcl_symmetry::writeInstancesPly ("out/instances.ply", points, result.symmetry);
  * pcl_symmetry::writeResidualsPly ("out/residuals.ply", points, result.symmetry,
  *                                  result.point_residuals, 0.01);
  * \endcode */

#include <pcl_symmetry/common/symmetry_set.h>
#include <pcl_symmetry/exports.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace pcl_symmetry {

/** An 8-bit red, green, blue colour. */
using Rgb = std::array<std::uint8_t, 3>;

/** The colour of points that belong to no instance (and of NaN residuals). */
constexpr Rgb kUncoveredColour{{160, 160, 160}};

/** \brief The colour of instance \a instance_index of the instance set at position
  * \a set_index of SymmetrySet::instance_sets.
  *
  * The hue is set by the set: set_index x 137.5 degrees (the golden angle), so consecutive
  * sets get well separated hues for any number of sets. Within the set, instance k gets a shade
  * of that hue: saturation and value step through [0.5, 1] along the golden-ratio sequence
  * frac (k x 0.618...), so neighbouring instances differ. Saturation stays >= 0.5: never grey.
  * \param[in] set_index position of the set in SymmetrySet::instance_sets (0-based)
  * \param[in] instance_index position of the instance in its set (0-based) */
PCL_SYMMETRY_EXPORT Rgb
instanceColour (std::size_t set_index, std::size_t instance_index);

/** \brief The residual colour map: a rainbow from dark blue (0) through blue, cyan, green,
  * yellow and orange to dark red (1), in the manner of Google's "Turbo" map (smooth, ordered
  * hues, dark at both ends). It is piecewise linear through 8 control colours of our own.
  * \param[in] t residual / max residual; clamped to [0, 1]; NaN gives kUncoveredColour. */
PCL_SYMMETRY_EXPORT Rgb
residualColour (double t);

/** \brief Write instances.ply: every point of \a points_local coloured by its instance.
  *
  * Vertex properties: x y z (float or double, see the file documentation), uchar red green
  * blue (instanceColour (), grey for uncovered points), int set_id and int instance_id (the ids
  * of SymmetrySet; 0 for uncovered points). Written atomically.
  * \param[in] path the file to write
  * \param[in] points_local the input cloud in the local frame (file = local + offset)
  * \param[in] symmetry the result; its instances' point_indices index \a points_local
  * \throws OutputError naming \a path when the file cannot be written; std::invalid_argument
  *         when \a symmetry is invalid for the cloud (SymmetrySet::validate ()). */
PCL_SYMMETRY_EXPORT void
writeInstancesPly (const std::string& path, const pcl::PointCloud<pcl::PointXYZ>& points_local,
                   const SymmetrySet& symmetry);

/** \brief Write residuals.ply: every point of \a points_local coloured by its residual.
  *
  * Vertex properties: x y z, uchar red green blue = residualColour (residual / max_residual),
  * grey where the residual is NaN (uncovered points), and float residual (metres, NaN for
  * uncovered points). Written atomically.
  * \param[in] path the file to write
  * \param[in] points_local the input cloud in the local frame (file = local + offset)
  * \param[in] symmetry the result (its offset is used)
  * \param[in] residuals one per point (DetectionResult::point_residuals), NaN = none
  * \param[in] max_residual the residual shown as the top of the map (dark red), > 0
  * \throws OutputError naming \a path when the file cannot be written; std::invalid_argument
  *         when residuals.size () != points_local.size () or max_residual is not > 0. */
PCL_SYMMETRY_EXPORT void
writeResidualsPly (const std::string& path, const pcl::PointCloud<pcl::PointXYZ>& points_local,
                   const SymmetrySet& symmetry, const std::vector<float>& residuals,
                   double max_residual);

} // namespace pcl_symmetry
