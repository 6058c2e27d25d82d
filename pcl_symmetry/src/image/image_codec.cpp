#include "image_codec.h"

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/image/image_io.h>

#include <cstring>

namespace pcl_symmetry {
namespace detail {

namespace {

constexpr unsigned char kPngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
constexpr unsigned char kJpegSignature[3] = {0xFF, 0xD8, 0xFF};

bool
startsWith (const std::string& bytes, const unsigned char* signature, std::size_t length)
{
  return (bytes.size () >= length && std::memcmp (bytes.data (), signature, length) == 0);
}

[[noreturn]] void
throwTooLarge (const std::string& source, std::uint64_t width, std::uint64_t height)
{
  throw InputError (source + ": image too large (" + std::to_string (width) + " x " +
                    std::to_string (height) + " = " + std::to_string (width * height) +
                    " pixels; at most " + std::to_string (kMaxImagePixels) + " are read)");
}

} // namespace

void
keepMessage (char* buffer, const char* text) noexcept
{
  std::size_t i = 0;
  if (text)
    for (; text[i] != '\0' && i + 1 < kMessageLength; ++i)
      buffer[i] = (text[i] == '\n' || text[i] == '\r') ? ' ' : text[i];
  buffer[i] = '\0';
}

void
checkSignature (const std::string& bytes, ImageFormat format, const std::string& source)
{
  const bool is_png = startsWith (bytes, kPngSignature, sizeof (kPngSignature));
  const bool is_jpeg = startsWith (bytes, kJpegSignature, sizeof (kJpegSignature));
  if (format == ImageFormat::png && !is_png)
  {
    if (is_jpeg)
      throw InputError (source + ": not a PNG file: it holds JPEG data (wrong extension?)");
    if (bytes.size () < sizeof (kPngSignature) &&
        std::memcmp (bytes.data (), kPngSignature, bytes.size ()) == 0)
      throw InputError (source + ": truncated PNG file (" + std::to_string (bytes.size ()) +
                        " bytes, shorter than the PNG signature)");
    throw InputError (source + ": not a PNG file (the PNG signature is missing)");
  }
  if (format == ImageFormat::jpeg && !is_jpeg)
  {
    if (is_png)
      throw InputError (source + ": not a JPEG file: it holds PNG data (wrong extension?)");
    throw InputError (source + ": not a JPEG file (the JPEG signature FF D8 FF is missing)");
  }
}

void
checkDimensions (const std::string& source, const char* format, std::uint64_t width,
                 std::uint64_t height)
{
  if (width == 0 || height == 0)
    throw InputError (source + ": " + format + " image has zero width or height (" +
                      std::to_string (width) + " x " + std::to_string (height) + ")");
  if (width * height > kMaxImagePixels)
    throwTooLarge (source, width, height);
}

void
prepareImage (RgbImage& image, std::uint32_t width, std::uint32_t height)
{
  image.width = width;
  image.height = height;
  image.is_dense = true;
  image.points.resize (static_cast<std::size_t> (width) * height);
}

} // namespace detail
} // namespace pcl_symmetry
