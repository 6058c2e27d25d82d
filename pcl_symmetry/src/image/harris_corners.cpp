#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/image/harris_corners.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace pcl_symmetry {

namespace {

/** A float image, row-major, with replicated borders on reading. */
struct Plane
{
  int width = 0;
  int height = 0;
  std::vector<float> values;

  Plane (int w, int h) : width (w), height (h), values (static_cast<std::size_t> (w) * h, 0.0f) {}

  float
  at (int u, int v) const
  {
    u = std::clamp (u, 0, width - 1);
    v = std::clamp (v, 0, height - 1);
    return values[static_cast<std::size_t> (v) * width + u];
  }
  float&
  operator() (int u, int v)
  {
    return values[static_cast<std::size_t> (v) * width + u];
  }
};

/** Separable Gaussian blur of \a plane, kernel radius ceil (3 sigma). */
Plane
gaussianBlur (const Plane& plane, double sigma)
{
  const int radius = std::max (1, static_cast<int> (std::ceil (3.0 * sigma)));
  std::vector<float> kernel (static_cast<std::size_t> (2 * radius + 1));
  double sum = 0.0;
  for (int i = -radius; i <= radius; ++i)
    sum += kernel[static_cast<std::size_t> (i + radius)] =
        static_cast<float> (std::exp (-0.5 * i * i / (sigma * sigma)));
  for (float& w : kernel)
    w = static_cast<float> (w / sum);

  Plane rows (plane.width, plane.height), out (plane.width, plane.height);
  for (int v = 0; v < plane.height; ++v)
    for (int u = 0; u < plane.width; ++u) {
      float s = 0.0f;
      for (int i = -radius; i <= radius; ++i)
        s += kernel[static_cast<std::size_t> (i + radius)] * plane.at (u + i, v);
      rows (u, v) = s;
    }
  for (int v = 0; v < plane.height; ++v)
    for (int u = 0; u < plane.width; ++u) {
      float s = 0.0f;
      for (int i = -radius; i <= radius; ++i)
        s += kernel[static_cast<std::size_t> (i + radius)] * rows.at (u, v + i);
      out (u, v) = s;
    }
  return out;
}

void
checkParameters (const HarrisParameters& p)
{
  const auto fail = [] (const std::string& what) {
    throw ParameterError ("detectHarrisCorners: " + what);
  };
  if (!(p.sigma > 0.0) || !std::isfinite (p.sigma) || p.sigma > 100.0)
    fail ("sigma " + std::to_string (p.sigma) + " is not in (0, 100]");
  if (!(p.k > 0.0 && p.k < 0.25))
    fail ("k " + std::to_string (p.k) + " is not in (0, 0.25)");
  if (!(p.relative_threshold >= 0.0 && p.relative_threshold < 1.0))
    fail ("relative_threshold " + std::to_string (p.relative_threshold) + " is not in [0, 1)");
  if (p.suppression_radius < 1 || p.suppression_radius > 1000)
    fail ("suppression_radius " + std::to_string (p.suppression_radius) +
          " is not in [1, 1000]");
}

/** Offset in [-0.5, 0.5] of the vertex of the parabola through (-1, a), (0, b), (1, c). */
double
parabolaVertex (double a, double b, double c)
{
  const double curvature = a - 2.0 * b + c;
  if (!(curvature < 0.0))
    return 0.0;
  return std::clamp (0.5 * (a - c) / curvature, -0.5, 0.5);
}

} // namespace

std::vector<HarrisCorner>
detectHarrisCorners (const RgbImage& image, const HarrisParameters& parameters)
{
  checkParameters (parameters);
  const int width = static_cast<int> (image.width);
  const int height = static_cast<int> (image.height);
  if (width < 3 || height < 3 || image.size () != static_cast<std::size_t> (width) * height)
    return {};

  Plane grey (width, height);
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) {
      const pcl::RGB& c = image[static_cast<std::size_t> (v) * width + u];
      grey (u, v) = (static_cast<float> (c.r) + c.g + c.b) / (3.0f * 255.0f);
    }

  // Sobel gradients, then the structure tensor's entries summed in the Gaussian window.
  Plane xx (width, height), xy (width, height), yy (width, height);
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) {
      const float gu = (grey.at (u + 1, v - 1) + 2.0f * grey.at (u + 1, v) + grey.at (u + 1, v + 1)) -
                       (grey.at (u - 1, v - 1) + 2.0f * grey.at (u - 1, v) + grey.at (u - 1, v + 1));
      const float gv = (grey.at (u - 1, v + 1) + 2.0f * grey.at (u, v + 1) + grey.at (u + 1, v + 1)) -
                       (grey.at (u - 1, v - 1) + 2.0f * grey.at (u, v - 1) + grey.at (u + 1, v - 1));
      xx (u, v) = gu * gu;
      xy (u, v) = gu * gv;
      yy (u, v) = gv * gv;
    }
  xx = gaussianBlur (xx, parameters.sigma);
  xy = gaussianBlur (xy, parameters.sigma);
  yy = gaussianBlur (yy, parameters.sigma);

  Plane response (width, height);
  float largest = 0.0f;
  const float k = static_cast<float> (parameters.k);
  for (std::size_t i = 0; i < response.values.size (); ++i) {
    const float a = xx.values[i], b = xy.values[i], c = yy.values[i];
    const float trace = a + c;
    response.values[i] = a * c - b * b - k * trace * trace;
    largest = std::max (largest, response.values[i]);
  }
  if (!(largest > 0.0f))
    return {};

  // A corner is the largest response in its square; of equal ones, the first in row-major
  // order (the parabola below moves both members of a plateau of two to the same point).
  const float threshold =
      std::max (static_cast<float> (parameters.relative_threshold) * largest,
                std::numeric_limits<float>::min ());
  const int r = parameters.suppression_radius;
  std::vector<HarrisCorner> corners;
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) {
      const float here = response (u, v);
      if (here < threshold)
        continue;
      bool maximum = true;
      for (int dv = -r; dv <= r && maximum; ++dv)
        for (int du = -r; du <= r; ++du) {
          const int nu = u + du, nv = v + dv;
          if ((du == 0 && dv == 0) || nu < 0 || nv < 0 || nu >= width || nv >= height)
            continue;
          const float there = response (nu, nv);
          const bool earlier = dv < 0 || (dv == 0 && du < 0);
          if (there > here || (earlier && there == here)) {
            maximum = false;
            break;
          }
        }
      if (!maximum)
        continue;
      HarrisCorner corner;
      // Kept inside the image: rounded, a corner must name one of its pixels.
      corner.u = std::clamp (
          u + parabolaVertex (response.at (u - 1, v), here, response.at (u + 1, v)), 0.0,
          width - 1.0);
      corner.v = std::clamp (
          v + parabolaVertex (response.at (u, v - 1), here, response.at (u, v + 1)), 0.0,
          height - 1.0);
      corner.response = here;
      corners.push_back (corner);
    }
  return corners;
}

} // namespace pcl_symmetry
