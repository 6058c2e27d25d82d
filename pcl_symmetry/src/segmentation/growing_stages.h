#pragma once

/** \file growing_stages.h  (private) The stages of growSymmetricRegions, one file each. */

#include "growing_context.h"

#include <pcl_symmetry/segmentation/symmetric_region_growing.h>

#include <vector>

namespace pcl_symmetry {
namespace growing_detail {

/** Ch. 2.4.5, ICP verification, before growing: refine each non-reference instance's transform
  * by ICP of the data around the reference's seeds onto the data around its own, and take the
  * mirror image of the transform where the seeds leave the handedness open and the mirror
  * explains clearly more (RegionGrowingParameters::align_seeds). */
void
alignSeeds (Context& context);

/** Ch. 2.4.5, after alignSeeds (): drop the instances with fewer than verify_below_seeds seeds
  * whose reference surface near the seeds does not lie distinctly on the data around their
  * own seeds; sets left with one instance are cleared. \return how many were dropped. */
std::size_t
checkWeakInstances (Context& context);

/** Ch. 2.5: grow every instance point by point from its seeds; fills context.labels.
  * \return false when \a progress cancelled. */
bool
growPointWise (Context& context, const GrowingProgress& progress);

/** Ch. 2.6: grow every instance set cell by cell on a grid over its urshape; fills
  * context.labels. \return false when \a progress cancelled. */
bool
growOnGrid (Context& context, const GrowingProgress& progress);

/** What the pairwise ICP of refineTransforms () aligns. */
enum class RefinementReach
{
  /** The grown regions alone. After the first pass, where the regions are still small, the
    * data around them is mostly what no instance agrees on yet (generated facades and reliefs,
    * seed 2, with the surroundings in both passes: recall 0.58 -> 0.53 at 250k points, 0.89 ->
    * 0.84 at 1M, relief coverage 78 -> 73 %). */
  regions,
  /** The regions and the data within twice the distance tolerance around them. After the
    * second pass: where a transform is still off, the region grew without the pieces that
    * disagreed (a window's far jamb), and those are the ones that tell the slide along the
    * wall (1M-point facade, seed 2: median transform error 6.8 -> 2.3 mm against the regions
    * alone). */
  surroundings
};

/** Ch. 2.5, "Improving the accuracy": a mirrored instance takes the proper motion (the set's
  * most common linear part) when that explains its region at least 90 % as well (mirror-
  * symmetric pieces, windows, match both ways); then every non-reference instance's transform
  * is re-estimated by a pose graph over pairwise point-to-plane ICP of the regions (with the
  * data within reach around them, see RefinementReach) onto the set's reference and the
  * nearest instances. */
void
refineTransforms (Context& context, RefinementReach reach);

/** Ch. 2.4.5, after the first pass and the refinement: stop growing every set that repeats a
  * larger set's symmetry inside the larger set's pattern (its instances lie there and its
  * motions are the larger set's), freeing its points of \a region (per instance, from the
  * first pass) for the second pass. \return how many sets were removed. */
std::size_t
removeNestedSets (Context& context, const std::vector<std::vector<int>>& region);

/** Ch. 2.4.5, second stage, after the first pass: add to each set the instances the matching
  * missed, where a composition T_a T_b^-1 T_c of its members maps the reference's \a region
  * (per instance, from the first pass) onto free data as well as its members do. New
  * instances are appended to context.instances and their set's members.
  * \return how many were added. */
std::size_t
completeSets (Context& context, const std::vector<std::vector<int>>& region);

/** Per point: median point-to-plane distance of its images in (up to 6) other instances of
  * its set to the data there; NaN for unlabelled points. */
std::vector<float>
pointResiduals (const Context& context);

} // namespace growing_detail
} // namespace pcl_symmetry
