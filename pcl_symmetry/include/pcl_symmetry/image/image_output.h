#pragma once

/** \file image_output.h  The pictures of pcl_symmetry_image (docs/image_symmetry.md):
  * labels.png, instances.png and overlay.png. symmetry.json is writeSymmetryFile (). */

#include <pcl_symmetry/common/symmetry_set.h>
#include <pcl_symmetry/exports.h>
#include <pcl_symmetry/image/image_io.h>
#include <pcl_symmetry/image/rgb_image.h>

#include <cstdint>
#include <vector>

namespace pcl_symmetry {

/** \brief labels.png's content: per pixel its global instance id (0 = none) as a 16-bit grey
  * image of the size of the input.
  * \throws std::invalid_argument when \a labels is not width x height, or an id is above
  *   65535 (labels.png cannot hold it). */
PCL_SYMMETRY_EXPORT Grey16Image
labelImage (const std::vector<std::uint32_t>& labels, std::uint32_t width, std::uint32_t height);

/** \brief instances.png's content: every pixel of an instance in its instance's colour
  * (instanceColour () of its set and position in the set), the others the input faded
  * towards white, so that what no instance covers stays readable.
  * \throws std::invalid_argument when the sizes differ or a label names no instance. */
PCL_SYMMETRY_EXPORT RgbImage
instancesImage (const RgbImage& input, const std::vector<std::uint32_t>& labels,
                const SymmetrySet& symmetry);

/** \brief overlay.png's content: the input with each instance outlined in its colour (the
  * pixels just outside its region, 2 pixels wide).
  * \throws std::invalid_argument when the sizes differ or a label names no instance. */
PCL_SYMMETRY_EXPORT RgbImage
overlayImage (const RgbImage& input, const std::vector<std::uint32_t>& labels,
              const SymmetrySet& symmetry);

} // namespace pcl_symmetry
