#include <pcl_symmetry/common/errors.h>
#include "parameter_checks.h"
#include <pcl_symmetry/generation/glyph_plane.h>
#include <pcl_symmetry/generation/height_field_glyph.h>
#include <pcl_symmetry/generation/random_stream.h>
#include <pcl_symmetry/generation/relief_generator.h>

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
const generation_detail::ParameterFailure fail ("ReliefParameters");

} // namespace

void
ReliefParameters::validate () const
{
  if (num_points < 100 || num_points > 50000000)
    fail ("num_points", "must be in 100 .. 50000000, got " + text (num_points));
  if (!(noise >= 0.0 && noise <= 2.0))
    fail ("noise", "must be in [0, 2] (a fraction of amplitude), got " + text (noise));
  if (!(plane_size > 0.0 && plane_size <= 10000.0))
    fail ("plane_size", "must be in (0, 10000] m, got " + text (plane_size));
  if (!(glyph_radius > 0.0 && glyph_radius < plane_size / 2))
    fail ("glyph_radius", "must be in (0, plane_size / 2) m, got " + text (glyph_radius));
  if (!(amplitude > 0.0))
    fail ("amplitude", "must be > 0 m, got " + text (amplitude));
  if (num_kinds < 1 || num_kinds > numGlyphKinds ())
    fail ("num_kinds", "must be in 1 .. " + text (numGlyphKinds ()) + ", got " + text (num_kinds));
  if (num_glyphs < num_kinds || num_glyphs > 100000)
    fail ("num_glyphs", "must be in num_kinds .. 100000, got " + text (num_glyphs));
  if (num_distractors < 0 || num_distractors > 100000)
    fail ("num_distractors", "must be in 0 .. 100000, got " + text (num_distractors));
  if (!(mirror_fraction >= 0.0 && mirror_fraction <= 1.0))
    fail ("mirror_fraction", "must be in [0, 1], got " + text (mirror_fraction));
  if (!(gap >= 0.0))
    fail ("gap", "must be >= 0 m, got " + text (gap));
  if (!(jitter >= 0.0 && jitter <= 1.0))
    fail ("jitter", "must be in [0, 1], got " + text (jitter));
}

GeneratedScene
generateRelief (const ReliefParameters& p)
{
  p.validate ();
  GeneratedScene scene;
  scene.kind = "relief";

  // Shapes: the kinds, then one random shape per distractor.
  std::vector<GlyphShape> shapes;
  for (int kind = 0; kind < p.num_kinds; ++kind)
    shapes.push_back (glyphKind (kind));
  std::mt19937 shape_rng = makeRandomStream (p.seed, kStreamShapes);
  for (int k = 0; k < p.num_distractors; ++k)
    shapes.push_back (randomGlyph (shape_rng));

  // Placement: glyph i < num_glyphs is of kind i % num_kinds, the rest are distractors.
  const int total = p.num_glyphs + p.num_distractors;
  std::mt19937 rng = makeRandomStream (p.seed, kStreamPlacement);
  const std::vector<double> radii (static_cast<std::size_t> (total), p.glyph_radius);
  const std::vector<Eigen::Vector2d> centres =
      placeDiscs (radii, p.plane_size, p.gap, rng, "ReliefParameters::plane_size");
  std::uniform_real_distribution<double> angle (0.0, 2.0 * kPi);
  std::bernoulli_distribution mirror (p.mirror_fraction);
  std::vector<GlyphPlacement> placements (static_cast<std::size_t> (total));
  std::vector<int> first_of_kind (static_cast<std::size_t> (p.num_kinds), -1);
  for (int i = 0; i < total; ++i) {
    GlyphPlacement& g = placements[static_cast<std::size_t> (i)];
    g.shape = i < p.num_glyphs ? i % p.num_kinds : p.num_kinds + (i - p.num_glyphs);
    g.centre = centres[static_cast<std::size_t> (i)];
    g.radius = p.glyph_radius;
    g.angle = angle (rng);
    g.mirrored = mirror (rng);
    if (i < p.num_glyphs && first_of_kind[static_cast<std::size_t> (g.shape)] < 0) {
      first_of_kind[static_cast<std::size_t> (g.shape)] = i;
      g.mirrored = false;
    }
  }
  // Every kind with two or more glyphs gets a mirrored one when mirroring is asked for.
  if (p.mirror_fraction > 0.0)
    for (int kind = 0; kind < p.num_kinds; ++kind) {
      int last = -1;
      bool any = false;
      for (int i = kind; i < p.num_glyphs; i += p.num_kinds) {
        any = any || placements[static_cast<std::size_t> (i)].mirrored;
        last = i;
      }
      if (!any && last != first_of_kind[static_cast<std::size_t> (kind)])
        placements[static_cast<std::size_t> (last)].mirrored = true;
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

  // Ground truth: a set per kind, instances in placement order, global ids set by set.
  SymmetrySet& truth = scene.truth;
  truth.producer = "pcl_symmetry_generate relief";
  std::vector<std::uint32_t> id_of_glyph (static_cast<std::size_t> (total), 0);
  int next_id = 1;
  for (int kind = 0; kind < p.num_kinds; ++kind) {
    InstanceSet set;
    set.id = kind + 1;
    set.name = "glyph_" + shapes[static_cast<std::size_t> (kind)].name;
    const Eigen::Matrix4d reference_inverse =
        placements[static_cast<std::size_t> (kind)].matrix ().inverse ();
    for (int i = kind; i < p.num_glyphs; i += p.num_kinds) {
      Instance instance;
      instance.id = next_id++;
      instance.transform = placements[static_cast<std::size_t> (i)].matrix () * reference_inverse;
      instance.score = 1.0;
      id_of_glyph[static_cast<std::size_t> (i)] = static_cast<std::uint32_t> (instance.id);
      set.instances.push_back (instance);
    }
    truth.instance_sets.push_back (std::move (set));
  }
  std::vector<std::uint32_t> labels (glyph_of_point.size (), 0);
  for (std::size_t i = 0; i < labels.size (); ++i)
    if (glyph_of_point[i] >= 0)
      labels[i] = id_of_glyph[static_cast<std::size_t> (glyph_of_point[i])];

  auto& parameters = truth.parameters;
  parameters["kind"] = std::string ("relief");
  parameters["seed"] = static_cast<std::int64_t> (p.seed);
  parameters["num_points"] = static_cast<std::int64_t> (p.num_points);
  parameters["noise"] = p.noise;
  parameters["plane_size"] = p.plane_size;
  parameters["glyph_radius"] = p.glyph_radius;
  parameters["amplitude"] = p.amplitude;
  parameters["num_glyphs"] = static_cast<std::int64_t> (p.num_glyphs);
  parameters["num_kinds"] = static_cast<std::int64_t> (p.num_kinds);
  parameters["num_distractors"] = static_cast<std::int64_t> (p.num_distractors);
  parameters["mirror_fraction"] = p.mirror_fraction;
  parameters["gap"] = p.gap;
  parameters["jitter"] = p.jitter;
  parameters["derived_noise_sigma"] = sampling.noise_sigma;
  parameters["derived_grid_step"] =
      p.plane_size / std::max (1.0, std::round (std::sqrt (static_cast<double> (p.num_points))));

  finalizeGeneratedScene (scene, labels);
  return scene;
}

} // namespace pcl_symmetry
