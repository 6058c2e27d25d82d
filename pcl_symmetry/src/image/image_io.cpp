#include <pcl_symmetry/image/image_io.h>

#include "../io/readers/file_bytes.h"

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/io/atomic_file.h>

#include <png.h>

// jpeglib.h needs size_t and FILE declared before it.
#include <cstddef>
#include <cstdio>
#include <jerror.h>
#include <jpeglib.h>

#include <algorithm>
#include <cctype>
#include <csetjmp>
#include <cstring>
#include <filesystem>
#include <new>

// The decoders are libpng and libjpeg(-turbo) used directly, not VTK's readers: on a truncated
// or corrupt PNG vtkPNGReader prints libpng's message and then crashes (VTK 9.1), and
// vtkJPEGReader reports JPEG errors only through vtkOutputWindow. libpng and libjpeg report
// every problem to callbacks of ours, which keep the message and longjmp out of the decoder.
//
// setjmp / longjmp rules kept below: the function that calls setjmp keeps all its state in a
// struct passed by reference (no non-volatile local is modified after setjmp), and no C++
// object with a destructor lives in the frames that longjmp skips (libpng/libjpeg's own and
// the callbacks, which only copy the message into a fixed buffer).

namespace pcl_symmetry {

namespace {

constexpr unsigned char kPngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
constexpr unsigned char kJpegSignature[3] = {0xFF, 0xD8, 0xFF};
/** Progressive JPEGs can hold any number of scans; more than this is an attack, not a photo. */
constexpr int kMaxJpegScans = 1000;
constexpr std::size_t kMessageLength = 200;

enum class ImageFormat
{
  png,
  jpeg,
  unknown
};

std::string
toLower (std::string text)
{
  std::transform (text.begin (), text.end (), text.begin (),
                  [] (unsigned char c) { return (static_cast<char> (std::tolower (c))); });
  return (text);
}

ImageFormat
formatOfExtension (const std::string& extension)
{
  const std::string e = toLower (extension);
  if (e == ".png")
    return (ImageFormat::png);
  if (e == ".jpg" || e == ".jpeg")
    return (ImageFormat::jpeg);
  return (ImageFormat::unknown);
}

bool
startsWith (const std::string& bytes, const unsigned char* signature, std::size_t length)
{
  return (bytes.size () >= length && std::memcmp (bytes.data (), signature, length) == 0);
}

/** Copy \a text into \a buffer (kMessageLength bytes), on one line. Never throws. */
void
keepMessage (char* buffer, const char* text) noexcept
{
  std::size_t i = 0;
  if (text)
    for (; text[i] != '\0' && i + 1 < kMessageLength; ++i)
      buffer[i] = (text[i] == '\n' || text[i] == '\r') ? ' ' : text[i];
  buffer[i] = '\0';
}

/** \throws InputError unless \a bytes starts with the signature of \a format. */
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

[[noreturn]] void
throwTooLarge (const std::string& source, std::uint64_t width, std::uint64_t height)
{
  throw InputError (source + ": image too large (" + std::to_string (width) + " x " +
                    std::to_string (height) + " = " + std::to_string (width * height) +
                    " pixels; at most " + std::to_string (kMaxImagePixels) + " are read)");
}

/** \throws InputError for an empty or too large image. */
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

std::uint32_t
bigEndian32 (const std::string& bytes, std::size_t at)
{
  std::uint32_t value = 0;
  for (std::size_t i = 0; i < 4; ++i)
    value = (value << 8) | static_cast<unsigned char> (bytes[at + i]);
  return (value);
}

/** Look at the IHDR chunk before libpng does, for clear messages on a zero or huge size (libpng
  * says only "Invalid IHDR data"), and at every chunk's length: libpng allocates what a chunk
  * claims before reading it, so a 41-byte file with an sCAL chunk of 2^31 - 2 bytes cost 2 GiB
  * (found by fuzz/fuzz_png; png_set_chunk_malloc_max does not stop it in libpng 1.6.39).
  * Files too short to hold IHDR, and the end of a file cut at a chunk boundary, are left to
  * libpng. */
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

// ---------------------------------------------------------------------------------- PNG in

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

void
prepareImage (RgbImage& image, std::uint32_t width, std::uint32_t height)
{
  image.width = width;
  image.height = height;
  image.is_dense = true;
  image.points.resize (static_cast<std::size_t> (width) * height);
}

RgbImage
decodePng (const std::string& bytes, const std::string& source)
{
  checkSignature (bytes, ImageFormat::png, source);
  checkPngHeader (bytes, source);
  PngReadJob job;
  if (!createPngReader (job, bytes))
    throw InputError (source + ": cannot decode: libpng out of memory");
  if (!readPngHeader (job))
    throwPngError (job, source);
  checkDimensions (source, "PNG", job.width, job.height);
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

// --------------------------------------------------------------------------------- JPEG in

/** libjpeg's error manager plus what we need to leave the decoder. */
struct JpegErrorManager
{
  jpeg_error_mgr base;     // first: libjpeg's cinfo->err points here
  std::jmp_buf jump;
  bool truncated = false;
  bool empty = false;
  char error[kMessageLength] = {};
};

struct JpegReadJob
{
  JpegErrorManager error;
  jpeg_decompress_struct cinfo;
  jpeg_progress_mgr progress;
  bool created = false;
  std::vector<unsigned char> row;

  JpegReadJob ()
  {
    std::memset (&cinfo, 0, sizeof (cinfo));
    std::memset (&progress, 0, sizeof (progress));
  }
  JpegReadJob (const JpegReadJob&) = delete;
  JpegReadJob&
  operator= (const JpegReadJob&) = delete;
  ~JpegReadJob ()
  {
    if (created)
      jpeg_destroy_decompress (&cinfo);
  }
};

JpegErrorManager&
errorManagerOf (j_common_ptr cinfo)
{
  return (*reinterpret_cast<JpegErrorManager*> (cinfo->err));
}

void
jpegErrorExit (j_common_ptr cinfo)
{
  JpegErrorManager& manager = errorManagerOf (cinfo);
  char text[JMSG_LENGTH_MAX];
  manager.base.format_message (cinfo, text);
  keepMessage (manager.error, text);
  if (manager.base.msg_code == JERR_EMPTY_IMAGE)
    manager.empty = true;
  std::longjmp (manager.jump, 1);
}

/** Warnings (level < 0) are errors for us: libjpeg warns on truncated or corrupt data and goes
  * on with invented pixels. Trace messages (level >= 0) are ignored. */
void
jpegEmitMessage (j_common_ptr cinfo, int level)
{
  if (level >= 0)
    return;
  if (errorManagerOf (cinfo).base.msg_code == JWRN_JPEG_EOF)
    errorManagerOf (cinfo).truncated = true;
  jpegErrorExit (cinfo);
}

void
jpegOutputMessage (j_common_ptr)
{}

void
jpegProgress (j_common_ptr cinfo)
{
  if (!cinfo->is_decompressor)
    return;
  const auto* decompress = reinterpret_cast<j_decompress_ptr> (cinfo);
  if (decompress->input_scan_number > kMaxJpegScans)
  {
    JpegErrorManager& manager = errorManagerOf (cinfo);
    keepMessage (manager.error, "too many progressive scans");
    std::longjmp (manager.jump, 1);
  }
}

/** Create the decompressor and read the header. \return false on a libjpeg error. */
bool
readJpegHeader (JpegReadJob& job, const std::string& bytes)
{
  job.cinfo.err = jpeg_std_error (&job.error.base);
  job.error.base.error_exit = jpegErrorExit;
  job.error.base.emit_message = jpegEmitMessage;
  job.error.base.output_message = jpegOutputMessage;
  if (setjmp (job.error.jump))
    return (false);
  jpeg_create_decompress (&job.cinfo);
  job.created = true;
  job.progress.progress_monitor = jpegProgress;
  job.cinfo.progress = &job.progress;
  jpeg_mem_src (&job.cinfo, reinterpret_cast<const unsigned char*> (bytes.data ()),
                static_cast<unsigned long> (bytes.size ()));
  jpeg_read_header (&job.cinfo, TRUE);
  return (true);
}

/** Decode the pixels, row by row, into \a image (allocated). \return false on an error. */
bool
readJpegPixels (JpegReadJob& job, RgbImage& image)
{
  if (setjmp (job.error.jump))
    return (false);
  const bool grey = job.cinfo.jpeg_color_space == JCS_GRAYSCALE;
  job.cinfo.out_color_space = grey ? JCS_GRAYSCALE : JCS_RGB;
  jpeg_start_decompress (&job.cinfo);
  const int components = job.cinfo.output_components;
  if (job.cinfo.output_width != image.width || job.cinfo.output_height != image.height ||
      components != (grey ? 1 : 3))
  {
    keepMessage (job.error.error, "unexpected output layout");
    return (false);
  }
  job.row.resize (static_cast<std::size_t> (image.width) * static_cast<std::size_t> (components));
  while (job.cinfo.output_scanline < job.cinfo.output_height)
  {
    const std::size_t v = job.cinfo.output_scanline;
    JSAMPROW row = job.row.data ();
    if (jpeg_read_scanlines (&job.cinfo, &row, 1) != 1)
    {
      keepMessage (job.error.error, "no scanline decoded");
      return (false);
    }
    pcl::RGB* out = &image.points[v * image.width];
    const unsigned char* in = job.row.data ();
    for (std::uint32_t u = 0; u < image.width; ++u, in += components)
    {
      out[u].r = in[0];
      out[u].g = in[grey ? 0 : 1];
      out[u].b = in[grey ? 0 : 2];
      out[u].a = 255;
    }
  }
  jpeg_finish_decompress (&job.cinfo);
  return (true);
}

[[noreturn]] void
throwJpegError (const JpegReadJob& job, const std::string& source)
{
  if (job.error.truncated)
    throw InputError (source + ": truncated JPEG file (it ends before the image is complete)");
  if (job.error.empty)
    throw InputError (source + ": JPEG image has zero width or height");
  throw InputError (source + ": corrupt JPEG file (" +
                    std::string (job.error.error[0] ? job.error.error : "unknown libjpeg error") +
                    ")");
}

RgbImage
decodeJpeg (const std::string& bytes, const std::string& source)
{
  checkSignature (bytes, ImageFormat::jpeg, source);
  JpegReadJob job;
  if (!readJpegHeader (job, bytes))
    throwJpegError (job, source);
  checkDimensions (source, "JPEG", job.cinfo.image_width, job.cinfo.image_height);
  // Huffman-coded 8 x 8 blocks take at least a few bits each, so a JPEG holds at most a few
  // hundred pixels a byte; the image is allocated before the data is read.
  const std::uint64_t pixels = std::uint64_t (job.cinfo.image_width) * job.cinfo.image_height;
  if (pixels > 1024 * std::uint64_t (bytes.size ()) + 1024 * 1024)
    throw InputError (source + ": truncated JPEG file (" + std::to_string (bytes.size ()) +
                      " bytes cannot hold " + std::to_string (job.cinfo.image_width) + " x " +
                      std::to_string (job.cinfo.image_height) + " pixels)");
  switch (job.cinfo.jpeg_color_space)
  {
  case JCS_GRAYSCALE:
  case JCS_YCbCr:
  case JCS_RGB:
    break;
  case JCS_CMYK:
  case JCS_YCCK:
    throw InputError (source + ": CMYK JPEG images are not supported (convert it to RGB)");
  default:
    throw InputError (source + ": JPEG colour space " +
                      std::to_string (static_cast<int> (job.cinfo.jpeg_color_space)) +
                      " is not supported");
  }
  RgbImage image;
  prepareImage (image, job.cinfo.image_width, job.cinfo.image_height);
  if (!readJpegPixels (job, image))
    throwJpegError (job, source);
  return (image);
}

// ------------------------------------------------------------------------------- PNG out

struct PngWriteJob
{
  std::string* out = nullptr;
  char error[kMessageLength] = {};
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
  keepMessage (static_cast<PngWriteJob*> (png_get_error_ptr (png))->error, message);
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

RgbImage
readImageFromMemory (const std::string& bytes, const std::string& extension,
                     const std::string& source_name)
{
  const ImageFormat format = formatOfExtension (extension);
  if (format == ImageFormat::unknown)
    throw InputError (source_name + ": unknown image extension '" + extension +
                      "' (supported: .png .jpg .jpeg)");
  if (bytes.empty ())
    throw InputError (source_name + ": empty file");
  try
  {
    return (format == ImageFormat::png ? decodePng (bytes, source_name)
                                       : decodeJpeg (bytes, source_name));
  }
  catch (const std::bad_alloc&)
  {
    throw InputError (source_name + ": not enough memory to decode the image");
  }
}

RgbImage
readImage (const std::string& path)
{
  detail::checkInputFile (path);
  const std::string extension = std::filesystem::path (path).extension ().string ();
  if (formatOfExtension (extension) == ImageFormat::unknown)
  {
    if (extension.empty ())
      throw InputError (path + ": no file extension, cannot tell the image format "
                               "(supported: .png .jpg .jpeg)");
    throw InputError (path + ": unknown image extension '" + extension +
                      "' (supported: .png .jpg .jpeg)");
  }
  return (readImageFromMemory (detail::readFileBytes (path), extension, path));
}

Grey16Image
readGrey16Png (const std::string& path)
{
  detail::checkInputFile (path);
  if (formatOfExtension (std::filesystem::path (path).extension ().string ()) != ImageFormat::png)
    throw InputError (path + ": expected a .png file (a 16-bit grey PNG)");
  const std::string bytes = detail::readFileBytes (path);
  if (bytes.empty ())
    throw InputError (path + ": empty file");
  checkSignature (bytes, ImageFormat::png, path);
  checkPngHeader (bytes, path);
  try
  {
    PngReadJob job;
    if (!createPngReader (job, bytes))
      throw InputError (path + ": cannot decode: libpng out of memory");
    if (!readPngHeader (job))
      throwPngError (job, path);
    checkDimensions (path, "PNG", job.width, job.height);
    if (job.colour_type != PNG_COLOR_TYPE_GRAY || job.bit_depth != 16)
      throw InputError (path + ": not a 16-bit grey PNG (it is " +
                        pngLayoutName (job.bit_depth, job.colour_type) + ")");
    if (!setPngTransforms (job, false))
      throwPngError (job, path);
    if (png_get_rowbytes (job.png, job.info) != std::size_t (2) * job.width)
      throw InputError (path + ": cannot decode this PNG layout");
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
      throwPngError (job, path);
    for (std::size_t i = 0; i < image.pixels.size (); ++i)
      image.pixels[i] =
        static_cast<std::uint16_t> ((bytes_out[2 * i] << 8) | bytes_out[2 * i + 1]);
    return (image);
  }
  catch (const std::bad_alloc&)
  {
    throw InputError (path + ": not enough memory to decode the image");
  }
}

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
