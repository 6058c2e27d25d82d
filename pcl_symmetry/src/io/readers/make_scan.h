#pragma once

#include "raw_scan.h"

#include <pcl_symmetry/io/scan.h>
#include <pcl_symmetry/io/scan_io.h>

#include <string>

namespace pcl_symmetry {
namespace detail {

/** \brief Turn what a reader extracted into a Scan: choose the offset (chooseOffset ()),
  * store local = file - offset as float, fill absent fields (NaN normals, colour 0 with alpha
  * 255), copy a "curvature" scalar field into the points' curvature, set width/height and an
  * honest is_dense (false when any point has a non-finite coordinate, or a non-finite normal
  * when the file has normals). A sensor pose from the file (PCD VIEWPOINT) is moved to the
  * local frame; otherwise the cloud keeps PCL's default sensor pose.
  *
  * \param[in] raw the reader's output (moved from)
  * \param[in] source the path or name used at the start of error messages
  * \param[in] options recentring options
  * \throws InputError when the per-point fields do not match the point count, a face has
  *         fewer than 3 vertices or an index out of range, or a coordinate does not fit in a
  *         float even after recentring. */
Scan
makeScan (RawScan&& raw, const std::string& source, const ReadOptions& options);

} // namespace detail
} // namespace pcl_symmetry
