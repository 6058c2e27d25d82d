#pragma once

#include <pcl_symmetry/exports.h>
#include <pcl_symmetry/generation/height_field_glyph.h>
#include <pcl_symmetry/generation/scene.h>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace pcl_symmetry {

/** \brief A glyph embossed on the plane z = 0.
  *
  * The glyph's frame (metres, centred on the glyph, z up) maps to the world by
  * matrix () = Translate(centre) * Rz(angle) * (mirrored ? diag(1, -1, 1) : I); a plane point
  * p lies on the glyph when |p.xy - centre| < radius, and its height is
  * amplitude * shape.height (toLocal (p.xy)).
  */
struct PCL_SYMMETRY_EXPORT GlyphPlacement
{
  /** Index into the shape list the placement is used with. */
  int shape = 0;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero ();
  /** In-plane rotation, radians. */
  double angle = 0.0;
  /** Mirrored (v -> -v in the glyph frame, before the rotation). */
  bool mirrored = false;
  /** Support radius, metres. */
  double radius = 0.5;

  /** \return the glyph units (unit disc) of the plane point \a xy. */
  Eigen::Vector2d
  toLocal (const Eigen::Vector2d& xy) const;

  /** \return the glyph frame (metres) -> world transform. */
  Eigen::Matrix4d
  matrix () const;
};

/** \brief Random non-overlapping discs in the square [0, plane_size]^2: centre i is drawn
  * uniformly in the square shrunk by radii[i] + gap, and redrawn (up to 20000 times) while it
  * comes closer than radii[i] + radii[j] + gap to an earlier disc j.
  * \param[in] who the parameter to name in the error ("ReliefParameters::plane_size")
  * \throws ParameterError "<who>: cannot place N discs ..." when they do not fit. */
PCL_SYMMETRY_EXPORT std::vector<Eigen::Vector2d>
placeDiscs (const std::vector<double>& radii, double plane_size, double gap, std::mt19937& rng,
            const std::string& who);

/** \brief How sampleGlyphPlane() samples. */
struct PCL_SYMMETRY_EXPORT GlyphPlaneSampling
{
  /** Side of the square plane [0, plane_size]^2, metres. */
  double plane_size = 12.0;
  /** Points wanted; the grid is n x n with n = round(sqrt(num_points)). */
  std::size_t num_points = 200000;
  /** Jitter of each grid sample, as a fraction of the grid step (uniform in +-jitter / 2). */
  double jitter = 0.8;
  /** Glyph amplitude (the height of a unit feature), metres. */
  double amplitude = 0.05;
  /** Standard deviation of the Gaussian noise added to z, metres. */
  double noise_sigma = 0.0;
  /** Seed; the rows of the grid use makeRandomStream (seed, stream, row). */
  std::uint32_t seed = 1;
  std::uint32_t stream = 1;
};

/** \brief Sample the plane with glyphs on a jittered grid (in parallel over rows, bit-identical
  * for any thread count). Normals are those of the noise-free height field (up).
  * \param[out] cloud the points, row by row
  * \param[out] glyph_of_point for every point, the index of the placement whose disc holds its
  *             footprint, or -1 */
PCL_SYMMETRY_EXPORT void
sampleGlyphPlane (const std::vector<GlyphShape>& shapes,
                  const std::vector<GlyphPlacement>& placements,
                  const GlyphPlaneSampling& sampling, GeneratedScene::Cloud& cloud,
                  std::vector<int>& glyph_of_point);

} // namespace pcl_symmetry
