#pragma once

#include <pcl_symmetry/exports.h>
#include <pcl_symmetry/io/scan.h>

#include <string>

namespace pcl_symmetry {

/** How readScan() chooses the local origin. */
enum class Recentring
{
  /** Recentre when any finite coordinate's magnitude exceeds ReadOptions::recentre_above. */
  automatic,
  /** Always recentre on the bounding box centre. */
  always,
  /** Keep file coordinates (offset = 0). */
  never
};

struct PCL_SYMMETRY_EXPORT ReadOptions
{
  Recentring recentring = Recentring::automatic;
  /** Magnitude (file units) above which automatic recentring applies. float has a 0.06 mm
    * step at 1000 m; at 500 km it is 3 cm, too coarse for scans. */
  double recentre_above = 1000.0;
};

/** \brief Read a point cloud or mesh, choosing the reader by extension (case-insensitive):
  * .pcd, .ply (points or mesh, ASCII or binary), .obj, .off, .stl (ASCII or binary), .xyz /
  * .txt / .asc / .pts (whitespace-separated "x y z [extra columns]", '#' comments).
  *
  * The offset is the bounding-box centre of the finite points rounded to whole file units
  * (when recentring applies).
  *
  * \throws InputError with a one-line message that starts with the path: missing file, a
  *         directory, no permission, empty, unknown extension, malformed header or body. */
PCL_SYMMETRY_EXPORT Scan
readScan (const std::string& path, const ReadOptions& options = ReadOptions ());

} // namespace pcl_symmetry
