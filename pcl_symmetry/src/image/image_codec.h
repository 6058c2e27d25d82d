#pragma once

/** What the PNG and JPEG readers and the PNG writer of image_io.h share: the fixed message
  * buffer their libpng / libjpeg callbacks fill, the signature check, the size limits, and the
  * image allocation.
  *
  * The codecs are libpng and libjpeg(-turbo) used directly, with callbacks of ours that keep
  * the library's message and longjmp out of it. The setjmp / longjmp rules kept in
  * png_reader.cpp, jpeg_reader.cpp and png_writer.cpp: the function that calls setjmp keeps all
  * its state in a struct passed by reference (no non-volatile local is modified after setjmp),
  * and no C++ object with a destructor lives in the frames that longjmp skips (libpng/libjpeg's
  * own and the callbacks, which only copy the message into a fixed buffer: keepMessage ()). */

#include <pcl_symmetry/image/rgb_image.h>

#include <cstddef>
#include <cstdint>
#include <string>

namespace pcl_symmetry {
namespace detail {

/** The size of the message buffers filled by the codecs' callbacks, terminating '\0' included. */
constexpr std::size_t kMessageLength = 200;

/** The two formats read, told by extension and checked by signature. */
enum class ImageFormat
{
  png,
  jpeg,
  unknown
};

/** \brief Copy \a text (may be null) into \a buffer, kMessageLength bytes, on one line: line
  * breaks become spaces, a longer text is cut. Never throws: called from libpng / libjpeg
  * callbacks before they longjmp. */
void
keepMessage (char* buffer, const char* text) noexcept;

/** \brief Check that \a bytes starts with the signature of \a format (PNG: 89 50 4E 47 0D 0A
  * 1A 0A; JPEG: FF D8 FF).
  * \throws InputError "<source>: not a PNG file ..." / "not a JPEG file ..." (saying so when
  *         the file holds the other format) / "truncated PNG file ..." for a file shorter than
  *         the PNG signature that starts like it. */
void
checkSignature (const std::string& bytes, ImageFormat format, const std::string& source);

/** \brief Check an image size read from a file header before anything is allocated.
  * \param[in] source the name that starts error messages
  * \param[in] format "PNG" or "JPEG", for the message
  * \param[in] width, height the size in pixels, as the file claims it
  * \throws InputError for a zero width or height, or more than kMaxImagePixels pixels. */
void
checkDimensions (const std::string& source, const char* format, std::uint64_t width,
                 std::uint64_t height);

/** \brief Make \a image an organised, dense \a width x \a height image (pixels not set). */
void
prepareImage (RgbImage& image, std::uint32_t width, std::uint32_t height);

} // namespace detail
} // namespace pcl_symmetry
