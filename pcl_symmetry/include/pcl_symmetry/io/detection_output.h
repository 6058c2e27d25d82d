#pragma once

#include <pcl_symmetry/common/symmetry_set.h>
#include <pcl_symmetry/exports.h>
#include <pcl_symmetry/io/scan.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstdint>
#include <string>
#include <vector>

namespace pcl_symmetry {

/** \brief The output contract of every detection app (README, "Output formats"):
  * DIR/symmetry.json and DIR/labels.pcd.
  *
  * labels.pcd is a binary pcl::PointXYZL cloud with exactly the input's points in input order,
  * x y z in the input's (file) coordinates and label = the global instance id of the point,
  * 0 for none. Both files are written atomically; \a dir is created when missing.
  *
  * \param[in] dir output directory
  * \param[in] points the input cloud in the local frame (symmetry.offset takes it back to file
  *            coordinates); any PCL point type with x y z.
  * \param[in] symmetry the result; its point_indices give the labels.
  * \throws OutputError (directory, writing) or std::invalid_argument (an invalid symmetry set,
  *         e.g. indices beyond the cloud; the message names the field). */
PCL_SYMMETRY_EXPORT void
writeDetectionOutput (const std::string& dir, const pcl::PointCloud<pcl::PointXYZ>& points,
                      const SymmetrySet& symmetry);

/** \brief Overload for a Scan (its cloud and offset; symmetry.offset must equal scan.offset). */
PCL_SYMMETRY_EXPORT void
writeDetectionOutput (const std::string& dir, const Scan& scan, const SymmetrySet& symmetry);

/** \brief A detection result read back: the symmetry set with point_indices filled from the
  * labels, and the labelled cloud (file coordinates). */
struct PCL_SYMMETRY_EXPORT DetectionOutput
{
  SymmetrySet symmetry;
  pcl::PointCloud<pcl::PointXYZL> labels;
};

/** \brief Read DIR/symmetry.json and DIR/labels.pcd and check that they agree (every label
  * names an instance of the file; sizes match num_input_points when that is recorded).
  * \throws InputError naming the file and the problem. */
PCL_SYMMETRY_EXPORT DetectionOutput
readDetectionOutput (const std::string& dir);

} // namespace pcl_symmetry
