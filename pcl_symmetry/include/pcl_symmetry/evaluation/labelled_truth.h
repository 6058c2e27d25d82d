#pragma once

/** \file labelled_truth.h  Ground truth from a scan whose points carry a class and an instance
  * label (per-point scalar columns), such as the labelled NUIST facade scans. */

#include <pcl_symmetry/common/symmetry_set.h>
#include <pcl_symmetry/exports.h>
#include <pcl_symmetry/io/scan.h>

#include <map>
#include <string>

namespace pcl_symmetry {

/** \brief Build the ground truth of a labelled scan: one InstanceSet per class of
  * \a class_names, one Instance per distinct instance label within that class.
  *
  * A point belongs to the instance (c, k) when its \a class_field value is c, a key of
  * \a class_names, and its \a instance_field value is k. Instance labels are numbered per class
  * (window 1 and door 1 are two instances); every distinct value is an instance, 0 and negative
  * values included. Classes that are not keys of \a class_names (a wall, clutter) belong to no
  * set. Points with a non-finite position are left out (a detector never labels them).
  *
  * The result, over the scan's cloud (point_indices into scan.cloud, in increasing order):
  *  - sets in increasing class value, set ids 1, 2, ... in that order, named by
  *    \a class_names; a listed class without any point gets no set;
  *  - instances of a set in increasing instance label; global instance ids 1, 2, ... over all
  *    sets in that order; num_points = point_indices.size ();
  *  - offset = scan.offset, num_input_points = scan.cloud->size (), producer
  *    "truthFromLabels <scan.path>", parameters "class_field", "instance_field" and
  *    "class.<value>" = name.
  *
  * \note The transforms between real instances are unknown: every transform is the identity.
  *       evaluateSymmetry () then still gives meaningful instance_recall, precision and
  *       set_purity, but its median_transform_error compares the predicted relative transforms
  *       with the identity (it comes out near the distance between instances): ignore it for
  *       truth built here. Per-set recall can be read from EvaluationResult::matches
  *       (true_set_id).
  *
  * \code
  * // NUIST facades: x y z intensity class instance -> column_3 .. column_5
  * const pcl_symmetry::Scan scan = pcl_symmetry::readScan ("building_1_facade_1_labelled.xyz");
  * const pcl_symmetry::SymmetrySet truth = pcl_symmetry::truthFromLabels (
  *     scan, "column_4", "column_5", {{1, "window"}, {2, "door"}});
  * const pcl_symmetry::EvaluationResult score =
  *     pcl_symmetry::evaluateSymmetry (truth, detected, local_xyz);
  * \endcode
  *
  * \param[in] scan the labelled scan (readScan ()); its scalar_fields hold the two labels
  * \param[in] class_field name of the class column ("column_4" for the NUIST text files)
  * \param[in] instance_field name of the instance column ("column_5" for NUIST)
  * \param[in] class_names class value -> set name, e.g. {{1, "window"}, {2, "door"}}
  * \throws InputError "<scan.path>: ..." when a field is missing (naming it and the fields
  *         the scan has), a field's length is not the number of points, or a class value (any
  *         point) or an instance value (points of listed classes) is not a finite integer
  *         (naming the point index). */
PCL_SYMMETRY_EXPORT SymmetrySet
truthFromLabels (const Scan& scan, const std::string& class_field,
                 const std::string& instance_field, const std::map<int, std::string>& class_names);

} // namespace pcl_symmetry
