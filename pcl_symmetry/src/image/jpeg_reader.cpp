#include "jpeg_reader.h"

#include "image_codec.h"

#include <pcl_symmetry/common/errors.h>

// jpeglib.h needs size_t and FILE declared before it.
#include <cstddef>
#include <cstdio>
#include <jerror.h>
#include <jpeglib.h>

#include <csetjmp>
#include <cstdint>
#include <cstring>
#include <vector>

// libjpeg reports every problem to jpegErrorExit () / jpegEmitMessage (), which keep the
// message and longjmp out of the decoder: image_codec.h has the setjmp rules kept here.

namespace pcl_symmetry {
namespace detail {

namespace {

/** Progressive JPEGs can hold any number of scans; more than this is an attack, not a photo. */
constexpr int kMaxJpegScans = 1000;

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

} // namespace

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

} // namespace detail
} // namespace pcl_symmetry
