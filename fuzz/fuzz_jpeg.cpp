/* libFuzzer harness: readImageFromMemory () on a .jpg (libjpeg through our error manager:
 * warnings are errors, progressive scans are bounded, CMYK is refused). What it reads must be an
 * opaque organised image that survives encodePng (): the PNG written reads back to the same
 * pixels. Seeds: fuzz/corpus/jpeg/, dictionary fuzz/dict/jpeg.dict. */

#include "fuzz_support.h"

#include <pcl_symmetry/image/image_io.h>

#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

extern "C" int
LLVMFuzzerTestOneInput (const std::uint8_t* data, std::size_t size)
{
  const std::string source = "fuzz.jpg";
  const std::string bytes (reinterpret_cast<const char*> (data), size);
  pcl_symmetry::RgbImage image;
  try
  {
    image = pcl_symmetry::readImageFromMemory (bytes, ".jpg", source);
  }
  catch (const pcl_symmetry::InputError& e)
  {
    pcl_symmetry::fuzz::checkInputError (e, source);
    return (0);
  }
  if (image.width == 0 || image.height == 0)
    pcl_symmetry::fuzz::fail ("an image with zero width or height was returned");
  if (static_cast<std::uint64_t> (image.width) * image.height != image.size ())
    pcl_symmetry::fuzz::fail ("width x height != number of pixels");
  if (image.size () > pcl_symmetry::kMaxImagePixels)
    pcl_symmetry::fuzz::fail ("more than kMaxImagePixels pixels were returned");
  if (!image.is_dense)
    pcl_symmetry::fuzz::fail ("is_dense is false");
  for (const pcl::RGB& p : image)
    if (p.a != 255)
      pcl_symmetry::fuzz::fail ("a JPEG pixel with alpha != 255");

  std::string encoded;
  pcl_symmetry::RgbImage again;
  try
  {
    encoded = pcl_symmetry::encodePng (image);
    again = pcl_symmetry::readImageFromMemory (encoded, ".png", "encoded.png");
  }
  catch (const std::exception& e)
  {
    pcl_symmetry::fuzz::fail (std::string ("encodePng / reading its output failed: ") + e.what ());
  }
  if (again.width != image.width || again.height != image.height || again.size () != image.size ())
    pcl_symmetry::fuzz::fail ("encodePng's output reads back with another size");
  for (std::size_t i = 0; i < image.size (); ++i)
    if (image[i].rgba != again[i].rgba)
      pcl_symmetry::fuzz::fail ("encodePng's output reads back with other pixels (pixel " +
                                std::to_string (i) + ")");
  return (0);
}
