#include <pcl_symmetry/common/errors.h>
#include "parameter_checks.h"
#include <pcl_symmetry/generation/clutter_generator.h>
#include <pcl_symmetry/generation/glyph_plane.h>
#include <pcl_symmetry/generation/height_field_glyph.h>
#include <pcl_symmetry/generation/random_stream.h>

#include <cmath>
#include <random>
#include <sstream>

namespace pcl_symmetry {

namespace {

constexpr std::uint32_t kStreamPlacement = 1;
constexpr std::uint32_t kStreamShapes = 2;
constexpr std::uint32_t kStreamSampling = 3;

using generation_detail::kPi;
using generation_detail::text;
const generation_detail::ParameterFailure fail ("ClutterParameters");

} // namespace

void
ClutterParameters::validate () const
{
  if (num_points < 100 || num_points > 50000000)
    fail ("num_points", "must be in 100 .. 50000000, got " + text (num_points));
  if (!(noise >= 0.0 && noise <= 2.0))
    fail ("noise", "must be in [0, 2] (a fraction of amplitude), got " + text (noise));
  if (!(plane_size > 0.0 && plane_size <= 10000.0))
    fail ("plane_size", "must be in (0, 10000] m, got " + text (plane_size));
  if (!(min_glyph_radius > 0.0))
    fail ("min_glyph_radius", "must be > 0 m, got " + text (min_glyph_radius));
  if (!(max_glyph_radius >= min_glyph_radius && max_glyph_radius < plane_size / 2))
    fail ("max_glyph_radius", "must be in [min_glyph_radius, plane_size / 2) m, got " +
                                  text (max_glyph_radius));
  if (!(amplitude > 0.0))
    fail ("amplitude", "must be > 0 m, got " + text (amplitude));
  if (num_glyphs < 0 || num_glyphs > 100000)
    fail ("num_glyphs", "must be in 0 .. 100000, got " + text (num_glyphs));
  if (!(gap >= 0.0))
    fail ("gap", "must be >= 0 m, got " + text (gap));
  if (!(jitter >= 0.0 && jitter <= 1.0))
    fail ("jitter", "must be in [0, 1], got " + text (jitter));
}

GeneratedScene
generateClutter (const ClutterParameters& p)
{
  p.validate ();
  GeneratedScene scene;
  scene.kind = "none";

  std::mt19937 shape_rng = makeRandomStream (p.seed, kStreamShapes);
  std::vector<GlyphShape> shapes;
  for (int k = 0; k < p.num_glyphs; ++k)
    shapes.push_back (randomGlyph (shape_rng));

  std::mt19937 rng = makeRandomStream (p.seed, kStreamPlacement);
  std::uniform_real_distribution<double> radius (p.min_glyph_radius, p.max_glyph_radius);
  std::vector<double> radii (static_cast<std::size_t> (p.num_glyphs));
  for (double& r : radii)
    r = radius (rng);
  std::vector<Eigen::Vector2d> centres;
  if (p.num_glyphs > 0)
    centres = placeDiscs (radii, p.plane_size, p.gap, rng, "ClutterParameters::plane_size");
  std::uniform_real_distribution<double> angle (0.0, 2.0 * kPi);
  std::vector<GlyphPlacement> placements (static_cast<std::size_t> (p.num_glyphs));
  for (std::size_t i = 0; i < placements.size (); ++i) {
    placements[i].shape = static_cast<int> (i);
    placements[i].centre = centres[i];
    placements[i].radius = radii[i];
    placements[i].angle = angle (rng);
  }

  GlyphPlaneSampling sampling;
  sampling.plane_size = p.plane_size;
  sampling.num_points = p.num_points;
  sampling.jitter = p.jitter;
  sampling.amplitude = p.amplitude;
  sampling.noise_sigma = p.noise * p.amplitude;
  sampling.seed = p.seed;
  sampling.stream = kStreamSampling;
  std::vector<int> glyph_of_point;
  sampleGlyphPlane (shapes, placements, sampling, *scene.cloud, glyph_of_point);

  SymmetrySet& truth = scene.truth;
  truth.producer = "pcl_symmetry_generate none";
  auto& parameters = truth.parameters;
  parameters["kind"] = std::string ("none");
  parameters["seed"] = static_cast<std::int64_t> (p.seed);
  parameters["num_points"] = static_cast<std::int64_t> (p.num_points);
  parameters["noise"] = p.noise;
  parameters["plane_size"] = p.plane_size;
  parameters["min_glyph_radius"] = p.min_glyph_radius;
  parameters["max_glyph_radius"] = p.max_glyph_radius;
  parameters["amplitude"] = p.amplitude;
  parameters["num_glyphs"] = static_cast<std::int64_t> (p.num_glyphs);
  parameters["gap"] = p.gap;
  parameters["jitter"] = p.jitter;
  parameters["derived_noise_sigma"] = sampling.noise_sigma;

  finalizeGeneratedScene (scene, std::vector<std::uint32_t> (scene.cloud->size (), 0));
  return scene;
}

} // namespace pcl_symmetry
