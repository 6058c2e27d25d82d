#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/image/colour_histogram.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace pcl_symmetry {

namespace {

void
checkParameters (const ColourHistogramParameters& p)
{
  const auto fail = [] (const std::string& what) {
    throw ParameterError ("colourRingHistogram: " + what);
  };
  if (!(p.radius >= 1.0 && p.radius <= 100.0))
    fail ("radius " + std::to_string (p.radius) + " is not in [1, 100]");
  if (p.rings < 1 || p.rings > 16)
    fail ("rings " + std::to_string (p.rings) + " is not in [1, 16]");
  if (p.bins_per_channel < 2 || p.bins_per_channel > 16)
    fail ("bins_per_channel " + std::to_string (p.bins_per_channel) + " is not in [2, 16]");
}

} // namespace

int
colourHistogramSize (const ColourHistogramParameters& parameters)
{
  const int b = parameters.bins_per_channel;
  return parameters.rings * b * b * b;
}

std::vector<float>
colourRingHistogram (const RgbImage& image, double u, double v,
                     const ColourHistogramParameters& parameters)
{
  checkParameters (parameters);
  const int bins = parameters.bins_per_channel;
  const int ring_size = bins * bins * bins;
  std::vector<float> histogram (static_cast<std::size_t> (colourHistogramSize (parameters)), 0.0f);
  std::vector<double> ring_weight (static_cast<std::size_t> (parameters.rings), 0.0);

  const double radius = parameters.radius;
  const int width = static_cast<int> (image.width), height = static_cast<int> (image.height);
  const int u_min = std::max (0, static_cast<int> (std::ceil (u - radius)));
  const int u_max = std::min (width - 1, static_cast<int> (std::floor (u + radius)));
  const int v_min = std::max (0, static_cast<int> (std::ceil (v - radius)));
  const int v_max = std::min (height - 1, static_cast<int> (std::floor (v + radius)));
  const double scale = (bins - 1) / 255.0;
  for (int pv = v_min; pv <= v_max; ++pv)
    for (int pu = u_min; pu <= u_max; ++pu) {
      const double distance = std::hypot (pu - u, pv - v);
      if (distance > radius)
        continue;
      const int ring =
          std::min (parameters.rings - 1, static_cast<int> (distance / radius * parameters.rings));
      const pcl::RGB& colour = image[static_cast<std::size_t> (pv) * width + pu];
      // Trilinear spreading over the bins around the colour.
      int low[3];
      double frac[3];
      const double channel[3] = {colour.r * scale, colour.g * scale, colour.b * scale};
      for (int c = 0; c < 3; ++c) {
        low[c] = std::min (bins - 2, static_cast<int> (channel[c]));
        frac[c] = channel[c] - low[c];
      }
      float* out = histogram.data () + static_cast<std::size_t> (ring) * ring_size;
      for (int corner = 0; corner < 8; ++corner) {
        double w = 1.0;
        int bin = 0;
        for (int c = 0; c < 3; ++c) {
          const bool high = (corner >> c) & 1;
          w *= high ? frac[c] : 1.0 - frac[c];
          bin = bin * bins + low[c] + (high ? 1 : 0);
        }
        out[bin] += static_cast<float> (w);
      }
      ring_weight[static_cast<std::size_t> (ring)] += 1.0;
    }
  for (int ring = 0; ring < parameters.rings; ++ring) {
    const double total = ring_weight[static_cast<std::size_t> (ring)];
    if (total > 0.0)
      for (int b = 0; b < ring_size; ++b)
        histogram[static_cast<std::size_t> (ring) * ring_size + b] /= static_cast<float> (total);
  }
  return histogram;
}

} // namespace pcl_symmetry
