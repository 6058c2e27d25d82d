#include "../support/temp_dir.h"

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/generation/circuit_image.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iterator>
#include <set>
#include <string>
#include <utility>

using namespace pcl_symmetry;

namespace {

bool
samePixel (const pcl::RGB& a, const pcl::RGB& b)
{
  return a.r == b.r && a.g == b.g && a.b == b.b && a.a == b.a;
}

bool
isInk (const pcl::RGB& pixel)
{
  return pixel.r < 128 || pixel.g < 128 || pixel.b < 128;
}

bool
sameImage (const RgbImage& a, const RgbImage& b)
{
  if (a.width != b.width || a.height != b.height)
    return false;
  for (std::size_t i = 0; i < a.size (); ++i)
    if (!samePixel (a[i], b[i]))
      return false;
  return true;
}

const pcl::RGB&
pixelAt (const CircuitImage& scene, const std::array<std::uint32_t, 2>& uv)
{
  return scene.image.at (static_cast<int> (uv[0]), static_cast<int> (uv[1]));
}

bool
insideBox (const CircuitStamp& stamp, std::uint32_t u, std::uint32_t v)
{
  return u >= stamp.u0 && u < stamp.u0 + stamp.box_width && v >= stamp.v0 &&
         v < stamp.v0 + stamp.box_height;
}

/** The bitmap under the transform (turns, mirrored), as CircuitStamp defines it, or an empty
  * image when the transformed size differs from the bitmap's. */
RgbImage
transformed (const RgbImage& bitmap, int turns, bool mirrored)
{
  CircuitStamp stamp;
  stamp.quarter_turns = turns;
  stamp.mirrored = mirrored;
  stamp.box_width = turns % 2 == 0 ? bitmap.width : bitmap.height;
  stamp.box_height = turns % 2 == 0 ? bitmap.height : bitmap.width;
  if (stamp.box_width != bitmap.width)
    return RgbImage ();
  RgbImage result (stamp.box_width, stamp.box_height);
  for (std::uint32_t y = 0; y < bitmap.height; ++y)
    for (std::uint32_t x = 0; x < bitmap.width; ++x) {
      const std::array<std::uint32_t, 2> uv = stamp.toImage (x, y);
      result.at (static_cast<int> (uv[0]), static_cast<int> (uv[1])) =
          bitmap.at (static_cast<int> (x), static_cast<int> (y));
    }
  return result;
}

/** Number of the 7 non-identity transforms that leave \a bitmap unchanged. */
int
symmetries (const RgbImage& bitmap)
{
  int count = 0;
  for (int mirrored = 0; mirrored < 2; ++mirrored)
    for (int turns = 0; turns < 4; ++turns)
      if ((turns != 0 || mirrored != 0) &&
          sameImage (transformed (bitmap, turns, mirrored != 0), bitmap))
        ++count;
  return count;
}

/** Expect \a parameters to be refused with a message naming \a name. */
void
expectRefused (const CircuitImageParameters& parameters, const std::string& name)
{
  try {
    generateCircuitImage (parameters);
    ADD_FAILURE () << "no ParameterError for " << name;
  }
  catch (const ParameterError& error) {
    EXPECT_NE (std::string (error.what ()).find ("CircuitImageParameters::" + name),
               std::string::npos)
        << error.what ();
  }
}

} // namespace

TEST (CircuitImage, SameSeedSameBytesOtherSeedOtherImage)
{
  CircuitImageParameters parameters;
  parameters.noise_sigma = 5.0;
  const CircuitImage a = generateCircuitImage (parameters);
  const CircuitImage b = generateCircuitImage (parameters);
  EXPECT_TRUE (sameImage (a.image, b.image));
  EXPECT_EQ (a.stamp_of_pixel, b.stamp_of_pixel);
  ASSERT_EQ (a.stamps.size (), b.stamps.size ());
  for (std::size_t s = 0; s < a.stamps.size (); ++s) {
    EXPECT_EQ (a.stamps[s].u0, b.stamps[s].u0);
    EXPECT_EQ (a.stamps[s].v0, b.stamps[s].v0);
    EXPECT_EQ (a.stamps[s].quarter_turns, b.stamps[s].quarter_turns);
    EXPECT_EQ (a.stamps[s].mirrored, b.stamps[s].mirrored);
  }
  parameters.seed = 2;
  const CircuitImage c = generateCircuitImage (parameters);
  EXPECT_FALSE (sameImage (a.image, c.image));
  EXPECT_NE (a.stamp_of_pixel, c.stamp_of_pixel);
}

