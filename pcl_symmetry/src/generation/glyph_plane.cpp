#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/generation/glyph_plane.h>
#include <pcl_symmetry/generation/random_stream.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace pcl_symmetry {

Eigen::Vector2d
GlyphPlacement::toLocal (const Eigen::Vector2d& xy) const
{
  const Eigen::Vector2d d = (xy - centre) / radius;
  const double c = std::cos (angle);
  const double s = std::sin (angle);
  // Inverse rotation, then the mirror (its own inverse).
  const double u = c * d.x () + s * d.y ();
  const double v = -s * d.x () + c * d.y ();
  return Eigen::Vector2d (u, mirrored ? -v : v);
}

Eigen::Matrix4d
GlyphPlacement::matrix () const
{
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity ();
  const double c = std::cos (angle);
  const double s = std::sin (angle);
  const double f = mirrored ? -1.0 : 1.0;
  m (0, 0) = c;
  m (0, 1) = -s * f;
  m (1, 0) = s;
  m (1, 1) = c * f;
  m (0, 3) = centre.x ();
  m (1, 3) = centre.y ();
  return m;
}

std::vector<Eigen::Vector2d>
placeDiscs (const std::vector<double>& radii, double plane_size, double gap, std::mt19937& rng,
            const std::string& who)
{
  constexpr int kAttempts = 20000;
  std::uniform_real_distribution<double> unit (0.0, 1.0);
  std::vector<Eigen::Vector2d> centres;
  centres.reserve (radii.size ());
  for (std::size_t i = 0; i < radii.size (); ++i) {
    const double lo = radii[i] + gap;
    const double span = plane_size - 2.0 * lo;
    bool placed = false;
    for (int attempt = 0; attempt < kAttempts && span > 0.0 && !placed; ++attempt) {
      const double x = lo + span * unit (rng);
      const double y = lo + span * unit (rng);
      const Eigen::Vector2d candidate (x, y);
      placed = true;
      for (std::size_t j = 0; j < centres.size () && placed; ++j)
        placed = (candidate - centres[j]).norm () >= radii[i] + radii[j] + gap;
      if (placed)
        centres.push_back (candidate);
    }
    if (!placed) {
      std::ostringstream message;
      message << who << ": cannot place " << radii.size () << " glyphs of radius up to "
              << *std::max_element (radii.begin (), radii.end ()) << " m apart by " << gap
              << " m on a " << plane_size << " m plane (placed " << centres.size ()
              << "); make the plane larger or use fewer glyphs";
      throw ParameterError (message.str ());
    }
  }
  return centres;
}

void
sampleGlyphPlane (const std::vector<GlyphShape>& shapes,
                  const std::vector<GlyphPlacement>& placements,
                  const GlyphPlaneSampling& sampling, GeneratedScene::Cloud& cloud,
                  std::vector<int>& glyph_of_point)
{
  const long n = std::max (1L, std::lround (std::sqrt (static_cast<double> (sampling.num_points))));
  const double step = sampling.plane_size / static_cast<double> (n);

  // Buckets of a grid with cells of the largest glyph diameter: a point's candidates.
  double max_radius = 0.0;
  for (const GlyphPlacement& placement : placements)
    max_radius = std::max (max_radius, placement.radius);
  const double cell = std::max (2.0 * max_radius, 1e-3);
  const long cells = std::max (1L, static_cast<long> (std::ceil (sampling.plane_size / cell)));
  auto cellOf = [&] (double coordinate) {
    return std::min (cells - 1, std::max (0L, static_cast<long> (std::floor (coordinate / cell))));
  };
  std::vector<std::vector<int>> buckets (static_cast<std::size_t> (cells * cells));
  for (std::size_t k = 0; k < placements.size (); ++k) {
    const GlyphPlacement& g = placements[k];
    for (long cy = cellOf (g.centre.y () - g.radius); cy <= cellOf (g.centre.y () + g.radius); ++cy)
      for (long cx = cellOf (g.centre.x () - g.radius); cx <= cellOf (g.centre.x () + g.radius);
           ++cx)
        buckets[static_cast<std::size_t> (cy * cells + cx)].push_back (static_cast<int> (k));
  }
  auto glyphAt = [&] (const Eigen::Vector2d& xy) {
    for (int k : buckets[static_cast<std::size_t> (cellOf (xy.y ()) * cells + cellOf (xy.x ()))]) {
      const GlyphPlacement& g = placements[static_cast<std::size_t> (k)];
      if ((xy - g.centre).squaredNorm () < g.radius * g.radius)
        return k;
    }
    return -1;
  };
  auto heightAt = [&] (const Eigen::Vector2d& xy, int k) {
    if (k < 0)
      return 0.0;
    const GlyphPlacement& g = placements[static_cast<std::size_t> (k)];
    return sampling.amplitude * shapes[static_cast<std::size_t> (g.shape)].height (g.toLocal (xy));
  };

  const std::size_t total = static_cast<std::size_t> (n * n);
  cloud.resize (total);
  glyph_of_point.assign (total, -1);
  const double h = 1e-5 * std::max (max_radius, step);

#pragma omp parallel for schedule(dynamic, 8)
  for (long row = 0; row < n; ++row) {
    std::mt19937 rng =
        makeRandomStream (sampling.seed, sampling.stream, static_cast<std::uint64_t> (row));
    std::uniform_real_distribution<double> jitter (-0.5 * sampling.jitter, 0.5 * sampling.jitter);
    std::normal_distribution<double> noise (0.0, 1.0);
    for (long column = 0; column < n; ++column) {
      const double jx = jitter (rng);
      const double jy = jitter (rng);
      const double nz = noise (rng);
      const Eigen::Vector2d xy ((column + 0.5 + jx) * step, (row + 0.5 + jy) * step);
      const int k = glyphAt (xy);
      const double z = heightAt (xy, k);
      // Normal of the noise-free height field by central differences (0 slope off glyphs).
      double gx = 0.0;
      double gy = 0.0;
      if (k >= 0) {
        gx = (heightAt (xy + Eigen::Vector2d (h, 0), k) - heightAt (xy - Eigen::Vector2d (h, 0), k)) /
             (2 * h);
        gy = (heightAt (xy + Eigen::Vector2d (0, h), k) - heightAt (xy - Eigen::Vector2d (0, h), k)) /
             (2 * h);
      }
      const Eigen::Vector3d normal = Eigen::Vector3d (-gx, -gy, 1.0).normalized ();
      const std::size_t index = static_cast<std::size_t> (row * n + column);
      pcl::PointNormal& point = cloud[index];
      point.x = static_cast<float> (xy.x ());
      point.y = static_cast<float> (xy.y ());
      point.z = static_cast<float> (z + sampling.noise_sigma * nz);
      point.normal_x = static_cast<float> (normal.x ());
      point.normal_y = static_cast<float> (normal.y ());
      point.normal_z = static_cast<float> (normal.z ());
      point.curvature = 0.0f;
      glyph_of_point[index] = k;
    }
  }
  cloud.width = static_cast<std::uint32_t> (total);
  cloud.height = 1;
  cloud.is_dense = true;
}

} // namespace pcl_symmetry
