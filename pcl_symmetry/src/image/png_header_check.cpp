#include "png_header_check.h"

#include "image_codec.h"

#include <pcl_symmetry/common/errors.h>

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <cstdint>

namespace pcl_symmetry {
namespace detail {

namespace {

std::uint32_t
bigEndian32 (const std::string& bytes, std::size_t at)
{
  std::uint32_t value = 0;
  for (std::size_t i = 0; i < 4; ++i)
    value = (value << 8) | static_cast<unsigned char> (bytes[at + i]);
  return (value);
}

} // namespace

void
checkPngHeader (const std::string& bytes, const std::string& source)
{
  if (bytes.size () < 8 + 8 + 13 || bytes.compare (12, 4, "IHDR") != 0)
    return;
  const std::uint64_t width = bigEndian32 (bytes, 16), height = bigEndian32 (bytes, 20);
  checkDimensions (source, "PNG", width, height);
  std::uint64_t image_data = 0; // bytes of the IDAT chunks
  for (std::size_t at = 8; at + 8 <= bytes.size ();)
  {
    const std::uint32_t length = bigEndian32 (bytes, at);
    const std::string type = bytes.substr (at + 4, 4);
    const bool printable = std::all_of (type.begin (), type.end (), [] (char c) {
      return std::isalpha (static_cast<unsigned char> (c)) != 0;
    });
    const std::string name = printable ? "'" + type + "'" : "at byte " + std::to_string (at);
    const std::size_t left = bytes.size () - at - 8;
    if (length > 0x7fffffffu || std::size_t (length) + 4 > left)
      throw InputError (source + ": truncated PNG file (chunk " + name + " claims " +
                        std::to_string (length) + " bytes, " +
                        std::to_string (left < 4 ? 0 : left - 4) + " are left)");
    if (type == "IDAT")
      image_data += length;
    if (type == "IEND")
      break;
    at += std::size_t (length) + 12;
  }
  // Deflate expands at most ~1032 times, and the image is allocated before it is read: a few
  // bytes claiming 16384 x 16384 pixels must not cost a gigabyte. The raw size: bits per
  // pixel = bit depth x channels of the colour type, plus a filter byte a row.
  const unsigned depth = static_cast<unsigned char> (bytes[24]);
  const unsigned colour_type = static_cast<unsigned char> (bytes[25]);
  const unsigned channels = colour_type == 2 ? 3 : colour_type == 4 ? 2 : colour_type == 6 ? 4 : 1;
  const std::uint64_t raw_bytes = (width * depth * channels + 7) / 8 * height + height;
  if (raw_bytes > 1100 * image_data + 1024 * 1024)
    throw InputError (source + ": corrupt PNG file (" + std::to_string (image_data) +
                      " bytes of image data cannot hold " + std::to_string (width) + " x " +
                      std::to_string (height) + " pixels)");
}

} // namespace detail
} // namespace pcl_symmetry