TEST (CircuitImage, DefaultScene)
{
  const CircuitImage scene = generateCircuitImage (CircuitImageParameters ());
  EXPECT_EQ (scene.image.width, 640u);
  EXPECT_EQ (scene.image.height, 480u);
  EXPECT_TRUE (scene.image.isOrganized ());
  ASSERT_EQ (scene.symbol_names.size (), 5u);
  ASSERT_EQ (scene.symbol_bitmaps.size (), 5u);
  EXPECT_EQ (scene.symbol_names[0], "resistor");
  ASSERT_EQ (scene.stamps.size (), 30u);
  ASSERT_EQ (scene.stamp_of_pixel.size (), scene.image.size ());
  for (int t = 0; t < 5; ++t) {
    std::set<std::pair<int, bool>> transforms;
    for (const CircuitStamp& stamp : scene.stamps)
      if (stamp.symbol == t)
        transforms.emplace (stamp.quarter_turns, stamp.mirrored);
    EXPECT_EQ (transforms.size (), 6u) << "symbol " << t; // 6 of the 8 transforms
  }
  for (std::size_t s = 0; s < scene.stamps.size (); ++s)
    EXPECT_EQ (scene.stamps[s].symbol, static_cast<int> (s / 6));
}

TEST (CircuitImage, EveryStampIsTheBitmapUnderItsTransform)
{
  const CircuitImage scene = generateCircuitImage (CircuitImageParameters ());
  std::vector<std::size_t> ink_of_stamp (scene.stamps.size (), 0);
  for (std::size_t s = 0; s < scene.stamps.size (); ++s) {
    const CircuitStamp& stamp = scene.stamps[s];
    const RgbImage& bitmap = scene.symbol_bitmaps[static_cast<std::size_t> (stamp.symbol)];
    ASSERT_EQ (stamp.symbolWidth (), bitmap.width);
    ASSERT_EQ (stamp.symbolHeight (), bitmap.height);
    for (std::uint32_t y = 0; y < bitmap.height; ++y)
      for (std::uint32_t x = 0; x < bitmap.width; ++x) {
        const std::array<std::uint32_t, 2> uv = stamp.toImage (x, y);
        ASSERT_TRUE (insideBox (stamp, uv[0], uv[1]));
        const pcl::RGB& expected = bitmap.at (static_cast<int> (x), static_cast<int> (y));
        ASSERT_TRUE (samePixel (pixelAt (scene, uv), expected))
            << "stamp " << s << " symbol pixel (" << x << ", " << y << ")";
        const std::uint32_t truth = scene.stamp_of_pixel[uv[1] * scene.image.width + uv[0]];
        EXPECT_EQ (truth, isInk (expected) ? s + 1 : 0u);
        ink_of_stamp[s] += isInk (expected) ? 1 : 0;
      }
  }
  // Two stamps of the same symbol agree pixel for pixel once their transforms are undone.
  for (std::size_t a = 0; a < scene.stamps.size (); ++a)
    for (std::size_t b = a + 1; b < scene.stamps.size (); ++b) {
      if (scene.stamps[a].symbol != scene.stamps[b].symbol)
        continue;
      for (std::uint32_t y = 0; y < scene.stamps[a].symbolHeight (); ++y)
        for (std::uint32_t x = 0; x < scene.stamps[a].symbolWidth (); ++x)
          ASSERT_TRUE (samePixel (pixelAt (scene, scene.stamps[a].toImage (x, y)),
                                  pixelAt (scene, scene.stamps[b].toImage (x, y))))
              << "stamps " << a << " and " << b << " at symbol pixel (" << x << ", " << y << ")";
    }
  // The truth labels exactly the stamps' ink.
  std::vector<std::size_t> labelled (scene.stamps.size (), 0);
  for (const std::uint32_t s : scene.stamp_of_pixel)
    if (s != 0)
      ++labelled[s - 1];
  EXPECT_EQ (labelled, ink_of_stamp);
}

