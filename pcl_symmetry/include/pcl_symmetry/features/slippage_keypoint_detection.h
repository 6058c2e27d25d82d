#pragma once

/** \file slippage_keypoint_detection.h  The non-template core of SlippageKeypoint: multi-scale
  * slippage analysis on a surfel pyramid and mean shift in scale space, on plain arrays. */

#include <pcl_symmetry/exports.h>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace pcl_symmetry {

struct PCL_SYMMETRY_EXPORT SlippageKeypointParameters
{
  /** eps_1 (metres); 0: spacing_factor x the median point spacing. */
  double smallest_scale = 0.0;
  /** eps_1 / median spacing when smallest_scale is 0: at 8 an eps_1 ball holds ~200 points,
    * ~50 surfels. */
  double spacing_factor = 8.0;
  /** k: scales eps_1 .. eps_k = 2^(k-1) eps_1. */
  int num_scales = 4;
  /** Surfel cell edge at scale eps_i: cell_fraction x eps_i (~50 surfels per ball). */
  double cell_fraction = 0.25;
  /** Fewer surfels in an eps_i ball give NaN there. */
  int min_neighbors = 10;
  /** Keypoints need uniqueness >= min_measure at their own scale. */
  float min_measure = 0.01f;
  /** OpenMP threads (0: OpenMP's default); the result does not depend on it. */
  int num_threads = 0;
};

struct PCL_SYMMETRY_EXPORT SlippageKeypointResult
{
  /** The scales eps_1 .. eps_k used (metres); empty on failure. */
  std::vector<double> scales;
  /** The keypoints: indices into the input arrays (ascending, distinct) ... */
  std::vector<int> indices;
  /** ... their scale eps(k_i) (metres, continuous in [eps_1, eps_k]) ... */
  std::vector<float> keypoint_scales;
  /** ... and uniqueness at that scale. */
  std::vector<float> measures;
  /** Why it failed, when scales is empty (for the caller's PCL_ERROR). */
  std::string error;
};

/** \brief Multi-scale slippage keypoints (Bokeloh et al. 2008, thesis ch. 2.3.1).
  *
  * 1. eps_1 from the median point spacing unless given; eps_{i+1} = 2 eps_i.
  * 2. Surfel pyramid (buildSurfelPyramid ()) with cells cell_fraction x eps_i, aligned on the
  *    bounding box minimum, so that scale i is analysed on ~50 density-normalised surfels per
  *    ball whatever i (the coarse scales cost 4x less each, instead of 4x more).
  * 3. Uniqueness (lambda_min / lambda_max of the slippage matrix) of every surfel at its
  *    level's scale (surfelUniqueness ()).
  * 4. Seeds: local maxima of the uniqueness within eps_i / 2 per level, >= min_measure.
  * 5. Mean shift in (position, log2 scale) over all levels (scaleSpaceMeanShift ()), samples
  *    weighted by uniqueness (equal weight per sample: scale-invariant structures settle at
  *    the finest scale where they exist); merged modes.
  * 6. Each mode snaps to the nearest input point (its index is the keypoint), scale =
  *    eps_1 2^level of the mode; modes with uniqueness < min_measure at their scale, or
  *    snapping to an input point already taken, are dropped.
  *
  * \param[in] points finite positions (metres), n entries
  * \param[in] normals finite unit normals, n entries (signs do not matter)
  * \param[in] parameters see SlippageKeypointParameters
  * \return the keypoints; scales empty and error set when the input cannot be analysed
  *         (empty, sizes differ, no spacing, grid too fine for the extent). */
PCL_SYMMETRY_EXPORT SlippageKeypointResult
detectSlippageKeypoints (const std::vector<Eigen::Vector3f>& points,
                         const std::vector<Eigen::Vector3f>& normals,
                         const SlippageKeypointParameters& parameters);

} // namespace pcl_symmetry
