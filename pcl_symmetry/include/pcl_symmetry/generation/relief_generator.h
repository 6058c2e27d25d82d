#pragma once

#include <pcl_symmetry/exports.h>
#include <pcl_symmetry/generation/scene.h>

#include <cstddef>
#include <cstdint>

namespace pcl_symmetry {

/** \brief The parameters of generateRelief(). Lengths in metres. */
struct PCL_SYMMETRY_EXPORT ReliefParameters
{
  /** Seed of the placement, rotations, mirror flags, distractor shapes, jitter and noise. */
  std::uint32_t seed = 1;
  /** Points wanted (the grid is n x n, n = round(sqrt(num_points))). 100 .. 50 000 000. */
  std::size_t num_points = 200000;
  /** Standard deviation of the Gaussian noise on z, as a fraction of amplitude (0; the
    * thesis also uses 0.1). 0 .. 2. */
  double noise = 0.0;
  /** Side of the square plane (12). */
  double plane_size = 12.0;
  /** Radius of a glyph's support disc (0.5). */
  double glyph_radius = 0.5;
  /** Height of a unit glyph feature (0.05). */
  double amplitude = 0.05;
  /** Number of repeated glyphs (50), distributed over the kinds in turn. >= num_kinds. */
  int num_glyphs = 50;
  /** Number of glyph kinds used (3: face, flag, triad). 1 .. 3. */
  int num_kinds = 3;
  /** One-off random glyphs (label 0) (5). >= 0. */
  int num_distractors = 5;
  /** Probability that a repeated glyph is mirrored (0.3); the first of each kind never is,
    * and when the fraction is > 0 every kind with 2+ glyphs gets at least one mirrored. */
  double mirror_fraction = 0.3;
  /** Minimum free space between glyph discs and to the plane's border (0.1). */
  double gap = 0.1;
  /** Jitter of the sampling grid, as a fraction of its step (0.8). 0 .. 1. */
  double jitter = 0.8;

  /** \throws ParameterError "ReliefParameters::<name>: <why>". */
  void
  validate () const;
};

/** \brief A plane with embossed height-field glyphs: the thesis's synthetic faces benchmark
  * (ch. 2.8).
  *
  * num_glyphs glyphs of num_kinds kinds (glyphKind()) at random non-overlapping positions,
  * with random in-plane rotations, some mirrored, plus num_distractors one-off random glyphs.
  * The plane [0, plane_size]^2 (z = 0) is sampled on a jittered grid; z gets Gaussian noise
  * of noise * amplitude; normals are those of the noise-free surface.
  *
  * Ground truth: one instance set per kind ("glyph_face", "glyph_flag", "glyph_triad"), one
  * instance per glyph holding the points whose footprint (x, y) lies in the glyph's support
  * disc; transforms map the first glyph of the kind onto each (rotation about z and
  * translation in the plane, times a mirror for mirrored glyphs: det = -1). Distractor and
  * plain-plane points are 0.
  *
  * \code
  * pcl_symmetry::ReliefParameters parameters;
  * parameters.noise = 0.1;  // 10 % of the amplitude, as in the thesis
  * pcl_symmetry::GeneratedScene scene = pcl_symmetry::generateRelief (parameters);
  * \endcode
  * \throws ParameterError for invalid parameters or when the glyphs do not fit the plane. */
PCL_SYMMETRY_EXPORT GeneratedScene
generateRelief (const ReliefParameters& parameters);

} // namespace pcl_symmetry
