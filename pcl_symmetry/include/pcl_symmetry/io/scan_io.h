#pragma once

#include <pcl_symmetry/exports.h>
#include <pcl_symmetry/io/scan.h>

#include <string>
#include <vector>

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
  * .txt / .asc / .pts (whitespace- or comma-separated "x y z [extra columns]", '#' comments).
  *
  * Coordinates are read in double precision (PCD/PLY fields of type double included) and
  * recentred before they are stored as float: the offset is the bounding-box centre of the
  * finite points rounded to whole file units, when ReadOptions says recentring applies.
  * Every point is kept in file order, NaN points included (then cloud->is_dense is false).
  *
  * - PCD, PLY: normals from normal_x/y/z or nx/ny/nz; colour from rgb/rgba or red/green/blue;
  *   every other field (intensity, label, segment_index, curvature, ...) goes to
  *   Scan::scalar_fields; PLY faces go to Scan::polygons; an organised PCD keeps its width
  *   and height.
  * - OBJ: v (with optional colour), f (v, v/vt, v//vn, v/vt/vn, negative indices), polygons
  *   kept; vn only when each vertex gets exactly one normal.
  * - OFF: OFF / COFF / NOFF / CNOFF / STOFF headers, faces kept, face colours ignored.
  * - STL: a triangle soup, 3 points per facet (not welded), one triangle per facet; facet
  *   normals are used when every facet has a non-zero one.
  * - XYZ: the columns after x y z become scalar fields "column_3", "column_4", ...
  *
  * Absent fields: normals NaN (has_normals false), colour r = g = b = 0 with alpha 255
  * (has_color false). is_dense is false when a point has a non-finite coordinate, or a
  * non-finite normal when the file has normals. A file whose header declares zero points gives
  * an empty scan; XYZ text without any data line is an error. PLY layouts that PCL 1.13's
  * reader mishandles (uchar red, green, blue not consecutive in this order, list properties on
  * vertices, face lists other than "list uchar int/uint" or "list uint ...") are refused.
  *
  * \code
  * pcl_symmetry::Scan scan = pcl_symmetry::readScan ("facade.xyz");
  * Eigen::Vector3d p = scan.filePoint (0);    // as in the file, double precision
  * const std::vector<double>* label = scan.findScalarField ("column_4");
  * \endcode
  *
  * \throws InputError with a one-line message that starts with the path: missing file, a
  *         directory, no permission, empty, unknown extension, malformed header or body
  *         (with the line number for text formats), counts that do not match the file,
  *         indices out of range, NaN or infinite values in text formats other than PCD/PLY. */
PCL_SYMMETRY_EXPORT Scan
readScan (const std::string& path, const ReadOptions& options = ReadOptions ());

/** \brief Parse an in-memory file of one of our own text/binary formats (xyz, off, obj, stl),
  * as readScan () would read it from disk: used by tests and fuzzers; same errors as readScan.
  *
  * \param[in] bytes the whole file
  * \param[in] extension how the file name would end, like ".xyz" (case-insensitive; .txt,
  *            .asc and .pts are XYZ). .pcd and .ply are not accepted (PCL reads files only).
  * \param[in] source_name the name that starts error messages and goes to Scan::path
  * \param[in] options recentring options
  * \throws InputError "<source_name>: ..." */
PCL_SYMMETRY_EXPORT Scan
readScanFromMemory (const std::string& bytes, const std::string& extension,
                    const std::string& source_name, const ReadOptions& options = ReadOptions ());

/** \return the extensions readScan () accepts, lower case with the dot: ".pcd", ".ply", ... */
PCL_SYMMETRY_EXPORT std::vector<std::string>
supportedScanExtensions ();

/** \return true when readScan () has a reader for the extension of \a path. */
PCL_SYMMETRY_EXPORT bool
isSupportedScanExtension (const std::string& path);

} // namespace pcl_symmetry
