#pragma once

/** \file rgb_image.h  The image type of the image modality (thesis ch. 2.7). */

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

namespace pcl_symmetry {

/** \brief An RGB image as PCL holds images: an organised cloud of pcl::RGB, width x height,
  * pixel (u, v) (column u, row v, row 0 at the top) = image.at (u, v) = image[v * width + u].
  * Alpha is 255 unless the file had an alpha channel. */
using RgbImage = pcl::PointCloud<pcl::RGB>;

} // namespace pcl_symmetry
