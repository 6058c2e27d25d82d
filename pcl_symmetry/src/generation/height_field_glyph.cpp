#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/generation/height_field_glyph.h>

#include <cmath>
#include <string>

namespace pcl_symmetry {

namespace {

constexpr double kPi = 3.14159265358979323846;

GlyphBump
bump (double u, double v, double sigma_major, double sigma_minor, double angle, double weight)
{
  GlyphBump b;
  b.centre = Eigen::Vector2d (u, v);
  b.sigma_major = sigma_major;
  b.sigma_minor = sigma_minor;
  b.angle = angle;
  b.weight = weight;
  return b;
}

GlyphRidge
ridge (double u0, double v0, double u1, double v1, double sigma, double weight)
{
  GlyphRidge r;
  r.start = Eigen::Vector2d (u0, v0);
  r.end = Eigen::Vector2d (u1, v1);
  r.sigma = sigma;
  r.weight = weight;
  return r;
}

/** A point uniformly distributed in the disc of radius \a radius. */
Eigen::Vector2d
pointInDisc (std::mt19937& rng, double radius)
{
  std::uniform_real_distribution<double> unit (-1.0, 1.0);
  Eigen::Vector2d p;
  do {
    // Draw in sequence: the order of evaluation of function arguments is unspecified.
    const double u = unit (rng);
    const double v = unit (rng);
    p = Eigen::Vector2d (u, v);
  } while (p.squaredNorm () > 1.0);
  return radius * p;
}

} // namespace

double
GlyphShape::height (const Eigen::Vector2d& uv) const
{
  const double r2 = uv.squaredNorm ();
  if (r2 >= 1.0)
    return 0.0;
  const double fade = 1.0 - r2 * r2;
  double sum = 0.0;
  for (const GlyphBump& b : bumps) {
    const Eigen::Vector2d d = uv - b.centre;
    const double c = std::cos (b.angle);
    const double s = std::sin (b.angle);
    const double a = (c * d.x () + s * d.y ()) / b.sigma_major;
    const double e = (-s * d.x () + c * d.y ()) / b.sigma_minor;
    sum += b.weight * std::exp (-0.5 * (a * a + e * e));
  }
  for (const GlyphRidge& r : ridges) {
    const Eigen::Vector2d segment = r.end - r.start;
    const double length2 = segment.squaredNorm ();
    double t = length2 > 0.0 ? (uv - r.start).dot (segment) / length2 : 0.0;
    t = std::min (1.0, std::max (0.0, t));
    const double d2 = (uv - r.start - t * segment).squaredNorm ();
    sum += r.weight * std::exp (-0.5 * d2 / (r.sigma * r.sigma));
  }
  return fade * fade * sum;
}

int
numGlyphKinds ()
{
  return 3;
}

GlyphShape
glyphKind (int kind)
{
  GlyphShape shape;
  switch (kind) {
  case 0:
    shape.name = "face";
    shape.bumps = {bump (-0.32, 0.28, 0.12, 0.12, 0.0, 1.0),
                   bump (0.30, 0.34, 0.14, 0.09, 0.3, 0.8)};
    shape.ridges = {ridge (0.0, 0.22, 0.10, -0.08, 0.08, 0.7),
                    ridge (-0.40, -0.36, -0.05, -0.52, 0.08, 0.8),
                    ridge (-0.05, -0.52, 0.38, -0.32, 0.08, 0.6)};
    break;
  case 1:
    shape.name = "flag";
    shape.bumps = {bump (-0.25, 0.30, 0.16, 0.10, 0.5, 1.0)};
    shape.ridges = {ridge (-0.55, -0.30, 0.45, -0.30, 0.09, 0.9),
                    ridge (0.45, -0.30, 0.45, 0.50, 0.09, 0.9)};
    break;
  case 2:
    shape.name = "triad";
    shape.bumps = {bump (0.0, 0.48, 0.14, 0.14, 0.0, 1.0), bump (-0.42, -0.22, 0.10, 0.10, 0.0, 0.8),
                   bump (0.38, -0.30, 0.13, 0.08, -0.6, 0.6)};
    shape.ridges = {ridge (-0.15, 0.02, 0.22, 0.12, 0.08, 0.7)};
    break;
  default:
    throw ParameterError ("glyphKind: kind must be in 0 .. " + std::to_string (numGlyphKinds () - 1) +
                          ", got " + std::to_string (kind));
  }
  return shape;
}

GlyphShape
randomGlyph (std::mt19937& rng)
{
  std::uniform_int_distribution<int> num_bumps (2, 5);
  std::uniform_int_distribution<int> num_ridges (0, 2);
  std::uniform_real_distribution<double> uniform (0.0, 1.0);
  auto between = [&] (double lo, double hi) { return lo + (hi - lo) * uniform (rng); };

  GlyphShape shape;
  shape.name = "random";
  const int bumps = num_bumps (rng);
  for (int k = 0; k < bumps; ++k) {
    const Eigen::Vector2d centre = pointInDisc (rng, 0.6);
    const double major = between (0.08, 0.18);
    const double minor = between (0.07, major);
    const double angle = between (0.0, kPi);
    const double weight = between (0.4, 1.0);
    shape.bumps.push_back (bump (centre.x (), centre.y (), major, minor, angle, weight));
  }
  const int ridges = num_ridges (rng);
  for (int k = 0; k < ridges; ++k) {
    const Eigen::Vector2d start = pointInDisc (rng, 0.55);
    const double direction = between (0.0, 2.0 * kPi);
    const double length = between (0.2, 0.55);
    const Eigen::Vector2d end =
        start + length * Eigen::Vector2d (std::cos (direction), std::sin (direction));
    const double sigma = between (0.07, 0.11);
    const double weight = between (0.4, 0.9);
    shape.ridges.push_back (ridge (start.x (), start.y (), end.x (), end.y (), sigma, weight));
  }
  return shape;
}

} // namespace pcl_symmetry
