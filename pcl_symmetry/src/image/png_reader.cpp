#include "png_reader.h"

#include "image_codec.h"
#include "png_header_check.h"

#include <pcl_symmetry/common/errors.h>

#include <png.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <new>
#include <vector>

// libpng reports every problem to pngError () / pngWarning (), which keep the message and
// longjmp out of the decoder: image_codec.h has the setjmp rules kept here.

namespace pcl_symmetry {
namespace detail {

namespace {

/** Everything a PNG decode touches, kept out of the setjmp frame. */
struct PngReadJob
{
  const std::string* bytes = nullptr;
  std::size_t position = 0;
  bool truncated = false;
  char error[kMessageLength] = {};
  char warning[kMessageLength] = {};

  png_structp png = nullptr;
  png_infop info = nullptr;
  png_uint_32 width = 0;
  png_uint_32 height = 0;
  int bit_depth = 0;
  int colour_type = 0;
  int interlace = 0;
  std::vector<unsigned char> rows;          // the image (interlaced) or one row
  std::vector<png_bytep> row_pointers;

  PngReadJob () = default;
  PngReadJob (const PngReadJob&) = delete;
  PngReadJob&
  operator= (const PngReadJob&) = delete;
  ~PngReadJob ()
  {
    if (png)
      png_destroy_read_struct (&png, info ? &info : nullptr, nullptr);
  }
};

void
pngError (png_structp png, png_const_charp message)
{
  auto* job = static_cast<PngReadJob*> (png_get_error_ptr (png));
  keepMessage (job->error, message);
  png_longjmp (png, 1);
}

void
pngWarning (png_structp png, png_const_charp message)
{
  auto* job = static_cast<PngReadJob*> (png_get_error_ptr (png));
  if (job->warning[0] == '\0')
    keepMessage (job->warning, message);
}

void
pngRead (png_structp png, png_bytep out, png_size_t length)
{
  auto* job = static_cast<PngReadJob*> (png_get_io_ptr (png));
  if (length > job->bytes->size () - job->position)
  {
    job->truncated = true;
    png_error (png, "unexpected end of file");
  }
  std::memcpy (out, job->bytes->data () + job->position, length);
  job->position += length;
}

/** Create the read struct; \return false when libpng cannot (out of memory). */
bool
createPngReader (PngReadJob& job, const std::string& bytes)
{
  job.bytes = &bytes;
  job.png = png_create_read_struct (PNG_LIBPNG_VER_STRING, &job, pngError, pngWarning);
  if (job.png)
    job.info = png_create_info_struct (job.png);
  return (job.png && job.info);
}

/** Read the header (png_read_info). \return false on a libpng error (message in job). */
bool
readPngHeader (PngReadJob& job)
{
  if (setjmp (png_jmpbuf (job.png)))
    return (false);
  png_set_read_fn (job.png, &job, pngRead);
  // Our own limit (kMaxImagePixels) is on the product, and comes with a clearer message.
  png_set_user_limits (job.png, PNG_UINT_31_MAX, PNG_UINT_31_MAX);
  png_read_info (job.png, job.info);
  png_get_IHDR (job.png, job.info, &job.width, &job.height, &job.bit_depth, &job.colour_type,
                &job.interlace, nullptr, nullptr);
  return (true);
}

/** Set the transforms: to 8-bit RGBA when \a to_rgba, else none (samples as stored, 16-bit
  * big-endian); interlaced images are de-interlaced either way. \return false on a libpng
  * error. */
bool
setPngTransforms (PngReadJob& job, bool to_rgba)
{
  if (setjmp (png_jmpbuf (job.png)))
    return (false);
  if (to_rgba)
  {
    if (job.colour_type == PNG_COLOR_TYPE_PALETTE)
      png_set_palette_to_rgb (job.png);
    if (job.colour_type == PNG_COLOR_TYPE_GRAY && job.bit_depth < 8)
      png_set_expand_gray_1_2_4_to_8 (job.png);
    const bool has_trns = png_get_valid (job.png, job.info, PNG_INFO_tRNS) != 0;
    if (has_trns)
      png_set_tRNS_to_alpha (job.png);
    if (job.bit_depth == 16)
      png_set_scale_16 (job.png);
    if ((job.colour_type & PNG_COLOR_MASK_COLOR) == 0)
      png_set_gray_to_rgb (job.png);
    if ((job.colour_type & PNG_COLOR_MASK_ALPHA) == 0 && !has_trns)
      png_set_add_alpha (job.png, 0xFF, PNG_FILLER_AFTER);
  }
  png_set_interlace_handling (job.png);
  png_read_update_info (job.png, job.info);
  return (true);
}

/** Decode the pixels: into job.row_pointers (the whole image) when interlaced or without
  * \a store, else row by row into job.rows, each row handed to \a store (\a target is its
  * last argument). \return false on a libpng error. */
bool
readPngPixels (PngReadJob& job, void (*store) (const unsigned char*, std::uint32_t, void*),
               void* target)
{
  if (setjmp (png_jmpbuf (job.png)))
    return (false);
  if (job.interlace != PNG_INTERLACE_NONE || !store)
  {
    png_read_image (job.png, job.row_pointers.data ());
    if (store)
      for (png_uint_32 v = 0; v < job.height; ++v)
        store (job.row_pointers[v], v, target);
  }
  else
  {
    for (png_uint_32 v = 0; v < job.height; ++v)
    {
      png_read_row (job.png, job.rows.data (), nullptr);
      store (job.rows.data (), v, target);
    }
  }
  // Check the rest of the file (CRCs, IEND): a file cut after the pixels is truncated too.
  png_read_end (job.png, nullptr);
  return (true);
}

/** \throws InputError describing the libpng failure recorded in \a job. */
[[noreturn]] void
throwPngError (const PngReadJob& job, const std::string& source)
{
  if (job.truncated)
    throw InputError (source + ": truncated PNG file (it ends before the image is complete)");
  std::string what = job.error[0] ? job.error : "unknown libpng error";
  if (what == "Invalid IHDR data" && job.warning[0])
    what += std::string (": ") + job.warning;
  throw InputError (source + ": corrupt PNG file (" + what + ")");
}

/** Create the read struct and read the header into \a job.
  * \throws InputError when libpng cannot start, fails on the header, or the size is out of
  *         checkDimensions ()'s range. */
void
startPngRead (PngReadJob& job, const std::string& bytes, const std::string& source)
{
  if (!createPngReader (job, bytes))
    throw InputError (source + ": cannot decode: libpng out of memory");
  if (!readPngHeader (job))
    throwPngError (job, source);
  checkDimensions (source, "PNG", job.width, job.height);
}

/** Allocate the pixel buffers: the whole image for interlaced PNGs, one row otherwise. */
void
allocatePngRows (PngReadJob& job, std::size_t row_bytes)
{
  if (job.interlace != PNG_INTERLACE_NONE)
  {
    job.rows.resize (row_bytes * job.height);
    job.row_pointers.resize (job.height);
    for (png_uint_32 v = 0; v < job.height; ++v)
      job.row_pointers[v] = job.rows.data () + row_bytes * v;
  }
  else
    job.rows.resize (row_bytes);
}

void
storeRgbaRow (const unsigned char* rgba, std::uint32_t v, void* target)
{
  RgbImage& image = *static_cast<RgbImage*> (target);
  pcl::RGB* out = &image.points[static_cast<std::size_t> (v) * image.width];
  for (std::uint32_t u = 0; u < image.width; ++u, rgba += 4)
  {
    out[u].r = rgba[0];
    out[u].g = rgba[1];
    out[u].b = rgba[2];
    out[u].a = rgba[3];
  }
}

std::string
pngLayoutName (int bit_depth, int colour_type)
{
  std::string name = std::to_string (bit_depth) + "-bit ";
  switch (colour_type)
  {
  case PNG_COLOR_TYPE_GRAY:
    return (name + "grey");
  case PNG_COLOR_TYPE_GRAY_ALPHA:
    return (name + "grey + alpha");
  case PNG_COLOR_TYPE_PALETTE:
    return (name + "palette");
  case PNG_COLOR_TYPE_RGB:
    return (name + "RGB");
  case PNG_COLOR_TYPE_RGB_ALPHA:
    return (name + "RGBA");
  default:
    return (name + "colour type " + std::to_string (colour_type));
  }
}

} // namespace

RgbImage
decodePng (const std::string& bytes, const std::string& source)
{
  checkSignature (bytes, ImageFormat::png, source);
  checkPngHeader (bytes, source);
  PngReadJob job;
  startPngRead (job, bytes, source);
  if (!setPngTransforms (job, true))
    throwPngError (job, source);
  const std::size_t row_bytes = png_get_rowbytes (job.png, job.info);
  if (row_bytes != std::size_t (4) * job.width)
    throw InputError (source + ": cannot decode this PNG layout (" +
                      std::to_string (job.bit_depth) + "-bit, colour type " +
                      std::to_string (job.colour_type) + ")");
  RgbImage image;
  prepareImage (image, job.width, job.height);
  allocatePngRows (job, row_bytes);
  if (!readPngPixels (job, storeRgbaRow, &image))
    throwPngError (job, source);
  return (image);
}

Grey16Image
decodeGrey16Png (const std::string& bytes, const std::string& source)
{
  checkSignature (bytes, ImageFormat::png, source);
  checkPngHeader (bytes, source);
  try
  {
    PngReadJob job;
    startPngRead (job, bytes, source);
    if (job.colour_type != PNG_COLOR_TYPE_GRAY || job.bit_depth != 16)
      throw InputError (source + ": not a 16-bit grey PNG (it is " +
                        pngLayoutName (job.bit_depth, job.colour_type) + ")");
    if (!setPngTransforms (job, false))
      throwPngError (job, source);
    if (png_get_rowbytes (job.png, job.info) != std::size_t (2) * job.width)
      throw InputError (source + ": cannot decode this PNG layout");
    // Decoded in place: big-endian samples into the pixels' bytes, then put in host order.
    Grey16Image image;
    image.width = job.width;
    image.height = job.height;
    image.pixels.resize (static_cast<std::size_t> (job.width) * job.height);
    unsigned char* bytes_out = reinterpret_cast<unsigned char*> (image.pixels.data ());
    job.row_pointers.resize (job.height);
    for (png_uint_32 v = 0; v < job.height; ++v)
      job.row_pointers[v] = bytes_out + std::size_t (2) * job.width * v;
    if (!readPngPixels (job, nullptr, nullptr))
      throwPngError (job, source);
    for (std::size_t i = 0; i < image.pixels.size (); ++i)
      image.pixels[i] =
        static_cast<std::uint16_t> ((bytes_out[2 * i] << 8) | bytes_out[2 * i + 1]);
    return (image);
  }
  catch (const std::bad_alloc&)
  {
    throw InputError (source + ": not enough memory to decode the image");
  }
}

} // namespace detail
} // namespace pcl_symmetry
