#pragma once

#include <cstdint>
#include <string>

namespace pcl_symmetry {
namespace detail {

/** \brief Validate a PCD file before PCL's PCDReader sees it, so that a bad file gives our own
  * one-line message instead of a huge allocation (PCL allocates POINTS x point size as soon as
  * it reads the header) or silently invented values (PCL turns non-numbers into 0 and skips
  * short lines with a warning).
  *
  * Checks the header (FIELDS, SIZE, TYPE, COUNT, WIDTH, HEIGHT, POINTS, DATA), that the points
  * fit in the file size, and for DATA ascii every body line: the right number of values,
  * numbers ("nan" allowed), integers for I and U fields.
  *
  * \param[in] path the file
  * \param[in] file_size its size in bytes
  * \throws InputError "<path>: PCD header line <n>: ..." or "<path>: line <n>: ...". */
void
checkPcdFile (const std::string& path, std::uintmax_t file_size);

} // namespace detail
} // namespace pcl_symmetry
