/** Image reading and writing (issue #9): exact PNG round trips, every PNG layout and JPEG read
  * from files written independently (libpng's own writer, VTK), row order as viewers show it,
  * and a clear one-line InputError, with nothing printed, for every kind of bad file. */

#include "support/temp_dir.h"

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/image/image_io.h>

#include <gtest/gtest.h>
#include <png.h>
#include <vtkImageData.h>
#include <vtkJPEGWriter.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkUnsignedCharArray.h>
#include <zlib.h>

#include <csetjmp>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <vector>

namespace fs = std::filesystem;
using namespace pcl_symmetry;

namespace {

std::string
readBytes (const std::string& path)
{
  std::ifstream file (path, std::ios::binary);
  std::ostringstream contents;
  contents << file.rdbuf ();
  return contents.str ();
}

void
writeBytes (const std::string& path, const std::string& bytes)
{
  std::ofstream file (path, std::ios::binary | std::ios::trunc);
  file.write (bytes.data (), static_cast<std::streamsize> (bytes.size ()));
  ASSERT_TRUE (file.good ()) << path;
}

/** A PNG file as libpng's own writer makes it, from rows of packed samples in PNG's byte
  * layout (big-endian 16-bit samples). */
struct PngSpec
{
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  int bit_depth = 8;
  int colour_type = PNG_COLOR_TYPE_RGB;
  int interlace = PNG_INTERLACE_NONE;
  std::vector<unsigned char> data;          // height rows of rowBytes () bytes
  std::vector<png_color> palette;
  std::vector<unsigned char> transparency;  // tRNS for a palette

