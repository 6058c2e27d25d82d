#pragma once

#include "raw_scan.h"

#include <string>
#include <string_view>

namespace pcl_symmetry {
namespace detail {

/** \brief Parse XYZ text (.xyz, .txt, .asc, .pts): one point a line, "x y z [extra ...]",
  * values separated by spaces, tabs or commas; '#' starts a comment, lines starting with
  * "//" are headers (CloudCompare) and are skipped, blank lines are skipped. A first data line
  * holding a single integer is a point count (the .pts convention) and is skipped.
  * Every data line must have as many values as the first one (at least 3); the values after
  * x y z become scalar fields "column_3", "column_4", ... (0-based column numbers).
  *
  * \param[in] text the file contents
  * \param[in] source the name used at the start of error messages
  * \throws InputError "<source>: line <n>: <what>" on malformed lines or non-finite values,
  *         "<source>: no points (...)" when there is no data line at all. */
RawScan
readXyz (std::string_view text, const std::string& source);

} // namespace detail
} // namespace pcl_symmetry
