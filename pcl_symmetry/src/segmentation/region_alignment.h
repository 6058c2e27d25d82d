#pragma once

/** \file region_alignment.h  (private) What the transform stages share: point-to-plane ICP of
  * one instance's points onto another's, and the share of points a map explains. */

#include "growing_context.h"

#include <Eigen/Geometry>

#include <cstddef>
#include <vector>

namespace pcl_symmetry {
namespace growing_detail {

/** Every ceil (size / max_points)-th entry of \a region: at most \a max_points, spread evenly. */
std::vector<int>
subsample (const std::vector<int>& region, std::size_t max_points);

/** The points (indices into context.points) within \a radius of any of \a seeds, ascending. */
std::vector<int>
neighbourhood (const Context& context, const std::vector<int>& seeds, float radius);

/** What alignRegion () saw at its last step: the information of its pairs (A^T A of the
  * point-to-plane residuals, 6 x 6, for a twist about \a centre: rotation first) and the
  * centre (the centroid of the source as mapped on entry, metres). */
struct AlignmentInformation
{
  Eigen::Matrix<double, 6, 6> hessian = Eigen::Matrix<double, 6, 6>::Zero ();
  Eigen::Vector3d centre = Eigen::Vector3d::Zero ();
};

/** \brief Point-to-plane ICP of \a source (indices into context.points, mapped by \a map) onto
  * \a target, pairing a source point with its nearest target point within \a max_distance
  * whose normal agrees within the normal tolerance. Damped (Levenberg), so directions the
  * geometry does not constrain stay put.
  * \param[out] ok whether there were enough pairs (10) for a step
  * \param[out] information when given, what the last step saw (for a pose graph)
  * \return the correction to apply after \a map (identity when not ok). */
Eigen::Affine3f
alignRegion (const Context& context, const std::vector<int>& source, const std::vector<int>& target,
             const Eigen::Affine3f& map, float max_distance, bool& ok,
             AlignmentInformation* information = nullptr);

/** \brief alignRegion () coarse to fine: pairing within half the feature \a scale, then
  * halving down to 2 x the distance tolerance.
  * \return the aligned map; \a map when ICP had too few pairs or moved the image of \a anchor
  * (the seeds' centre, in the frame of \a source, before \a map) by more than half the scale:
  * the matched features are that close already, and a repeated neighbour is not. */
Eigen::Affine3f
alignCoarseToFine (const Context& context, const std::vector<int>& source, const std::vector<int>& target,
                   const Eigen::Affine3f& map, float scale, const Eigen::Vector3f& anchor);

/** Share of \a source (mapped by \a map) that lands within the distance tolerance of a point
  * of \a tree (over \a target) with a normal within the normal tolerance. */
double
inlierShare (const Context& context, const std::vector<int>& source, const std::vector<int>& target,
             const PointKdTree& tree, const Eigen::Affine3f& map);

/** Mean squared point-to-plane distance of \a source (mapped by \a map) to its nearest point of
  * \a tree (over \a target), each distance capped at the distance tolerance (also where the
  * nearest point is farther than twice it): how closely a map lays one instance's surface on
  * another's, finer than inlierShare () on shallow relief. */
double
cappedResidual (const Context& context, const std::vector<int>& source, const std::vector<int>& target,
                const PointKdTree& tree, const Eigen::Affine3f& map);

/** How \a source, mapped by \a map, lies on the data of \a tree (over \a target), holes aside:
  * the share of its points with data within twice the distance tolerance (covered), and over
  * those, the share of inliers (inlierShare ()'s test) and the capped residual. */
struct DataFit
{
  double covered = 0.0;
  double share = 0.0;
  double residual = 0.0;
};
DataFit
fitToData (const Context& context, const std::vector<int>& source, const std::vector<int>& target,
           const PointKdTree& tree, const Eigen::Affine3f& map);

/** The best capped residual (fitToData ()) of \a map shifted by \a shift along the surface,
  * one step each way along two directions normal to \a normal (in the target's frame): a
  * pattern that fits clearly worse shifted is distinct, a plain wall fits anywhere. */
double
shiftedResidual (const Context& context, const std::vector<int>& source, const std::vector<int>& target,
                 const PointKdTree& tree, const Eigen::Affine3f& map, const Eigen::Vector3f& normal, float shift);

/** The motions of the reference onto itself that \a seeds cannot rule out, beside the
  * identity, when the seeds lie on a line (within the distance tolerance): with n the seeds'
  * mean normal across the line, the reflection in the plane of the line and n, the half turn
  * about n through the seeds' centre (the features' ends swapped), and their product, the
  * reflection in the plane across the line. Reflections only when \a reflections. None when the
  * seeds span a plane (then they fix the motion), unless \a on_line_only is false: then the
  * line is the seeds' principal direction, and the motions map the seeds only roughly onto
  * themselves (a start for ICP where a few features were matched loosely, as a mirrored glyph's
  * three bumps by a proper motion). */
std::vector<Eigen::Affine3f>
seedAmbiguities (const Context& context, const std::vector<int>& seeds, bool reflections,
                 bool on_line_only = true);

} // namespace growing_detail
} // namespace pcl_symmetry
