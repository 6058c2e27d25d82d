#pragma once

/** \file image_transforms.h  Test helpers: the eight motions of the pixel grid applied to an
  * RgbImage as exact pixel permutations, and a few drawing primitives. */

#include <pcl_symmetry/image/rgb_image.h>

#include <Eigen/Core>

#include <cstdint>

namespace pcl_symmetry {
namespace test {

/** A white image of \a width x \a height. */
inline RgbImage
whiteImage (std::uint32_t width, std::uint32_t height)
{
  pcl::RGB white;
  white.r = white.g = white.b = white.a = 255;
  return RgbImage (width, height, white);
}

/** Fill the rectangle [u0, u1) x [v0, v1) with a colour. */
inline void
fillRect (RgbImage& image, int u0, int v0, int u1, int v1, std::uint8_t r, std::uint8_t g,
          std::uint8_t b)
{
  for (int v = v0; v < v1; ++v)
    for (int u = u0; u < u1; ++u) {
      pcl::RGB& c = image.at (u, v);
      c.r = r;
      c.g = g;
      c.b = b;
    }
}

/** \a image turned by \a quarter_turns x 90 degrees (after mirroring u when \a mirrored):
  * pixel (u, v) goes to map (u, v); \return the image, and in \a motion the 3 x 3 map of pixel
  * coordinates (homogeneous). */
inline RgbImage
transformImage (const RgbImage& image, int quarter_turns, bool mirrored, Eigen::Matrix3d& motion)
{
  const int w = static_cast<int> (image.width), h = static_cast<int> (image.height);
  Eigen::Matrix3d m = Eigen::Matrix3d::Identity ();
  int width = w, height = h;
  if (mirrored) {
    Eigen::Matrix3d f = Eigen::Matrix3d::Identity ();
    f (0, 0) = -1.0;
    f (0, 2) = w - 1;
    m = f * m;
  }
  for (int t = 0; t < ((quarter_turns % 4) + 4) % 4; ++t) {
    // (u, v) -> (v, width - 1 - u): a quarter turn as the image is seen (row 0 at the top).
    Eigen::Matrix3d q = Eigen::Matrix3d::Zero ();
    q (0, 1) = 1.0;
    q (1, 0) = -1.0;
    q (1, 2) = width - 1;
    q (2, 2) = 1.0;
    m = q * m;
    std::swap (width, height);
  }
  RgbImage out (static_cast<std::uint32_t> (width), static_cast<std::uint32_t> (height));
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const Eigen::Vector3d q = m * Eigen::Vector3d (u, v, 1.0);
      out.at (static_cast<int> (std::lround (q.x ())), static_cast<int> (std::lround (q.y ()))) =
          image.at (u, v);
    }
  motion = m;
  return out;
}

} // namespace test
} // namespace pcl_symmetry
