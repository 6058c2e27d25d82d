#include <pcl_symmetry/image/pixel_region_growing.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>

namespace pcl_symmetry {

namespace {

std::uint32_t
packColour (const pcl::RGB& c)
{
  return (std::uint32_t (c.r) << 16) | (std::uint32_t (c.g) << 8) | c.b;
}

bool
similar (const pcl::RGB& a, const pcl::RGB& b, int tolerance)
{
  return std::abs (int (a.r) - int (b.r)) <= tolerance &&
         std::abs (int (a.g) - int (b.g)) <= tolerance &&
         std::abs (int (a.b) - int (b.b)) <= tolerance;
}

/** The most frequent colour of \a image (of equal counts, the smallest packed value). */
pcl::RGB
mostFrequentColour (const RgbImage& image)
{
  std::map<std::uint32_t, std::size_t> counts;
  for (const pcl::RGB& c : image)
    ++counts[packColour (c)];
  std::uint32_t best = 0;
  std::size_t best_count = 0;
  for (const auto& [colour, count] : counts)
    if (count > best_count) {
      best = colour;
      best_count = count;
    }
  pcl::RGB background;
  background.r = static_cast<std::uint8_t> (best >> 16);
  background.g = static_cast<std::uint8_t> ((best >> 8) & 0xff);
  background.b = static_cast<std::uint8_t> (best & 0xff);
  background.a = 255;
  return background;
}

/** Per pixel, whether \a mask holds within Chebyshev distance \a radius: a square max filter,
  * rows then columns, each a sliding window count over a line of \a count values. */
std::vector<std::uint8_t>
dilate (const std::vector<std::uint8_t>& mask, int width, int height, int radius)
{
  const auto filterLine = [radius] (const std::uint8_t* in, std::uint8_t* out, int count,
                                    std::size_t stride) {
    int inside = 0; // set values in the window [i - radius, i + radius]
    for (int i = 0; i < std::min (radius, count); ++i)
      inside += in[i * stride] != 0;
    for (int i = 0; i < count; ++i) {
      if (i + radius < count)
        inside += in[(i + radius) * stride] != 0;
      if (i - radius - 1 >= 0)
        inside -= in[(i - radius - 1) * stride] != 0;
      out[i * stride] = inside > 0;
    }
  };
  std::vector<std::uint8_t> rows (mask.size ()), out (mask.size ());
  for (int v = 0; v < height; ++v)
    filterLine (mask.data () + static_cast<std::size_t> (v) * width,
                rows.data () + static_cast<std::size_t> (v) * width, width, 1);
  for (int u = 0; u < width; ++u)
    filterLine (rows.data () + u, out.data () + u, height, static_cast<std::size_t> (width));
  return out;
}

} // namespace

PixelRegionGrowing::PixelRegionGrowing (const RgbImage& image,
                                        const PixelGrowingParameters& parameters)
: image_ (image), parameters_ (parameters), background_ (mostFrequentColour (image)),
  ink_ (image.size ()), joinable_ (image.size (), 1), taken_ (image.size (), 0)
{
  for (std::size_t i = 0; i < image.size (); ++i)
    ink_[i] = !similar (image[i], background_, parameters_.colour_tolerance);
  if (parameters_.background_margin < 0 || image.empty ())
    return;
  joinable_ = dilate (ink_, static_cast<int> (image.width), static_cast<int> (image.height),
                      parameters_.background_margin);
}

std::vector<std::vector<int>>
PixelRegionGrowing::growInto (const std::vector<Eigen::Matrix3d>& transforms,
                              const std::vector<std::array<int, 2>>& seeds,
                              std::vector<std::uint8_t>& taken) const
{
  const std::size_t n = transforms.size ();
  std::vector<std::vector<int>> pixels (n);
  if (n < 2 || image_.empty ())
    return pixels;
  const int width = static_cast<int> (image_.width), height = static_cast<int> (image_.height);
  const std::size_t required = std::max<std::size_t> (
      2, static_cast<std::size_t> (std::ceil (parameters_.agreement_share * n - 1e-9)));

  // Breadth first from the seeds; every pixel is queued once.
  std::vector<std::uint8_t> queued (image_.size (), 0);
  std::vector<int> queue;
  for (const auto& [u, v] : seeds)
    if (u >= 0 && v >= 0 && u < width && v < height) {
      const int p = v * width + u;
      if (!queued[static_cast<std::size_t> (p)]) {
        queued[static_cast<std::size_t> (p)] = 1;
        queue.push_back (p);
      }
    }

  std::vector<int> image_of (n);
  std::vector<std::size_t> agreeing;
  agreeing.reserve (n);
  for (std::size_t head = 0; head < queue.size (); ++head) {
    const int p = queue[head];
    const int pu = p % width, pv = p / width;
    if (taken[static_cast<std::size_t> (p)] || !joinable_[static_cast<std::size_t> (p)])
      continue;
    const pcl::RGB& colour = image_[static_cast<std::size_t> (p)];
    agreeing.clear ();
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector3d q = transforms[i] * Eigen::Vector3d (pu, pv, 1.0);
      const long qu = std::lround (q.x ()), qv = std::lround (q.y ());
      image_of[i] = -1;
      if (qu < 0 || qv < 0 || qu >= width || qv >= height)
        continue;
      const int index = static_cast<int> (qv * width + qu);
      const std::size_t s = static_cast<std::size_t> (index);
      if (taken[s] || !joinable_[s] || !similar (image_[s], colour, parameters_.colour_tolerance))
        continue;
      bool repeated = false;
      for (const std::size_t j : agreeing)
        repeated = repeated || image_of[j] == index;
      if (repeated)
        continue;
      image_of[i] = index;
      agreeing.push_back (i);
    }
    if (agreeing.empty () || agreeing.front () != 0 || agreeing.size () < required)
      continue;
    for (const std::size_t i : agreeing) {
      taken[static_cast<std::size_t> (image_of[i])] = 1;
      pixels[i].push_back (image_of[i]);
    }
    const int neighbours[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    for (const auto& d : neighbours) {
      const int nu = pu + d[0], nv = pv + d[1];
      if (nu < 0 || nv < 0 || nu >= width || nv >= height)
        continue;
      const std::size_t q = static_cast<std::size_t> (nv) * width + nu;
      if (!queued[q]) {
        queued[q] = 1;
        queue.push_back (static_cast<int> (q));
      }
    }
  }

  return pixels;
}

std::vector<long>
PixelRegionGrowing::agreements (const std::vector<Eigen::Matrix3d>& transforms,
                                const std::vector<int>& pixels) const
{
  const int width = static_cast<int> (image_.width), height = static_cast<int> (image_.height);
  std::vector<long> scores (transforms.size (), 0);
  std::vector<int> valid;
  valid.reserve (pixels.size ());
  for (const int p : pixels)
    if (p >= 0 && static_cast<std::size_t> (p) < image_.size ())
      valid.push_back (p);
  for (std::size_t t = 0; t < transforms.size (); ++t) {
    const Eigen::Matrix3d& transform = transforms[t];
    // Motions of the pixel grid (integer entries) map in integers, the common case.
    const Eigen::Matrix<double, 2, 3> top = transform.topRows<2> ();
    const bool integral = (top.array ().round () - top.array ()).abs ().maxCoeff () < 1e-9 &&
                          top.cwiseAbs ().maxCoeff () < 1e8;
    const Eigen::Matrix<long, 2, 3> whole = top.array ().round ().cast<long> ();
    long score = 0;
    for (const int p : valid) {
      const std::size_t i = static_cast<std::size_t> (p);
      const long u = p % width, v = p / width;
      long qu, qv;
      if (integral) {
        qu = whole (0, 0) * u + whole (0, 1) * v + whole (0, 2);
        qv = whole (1, 0) * u + whole (1, 1) * v + whole (1, 2);
      }
      else {
        const Eigen::Vector3d q = transform * Eigen::Vector3d (u, v, 1.0);
        qu = std::lround (q.x ());
        qv = std::lround (q.y ());
      }
      if (qu < 0 || qv < 0 || qu >= width || qv >= height) {
        score -= ink_[i];
        continue;
      }
      const std::size_t s = static_cast<std::size_t> (qv * width + qu);
      if (ink_[i] || ink_[s])
        score += similar (image_[i], image_[s], parameters_.colour_tolerance) ? 1 : -1;
    }
    scores[t] = score;
  }
  return scores;
}

void
PixelRegionGrowing::release (const std::vector<int>& pixels)
{
  for (const int p : pixels)
    if (p >= 0 && static_cast<std::size_t> (p) < taken_.size ())
      taken_[static_cast<std::size_t> (p)] = 0;
}

std::vector<std::size_t>
PixelRegionGrowing::trial (const std::vector<Eigen::Matrix3d>& transforms,
                           const std::vector<std::array<int, 2>>& seeds) const
{
  std::vector<std::uint8_t> taken = taken_;
  const std::vector<std::vector<int>> pixels = growInto (transforms, seeds, taken);
  std::vector<std::size_t> sizes;
  for (const auto& list : pixels)
    sizes.push_back (list.size ());
  return sizes;
}

std::vector<std::vector<int>>
PixelRegionGrowing::grow (const std::vector<Eigen::Matrix3d>& transforms,
                          const std::vector<std::array<int, 2>>& seeds)
{
  std::vector<std::vector<int>> pixels = growInto (transforms, seeds, taken_);
  // Drop the instances that hardly grew; a set needs two.
  std::size_t largest = 0;
  for (const auto& list : pixels)
    largest = std::max (largest, list.size ());
  std::size_t kept = 0;
  for (const auto& list : pixels)
    kept += list.size () >= std::max (parameters_.min_instance_pixels, (largest + 1) / 2);
  for (auto& list : pixels) {
    if (kept >= 2 && list.size () >= std::max (parameters_.min_instance_pixels, (largest + 1) / 2)) {
      std::sort (list.begin (), list.end ());
      continue;
    }
    for (const int p : list)
      taken_[static_cast<std::size_t> (p)] = 0;
    list.clear ();
  }
  return pixels;
}

} // namespace pcl_symmetry
