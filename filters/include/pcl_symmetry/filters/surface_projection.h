#pragma once

/** \file surface_projection.h  Projection of points onto the surface a dense, noisy point set
  * samples: robust moving least squares with a weighted quadratic height field (the "quadratic
  * MLS approximation" of thesis ch. 2.9.2), made edge-aware by residual reweighting. */

#include <pcl_symmetry/features/point_kdtree.h>
#include <pcl_symmetry/filters/exports.h>

#include <Eigen/Core>

#include <vector>

namespace pcl_symmetry {

/** Parameters of projectOntoSurface (). */
struct PCL_SYMMETRY_FILTERS_EXPORT SurfaceProjectionOptions
{
  /** Support radius h of the MLS weight (1 - d^2 / h^2)^2 (metres, > 0). */
  double radius = 0.0;
  /** Neighbourhoods with fewer points than this within \a radius grow to this many nearest
    * points (>= 6). */
  int min_neighbours = 12;
  /** Height field degree: 1 (plane) or 2 (quadratic, the default). */
  int polynomial_order = 2;
  /** Residual scale sigma_r (metres, > 0): after a first plane fit, neighbour weights are
    * multiplied by exp (-(r / sigma_r)^2), r = distance to the current plane, so points of
    * another face (beyond an edge) stop pulling the fit. About 2.5 x the noise. */
  double residual_scale = 0.0;
  /** Reweighting iterations (>= 0; 0 = plain MLS), at most: a fit stops once its plane moves
    * by less than 1 % of residual_scale within the radius. */
  int iterations = 3;
  /** The second start is the plane of this many nearest points (>= 3): small enough to stay
    * on one face near an edge in a dense neighbourhood. */
  int initial_neighbours = 16;
};

/** One projected point. */
struct PCL_SYMMETRY_FILTERS_EXPORT SurfaceSample
{
  /** The projection (metres, frame of the tree's points). */
  Eigen::Vector3f point = Eigen::Vector3f::Zero ();
  /** Unit surface normal there (sign arbitrary). */
  Eigen::Vector3f normal = Eigen::Vector3f::UnitZ ();
  /** Weighted RMS distance of the neighbours to the fitted height field (metres). */
  float residual = 0.0f;
  /** Number of neighbours with a final weight above 0.1 of the largest. */
  int support = 0;
  /** false when the neighbourhood was degenerate (fewer than 3 points, or collinear). */
  bool valid = false;
};

/** \brief Project every query onto the MLS surface of the points of \a tree.
  *
  * Per query q: the neighbours within options.radius (at least options.min_neighbours nearest);
  * two starts, the MLS plane of all of them and the plane of the options.initial_neighbours
  * nearest, each refined by options.iterations reweighted plane fits (MLS weight times the
  * residual weight above); the plane keeping more weight wins. Then, with its final weights, a
  * height field of options.polynomial_order over that plane; q goes to the height field above
  * its foot point, the normal is the height field's. When q is one of the tree's points, it
  * counts for no plane's weight (it would vote for a plane through itself).
  *
  * Neighbourhoods of more than one sheet: when the winning plane keeps less than 3/4 of the
  * MLS weight (one noisy sheet keeps about 0.87 at sigma_r = 2.5 sigma) or q lies more than
  * sigma_r from it, the neighbourhood spans an edge or a step (or q is off the sheet), and
  * both starts can be a bevel across the edge that the reweighting does not leave: in a sparse
  * neighbourhood the nearest points of a query near an edge lie on both faces. Then 4 more
  * starts, small patches (a quarter of the neighbourhood) around points spread by farthest
  * point sampling from q, each refined to convergence (at most 20 fits). The sheet keeping the
  * most weight is the dominant one; when q is not within sigma_r of it, q goes to another
  * sheet that keeps it only if that sheet has at least 3 points of its own (points the sheets
  * keeping more weight do not explain: a bevel or a plane tilted through an off-sheet q has
  * none), else onto the dominant sheet as its outlier. The height field of such a
  * neighbourhood leaves q itself out (the quadratic would bend to q's own offset), and falls
  * back to the plane when it is more than sigma_r off the plane at q.
  *
  * \param[in] tree the surface samples (metres); at least 3 points
  * \param[in] queries the points to project (metres, same frame)
  * \param[in] options see SurfaceProjectionOptions
  * \return one sample per query, in query order; deterministic for any thread count.
  * \throws std::invalid_argument for an option out of range. */
PCL_SYMMETRY_FILTERS_EXPORT std::vector<SurfaceSample>
projectOntoSurface (const PointKdTree& tree, const std::vector<Eigen::Vector3f>& queries,
                    const SurfaceProjectionOptions& options);

/** \brief Resample the surface that projected points lie on: one sample per occupied voxel of
  * edge \a spacing (voxels aligned on the origin), the centroid of the valid \a projected
  * points in it projected again onto the surface of \a tree (projectOntoSurface () with
  * \a options). A sample is dropped when its fit residual exceeds \a max_residual or it moved
  * by more than \a spacing from the centroid (no single surface there).
  *
  * \param[in] tree the surface samples (metres); at least 3 points
  * \param[in] projected points already on the surface (invalid ones are skipped)
  * \param[in] spacing the voxel edge (metres, > 0): the target sample spacing
  * \param[in] max_residual the largest fit residual kept (metres)
  * \param[in] options the projection's parameters
  * \return the samples, in voxel order (x, then y, then z index); deterministic.
  * \throws std::invalid_argument when \a spacing is not positive or an option is out of
  *         range. */
PCL_SYMMETRY_FILTERS_EXPORT std::vector<SurfaceSample>
resampleSurface (const PointKdTree& tree, const std::vector<SurfaceSample>& projected,
                 double spacing, double max_residual, const SurfaceProjectionOptions& options);

/** \brief The noise of a point set: 1.4826 x the median distance of a point to the plane of its
  * \a k nearest neighbours (robust sigma), estimated on at most \a max_queries points taken at a
  * fixed stride. \return metres; 0 for fewer than \a k points. */
PCL_SYMMETRY_FILTERS_EXPORT double
estimateSurfaceNoise (const PointKdTree& tree, int k = 16, std::size_t max_queries = 4096);

} // namespace pcl_symmetry
