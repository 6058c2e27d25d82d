#pragma once

#include "raw_scan.h"

#include <string>
#include <string_view>

namespace pcl_symmetry {
namespace detail {

/** \brief Parse an STL file, ASCII or binary, as a triangle soup: 3 points a facet, in file
  * order, not welded, with one triangle polygon a facet. The facet normals become the
  * normals of the facet's 3 points when every facet has a finite, non-zero normal (many
  * exporters write 0 0 0); otherwise the scan has no normals.
  *
  * The file is binary when its size is exactly 84 + 50 n bytes, n being the triangle count at
  * byte 80 (a binary STL may begin with "solid"), unless it also reads as ASCII STL text
  * ("solid" followed by "facet"); otherwise it must be ASCII ("solid" ... "endsolid", one or
  * more solids).
  *
  * \param[in] bytes the file contents
  * \param[in] source the name used at the start of error messages
  * \throws InputError on a size that matches neither form, truncated or malformed ASCII
  *         (with the line), non-finite coordinates (with the triangle or line). */
RawScan
readStl (std::string_view bytes, const std::string& source);

} // namespace detail
} // namespace pcl_symmetry