TEST (CircuitImage, QuarterTurnIsCounterClockwiseInTheImage)
{
  CircuitStamp stamp;
  stamp.quarter_turns = 1;
  stamp.box_width = 3;  // a 4 x 3 symbol turned once
  stamp.box_height = 4;
  stamp.u0 = 10;
  stamp.v0 = 20;
  // The right end of the symbol's top row goes to the top-left: "right" becomes "up".
  EXPECT_EQ (stamp.toImage (3, 0), (std::array<std::uint32_t, 2>{10, 20}));
  EXPECT_EQ (stamp.toImage (0, 0), (std::array<std::uint32_t, 2>{10, 23}));
  EXPECT_EQ (stamp.toImage (0, 2), (std::array<std::uint32_t, 2>{12, 23}));
  stamp.mirrored = true;
  EXPECT_EQ (stamp.toImage (0, 0), (std::array<std::uint32_t, 2>{10, 20}));
}

TEST (CircuitImage, StampsDoNotOverlapAndKeepTheirMargin)
{
  CircuitImageParameters parameters;
  parameters.seed = 3;
  const CircuitImage scene = generateCircuitImage (parameters);
  const std::int64_t gap = 2 * parameters.margin + 1; // two margins and a channel
  for (std::size_t a = 0; a < scene.stamps.size (); ++a)
    for (std::size_t b = a + 1; b < scene.stamps.size (); ++b) {
      const CircuitStamp& p = scene.stamps[a];
      const CircuitStamp& q = scene.stamps[b];
      const bool apart_u = std::int64_t (p.u0) + p.box_width + gap <= q.u0 ||
                           std::int64_t (q.u0) + q.box_width + gap <= p.u0;
      const bool apart_v = std::int64_t (p.v0) + p.box_height + gap <= q.v0 ||
                           std::int64_t (q.v0) + q.box_height + gap <= p.v0;
      EXPECT_TRUE (apart_u || apart_v) << "stamps " << a << " and " << b;
    }
}

TEST (CircuitImage, WiresTouchSymbolsOnlyAtTerminals)
{
  for (const std::uint32_t seed : {1u, 2u, 3u}) {
    CircuitImageParameters parameters;
    parameters.seed = seed;
    parameters.symbol_types = 8;
    parameters.stamps_per_type = 4;
    const CircuitImage scene = generateCircuitImage (parameters);
    const int width = static_cast<int> (scene.image.width);
    const int height = static_cast<int> (scene.image.height);
    std::set<std::pair<int, int>> terminals;
    for (const CircuitStamp& stamp : scene.stamps)
      for (const auto& t : stamp.terminals) {
        terminals.emplace (int (t[0]), int (t[1]));
        EXPECT_NE (scene.stamp_of_pixel[t[1] * scene.image.width + t[0]], 0u);
      }
    std::size_t wire_pixels = 0;
    for (int v = 0; v < height; ++v)
      for (int u = 0; u < width; ++u) {
        const std::size_t i = static_cast<std::size_t> (v * width + u);
        if (scene.stamp_of_pixel[i] != 0 || !isInk (scene.image[i]))
          continue;
        ++wire_pixels;
        for (const CircuitStamp& stamp : scene.stamps)
          ASSERT_FALSE (insideBox (stamp, std::uint32_t (u), std::uint32_t (v)))
              << "seed " << seed << ": wire pixel (" << u << ", " << v << ") in a box";
        for (int dv = -1; dv <= 1; ++dv)
          for (int du = -1; du <= 1; ++du) {
            const int nu = u + du, nv = v + dv;
            if (nu < 0 || nv < 0 || nu >= width || nv >= height)
              continue;
            if (scene.stamp_of_pixel[static_cast<std::size_t> (nv * width + nu)] != 0) {
              EXPECT_TRUE (terminals.count ({nu, nv}) == 1 && (du == 0 || dv == 0))
                  << "seed " << seed << ": wire pixel (" << u << ", " << v
                  << ") touches symbol ink at (" << nu << ", " << nv << ")";
            }
          }
      }
    EXPECT_GT (wire_pixels, 1000u) << "seed " << seed;
    // Every terminal has its stub.
    for (const auto& t : terminals) {
      int stubs = 0;
      for (const auto& d : {std::make_pair (1, 0), std::make_pair (-1, 0), std::make_pair (0, 1),
                            std::make_pair (0, -1)}) {
        const int nu = t.first + d.first, nv = t.second + d.second;
        const std::size_t i = static_cast<std::size_t> (nv * width + nu);
        stubs += scene.stamp_of_pixel[i] == 0 && isInk (scene.image[i]) ? 1 : 0;
      }
      EXPECT_EQ (stubs, 1) << "terminal (" << t.first << ", " << t.second << ")";
    }
  }
}

