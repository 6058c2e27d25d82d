/** Tests of the image features (issue #9): Harris corners and colour ring histograms, their
  * known answers and their covariance under the motions of the pixel grid. */

#include "image/image_transforms.h"

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/image/colour_histogram.h>
#include <pcl_symmetry/image/harris_corners.h>

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

using namespace pcl_symmetry;

namespace {

/** An asymmetric drawing: an "L", an "F"-like mark and a red square, on white. */
RgbImage
asymmetricDrawing ()
{
  RgbImage image = test::whiteImage (61, 47);
  test::fillRect (image, 5, 5, 8, 30, 0, 0, 0);    // L: stem
  test::fillRect (image, 5, 27, 20, 30, 0, 0, 0);  // L: foot
  test::fillRect (image, 30, 8, 33, 35, 0, 0, 0);  // F: stem
  test::fillRect (image, 30, 8, 45, 11, 0, 0, 0);  // F: top bar
  test::fillRect (image, 30, 19, 40, 22, 0, 0, 0); // F: middle bar
  test::fillRect (image, 48, 30, 56, 38, 200, 0, 0);
  return image;
}

} // namespace

TEST (HarrisCorners, SquareHasItsFourCornersAndFlatImageNone)
{
  RgbImage image = test::whiteImage (40, 40);
  EXPECT_TRUE (detectHarrisCorners (image).empty ()) << "a flat image has no corner";
  test::fillRect (image, 10, 12, 30, 28, 0, 0, 0);
  const std::vector<HarrisCorner> corners = detectHarrisCorners (image);
  ASSERT_EQ (corners.size (), 4u);
  // The corners of the square [10, 29] x [12, 27] (pixel centres), up to a pixel inside.
  const double expected[4][2] = {{10, 12}, {29, 12}, {10, 27}, {29, 27}};
  for (const auto& e : expected) {
    double nearest = 1e9;
    for (const HarrisCorner& c : corners)
      nearest = std::min (nearest, std::hypot (c.u - e[0], c.v - e[1]));
    EXPECT_LT (nearest, 1.5) << "corner near (" << e[0] << ", " << e[1] << ")";
  }
}

TEST (HarrisCorners, CopiesUnderQuarterTurnsAndMirrorsHaveTheCopiedCorners)
{
  const RgbImage image = asymmetricDrawing ();
  const std::vector<HarrisCorner> corners = detectHarrisCorners (image);
  ASSERT_GE (corners.size (), 10u);
  for (int turns = 0; turns < 4; ++turns)
    for (const bool mirrored : {false, true}) {
      SCOPED_TRACE (std::to_string (turns) + " quarter turns" + (mirrored ? ", mirrored" : ""));
      Eigen::Matrix3d motion;
      const RgbImage copy = test::transformImage (image, turns, mirrored, motion);
      const std::vector<HarrisCorner> copied = detectHarrisCorners (copy);
      ASSERT_EQ (copied.size (), corners.size ());
      double worst = 0.0;
      for (const HarrisCorner& c : corners) {
        const Eigen::Vector3d q = motion * Eigen::Vector3d (c.u, c.v, 1.0);
        double nearest = 1e9;
        for (const HarrisCorner& d : copied)
          nearest = std::min (nearest, std::hypot (d.u - q.x (), d.v - q.y ()));
        worst = std::max (worst, nearest);
      }
      EXPECT_LT (worst, 1e-3) << "a corner moved under the motion";
    }
}

TEST (HarrisCorners, DeterministicAndCheckedParameters)
{
  const RgbImage image = asymmetricDrawing ();
  const auto a = detectHarrisCorners (image), b = detectHarrisCorners (image);
  ASSERT_EQ (a.size (), b.size ());
  for (std::size_t i = 0; i < a.size (); ++i) {
    EXPECT_EQ (a[i].u, b[i].u);
    EXPECT_EQ (a[i].v, b[i].v);
  }
  EXPECT_TRUE (detectHarrisCorners (test::whiteImage (2, 2)).empty ());
  HarrisParameters p;
  p.sigma = 0.0;
  EXPECT_THROW (detectHarrisCorners (image, p), ParameterError);
  p = HarrisParameters ();
  p.k = 0.3;
  EXPECT_THROW (detectHarrisCorners (image, p), ParameterError);
  p = HarrisParameters ();
  p.suppression_radius = 0;
  EXPECT_THROW (detectHarrisCorners (image, p), ParameterError);
  p = HarrisParameters ();
  p.relative_threshold = 1.0;
  EXPECT_THROW (detectHarrisCorners (image, p), ParameterError);
}

