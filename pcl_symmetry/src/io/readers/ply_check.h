#pragma once

#include <cstdint>
#include <string>

namespace pcl_symmetry {
namespace detail {

/** \brief Validate a PLY file before PCL's PLYReader sees it, so that a bad file gives our own
  * one-line message instead of a crash, a huge allocation or silently invented values.
  *
  * Checks the header (magic, format, element counts, property types PCL can read), that the
  * element counts fit in the file size, and for ASCII files every body line: one element a
  * line, the right number of values, numbers of the declared type (PCL's parser turns
  * non-numbers into NaN or 0 without a word).
  *
  * \param[in] path the file
  * \param[in] file_size its size in bytes
  * \throws InputError "<path>: PLY header line <n>: ..." or "<path>: line <n>: ...". */
void
checkPlyFile (const std::string& path, std::uintmax_t file_size);

} // namespace detail
} // namespace pcl_symmetry
