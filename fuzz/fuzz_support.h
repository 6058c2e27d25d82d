#pragma once

/** \file fuzz_support.h  What every harness of fuzz/ shares: the documented behaviour of a
  * reader on any input is a result or an InputError with a one-line message that starts with
  * the file name. Anything else (another exception, a crash, a sanitizer report, a broken
  * result) is a finding: the helpers abort, and libFuzzer keeps the input. The image harnesses
  * (fuzz_png, fuzz_jpeg) share readImageChecked () and checkPngRoundTrip (). */

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/image/image_io.h>
#include <pcl_symmetry/io/scan.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <string>

#include <unistd.h>

namespace pcl_symmetry {
namespace fuzz {

/** \brief Print \a what and abort: the input is a finding. */
[[noreturn]] inline void
fail (const std::string& what)
{
  std::fprintf (stderr, "fuzz finding: %s\n", what.c_str ());
  std::abort ();
}

/** \brief Check that \a error keeps the error policy: one line, starting with \a source. */
inline void
checkInputError (const InputError& error, const std::string& source)
{
  const std::string message = error.what ();
  if (message.compare (0, source.size (), source) != 0)
    fail ("InputError message does not start with '" + source + "': " + message);
  if (message.find_first_of ("\r\n") != std::string::npos)
    fail ("InputError message is not one line: " + message);
}

/** \brief Check what readScan () documents of a Scan: one entry a point in every per-point
  * field, face indices in range. */
inline void
checkScan (const Scan& scan)
{
  if (!scan.cloud)
    fail ("Scan::cloud is null");
  const std::size_t n = scan.cloud->size ();
  if (scan.cloud->width * scan.cloud->height != n)
    fail ("width x height != number of points");
  for (const auto& field : scan.scalar_fields)
    if (field.second.size () != n)
      fail ("scalar field '" + field.first + "' does not have one value a point");
  for (const auto& polygon : scan.polygons)
  {
    if (polygon.vertices.size () < 3)
      fail ("a polygon with fewer than 3 vertices");
    for (const auto index : polygon.vertices)
      if (index < 0 || static_cast<std::size_t> (index) >= n)
        fail ("a polygon index out of range");
  }
}

/** \brief readImageFromMemory (\a bytes, \a extension, \a source) into \a image, and check
  * what it documents of the result: organised, width * height pixels, within kMaxImagePixels,
  * is_dense. \return false when it threw an InputError (its message checked). */
inline bool
readImageChecked (const std::string& bytes, const std::string& extension,
                  const std::string& source, RgbImage& image)
{
  try
  {
    image = readImageFromMemory (bytes, extension, source);
  }
  catch (const InputError& e)
  {
    checkInputError (e, source);
    return (false);
  }
  if (image.width == 0 || image.height == 0)
    fail ("an image with zero width or height was returned");
  if (static_cast<std::uint64_t> (image.width) * image.height != image.size ())
    fail ("width x height != number of pixels");
  if (image.size () > kMaxImagePixels)
    fail ("more than kMaxImagePixels pixels were returned");
  if (!image.is_dense)
    fail ("is_dense is false");
  return (true);
}

/** \brief Check that encodePng (\a image) reads back to the same r, g, b, with alpha 255
  * (encodePng writes RGB: alpha is dropped). */
inline void
checkPngRoundTrip (const RgbImage& image)
{
  std::string encoded;
  RgbImage again;
  try
  {
    encoded = encodePng (image);
    again = readImageFromMemory (encoded, ".png", "encoded.png");
  }
  catch (const std::exception& e)
  {
    fail (std::string ("encodePng / reading its output failed: ") + e.what ());
  }
  if (again.width != image.width || again.height != image.height || again.size () != image.size ())
    fail ("encodePng's output reads back with another size");
  for (std::size_t i = 0; i < image.size (); ++i)
  {
    const pcl::RGB& a = image[i];
    const pcl::RGB& b = again[i];
    if (a.r != b.r || a.g != b.g || a.b != b.b)
      fail ("encodePng's output reads back with other pixels (pixel " + std::to_string (i) + ")");
    if (b.a != 255)
      fail ("encodePng's output (RGB) reads back with alpha != 255");
  }
}

/** \brief A file in a fresh private directory, rewritten for each input, for the readers that
  * only read from a path (PCD and PLY: PCL's readers read files). */
class ScratchFile
{
public:
  explicit ScratchFile (const std::string& name)
  {
    const char* tmp = std::getenv ("TMPDIR");
    std::string pattern = std::string (tmp && *tmp ? tmp : "/tmp") + "/pcl_symmetry_fuzz_XXXXXX";
    if (!::mkdtemp (pattern.data ()))
      fail ("cannot create a scratch directory in " + pattern);
    dir_ = pattern;
    path_ = dir_ + "/" + name;
  }
  ~ScratchFile ()
  {
    std::remove (path_.c_str ());
    ::rmdir (dir_.c_str ());
  }
  ScratchFile (const ScratchFile&) = delete;
  ScratchFile&
  operator= (const ScratchFile&) = delete;

  /** \brief Replace the file's content by \a size bytes at \a data. \return its path. */
  const std::string&
  write (const std::uint8_t* data, std::size_t size) const
  {
    std::ofstream out (path_, std::ios::binary | std::ios::trunc);
    out.write (reinterpret_cast<const char*> (data), static_cast<std::streamsize> (size));
    if (!out)
      fail ("cannot write " + path_);
    return (path_);
  }

private:
  std::string dir_;
  std::string path_;
};

} // namespace fuzz
} // namespace pcl_symmetry
