#pragma once

/** \file instance_set_growth.h  (private) Growing one instance set from a seed edge (thesis
  * ch. 2.4.5): instance expansion, feature expansion, instance search. */

#include "matching_context.h"

#include <pcl_symmetry/matching/match_result.h>

#include <random>

namespace pcl_symmetry {
namespace matching_detail {

/** \brief Grow an instance set from the edge graph->edges ()[seed_edge] among the free nodes
  * of \a occupancy.
  * \return true and the set in \a set when it has at least min_instances instances of at least
  *   min_features features each; its nodes are then claimed in \a occupancy (the caller marks
  *   them used). false otherwise (claims are dropped at the next newEpoch ()). */
bool
growInstanceSet (const Context& context, int seed_edge, Occupancy& occupancy, std::mt19937& rng,
                 MatchedSet& set);

/** \brief The free node that best corresponds to \a feature under \a transform: within the
  * position tolerance of the transformed position, normal and descriptor within tolerance,
  * smallest mean normalised term (ties by index); -1 when there is none. \a feature itself is
  * never returned; with \a require_free only free nodes are considered. */
int
findCounterpart (const Context& context, const Occupancy& occupancy, bool require_free,
                 int feature, const Eigen::Matrix4d& transform);

} // namespace matching_detail
} // namespace pcl_symmetry
