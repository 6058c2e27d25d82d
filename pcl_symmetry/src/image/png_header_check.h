#pragma once

#include <string>

namespace pcl_symmetry {
namespace detail {

/** \brief Look at a PNG file's IHDR chunk and chunk lengths before libpng does.
  *
  * For clear messages on a zero or huge size (libpng says only "Invalid IHDR data"), and
  * because libpng allocates what a chunk claims before reading it: a 41-byte file with an sCAL
  * chunk of 2^31 - 2 bytes cost 2 GiB (found by fuzz/fuzz_png; png_set_chunk_malloc_max does
  * not stop it in libpng 1.6.39). Files too short to hold IHDR, and the end of a file cut at a
  * chunk boundary, are left to libpng.
  *
  * \param[in] bytes the whole file, its PNG signature already checked (checkSignature ())
  * \param[in] source the name that starts error messages
  * \throws InputError as checkDimensions () for the IHDR size; "truncated PNG file (chunk ...
  *         claims N bytes, M are left)"; "corrupt PNG file (...)" when the IDAT chunks are too
  *         small to inflate to the claimed number of pixels. */
void
checkPngHeader (const std::string& bytes, const std::string& source);

} // namespace detail
} // namespace pcl_symmetry
