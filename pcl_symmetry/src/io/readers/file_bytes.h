#pragma once

#include <cstdint>
#include <string>

namespace pcl_symmetry {
namespace detail {

/** \brief Check that \a path names a readable, non-empty regular file.
  * \return its size in bytes.
  * \throws InputError "<path>: no such file" / "is a directory" / "not a regular file" /
  *         "cannot open: <reason>" / "empty file". */
std::uintmax_t
checkInputFile (const std::string& path);

/** \brief Read at most \a max_bytes from the start of \a path (the whole file by default).
  * \throws InputError "<path>: cannot read: <reason>". */
std::string
readFileBytes (const std::string& path, std::uintmax_t max_bytes = UINTMAX_MAX);

} // namespace detail
} // namespace pcl_symmetry
