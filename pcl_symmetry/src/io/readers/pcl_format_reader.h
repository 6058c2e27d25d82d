#pragma once

#include "raw_scan.h"

#include <cstdint>
#include <string>

namespace pcl_symmetry {
namespace detail {

/** \brief Read a PCD file with PCL's PCDReader (ASCII, binary or binary_compressed; organised
  * or not) after checkPcdFile (), and extract its fields with rawScanFromCloud2 (). The
  * VIEWPOINT becomes the sensor pose.
  * \param[in] path the file; \param[in] file_size its size in bytes
  * \throws InputError "<path>: ..." on any problem (PCL's own messages go to the console). */
RawScan
readPcdFile (const std::string& path, std::uintmax_t file_size);

/** \brief Read a PLY file (points or mesh, ASCII or binary) with PCL's PLYReader into a
  * pcl::PolygonMesh after checkPlyFile (), and extract its fields with rawScanFromCloud2 ();
  * the faces become polygons (validated later by makeScan ()).
  * \param[in] path the file; \param[in] file_size its size in bytes
  * \throws InputError "<path>: ..." on any problem. */
RawScan
readPlyFile (const std::string& path, std::uintmax_t file_size);

} // namespace detail
} // namespace pcl_symmetry
