#pragma once

/** \file pixel_grid_motion.h  The motions of the pixel grid (quarter turns, mirrors,
  * whole-pixel shifts), under which copies of a drawing are exact: snapping a fitted motion to
  * one, and refining it on the pixels (internal to the image detector). */

#include <pcl_symmetry/image/pixel_region_growing.h>

#include <Eigen/Core>

#include <array>
#include <vector>

namespace pcl_symmetry {
namespace detail {

/** \brief The 2 x 2 linear parts of the grid's motions: the 4 quarter turns (counter-clockwise
  * in (u, v)), followed by them mirrored (u -> -u first) when \a mirrors. */
std::vector<Eigen::Matrix2d>
gridTurns (bool mirrors);

/** \brief \a motion (3 x 3, homogeneous (u, v)) snapped to the nearest motion of the pixel
  * grid when its rotation is within 5 degrees of a quarter turn (else unchanged): a copy of a
  * pixel image under such a turn maps pixel centres onto pixel centres, so the translation,
  * refitted on the corner pairs (\a from -> \a to; none: \a motion's own) under the snapped
  * turn, is rounded. */
Eigen::Matrix3d
snapToPixelGrid (const Eigen::Matrix3d& motion, const std::vector<Eigen::Vector2d>& from,
                 const std::vector<Eigen::Vector2d>& to);

/** \brief The pixels (v * width + u) within \a radius (Chebyshev) of any of \a seeds ((u, v)),
  * inside the image, sorted and distinct. */
std::vector<int>
pixelsNearSeeds (const std::vector<std::array<int, 2>>& seeds, int radius, int width, int height);

/** \brief The grid motion that maps \a pixels of the first instance best onto its copy
  * (PixelRegionGrowing::agreements): \a motion, or one that sends \a centre within \a reach
  * pixels (Chebyshev) of \a target under any quarter turn (and mirror, when \a mirrors).
  *
  * The matcher's corners fix a motion only up to a pixel or two, and a symbol that is nearly
  * symmetric (a resistor's zigzag, which a mirror maps onto itself shifted by a pixel, and a
  * shift by one tooth onto most of itself; an op-amp, which a mirror changes only in its '+')
  * has corner constellations that fit a wrong motion as well as the right one: its pixels tell
  * them apart. Pass the centroids of the corners both instances have as \a centre and
  * \a target: a wrong motion may pair the corners wrongly, but their centroids still
  * correspond.
  *
  * Near motions (within 2 pixels) are scored first; when the best of them agrees on all the
  * ink among \a pixels, which no motion can beat, the search stops there. Else every motion
  * within \a reach is scored on every fourth pixel, and the best 16 of them on all.
  *
  * \param[out] agreement the chosen motion's agreement
  * \return \a motion unless another agrees strictly better */
Eigen::Matrix3d
refineOnPixelGrid (const PixelRegionGrowing& growing, const std::vector<int>& pixels,
                   const Eigen::Matrix3d& motion, const Eigen::Vector2d& centre,
                   const Eigen::Vector2d& target, int reach, bool mirrors, long& agreement);

} // namespace detail
} // namespace pcl_symmetry
