#pragma once

/** \file scale_space_mean_shift.h  Mean shift of a measure sampled on a surface at several
  * scales, in scale space (position x log2 scale): the modes become multi-scale keypoints. */

#include <pcl_symmetry/exports.h>
#include <pcl_symmetry/features/point_kdtree.h>

#include <Eigen/Core>

#include <vector>

namespace pcl_symmetry {

/** One scale of the samples: positions (in a kd-tree) with a measure each. */
struct PCL_SYMMETRY_EXPORT ScaleSpaceLevel
{
  /** Kd-tree over the sample positions (metres). Not owned. */
  const PointKdTree* tree = nullptr;
  /** One measure per sample, >= 0 or NaN (NaN and 0 carry no weight). Not owned. */
  const std::vector<float>* measure = nullptr;
  /** The scale eps of this level (metres); level l must have scale eps_0 * 2^l. */
  double scale = 0.0;
  /** Weight of every sample of the level. Equal weights for samples spaced at a fixed
    * fraction of their level's scale make a scale-invariant structure (a corner) drift to
    * the finest scale at which it exists (best localised); cell-area weights (m^2) would make
    * it drift to the coarsest. */
  double weight = 1.0;
};

/** A seed of the mean shift: sample \a index of level \a level. */
struct PCL_SYMMETRY_EXPORT ScaleSpaceSeed
{
  int level = 0;
  int index = 0;
};

/** A converged mode. */
struct PCL_SYMMETRY_EXPORT ScaleSpaceMode
{
  /** Position (metres); off the surface where it is curved (the weighted mean of samples). */
  Eigen::Vector3f position = Eigen::Vector3f::Zero ();
  /** Continuous level in [0, levels - 1]: the scale is eps_0 * 2^level. */
  double level = 0.0;
  /** Kernel density of the weighted measure at the mode (arbitrary unit; for ranking). */
  double density = 0.0;
  /** The seed it started from (index into the seeds). */
  int seed = 0;
};

struct PCL_SYMMETRY_EXPORT ScaleSpaceMeanShiftParameters
{
  /** Kernel radius in scale (octaves): Epanechnikov profile 1 - (dl / b)^2. Spatially the
    * radius is the mode's own scale eps_0 * 2^level, with the same profile. */
  double scale_bandwidth = 1.5;
  int max_iterations = 30;
  /** Stop when a step moves less than tolerance * eps (space) and tolerance octaves. */
  double tolerance = 1e-3;
  /** Modes closer than merge_distance * eps (eps: the smaller of their scales) in space
    * and scale_bandwidth / 1.5 octaves in scale are one: the denser survives. */
  double merge_distance = 0.5;

  /** OpenMP threads (0: OpenMP's default); the result does not depend on it. */
  int num_threads = 0;
};

/** \brief Run mean shift in (position, log2 scale) from every seed over the samples of all
  * \a levels, each weighted by measure x level weight x kernel; then merge modes that
  * converged together.
  *
  * \param[in] levels the scales, finest first (at least one)
  * \param[in] seeds starting samples (usually local maxima of the measure per level)
  * \param[in] parameters kernel and stopping rule
  * \return the merged modes, densest first (ties: lower seed index). */
PCL_SYMMETRY_EXPORT std::vector<ScaleSpaceMode>
scaleSpaceMeanShift (const std::vector<ScaleSpaceLevel>& levels,
                     const std::vector<ScaleSpaceSeed>& seeds,
                     const ScaleSpaceMeanShiftParameters& parameters = ScaleSpaceMeanShiftParameters ());

} // namespace pcl_symmetry
