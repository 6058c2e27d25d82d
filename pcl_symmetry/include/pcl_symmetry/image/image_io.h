#pragma once

/** \file image_io.h  Reading and writing the images of the image modality (issue #9): PNG and
  * JPEG in, PNG out, plus exact 16-bit grey PNGs for label images. */

#include <pcl_symmetry/exports.h>
#include <pcl_symmetry/image/rgb_image.h>

#include <cstdint>
#include <string>
#include <vector>

namespace pcl_symmetry {

/** \brief The largest image (width * height, in pixels) the readers accept: 2^28, a 16384 x
  * 16384 image, 1 GiB as an RgbImage. Larger files are refused before anything is decoded. */
constexpr std::uint64_t kMaxImagePixels = std::uint64_t (1) << 28;

/** \brief A single-channel 16-bit image, e.g. a label image (one label per pixel).
  * Pixel (u, v) (column u, row v, row 0 at the top) = pixels[v * width + u]. */
struct PCL_SYMMETRY_EXPORT Grey16Image
{
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  /** width * height values, row-major, row 0 at the top. */
  std::vector<std::uint16_t> pixels;
};

/** \brief Read a PNG or JPEG image, choosing the decoder by extension (case-insensitive: .png,
  * .jpg, .jpeg) and checking the file's signature (PNG: 89 50 4E 47 0D 0A 1A 0A; JPEG: FF D8
  * FF), so that a mislabelled file is refused with a clear message.
  *
  * - PNG: every colour type (grey, grey + alpha, palette, RGB, RGBA), bit depths 1 to 16,
  *   interlaced or not. 16-bit samples are scaled to 8 bits (rounded: v8 = round (v16 / 257));
  *   grey is copied to r = g = b; a palette is expanded; tRNS transparency becomes alpha. No
  *   gamma or colour-profile correction: the stored sample values are returned.
  * - JPEG: baseline and progressive, grey or colour (YCbCr / RGB). CMYK is refused. A file
  *   that libjpeg decodes only with a warning (premature end, corrupt entropy data,
  *   extraneous bytes) is refused as well: the image would be partly invented.
  *
  * The result is organised (width x height), row 0 at the top of the image as viewers show it,
  * is_dense = true, alpha 255 unless the file has transparency. Nothing is printed, whatever
  * the file holds.
  *
  * \code
  * pcl_symmetry::RgbImage image = pcl_symmetry::readImage ("facade.png");
  * const pcl::RGB& top_left = image.at (0, 0);       // column 0, row 0 (the top row)
  * const pcl::RGB& pixel = image.at (u, v);          // = image[v * image.width + u]
  * pcl_symmetry::writePng ("out/facade_copy.png", image);
  * \endcode
  *
  * \param[in] path the file to read
  * \throws InputError with a one-line message that starts with \a path: missing file, a
  *         directory, no permission, empty file, unknown extension, wrong signature (not a
  *         PNG / JPEG, or the other of the two), truncated or corrupt data, zero width or
  *         height, more than kMaxImagePixels pixels, CMYK JPEG. */
PCL_SYMMETRY_EXPORT RgbImage
readImage (const std::string& path);

/** \brief Decode an in-memory PNG or JPEG file, as readImage () would read it from disk: used
  * by tests and fuzzers; same conversions and errors as readImage ().
  *
  * \param[in] bytes the whole file
  * \param[in] extension how the file name would end: ".png", ".jpg" or ".jpeg"
  *            (case-insensitive)
  * \param[in] source_name the name that starts error messages
  * \throws InputError "<source_name>: ..." */
PCL_SYMMETRY_EXPORT RgbImage
readImageFromMemory (const std::string& bytes, const std::string& extension,
                     const std::string& source_name);

/** \brief Read a 16-bit single-channel (grey) PNG exactly, sample for sample (label images).
  *
  * \param[in] path a .png file (case-insensitive) with colour type grey and bit depth 16,
  *            interlaced or not; a tRNS chunk is ignored
  * \return width x height values, row 0 at the top
  * \throws InputError "<path>: ..." for the same problems as readImage (), and when the PNG is
  *         not 16-bit grey (the message says what it is, e.g. "8-bit RGB"). */
PCL_SYMMETRY_EXPORT Grey16Image
readGrey16Png (const std::string& path);

/** \brief Encode \a image as a complete PNG file in memory: 8-bit RGB (alpha dropped),
  * not interlaced, row 0 at the top.
  *
  * \param[in] image an organised image, width * height == size (); an unorganised cloud
  *            (height 1) is a one-row image
  * \return the bytes of the file
  * \throws ParameterError when the image is empty, width * height differs from the number of
  *         pixels, or a side exceeds PNG's 2^31 - 1; OutputError when libpng fails. */
PCL_SYMMETRY_EXPORT std::string
encodePng (const RgbImage& image);

/** \brief Encode \a image as a complete 16-bit grey PNG file in memory (exact: readGrey16Png ()
  * gives the same values back).
  *
  * \param[in] image width * height == pixels.size () values, row 0 at the top
  * \return the bytes of the file
  * \throws ParameterError when the image is empty, width * height differs from
  *         pixels.size (), or a side exceeds 2^31 - 1; OutputError when libpng fails. */
PCL_SYMMETRY_EXPORT std::string
encodeGrey16Png (const Grey16Image& image);

/** \brief Write encodePng (\a image) to \a path atomically (writeTextFileAtomically: a failure
  * leaves no partial file, and the old file, if any, untouched).
  * \throws ParameterError as encodePng (); OutputError naming \a path. */
PCL_SYMMETRY_EXPORT void
writePng (const std::string& path, const RgbImage& image);

/** \brief Write encodeGrey16Png (\a image) to \a path atomically.
  * \throws ParameterError as encodeGrey16Png (); OutputError naming \a path. */
PCL_SYMMETRY_EXPORT void
writeGrey16Png (const std::string& path, const Grey16Image& image);

} // namespace pcl_symmetry