TEST (CircuitImage, WithoutWiresAllInkIsStampInk)
{
  CircuitImageParameters parameters;
  parameters.wires = false;
  const CircuitImage scene = generateCircuitImage (parameters);
  for (std::size_t i = 0; i < scene.image.size (); ++i)
    ASSERT_EQ (isInk (scene.image[i]), scene.stamp_of_pixel[i] != 0) << "pixel " << i;
}

TEST (CircuitImage, SymbolSymmetriesAreAsDocumented)
{
  CircuitImageParameters parameters;
  parameters.symbol_types = static_cast<int> (circuitSymbolNames ().size ());
  parameters.stamps_per_type = 1;
  const CircuitImage scene = generateCircuitImage (parameters);
  ASSERT_EQ (scene.symbol_names, circuitSymbolNames ());
  int asymmetric = 0;
  for (std::size_t t = 0; t < scene.symbol_names.size (); ++t) {
    const std::string& name = scene.symbol_names[t];
    const int count = symmetries (scene.symbol_bitmaps[t]);
    const bool left_right = name == "capacitor" || name == "ground";
    EXPECT_EQ (count, left_right ? 1 : 0) << name;
    if (left_right) {
      EXPECT_TRUE (sameImage (transformed (scene.symbol_bitmaps[t], 0, true),
                              scene.symbol_bitmaps[t]))
          << name;
    }
    if (t < 5)
      asymmetric += count == 0 ? 1 : 0;
    // Only the lead ends (the terminals) touch the bitmap border.
    const RgbImage& bitmap = scene.symbol_bitmaps[t];
    std::size_t border_ink = 0;
    for (std::uint32_t y = 0; y < bitmap.height; ++y)
      for (std::uint32_t x = 0; x < bitmap.width; ++x)
        if ((x == 0 || y == 0 || x + 1 == bitmap.width || y + 1 == bitmap.height) &&
            isInk (bitmap.at (int (x), int (y))))
          ++border_ink;
    EXPECT_EQ (border_ink, scene.stamps[t].terminals.size ()) << name;
  }
  // The default 5 types: most have no symmetry at all, so transforms are visible.
  EXPECT_GE (asymmetric, 3);
}

TEST (CircuitImage, TransformSwitches)
{
  CircuitImageParameters parameters;
  parameters.rotations = false;
  parameters.mirrors = false;
  for (const CircuitStamp& stamp : generateCircuitImage (parameters).stamps) {
    EXPECT_EQ (stamp.quarter_turns, 0);
    EXPECT_FALSE (stamp.mirrored);
  }
  parameters.mirrors = true;
  std::size_t mirrored = 0;
  for (const CircuitStamp& stamp : generateCircuitImage (parameters).stamps) {
    EXPECT_EQ (stamp.quarter_turns, 0);
    mirrored += stamp.mirrored ? 1 : 0;
  }
  EXPECT_EQ (mirrored, 15u); // 6 stamps a type cycle through the 2 transforms
}

TEST (CircuitImage, NoiseAndColours)
{
  CircuitImageParameters parameters;
  const CircuitImage clean = generateCircuitImage (parameters);
  parameters.noise_sigma = 10.0;
  const CircuitImage noisy = generateCircuitImage (parameters);
  EXPECT_EQ (clean.stamp_of_pixel, noisy.stamp_of_pixel);
  double sum = 0.0, squares = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < clean.image.size (); ++i)
    if (clean.image[i].r == 255 && clean.image[i].g == 255 && clean.image[i].b == 255) {
      const double d = 255.0 - noisy.image[i].g;
      sum += d;
      squares += d * d;
      ++n;
    }
  // white clamps the upper half: d = max (0, -X), E d = sigma / sqrt (2 pi), E d^2 = sigma^2 / 2
  EXPECT_NEAR (sum / n, 10.0 / std::sqrt (2.0 * 3.14159265358979), 0.2);
  EXPECT_NEAR (squares / n, 50.0, 2.0);

  parameters.noise_sigma = 0.0;
  parameters.coloured_symbols = true;
  const CircuitImage coloured = generateCircuitImage (parameters);
  EXPECT_EQ (clean.stamp_of_pixel, coloured.stamp_of_pixel);
  std::set<std::uint32_t> colours;
  for (std::size_t i = 0; i < coloured.image.size (); ++i)
    if (coloured.stamp_of_pixel[i] != 0) {
      const pcl::RGB& c = coloured.image[i];
      EXPECT_TRUE (c.r < 128 && c.g < 128 && c.b < 128);
      colours.insert (c.rgba);
    }
  EXPECT_EQ (colours.size (), 5u);
}

