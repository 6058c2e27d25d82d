/* libFuzzer harness: readImageFromMemory () on a .png (libpng through our callbacks: signature
 * and IHDR checks, every colour type and bit depth, palette / tRNS expansion, 16-bit scaling,
 * interlacing, truncation and CRC errors). What it reads must survive encodePng (): the PNG
 * written reads back to the same pixels (r, g, b: encodePng drops alpha). A file whose IHDR says
 * 16-bit grey also goes to readGrey16Png () (it reads files only: a scratch file), whose
 * samples must scale to what readImageFromMemory () returned (round (v / 257)).
 * Seeds: fuzz/corpus/png/, dictionary fuzz/dict/png.dict. */

#include "fuzz_support.h"

#include <pcl_symmetry/image/image_io.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

namespace {

/** IHDR of a 16-bit grey PNG: bit depth 16 and colour type 0 at bytes 24 and 25. */
bool
saysGrey16 (const std::uint8_t* data, std::size_t size)
{
  return (size > 25 && std::memcmp (data + 12, "IHDR", 4) == 0 && data[24] == 16 && data[25] == 0);
}

void
checkGrey16 (const std::uint8_t* data, std::size_t size, const pcl_symmetry::RgbImage* image)
{
  static const pcl_symmetry::fuzz::ScratchFile file ("fuzz.png");
  const std::string& path = file.write (data, size);
  pcl_symmetry::Grey16Image grey;
  try
  {
    grey = pcl_symmetry::readGrey16Png (path);
  }
  catch (const pcl_symmetry::InputError& e)
  {
    pcl_symmetry::fuzz::checkInputError (e, path);
    return;
  }
  if (grey.width == 0 || grey.height == 0 ||
      static_cast<std::uint64_t> (grey.width) * grey.height != grey.pixels.size ())
    pcl_symmetry::fuzz::fail ("readGrey16Png: width x height != number of pixels");
  if (!image)
    return;   // readImageFromMemory refused what readGrey16Png read: tRNS, which only it uses
  if (grey.width != image->width || grey.height != image->height)
    pcl_symmetry::fuzz::fail ("readGrey16Png and readImageFromMemory disagree on the size");
  for (std::size_t i = 0; i < grey.pixels.size (); ++i)
  {
    const unsigned expected = (grey.pixels[i] + 128u) / 257u;   // round (v / 257)
    const pcl::RGB& p = (*image)[i];
    if (p.r != expected || p.g != expected || p.b != expected)
      pcl_symmetry::fuzz::fail ("16-bit grey sample " + std::to_string (grey.pixels[i]) +
                                " read as (" + std::to_string (p.r) + ", " +
                                std::to_string (p.g) + ", " + std::to_string (p.b) +
                                "), not round (v / 257) = " + std::to_string (expected));
  }
}

} // namespace

extern "C" int
LLVMFuzzerTestOneInput (const std::uint8_t* data, std::size_t size)
{
  const std::string source = "fuzz.png";
  const std::string bytes (reinterpret_cast<const char*> (data), size);
  pcl_symmetry::RgbImage image;
  const bool read = pcl_symmetry::fuzz::readImageChecked (bytes, ".png", source, image);
  if (read)
    pcl_symmetry::fuzz::checkPngRoundTrip (image);
  if (saysGrey16 (data, size))
    checkGrey16 (data, size, read ? &image : nullptr);
  return (0);
}
