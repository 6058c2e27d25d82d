#pragma once

#include "raw_scan.h"

#include <string>
#include <string_view>

namespace pcl_symmetry {
namespace detail {

/** \brief Parse an ASCII OFF mesh (Geomview): an optional header keyword [ST][C][N]OFF (OFF,
  * COFF, NOFF, CNOFF, STOFF, ...), the counts "vertices faces [edges]" (on the header line or the
  * next), then one vertex a line ("x y z", followed by "nx ny nz" for N, "r g b [a]" for C and
  * "s t" for ST) and one face a line ("n i_1 ... i_n [colour]", colours ignored). '#' starts a
  * comment. Vertex colours are integers in 0..255 or, when written with a decimal point,
  * floats in 0..1. 4OFF, nOFF and binary OFF are rejected.
  *
  * \param[in] text the file contents
  * \param[in] source the name used at the start of error messages
  * \throws InputError "<source>: line <n>: <what>" on a bad header, too few vertices or faces,
  *         non-numbers, non-finite values, faces with fewer than 3 vertices, indices out of
  *         range or data after the last face. */
RawScan
readOff (std::string_view text, const std::string& source);

} // namespace detail
} // namespace pcl_symmetry
