#pragma once

/** \file surfel_pyramid.h  A voxel pyramid of surfels (mean position and normal per cell) on
  * which the coarse scales of the multi-scale slippage analysis are evaluated. */

#include <pcl_symmetry/exports.h>

#include <Eigen/Core>

#include <vector>

namespace pcl_symmetry {

/** One level of a SurfelPyramid: the occupied cells of a grid, one surfel each. */
struct PCL_SYMMETRY_EXPORT SurfelLevel
{
  /** Edge of the cells (metres). */
  double cell_size = 0.0;
  /** Mean position of the points of each occupied cell (metres). */
  std::vector<Eigen::Vector3f> positions;
  /** Mean normal (unit length; sign-aligned to the cell's first point) of each cell. */
  std::vector<Eigen::Vector3f> normals;
  /** Number of input points in each cell. */
  std::vector<int> counts;
  /** Level 0 only: the input points of surfel s are members[first[s] .. first[s + 1]),
    * ascending (first has size () + 1 entries). Empty on the other levels. */
  std::vector<int> first;
  std::vector<int> members;

  std::size_t
  size () const
  {
    return positions.size ();
  }
};

/** \brief Average points and normals over nested grids: level l has cells of edge
  * cell_size * 2^l, all aligned on \a origin, so that each level-(l+1) cell is the union of
  * up to 8 level-l cells (exact, hierarchical aggregation).
  *
  * Averaging over cells makes the surfels' density uniform (one per cell whatever the
  * scanner's point density), which the slippage analysis wants, and cuts the cost of coarse
  * scales by 4x per level.
  *
  * \param[in] points input positions (metres, finite), n entries
  * \param[in] normals unit normals (finite), n entries; their signs do not matter
  * \param[in] origin grid origin (metres), at or below every point in x, y and z
  * \param[in] cell_size edge of the level-0 cells (metres, > 0)
  * \param[in] num_levels number of levels (>= 1)
  * \return the levels, finest first; empty when the grid would exceed 2^20 cells along an
  *         axis (cell_size too small for the extent). Deterministic: surfels are ordered by
  *         cell (z, y, x). */
PCL_SYMMETRY_EXPORT std::vector<SurfelLevel>
buildSurfelPyramid (const std::vector<Eigen::Vector3f>& points,
                    const std::vector<Eigen::Vector3f>& normals, const Eigen::Vector3d& origin,
                    double cell_size, int num_levels);

} // namespace pcl_symmetry
