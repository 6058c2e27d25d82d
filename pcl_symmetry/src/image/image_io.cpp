#include <pcl_symmetry/image/image_io.h>

#include "image_codec.h"
#include "jpeg_reader.h"
#include "png_reader.h"
#include "../io/readers/file_bytes.h"
#include "../io/readers/to_lower.h"

#include <pcl_symmetry/common/errors.h>

#include <filesystem>
#include <new>

// The readers of image_io.h: the file and extension checks here, the decoding in
// png_reader.cpp and jpeg_reader.cpp, the writers in png_writer.cpp. The decoders are libpng
// and libjpeg(-turbo) used directly, not VTK's readers: on a truncated or corrupt PNG
// vtkPNGReader prints libpng's message and then crashes (VTK 9.1), and vtkJPEGReader reports
// JPEG errors only through vtkOutputWindow.

namespace pcl_symmetry {

namespace {

using detail::ImageFormat;

ImageFormat
formatOfExtension (const std::string& extension)
{
  const std::string e = detail::toLower (extension);
  if (e == ".png")
    return (ImageFormat::png);
  if (e == ".jpg" || e == ".jpeg")
    return (ImageFormat::jpeg);
  return (ImageFormat::unknown);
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
    return (format == ImageFormat::png ? detail::decodePng (bytes, source_name)
                                       : detail::decodeJpeg (bytes, source_name));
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
  return (detail::decodeGrey16Png (bytes, path));
}

} // namespace pcl_symmetry
