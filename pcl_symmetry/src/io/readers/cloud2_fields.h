#pragma once

#include "raw_scan.h"

#include <pcl/PCLPointCloud2.h>

#include <string>

namespace pcl_symmetry {
namespace detail {

/** \brief Extract the points of a PCLPointCloud2 (as PCL's PCD and PLY readers give them),
  * reading every field with its own data type, so that FLOAT64 coordinates keep double
  * precision.
  *
  * - x y z (any numeric type): required.
  * - normals: normal_x normal_y normal_z, else nx ny nz.
  * - colour: a 4-byte "rgba" or "rgb" field (packed as PCL does; "rgb" gets alpha 255), else
  *   red green blue [alpha] fields (8-bit values as they are, 16-bit divided by 257, floats in
  *   0..1 scaled by 255 when no value exceeds 1, everything clamped to 0..255).
  * - every other field (intensity, label, curvature, ...) becomes a scalar field, in file
  *   order; a field with count c > 1 becomes c fields "name_0" ... "name_<c-1>"; PCD padding
  *   fields "_" are skipped.
  * - an organised cloud (height > 1) keeps its width and height.
  *
  * \param[in] cloud the blob
  * \param[in] source the name used at the start of error messages
  * \throws InputError when x, y or z is missing, a field does not fit in point_step or has an
  *         unknown data type, or the data is shorter than width x height points. */
RawScan
rawScanFromCloud2 (const pcl::PCLPointCloud2& cloud, const std::string& source);

} // namespace detail
} // namespace pcl_symmetry
