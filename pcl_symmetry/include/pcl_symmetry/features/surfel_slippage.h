#pragma once

/** \file surfel_slippage.h  The slippage uniqueness of every surfel of one pyramid level, and
  * its local maxima: one scale of the multi-scale keypoint detector. */

#include <pcl_symmetry/exports.h>
#include <pcl_symmetry/features/point_kdtree.h>
#include <pcl_symmetry/features/surfel_pyramid.h>

#include <vector>

namespace pcl_symmetry {

/** \brief For each surfel of \a level, the uniqueness lambda_min / lambda_max of the slippage
  * matrix (slippageMatrix (), centred on the neighbourhood and scaled by \a radius) of the
  * surfels within \a radius of it, each counted once (density normalised).
  *
  * \param[in] level the surfels (positions and unit normals, metres)
  * \param[in] tree kd-tree over level.positions
  * \param[in] radius the scale eps (metres, > 0)
  * \param[in] min_neighbors fewer surfels than this in the ball (itself included) give NaN
  * \param[in] num_threads OpenMP threads (0: OpenMP's default); the result does not depend on it
  * \return level.size () values in [0, 1], or NaN. */
PCL_SYMMETRY_EXPORT std::vector<float>
surfelUniqueness (const SurfelLevel& level, const PointKdTree& tree, double radius,
                  int min_neighbors, int num_threads = 0);

/** \brief The surfels whose \a measure is at least \a min_measure and larger than that of
  * every other surfel within \a radius (ties: the lower index wins); NaN never wins.
  *
  * \param[in] tree kd-tree over the level's surfel positions (metres)
  * \param[in] measure one value per surfel (NaN allowed)
  * \param[in] radius suppression radius (metres)
  * \param[in] min_measure threshold on the measure
  * \param[in] num_threads OpenMP threads (0: OpenMP's default)
  * \return the surfel indices, ascending. */
PCL_SYMMETRY_EXPORT std::vector<int>
measureMaxima (const PointKdTree& tree, const std::vector<float>& measure, double radius,
               float min_measure, int num_threads = 0);

} // namespace pcl_symmetry
