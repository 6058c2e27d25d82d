#pragma once

#include "raw_scan.h"

#include <string>
#include <string_view>

namespace pcl_symmetry {
namespace detail {

/** \brief Parse a Wavefront OBJ file: "v x y z [w]" or "v x y z r g b [a]" vertices (colours
  * in 0..1, or 0..255 when some value exceeds 1; kept only when every vertex has one), "vn"
  * normals, "f" faces of 3 or more corners written "v", "v/vt", "v//vn" or "v/vt/vn" with
  * 1-based or negative (relative) indices. Polygons are kept as they are. Normals are kept
  * only when each vertex gets exactly one: every face corner names a normal and the corners
  * of a vertex agree, or there are no face normals and as many "vn" as "v" lines. Other
  * statements (vt, o, g, s, usemtl, mtllib, l, p, ...) are ignored; '#' starts a comment.
  *
  * \param[in] text the file contents
  * \param[in] source the name used at the start of error messages
  * \throws InputError "<source>: line <n>: <what>" on wrong value counts, non-numbers,
  *         non-finite values, faces with fewer than 3 corners or indices out of range. */
RawScan
readObj (std::string_view text, const std::string& source);

} // namespace detail
} // namespace pcl_symmetry