TEST (CircuitImage, ImpossibleParametersAreRefused)
{
  auto with = [] (const std::function<void (CircuitImageParameters&)>& change) {
    CircuitImageParameters parameters;
    change (parameters);
    return parameters;
  };
  expectRefused (with ([] (CircuitImageParameters& p) { p.width = 0; }), "width");
  expectRefused (with ([] (CircuitImageParameters& p) { p.height = 0; }), "height");
  expectRefused (with ([] (CircuitImageParameters& p) { p.width = 40; }), "width");
  expectRefused (with ([] (CircuitImageParameters& p) { p.height = 100000; }), "height");
  expectRefused (with ([] (CircuitImageParameters& p) { p.symbol_types = 0; }), "symbol_types");
  expectRefused (with ([] (CircuitImageParameters& p) { p.symbol_types = 9; }), "symbol_types");
  expectRefused (with ([] (CircuitImageParameters& p) { p.stamps_per_type = -1; }),
                 "stamps_per_type");
  expectRefused (with ([] (CircuitImageParameters& p) { p.stamps_per_type = 13; }),
                 "stamps_per_type"); // 65 stamps, 9 x 7 = 63 cells
  expectRefused (with ([] (CircuitImageParameters& p) { p.cell_size = 40; }), "cell_size");
  expectRefused (with ([] (CircuitImageParameters& p) { p.margin = 0; }), "margin");
  expectRefused (with ([] (CircuitImageParameters& p) { p.noise_sigma = -1.0; }), "noise_sigma");
  expectRefused (with ([] (CircuitImageParameters& p) { p.noise_sigma = std::nan (""); }),
                 "noise_sigma");
  // The limits themselves are fine.
  EXPECT_NO_THROW (generateCircuitImage (with ([] (CircuitImageParameters& p) {
    p.symbol_types = 7;
    p.stamps_per_type = 9; // 63 stamps in 63 cells
  })));
  EXPECT_NO_THROW (generateCircuitImage (with ([] (CircuitImageParameters& p) {
    p.stamps_per_type = 0;
    p.width = p.height = 66;
  })));
}

/** Writes the default image as a binary PPM; set PCL_SYMMETRY_CIRCUIT_PPM=<path> to keep a
  * copy to look at. */
TEST (CircuitImage, WritesPpm)
{
  const test::TempDir directory;
  std::vector<std::string> paths = {directory.path ("circuit.ppm")};
  if (const char* keep = std::getenv ("PCL_SYMMETRY_CIRCUIT_PPM"))
    paths.emplace_back (keep);
  CircuitImageParameters parameters;
  if (const char* seed = std::getenv ("PCL_SYMMETRY_CIRCUIT_SEED"))
    parameters.seed = static_cast<std::uint32_t> (std::strtoul (seed, nullptr, 10));
  const CircuitImage scene = generateCircuitImage (parameters);
  for (const std::string& path : paths) {
    std::ofstream out (path, std::ios::binary);
    out << "P6\n" << scene.image.width << " " << scene.image.height << "\n255\n";
    for (const pcl::RGB& pixel : scene.image)
      out << static_cast<char> (pixel.r) << static_cast<char> (pixel.g)
          << static_cast<char> (pixel.b);
    ASSERT_TRUE (out.good ()) << path;
  }
  std::ifstream in (paths.front (), std::ios::binary);
  const std::string bytes ((std::istreambuf_iterator<char> (in)), std::istreambuf_iterator<char> ());
  EXPECT_EQ (bytes.size (), std::string ("P6\n640 480\n255\n").size () + 640u * 480u * 3u);
}
