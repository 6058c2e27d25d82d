#pragma once

#include <string>

namespace pcl_symmetry {
namespace detail {

/** \brief \a text with every letter in lower case (std::tolower, byte by byte): file name
  * extensions are compared case-insensitively, ".PLY" and ".Jpeg" as ".ply" and ".jpeg". */
std::string
toLower (std::string text);

} // namespace detail
} // namespace pcl_symmetry
