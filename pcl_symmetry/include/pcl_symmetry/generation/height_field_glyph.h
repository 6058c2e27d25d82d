#pragma once

#include <pcl_symmetry/exports.h>

#include <Eigen/Core>

#include <random>
#include <string>
#include <vector>

namespace pcl_symmetry {

/** \brief An anisotropic Gaussian bump of a glyph, in glyph units (the support disc has
  * radius 1). height = weight * exp(-(a^2 / sigma_major^2 + b^2 / sigma_minor^2) / 2) where
  * (a, b) are the offsets from \a centre along the axes rotated by \a angle (radians). */
struct PCL_SYMMETRY_EXPORT GlyphBump
{
  Eigen::Vector2d centre = Eigen::Vector2d::Zero ();
  double sigma_major = 0.1;
  double sigma_minor = 0.1;
  double angle = 0.0;
  double weight = 1.0;
};

/** \brief A ridge of a glyph: a Gaussian profile of width \a sigma around the segment
  * start -> end, in glyph units. height = weight * exp(-d^2 / (2 sigma^2)), d = distance to
  * the segment. */
struct PCL_SYMMETRY_EXPORT GlyphRidge
{
  Eigen::Vector2d start = Eigen::Vector2d::Zero ();
  Eigen::Vector2d end = Eigen::Vector2d::Zero ();
  double sigma = 0.05;
  double weight = 1.0;
};

/** \brief A height-field glyph, the "sketched face" of the thesis's synthetic benchmark
  * (ch. 2.8): a sum of bumps and ridges on the unit disc, faded to zero at the rim by the
  * taper (1 - r^4)^2 so that it blends into the plane with a continuous slope.
  *
  * Heights are in units of the glyph's amplitude (features peak near 1) and coordinates in
  * units of the glyph's radius. The three built-in kinds (glyphKind()) are neither rotation
  * nor mirror symmetric, so a placement's rotation angle and mirror flag are well defined.
  *
  * \code
  * const pcl_symmetry::GlyphShape face = pcl_symmetry::glyphKind (0);
  * double h = face.height (Eigen::Vector2d (-0.32, 0.28));  // on the left eye: about 0.9
  * \endcode
  */
struct PCL_SYMMETRY_EXPORT GlyphShape
{
  std::string name;
  std::vector<GlyphBump> bumps;
  std::vector<GlyphRidge> ridges;

  /** \return the height at \a uv (glyph units); 0 outside the unit disc. */
  double
  height (const Eigen::Vector2d& uv) const;
};

/** \return the number of built-in glyph kinds (3). */
PCL_SYMMETRY_EXPORT int
numGlyphKinds ();

/** \brief A built-in glyph: 0 "face" (two unequal eyes, a slanted nose, a lopsided mouth),
  * 1 "flag" (an L of two unequal ridges and an elongated dot), 2 "triad" (three unequal
  * bumps and a short ridge). \throws ParameterError for another \a kind. */
PCL_SYMMETRY_EXPORT GlyphShape
glyphKind (int kind);

/** \brief A random one-off glyph (2-5 anisotropic bumps of widths 0.07 .. 0.18, 0-2 ridges of
  * widths 0.07 .. 0.11, random weights, positions and orientations), for
  * distractors and for the no-repetition control scene. Named "random". */
PCL_SYMMETRY_EXPORT GlyphShape
randomGlyph (std::mt19937& rng);

} // namespace pcl_symmetry
