/* libFuzzer harness: readImageFromMemory () on a .jpg (libjpeg through our error manager:
 * warnings are errors, progressive scans are bounded, CMYK is refused). What it reads must be an
 * opaque organised image that survives encodePng (): the PNG written reads back to the same
 * pixels. Seeds: fuzz/corpus/jpeg/, dictionary fuzz/dict/jpeg.dict. */

#include "fuzz_support.h"

#include <pcl_symmetry/image/image_io.h>

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int
LLVMFuzzerTestOneInput (const std::uint8_t* data, std::size_t size)
{
  const std::string source = "fuzz.jpg";
  const std::string bytes (reinterpret_cast<const char*> (data), size);
  pcl_symmetry::RgbImage image;
  if (!pcl_symmetry::fuzz::readImageChecked (bytes, ".jpg", source, image))
    return (0);
  for (const pcl::RGB& p : image)
    if (p.a != 255)
      pcl_symmetry::fuzz::fail ("a JPEG pixel with alpha != 255");
  pcl_symmetry::fuzz::checkPngRoundTrip (image);
  return (0);
}
