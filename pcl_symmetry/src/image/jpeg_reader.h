#pragma once

#include <pcl_symmetry/image/rgb_image.h>

#include <string>

namespace pcl_symmetry {
namespace detail {

/** \brief Decode an in-memory JPEG file with libjpeg into RGB (alpha 255), as readImage ()
  * documents it: baseline and progressive, grey or colour (YCbCr / RGB). A libjpeg warning is
  * an error: the image would be partly invented.
  *
  * \param[in] bytes the whole file, not empty
  * \param[in] source the name that starts error messages
  * \throws InputError "<source>: ..." for a wrong signature (checkSignature ()), a size out of
  *         checkDimensions ()'s range or too large for the file, CMYK and other colour spaces,
  *         more than 1000 progressive scans, a truncated or corrupt file; std::bad_alloc when
  *         memory runs out (the caller says so in an InputError). */
RgbImage
decodeJpeg (const std::string& bytes, const std::string& source);

} // namespace detail
} // namespace pcl_symmetry
