#pragma once

/** \file reconstruction_error.h  How far a reconstruction (e.g. a decompressed cloud) is from
  * the input points it replaces, instance by instance, as nearest-point distances. */

#include <pcl_symmetry/common/symmetry_set.h>
#include <pcl_symmetry/filters/exports.h>

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace pcl_symmetry {

/** Nearest-point distances of one direction (metres, local units). */
struct PCL_SYMMETRY_FILTERS_EXPORT DistanceStatistics
{
  /** Points measured (finite points with a counterpart instance holding points). */
  std::size_t num_points = 0;
  double rms = 0.0;
  double max = 0.0;
};

/** Both directions of measureReconstructionError (). */
struct PCL_SYMMETRY_FILTERS_EXPORT ReconstructionError
{
  /** For every covered input point, the distance to the nearest reconstructed point of the
    * same instance: how well the reconstruction replaces the input. */
  DistanceStatistics input_to_output;
  /** For every reconstructed point, the distance to the nearest input point of the same
    * instance. Larger where the reconstruction fills holes of the input (occlusions). */
  DistanceStatistics output_to_input;
};

/** \brief Compare the covered points of an input with their reconstruction, matching
  * instances by global id.
  *
  * \param[in] input the input points (local frame)
  * \param[in] input_symmetry its instances (point_indices into \a input)
  * \param[in] output the reconstructed points, same local frame (same offset)
  * \param[in] output_symmetry its instances (point_indices into \a output)
  * \return the statistics; instances present on one side only are skipped.
  * \throws std::out_of_range when a point index is outside its cloud. */
PCL_SYMMETRY_FILTERS_EXPORT ReconstructionError
measureReconstructionError (const std::vector<Eigen::Vector3f>& input,
                            const SymmetrySet& input_symmetry,
                            const std::vector<Eigen::Vector3f>& output,
                            const SymmetrySet& output_symmetry);

} // namespace pcl_symmetry
