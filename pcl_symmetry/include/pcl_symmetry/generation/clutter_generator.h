#pragma once

#include <pcl_symmetry/exports.h>
#include <pcl_symmetry/generation/scene.h>

#include <cstddef>
#include <cstdint>

namespace pcl_symmetry {

/** \brief The parameters of generateClutter() (scene kind "none"). Lengths in metres. The
  * defaults match ReliefParameters, so that both scenes have the same size, sampling and
  * number of glyphs. */
struct PCL_SYMMETRY_EXPORT ClutterParameters
{
  /** Seed of the shapes, radii, placement, rotations, jitter and noise. */
  std::uint32_t seed = 1;
  /** Points wanted (n x n grid, n = round(sqrt(num_points))). 100 .. 50 000 000. */
  std::size_t num_points = 200000;
  /** Gaussian noise on z as a fraction of amplitude (0). 0 .. 2. */
  double noise = 0.0;
  /** Side of the square plane (12). */
  double plane_size = 12.0;
  /** Glyph support radii are drawn uniformly in [min_glyph_radius, max_glyph_radius]
    * (0.3 .. 0.5). */
  double min_glyph_radius = 0.3;
  double max_glyph_radius = 0.5;
  /** Height of a unit glyph feature (0.05). */
  double amplitude = 0.05;
  /** Number of glyphs, every one a different random shape (55 = the relief's 50 + 5). */
  int num_glyphs = 55;
  /** Minimum free space between glyph discs and to the border (0.1). */
  double gap = 0.1;
  /** Jitter of the sampling grid, as a fraction of its step (0.8). 0 .. 1. */
  double jitter = 0.8;

  /** \throws ParameterError "ClutterParameters::<name>: <why>". */
  void
  validate () const;
};

/** \brief The control scene: like generateRelief() but every glyph is a different random
  * shape (randomGlyph(): anisotropic bumps and ridges with random widths, weights and
  * positions) of a random radius and orientation, so that nothing repeats. A detector must
  * find nothing here; the truth has no instance sets and every label is 0.
  *
  * Note that generic low-level shapes (the plane itself, the flank of a bump) are always
  * locally self-similar; a detector is expected to reject such matches by its minimum
  * instance size, as it must on any real scan.
  *
  * \code
  * pcl_symmetry::GeneratedScene control = pcl_symmetry::generateClutter (pcl_symmetry::ClutterParameters ());
  * assert (control.truth.instance_sets.empty ());
  * \endcode
  * \throws ParameterError for invalid parameters or when the glyphs do not fit the plane. */
PCL_SYMMETRY_EXPORT GeneratedScene
generateClutter (const ClutterParameters& parameters);

} // namespace pcl_symmetry
