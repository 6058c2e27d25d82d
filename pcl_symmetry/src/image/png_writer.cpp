#include <pcl_symmetry/image/image_io.h>

#include "image_codec.h"

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/io/atomic_file.h>

#include <png.h>

#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>
#include <vector>

// libpng reports a failure to pngWriteError (), which keeps the message and longjmps out of
// the encoder: image_codec.h has the setjmp rules kept here.

namespace pcl_symmetry {

namespace {

struct PngWriteJob
{
  std::string* out = nullptr;
  char error[detail::kMessageLength] = {};
  png_structp png = nullptr;
  png_infop info = nullptr;
  std::vector<unsigned char> row;

  PngWriteJob () = default;
  PngWriteJob (const PngWriteJob&) = delete;
  PngWriteJob&
  operator= (const PngWriteJob&) = delete;
  ~PngWriteJob ()
  {
    if (png)
      png_destroy_write_struct (&png, info ? &info : nullptr);
  }
};

void
pngWriteError (png_structp png, png_const_charp message)
{
  detail::keepMessage (static_cast<PngWriteJob*> (png_get_error_ptr (png))->error, message);
  png_longjmp (png, 1);
}

void
pngWriteWarning (png_structp, png_const_charp)
{}

void
pngWrite (png_structp png, png_bytep data, png_size_t length)
{
  auto* job = static_cast<PngWriteJob*> (png_get_io_ptr (png));
  bool failed = false;
  try
  {
    job->out->append (reinterpret_cast<const char*> (data), length);
  }
  catch (const std::exception&)
  {
    failed = true;
  }
  if (failed)
    png_error (png, "out of memory");
}

void
pngFlush (png_structp)
{}

/** One row of the image to write, in PNG's byte layout. */
using FillRow = void (*) (const void* image, std::uint32_t v, unsigned char* row);

/** \return false on a libpng error (message in job.error). */
bool
runPngWrite (PngWriteJob& job, std::uint32_t width, std::uint32_t height, int bit_depth,
             int colour_type, FillRow fill, const void* image)
{
  if (setjmp (png_jmpbuf (job.png)))
    return (false);
  png_set_write_fn (job.png, &job, pngWrite, pngFlush);
  png_set_user_limits (job.png, PNG_UINT_31_MAX, PNG_UINT_31_MAX);
  png_set_IHDR (job.png, job.info, width, height, bit_depth, colour_type, PNG_INTERLACE_NONE,
                PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info (job.png, job.info);
  for (std::uint32_t v = 0; v < height; ++v)
  {
    fill (image, v, job.row.data ());
    png_write_row (job.png, job.row.data ());
  }
  png_write_end (job.png, nullptr);
  return (true);
}

std::string
encode (const char* function, std::uint32_t width, std::uint32_t height, int bit_depth,
        int colour_type, std::size_t bytes_per_pixel, FillRow fill, const void* image)
{
  std::string out;
  PngWriteJob job;
  job.out = &out;
  job.png = png_create_write_struct (PNG_LIBPNG_VER_STRING, &job, pngWriteError, pngWriteWarning);
  if (job.png)
    job.info = png_create_info_struct (job.png);
  if (!job.png || !job.info)
    throw OutputError (std::string (function) + ": libpng out of memory");
  job.row.resize (bytes_per_pixel * width);
  if (!runPngWrite (job, width, height, bit_depth, colour_type, fill, image))
    throw OutputError (std::string (function) + ": libpng failed: " + job.error);
  return (out);
}

void
checkSizeToWrite (const char* function, std::uint64_t width, std::uint64_t height,
                  std::uint64_t pixels)
{
  const std::string prefix = std::string ("pcl_symmetry::") + function + ": ";
  if (width == 0 || height == 0 || pixels == 0)
    throw ParameterError (prefix + "the image is empty (" + std::to_string (width) + " x " +
                          std::to_string (height) + ", " + std::to_string (pixels) +
                          " pixels)");
  if (width * height != pixels)
    throw ParameterError (prefix + "width * height = " + std::to_string (width) + " * " +
                          std::to_string (height) + " = " + std::to_string (width * height) +
                          " but the image has " + std::to_string (pixels) + " pixels");
  if (width > PNG_UINT_31_MAX || height > PNG_UINT_31_MAX)
    throw ParameterError (prefix + "a PNG side is at most 2^31 - 1 pixels, got " +
                          std::to_string (width) + " x " + std::to_string (height));
}

void
fillRgbRow (const void* image, std::uint32_t v, unsigned char* row)
{
  const RgbImage& rgb = *static_cast<const RgbImage*> (image);
  const pcl::RGB* in = &rgb.points[static_cast<std::size_t> (v) * rgb.width];
  for (std::uint32_t u = 0; u < rgb.width; ++u, row += 3)
  {
    row[0] = in[u].r;
    row[1] = in[u].g;
    row[2] = in[u].b;
  }
}

void
fillGrey16Row (const void* image, std::uint32_t v, unsigned char* row)
{
  const Grey16Image& grey = *static_cast<const Grey16Image*> (image);
  const std::uint16_t* in = &grey.pixels[static_cast<std::size_t> (v) * grey.width];
  for (std::uint32_t u = 0; u < grey.width; ++u, row += 2)
  {
    row[0] = static_cast<unsigned char> (in[u] >> 8);
    row[1] = static_cast<unsigned char> (in[u] & 0xFF);
  }
}

} // namespace

std::string
encodePng (const RgbImage& image)
{
  checkSizeToWrite ("encodePng", image.width, image.height, image.size ());
  return (encode ("pcl_symmetry::encodePng", image.width, image.height, 8, PNG_COLOR_TYPE_RGB,
                  3, fillRgbRow, &image));
}

std::string
encodeGrey16Png (const Grey16Image& image)
{
  checkSizeToWrite ("encodeGrey16Png", image.width, image.height, image.pixels.size ());
  return (encode ("pcl_symmetry::encodeGrey16Png", image.width, image.height, 16,
                  PNG_COLOR_TYPE_GRAY, 2, fillGrey16Row, &image));
}

void
writePng (const std::string& path, const RgbImage& image)
{
  writeTextFileAtomically (path, encodePng (image));
}

void
writeGrey16Png (const std::string& path, const Grey16Image& image)
{
  writeTextFileAtomically (path, encodeGrey16Png (image));
}

} // namespace pcl_symmetry
