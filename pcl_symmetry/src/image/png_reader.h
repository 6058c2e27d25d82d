#pragma once

#include <pcl_symmetry/image/image_io.h>

#include <string>

namespace pcl_symmetry {
namespace detail {

/** \brief Decode an in-memory PNG file with libpng into 8-bit RGBA, as readImage () documents
  * it: every colour type and bit depth, interlaced or not (the conversions are listed there).
  *
  * \param[in] bytes the whole file, not empty
  * \param[in] source the name that starts error messages
  * \throws InputError "<source>: ..." for a wrong signature (checkSignature ()), a header or
  *         chunk that checkPngHeader () refuses, a truncated or corrupt file, or a size out of
  *         checkDimensions ()'s range; std::bad_alloc when memory runs out (the caller says
  *         so in an InputError). */
RgbImage
decodePng (const std::string& bytes, const std::string& source);

/** \brief Decode an in-memory 16-bit grey PNG exactly, sample for sample, as readGrey16Png ()
  * documents it.
  *
  * \param[in] bytes the whole file, not empty
  * \param[in] source the name that starts error messages
  * \throws InputError "<source>: ..." for the problems decodePng () refuses, for a PNG that is
  *         not 16-bit grey (naming what it is, e.g. "8-bit RGB"), and when memory runs out. */
Grey16Image
decodeGrey16Png (const std::string& bytes, const std::string& source);

} // namespace detail
} // namespace pcl_symmetry
