#pragma once

/** \file symmetry_input.h  Reading a symmetry.json for the apps that work on a detected (or
  * given) symmetry: pcl_symmetry_compress, pcl_symmetry_reconstruct. */

#include <pcl_symmetry/common/symmetry_set.h>
#include <pcl_symmetry/io/scan.h>

#include <string>

namespace pcl_symmetry {
namespace apps {

/** The symmetry set of \a path with point_indices: from its "points" lists, else from the
  * labels.pcd beside it (the output directory of pcl_symmetry_detect).
  * \throws pcl_symmetry::InputError naming the file. */
SymmetrySet
readSymmetryWithPoints (const std::string& path);

/** readSymmetryWithPoints (\a path), checked against \a scan (read from \a input): point
  * indices inside the cloud, the point count, and the transforms moved into the scan's local
  * frame (its own recentring offset). \throws pcl_symmetry::InputError naming both files. */
SymmetrySet
readSymmetryForScan (const std::string& path, const std::string& input, const Scan& scan);

/** Coordinates beyond this extent (file units, after recentring) overflow the float arithmetic
  * of the filters (squared distances reach float's 3.4e38 at 1.8e19). */
constexpr double kMaxScanExtent = 1e15;

/** \throws pcl_symmetry::InputError naming \a input when the finite points of \a scan span
  * more than kMaxScanExtent (coordinates around 1e30 that recentring cannot bring down). */
void
checkScanExtent (const Scan& scan, const std::string& input);

} // namespace apps
} // namespace pcl_symmetry