  int
  channels () const
  {
    switch (colour_type)
    {
    case PNG_COLOR_TYPE_GRAY:
    case PNG_COLOR_TYPE_PALETTE:
      return 1;
    case PNG_COLOR_TYPE_GRAY_ALPHA:
      return 2;
    case PNG_COLOR_TYPE_RGB:
      return 3;
    default:
      return 4;
    }
  }
  std::size_t
  rowBytes () const
  {
    return (static_cast<std::size_t> (width) * static_cast<std::size_t> (channels ()) *
              static_cast<std::size_t> (bit_depth) +
            7) /
           8;
  }
};

void
appendToString (png_structp png, png_bytep data, png_size_t length)
{
  static_cast<std::string*> (png_get_io_ptr (png))
    ->append (reinterpret_cast<const char*> (data), length);
}

/** libpng's writer; returns an empty string when libpng fails. */
std::string
libpngEncode (const PngSpec& spec)
{
  std::string out;
  png_structp png = png_create_write_struct (PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct (png);
  std::vector<png_bytep> rows (spec.height);
  if (setjmp (png_jmpbuf (png)))
  {
    png_destroy_write_struct (&png, &info);
    return std::string ();
  }
  png_set_write_fn (png, &out, appendToString, nullptr);
  png_set_IHDR (png, info, spec.width, spec.height, spec.bit_depth, spec.colour_type,
                spec.interlace, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (!spec.palette.empty ())
    png_set_PLTE (png, info, spec.palette.data (), static_cast<int> (spec.palette.size ()));
  if (!spec.transparency.empty ())
    png_set_tRNS (png, info, spec.transparency.data (),
                  static_cast<int> (spec.transparency.size ()), nullptr);
  png_write_info (png, info);
  for (std::uint32_t v = 0; v < spec.height; ++v)
    rows[v] = const_cast<png_bytep> (spec.data.data () + spec.rowBytes () * v);
  png_write_image (png, rows.data ());
  png_write_end (png, nullptr);
  png_destroy_write_struct (&png, &info);
  return out;
}

RgbImage
randomImage (std::uint32_t width, std::uint32_t height, unsigned seed)
{
  std::mt19937 random (seed);
  std::uniform_int_distribution<int> byte (0, 255);
  RgbImage image (width, height);
  for (auto& p : image.points)
  {
    p.r = static_cast<std::uint8_t> (byte (random));
    p.g = static_cast<std::uint8_t> (byte (random));
    p.b = static_cast<std::uint8_t> (byte (random));
    p.a = 255;
  }
  return image;
}

/** A noisy 8-bit RGB PNG (so that the pixel data fills most of the file). */
std::string
noisyPng (std::uint32_t width, std::uint32_t height)
{
  return encodePng (randomImage (width, height, 7));
}

/** A JPEG written by VTK: 64 x 32, four flat quadrants (top-left red, top-right green,
  * bottom-left blue, bottom-right white), or a grey gradient when \a grey. */
std::string
vtkJpeg (bool grey = false, int quality = 95)
{
  const int width = 64, height = 32;
  vtkNew<vtkImageData> data;
  data->SetDimensions (width, height, 1);
  data->AllocateScalars (VTK_UNSIGNED_CHAR, grey ? 1 : 3);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
    {
      auto* p = static_cast<unsigned char*> (data->GetScalarPointer (x, y, 0));
      // VTK's row y = 0 is the bottom row of the image: row v = height - 1 - y.
      const int v = height - 1 - y;
      if (grey)
      {
        p[0] = static_cast<unsigned char> (4 * x);
        continue;
      }
      const bool top = v < height / 2, left = x < width / 2;
      const unsigned char rgb[4][3] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {255, 255, 255}};
      const int quadrant = (top ? 0 : 2) + (left ? 0 : 1);
      for (int c = 0; c < 3; ++c)
        p[c] = rgb[quadrant][c];
    }
  vtkNew<vtkJPEGWriter> writer;
  writer->SetInputData (data);
  writer->SetQuality (quality);
  writer->WriteToMemoryOn ();
  writer->Write ();
  vtkUnsignedCharArray* result = writer->GetResult ();
  return std::string (reinterpret_cast<const char*> (result->GetPointer (0)),
                      static_cast<std::size_t> (result->GetNumberOfTuples ()));
}

/** A PNG made of the signature and an IHDR chunk (with a valid CRC) only. */
std::string
headerOnlyPng (std::uint32_t width, std::uint32_t height)
{
  std::string chunk = "IHDR";
  for (std::uint32_t value : {width, height})
    for (int shift = 24; shift >= 0; shift -= 8)
      chunk += static_cast<char> ((value >> shift) & 0xFF);
  chunk += std::string ("\x08\x02\x00\x00\x00", 5);   // 8-bit RGB
  const uLong crc = crc32 (0L, reinterpret_cast<const Bytef*> (chunk.data ()),
                           static_cast<uInt> (chunk.size ()));
  std::string png ("\x89PNG\r\n\x1a\n", 8);
  png += std::string ("\x00\x00\x00\x0d", 4) + chunk;
  for (int shift = 24; shift >= 0; shift -= 8)
    png += static_cast<char> ((crc >> shift) & 0xFF);
  return png;
}

/** \a jpeg with the size in its SOF0 / SOF1 / SOF2 segment replaced. */
std::string
withJpegSize (std::string jpeg, std::uint16_t width, std::uint16_t height)
{
  for (std::size_t i = 2; i + 9 < jpeg.size (); ++i)
    if (static_cast<unsigned char> (jpeg[i]) == 0xFF &&
        static_cast<unsigned char> (jpeg[i + 1]) >= 0xC0 &&
        static_cast<unsigned char> (jpeg[i + 1]) <= 0xC2)
    {
      jpeg[i + 5] = static_cast<char> (height >> 8);
      jpeg[i + 6] = static_cast<char> (height & 0xFF);
      jpeg[i + 7] = static_cast<char> (width >> 8);
      jpeg[i + 8] = static_cast<char> (width & 0xFF);
      return jpeg;
    }
  ADD_FAILURE () << "no SOF marker in the JPEG";
  return jpeg;
}

/** \a bytes with a run of 16 bytes in the middle inverted. */
std::string
flippedInTheMiddle (std::string bytes)
{
  for (std::size_t i = bytes.size () / 2; i < bytes.size () / 2 + 16; ++i)
    bytes[i] = static_cast<char> (~bytes[i]);
  return bytes;
}

/** \a read must throw InputError with a one-line message starting with "<path>: " and holding
  * \a fragment, print nothing, and leave the file as it was. */
void
expectInputError (const std::function<void ()>& read, const std::string& path,
                  const std::string& fragment)
{
  const std::string before = readBytes (path);
  testing::internal::CaptureStdout ();
  testing::internal::CaptureStderr ();
  std::string message;
  bool input_error = false;
  try
  {
    read ();
    message = "(no exception)";
  }
  catch (const InputError& e)
  {
    input_error = true;
    message = e.what ();
  }
  catch (const std::exception& e)
  {
    message = std::string ("(other exception) ") + e.what ();
  }
  const std::string out = testing::internal::GetCapturedStdout ();
  const std::string err = testing::internal::GetCapturedStderr ();
  EXPECT_TRUE (input_error) << path << ": " << message;
  EXPECT_EQ (message.rfind (path + ": ", 0), 0u) << message;
  EXPECT_EQ (message.find ('\n'), std::string::npos) << message;
  EXPECT_NE (message.find (fragment), std::string::npos) << "expected '" << fragment << "' in: "
                                                         << message;
  EXPECT_EQ (out, "") << message;
  EXPECT_EQ (err, "") << message;
  EXPECT_EQ (readBytes (path), before) << path << " was changed";
}

void
expectSameRgb (const RgbImage& actual, const RgbImage& expected)
{
  ASSERT_EQ (actual.width, expected.width);
  ASSERT_EQ (actual.height, expected.height);
  ASSERT_EQ (actual.size (), expected.size ());
  for (std::size_t i = 0; i < actual.size (); ++i)
  {
    ASSERT_EQ (actual[i].r, expected[i].r) << "pixel " << i;
    ASSERT_EQ (actual[i].g, expected[i].g) << "pixel " << i;
    ASSERT_EQ (actual[i].b, expected[i].b) << "pixel " << i;
    ASSERT_EQ (actual[i].a, 255) << "pixel " << i;
  }
}

} // namespace

TEST (ImageIo, RgbPngRoundTripIsExact)
{
  test::TempDir dir;
  const std::pair<std::uint32_t, std::uint32_t> sizes[] = {{1, 1}, {7, 3}, {3, 7}, {64, 48},
                                                           {1, 13}, {257, 2}};
  unsigned seed = 1;
  for (const auto& size : sizes)
  {
    SCOPED_TRACE (std::to_string (size.first) + " x " + std::to_string (size.second));
    RgbImage image = randomImage (size.first, size.second, seed++);
    image[0].a = 17;    // alpha is dropped on writing
    const std::string path = dir.path ("image.png");
    writePng (path, image);
    image[0].a = 255;
    const RgbImage back = readImage (path);
    EXPECT_TRUE (back.isOrganized () || back.height == 1);
    EXPECT_TRUE (back.is_dense);
    expectSameRgb (back, image);
    expectSameRgb (readImageFromMemory (encodePng (image), ".PNG", "memory"), image);
  }
}

TEST (ImageIo, RowZeroIsTheTopRow)
{
  // libpng's writer: the first row written is the top row of the image.
  PngSpec spec;
  spec.width = 2;
  spec.height = 3;
  spec.data = {255, 0, 0, 0, 255, 0,      // top row: red, green
               0, 0, 255, 9, 9, 9,        //
               1, 2, 3, 4, 5, 6};         // bottom row
  const RgbImage image = readImageFromMemory (libpngEncode (spec), ".png", "libpng.png");
  ASSERT_EQ (image.width, 2u);
  ASSERT_EQ (image.height, 3u);
  EXPECT_EQ (image.at (0, 0).r, 255);     // top-left red
  EXPECT_EQ (image.at (0, 0).g, 0);
  EXPECT_EQ (image.at (1, 0).g, 255);     // top-right green
  EXPECT_EQ (image[1].g, 255);            // at (u, v) = [v * width + u]
  EXPECT_EQ (image.at (0, 2).r, 1);       // bottom-left
  EXPECT_EQ (image.at (1, 2).b, 6);

  // VTK's reader, independent of ours, sees our top row as its last row (VTK's y = 0 is the
  // bottom of the image).
  const RgbImage written = randomImage (7, 3, 3);
  const std::string png = encodePng (written);
  vtkNew<vtkPNGReader> reader;
  reader->SetMemoryBuffer (png.data ());
  reader->SetMemoryBufferLength (static_cast<vtkIdType> (png.size ()));
  reader->Update ();
  vtkImageData* data = reader->GetOutput ();
  int dims[3];
  data->GetDimensions (dims);
  ASSERT_EQ (dims[0], 7);
  ASSERT_EQ (dims[1], 3);
  ASSERT_EQ (data->GetNumberOfScalarComponents (), 3);
  for (int v = 0; v < 3; ++v)
    for (int u = 0; u < 7; ++u)
    {
      const auto* p = static_cast<const unsigned char*> (data->GetScalarPointer (u, 2 - v, 0));
      const pcl::RGB& q = written.at (u, v);
      EXPECT_EQ (p[0], q.r);
      EXPECT_EQ (p[1], q.g);
      EXPECT_EQ (p[2], q.b);
    }
}

TEST (ImageIo, Grey16RoundTripIsExact)
{
  test::TempDir dir;
  Grey16Image image;
  image.width = 7;
  image.height = 3;
  std::mt19937 random (5);
  std::uniform_int_distribution<int> value (0, 65535);
  for (std::uint32_t i = 0; i < 21; ++i)
    image.pixels.push_back (static_cast<std::uint16_t> (value (random)));
  image.pixels[0] = 65535;
  image.pixels[1] = 0;
  image.pixels[2] = 256;
  image.pixels[3] = 255;
  image.pixels[20] = 65534;
  const std::string path = dir.path ("labels.png");
  writeGrey16Png (path, image);
  const Grey16Image back = readGrey16Png (path);
  EXPECT_EQ (back.width, 7u);
  EXPECT_EQ (back.height, 3u);
  EXPECT_EQ (back.pixels, image.pixels);

  // The bytes are PNG's: libpng's writer with big-endian samples gives the same values.
  PngSpec spec;
  spec.width = 7;
  spec.height = 3;
  spec.bit_depth = 16;
  spec.colour_type = PNG_COLOR_TYPE_GRAY;
  for (const std::uint16_t p : image.pixels)
  {
    spec.data.push_back (static_cast<unsigned char> (p >> 8));
    spec.data.push_back (static_cast<unsigned char> (p & 0xFF));
  }
  for (const int interlace : {PNG_INTERLACE_NONE, PNG_INTERLACE_ADAM7})
  {
    spec.interlace = interlace;
    writeBytes (dir.path ("libpng16.png"), libpngEncode (spec));
    EXPECT_EQ (readGrey16Png (dir.path ("libpng16.png")).pixels, image.pixels);
    // As an RGB image: scaled to 8 bits.
    const RgbImage rgb = readImage (dir.path ("libpng16.png"));
    ASSERT_EQ (rgb.size (), 21u);
    EXPECT_EQ (rgb[0].r, 255);
    EXPECT_EQ (rgb[1].g, 0);
    EXPECT_EQ (rgb[2].b, 1);        // 256 / 257 rounds to 1
    EXPECT_EQ (rgb[3].r, 1);        // 255 / 257 rounds to 1
  }
}

TEST (ImageIo, ReadsEveryPngLayout)
{
  test::TempDir dir;
  const std::string path = dir.path ("layout.png");
  auto read = [&] (const PngSpec& spec) {
    const std::string bytes = libpngEncode (spec);
    EXPECT_FALSE (bytes.empty ());
    writeBytes (path, bytes);
    return readImage (path);
  };
  PngSpec spec;
  spec.width = 3;
  spec.height = 2;

  // 8-bit grey
  spec.colour_type = PNG_COLOR_TYPE_GRAY;
  spec.data = {0, 100, 255, 7, 8, 9};
  RgbImage image = read (spec);
  ASSERT_EQ (image.size (), 6u);
  EXPECT_EQ (image.at (1, 0).r, 100);
  EXPECT_EQ (image.at (1, 0).g, 100);
  EXPECT_EQ (image.at (1, 0).b, 100);
  EXPECT_EQ (image.at (1, 0).a, 255);
  EXPECT_EQ (image.at (2, 1).g, 9);

  // 1-bit grey (packed, 3 pixels in the top bits of each row's byte)
  spec.bit_depth = 1;
  spec.data = {0xA0, 0x40};    // 101 / 010
  image = read (spec);
  EXPECT_EQ (image.at (0, 0).r, 255);
  EXPECT_EQ (image.at (1, 0).r, 0);
  EXPECT_EQ (image.at (2, 0).r, 255);
  EXPECT_EQ (image.at (1, 1).b, 255);
  spec.bit_depth = 8;

  // grey + alpha
  spec.colour_type = PNG_COLOR_TYPE_GRAY_ALPHA;
  spec.data = {10, 255, 20, 128, 30, 0, 40, 1, 50, 2, 60, 3};
  image = read (spec);
  EXPECT_EQ (image.at (1, 0).r, 20);
  EXPECT_EQ (image.at (1, 0).b, 20);
  EXPECT_EQ (image.at (1, 0).a, 128);
  EXPECT_EQ (image.at (2, 0).a, 0);
  EXPECT_EQ (image.at (2, 1).g, 60);

  // RGBA
  spec.colour_type = PNG_COLOR_TYPE_RGB_ALPHA;
  spec.data.clear ();
  for (int i = 0; i < 24; ++i)
    spec.data.push_back (static_cast<unsigned char> (10 * i));
  image = read (spec);
  EXPECT_EQ (image.at (0, 0).r, 0);
  EXPECT_EQ (image.at (0, 0).g, 10);
  EXPECT_EQ (image.at (0, 0).b, 20);
  EXPECT_EQ (image.at (0, 0).a, 30);
  EXPECT_EQ (image.at (2, 1).a, 230);

  // 16-bit RGB: scaled to 8 bits
  spec.colour_type = PNG_COLOR_TYPE_RGB;
  spec.bit_depth = 16;
  spec.data.clear ();
  const std::uint16_t samples[] = {65535, 0, 257 * 100, 128, 65535, 30000};
  for (int i = 0; i < 3; ++i)
    for (const std::uint16_t s : samples)
    {
      spec.data.push_back (static_cast<unsigned char> (s >> 8));
      spec.data.push_back (static_cast<unsigned char> (s & 0xFF));
    }
  image = read (spec);
  EXPECT_EQ (image.at (0, 0).r, 255);
  EXPECT_EQ (image.at (0, 0).g, 0);
  EXPECT_EQ (image.at (0, 0).b, 100);
  EXPECT_EQ (image.at (1, 0).r, 0);       // 128 / 257 rounds to 0
  EXPECT_EQ (image.at (1, 0).g, 255);
  EXPECT_EQ (image.at (1, 0).b, 117);     // 30000 / 257 = 116.7
  EXPECT_EQ (image.at (1, 0).a, 255);

  // palette, with transparency for entry 1
  spec.colour_type = PNG_COLOR_TYPE_PALETTE;
  spec.bit_depth = 8;
  spec.palette = {{255, 0, 0}, {0, 255, 0}, {1, 2, 3}};
  spec.transparency = {255, 64};
  spec.data = {0, 1, 2, 2, 1, 0};
  image = read (spec);
  EXPECT_EQ (image.at (0, 0).r, 255);
  EXPECT_EQ (image.at (0, 0).a, 255);
  EXPECT_EQ (image.at (1, 0).g, 255);
  EXPECT_EQ (image.at (1, 0).a, 64);
  EXPECT_EQ (image.at (2, 0).b, 3);
  EXPECT_EQ (image.at (2, 0).a, 255);    // beyond tRNS: opaque
  EXPECT_EQ (image.at (0, 1).g, 2);
  spec.palette.clear ();
  spec.transparency.clear ();

  // interlaced RGB, odd size
  const RgbImage expected = randomImage (13, 11, 9);
  spec.width = 13;
  spec.height = 11;
  spec.colour_type = PNG_COLOR_TYPE_RGB;
  spec.interlace = PNG_INTERLACE_ADAM7;
  spec.data.clear ();
  for (const auto& p : expected.points)
    spec.data.insert (spec.data.end (), {p.r, p.g, p.b});
  expectSameRgb (read (spec), expected);
}

TEST (ImageIo, ReadsJpeg)
{
  test::TempDir dir;
  for (const std::string name : {"photo.jpg", "photo.JPEG"})
  {
    SCOPED_TRACE (name);
    const std::string path = dir.path (name);
    writeBytes (path, vtkJpeg ());
    const RgbImage image = readImage (path);
    ASSERT_EQ (image.width, 64u);
    ASSERT_EQ (image.height, 32u);
    EXPECT_TRUE (image.is_dense);
    auto near = [] (const pcl::RGB& p, int r, int g, int b) {
      return std::abs (p.r - r) <= 12 && std::abs (p.g - g) <= 12 && std::abs (p.b - b) <= 12 &&
             p.a == 255;
    };
    EXPECT_TRUE (near (image.at (8, 4), 255, 0, 0));        // top-left red
    EXPECT_TRUE (near (image.at (56, 4), 0, 255, 0));       // top-right green
    EXPECT_TRUE (near (image.at (8, 28), 0, 0, 255));       // bottom-left blue
    EXPECT_TRUE (near (image.at (56, 28), 255, 255, 255));  // bottom-right white
  }
  const std::string grey = dir.path ("grey.jpg");
  writeBytes (grey, vtkJpeg (true));
  const RgbImage image = readImage (grey);
  ASSERT_EQ (image.size (), 64u * 32u);
  for (std::uint32_t u : {0u, 20u, 63u})
  {
    EXPECT_NEAR (image.at (u, 5).r, 4 * static_cast<int> (u), 6);
    EXPECT_EQ (image.at (u, 5).r, image.at (u, 5).g);
    EXPECT_EQ (image.at (u, 5).r, image.at (u, 5).b);
  }
}

TEST (ImageIo, BadFilesGiveOneLineInputErrors)
{
  test::TempDir dir;
  auto file = [&] (const std::string& name, const std::string& bytes) {
    const std::string path = dir.path (name);
    writeBytes (path, bytes);
    return path;
  };
  auto image = [] (const std::string& path) { return [path] () { readImage (path); }; };
  const std::string png = noisyPng (64, 64);
  const std::string jpeg = vtkJpeg ();

  expectInputError (image (dir.path ("missing.png")), dir.path ("missing.png"), "no such file");
  fs::create_directories (dir.path ("folder.png"));
  expectInputError (image (dir.path ("folder.png")), dir.path ("folder.png"), "is a directory");
  std::string path = file ("empty.png", "");
  expectInputError (image (path), path, "empty");
  path = file ("text.png", "hello, world\n");
  expectInputError (image (path), path, "not a PNG file");
  path = file ("short.png", png.substr (0, 5));
  expectInputError (image (path), path, "truncated");
  path = file ("jpeg_data.png", jpeg);
  expectInputError (image (path), path, "holds JPEG data");
  path = file ("png_data.jpg", png);
  expectInputError (image (path), path, "holds PNG data");
  path = file ("text.jpeg", "not a jpeg");
  expectInputError (image (path), path, "not a JPEG file");
  path = file ("image.bmp", png);
  expectInputError (image (path), path, "unknown image extension '.bmp'");
  path = file ("image", png);
  expectInputError (image (path), path, "no file extension");

  // Truncated: in the middle, and just before the end (the pixels complete, IEND missing).
  path = file ("half.png", png.substr (0, png.size () / 2));
  expectInputError (image (path), path, "truncated PNG file");
  path = file ("no_iend.png", png.substr (0, png.size () - 6));
  expectInputError (image (path), path, "truncated PNG file");
  path = file ("header_only.png", png.substr (0, 33));
  expectInputError (image (path), path, "truncated PNG file");
  path = file ("half.jpg", jpeg.substr (0, jpeg.size () / 2));
  expectInputError (image (path), path, "truncated JPEG file");
  path = file ("no_eoi.jpg", jpeg.substr (0, jpeg.size () - 2));
  expectInputError (image (path), path, "truncated JPEG file");
  path = file ("header_only.jpg", jpeg.substr (0, 200));
  expectInputError (image (path), path, "JPEG file");

  // Corrupt: bytes flipped in the middle.
  path = file ("flipped.png", flippedInTheMiddle (png));
  expectInputError (image (path), path, "corrupt PNG file");
  path = file ("flipped.jpg", flippedInTheMiddle (jpeg));
  expectInputError (image (path), path, "JPEG file");

  // Zero and huge sizes.
  path = file ("zero_width.png", headerOnlyPng (0, 10));
  expectInputError (image (path), path, "zero width or height");
  path = file ("zero_height.png", headerOnlyPng (10, 0));
  expectInputError (image (path), path, "zero width or height");
  path = file ("huge.png", headerOnlyPng (65536, 65536));
  expectInputError (image (path), path, "image too large (65536 x 65536 = 4294967296 pixels");
  path = file ("huge_row.png", headerOnlyPng (0x7FFFFFFF, 1));
  expectInputError (image (path), path, "image too large");
  path = file ("zero_height.jpg", withJpegSize (jpeg, 64, 0));
  expectInputError (image (path), path, "zero width or height");
  path = file ("huge.jpg", withJpegSize (jpeg, 60000, 60000));
  expectInputError (image (path), path, "image too large (60000 x 60000");

  // No read permission (root reads anything: then there is nothing to check).
  path = file ("locked.png", png);
  ::chmod (path.c_str (), 0);
  if (!std::ifstream (path))
    expectInputError (image (path), path, "cannot open");
  ::chmod (path.c_str (), 0644);
}

TEST (ImageIo, Grey16ReaderRefusesOtherPngs)
{
  test::TempDir dir;
  const std::string rgb = dir.path ("rgb.png");
  writeBytes (rgb, noisyPng (5, 4));
  expectInputError ([&] () { readGrey16Png (rgb); }, rgb, "not a 16-bit grey PNG (it is 8-bit RGB)");
  PngSpec spec;
  spec.width = 2;
  spec.height = 1;
  spec.colour_type = PNG_COLOR_TYPE_GRAY;
  spec.data = {1, 2};
  const std::string grey8 = dir.path ("grey8.png");
  writeBytes (grey8, libpngEncode (spec));
  expectInputError ([&] () { readGrey16Png (grey8); }, grey8, "(it is 8-bit grey)");
  const std::string jpg = dir.path ("labels.jpg");
  writeBytes (jpg, vtkJpeg ());
  expectInputError ([&] () { readGrey16Png (jpg); }, jpg, "expected a .png file");
  const std::string missing = dir.path ("missing.png");
  expectInputError ([&] () { readGrey16Png (missing); }, missing, "no such file");

  Grey16Image labels;
  labels.width = 40;
  labels.height = 30;
  labels.pixels.assign (1200, 0);
  for (std::size_t i = 0; i < labels.pixels.size (); ++i)
    labels.pixels[i] = static_cast<std::uint16_t> ((i * 2654435761u) >> 7);
  const std::string bytes = encodeGrey16Png (labels);
  const std::string half = dir.path ("half.png");
  writeBytes (half, bytes.substr (0, bytes.size () / 2));
  expectInputError ([&] () { readGrey16Png (half); }, half, "truncated PNG file");
  const std::string flipped = dir.path ("flipped.png");
  writeBytes (flipped, flippedInTheMiddle (bytes));
  expectInputError ([&] () { readGrey16Png (flipped); }, flipped, "corrupt PNG file");
  const std::string huge = dir.path ("huge.png");
  writeBytes (huge, headerOnlyPng (1u << 20, 1u << 20));
  expectInputError ([&] () { readGrey16Png (huge); }, huge, "image too large");
}

/** Every prefix length and many single-byte changes: a clean result or an InputError, never a
  * crash, a hang or a message on the console. */
TEST (ImageIo, DamagedFilesNeverCrash)
{
  const std::string png = noisyPng (24, 16);
  const std::string jpeg = vtkJpeg (false, 80);
  testing::internal::CaptureStdout ();
  testing::internal::CaptureStderr ();
  int decoded = 0, refused = 0, other = 0;
  for (const auto& original : {std::make_pair (png, std::string (".png")),
                               std::make_pair (jpeg, std::string (".jpg"))})
  {
    const std::string& bytes = original.first;
    auto attempt = [&] (const std::string& damaged) {
      try
      {
        const RgbImage image = readImageFromMemory (damaged, original.second, "damaged");
        ++decoded;
        if (image.size () != static_cast<std::size_t> (image.width) * image.height)
          ++other;
      }
      catch (const InputError& e)
      {
        ++refused;
        if (std::string (e.what ()).rfind ("damaged: ", 0) != 0)
          ++other;
      }
      catch (...)
      {
        ++other;
      }
    };
    for (std::size_t length = 0; length < bytes.size (); length += 7)
      attempt (bytes.substr (0, length));
    std::mt19937 random (11);
    for (int trial = 0; trial < 400; ++trial)
    {
      std::string damaged = bytes;
      const std::size_t at = std::uniform_int_distribution<std::size_t> (0, bytes.size () - 1) (random);
      damaged[at] = static_cast<char> (std::uniform_int_distribution<int> (0, 255) (random));
      attempt (damaged);
    }
  }
  const std::string out = testing::internal::GetCapturedStdout ();
  const std::string err = testing::internal::GetCapturedStderr ();
  EXPECT_EQ (other, 0);
  EXPECT_GT (refused, 0);
  EXPECT_GT (decoded, 0);   // JPEG has no checksum: some changes decode to a changed image
  EXPECT_EQ (out, "");
  EXPECT_EQ (err, "");
}

TEST (ImageIo, WritersRefuseBadImages)
{
  test::TempDir dir;
  EXPECT_THROW (encodePng (RgbImage ()), ParameterError);
  RgbImage mismatch (4, 3);
  mismatch.width = 5;
  EXPECT_THROW (encodePng (mismatch), ParameterError);
  EXPECT_THROW (writePng (dir.path ("bad.png"), mismatch), ParameterError);
  EXPECT_FALSE (fs::exists (dir.path ("bad.png")));
  try
  {
    encodePng (mismatch);
  }
  catch (const ParameterError& e)
  {
    EXPECT_NE (std::string (e.what ()).find ("5 * 3 = 15 but the image has 12 pixels"),
               std::string::npos)
      << e.what ();
  }

  Grey16Image grey;
  EXPECT_THROW (encodeGrey16Png (grey), ParameterError);
  grey.width = 2;
  grey.height = 2;
  grey.pixels = {1, 2, 3};
  EXPECT_THROW (encodeGrey16Png (grey), ParameterError);
  EXPECT_THROW (writeGrey16Png (dir.path ("bad16.png"), grey), ParameterError);
  EXPECT_FALSE (fs::exists (dir.path ("bad16.png")));

  // An unorganised cloud is a one-row image.
  RgbImage row = randomImage (5, 1, 4);
  expectSameRgb (readImageFromMemory (encodePng (row), ".png", "row"), row);

  // Output errors name the path; an existing file is replaced whole.
  const RgbImage image = randomImage (3, 2, 2);
  EXPECT_THROW (writePng (dir.path ("no/such/dir/out.png"), image), OutputError);
  const std::string path = dir.path ("out.png");
  writeBytes (path, "old contents");
  writePng (path, image);
  expectSameRgb (readImage (path), image);
  EXPECT_EQ (readBytes (path), encodePng (image));
}