TEST (ColourRingHistogram, RingsSumToOneAndHoldTheirColours)
{
  RgbImage image = test::whiteImage (30, 30);
  test::fillRect (image, 0, 0, 30, 30, 0, 0, 0);
  test::fillRect (image, 13, 13, 18, 18, 255, 255, 255); // white centre, black around
  ColourHistogramParameters p; // radius 6, 3 rings, 4 bins
  ASSERT_EQ (colourHistogramSize (p), 3 * 64);
  const std::vector<float> h = colourRingHistogram (image, 15.0, 15.0, p);
  ASSERT_EQ (h.size (), 192u);
  for (int ring = 0; ring < 3; ++ring) {
    const float sum = std::accumulate (h.begin () + ring * 64, h.begin () + (ring + 1) * 64, 0.0f);
    EXPECT_NEAR (sum, 1.0f, 1e-5f) << "ring " << ring;
  }
  EXPECT_NEAR (h[63], 1.0f, 1e-6f) << "the inner ring is all white (the last bin)";
  EXPECT_NEAR (h[2 * 64], 1.0f, 1e-6f) << "the outer ring is all black (the first bin)";
  // A colour between bins is spread over them.
  test::fillRect (image, 0, 0, 30, 30, 128, 0, 0);
  const std::vector<float> red = colourRingHistogram (image, 15.0, 15.0, p);
  float spread = 0.0f;
  for (const float x : red)
    spread += x > 0.0f;
  EXPECT_EQ (spread, 2.0f * 3) << "128 lies between two red bins, in each ring";
}

TEST (ColourRingHistogram, InvariantUnderTheMotionsOfThePixelGrid)
{
  const RgbImage image = asymmetricDrawing ();
  ColourHistogramParameters p;
  const double u = 31.0, v = 9.0; // on the F's corner
  const std::vector<float> h = colourRingHistogram (image, u, v, p);
  for (int turns = 0; turns < 4; ++turns)
    for (const bool mirrored : {false, true}) {
      Eigen::Matrix3d motion;
      const RgbImage copy = test::transformImage (image, turns, mirrored, motion);
      const Eigen::Vector3d q = motion * Eigen::Vector3d (u, v, 1.0);
      const std::vector<float> g = colourRingHistogram (copy, q.x (), q.y (), p);
      ASSERT_EQ (g.size (), h.size ());
      for (std::size_t i = 0; i < h.size (); ++i)
        EXPECT_NEAR (g[i], h[i], 1e-6f) << "bin " << i << ", turns " << turns;
    }
}

TEST (ColourRingHistogram, PixelsOutsideTheImageDoNotCountAndParametersAreChecked)
{
  RgbImage image = test::whiteImage (10, 10);
  const std::vector<float> corner = colourRingHistogram (image, 0.0, 0.0);
  for (int ring = 0; ring < 3; ++ring)
    EXPECT_NEAR (std::accumulate (corner.begin () + ring * 64, corner.begin () + (ring + 1) * 64,
                                  0.0f),
                 1.0f, 1e-5f);
  ColourHistogramParameters p;
  p.radius = 0.5;
  EXPECT_THROW (colourRingHistogram (image, 5, 5, p), ParameterError);
  p = ColourHistogramParameters ();
  p.rings = 0;
  EXPECT_THROW (colourRingHistogram (image, 5, 5, p), ParameterError);
  p = ColourHistogramParameters ();
  p.bins_per_channel = 1;
  EXPECT_THROW (colourRingHistogram (image, 5, 5, p), ParameterError);
}

TEST (HarrisCorners, CornersOnTheBorderStayInsideTheImage)
{
  // Random grey values up to the border: its maxima's parabolas reach past the last pixel.
  RgbImage image = test::whiteImage (37, 23);
  std::uint32_t state = 12345;
  for (pcl::RGB& c : image) {
    state = state * 1664525u + 1013904223u;
    c.r = c.g = c.b = static_cast<std::uint8_t> (state >> 24);
  }
  const std::vector<HarrisCorner> corners = detectHarrisCorners (image);
  ASSERT_FALSE (corners.empty ());
  for (const HarrisCorner& c : corners) {
    EXPECT_GE (c.u, 0.0);
    EXPECT_LE (c.u, 36.0);
    EXPECT_GE (c.v, 0.0);
    EXPECT_LE (c.v, 22.0);
  }
}
