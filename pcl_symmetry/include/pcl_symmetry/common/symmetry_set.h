#pragma once

#include <pcl_symmetry/exports.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <variant>
#include <vector>

namespace pcl_symmetry {

/** \brief One occurrence of a repeated piece of geometry (thesis ch. 2.4.1: a subgraph
  * S_j^(i) and, after region growing, its points).
  *
  * The transform maps the instance set's reference frame (its urshape) onto this instance. It
  * is a similarity: rotation (possibly improper, det = -1, for mirrored copies) times a uniform
  * scale (1 for rigid symmetries), plus a translation. In memory it is expressed in the local,
  * recentred frame of the cloud the library works on (see SymmetrySet::offset); files store it
  * in the input file's coordinates.
  */
struct PCL_SYMMETRY_EXPORT Instance
{
  /** Global instance id, >= 1 and unique over the whole symmetry set; the value written to
    * labels.pcd for this instance's points (0 means "no instance"). */
  int id = 0;

  /** Urshape frame -> this instance, local frame. Identity for the reference instance. */
  Eigen::Matrix4d transform = Eigen::Matrix4d::Identity ();

  /** Matching quality (larger is better); its meaning is stated by the producing stage. */
  double score = 0.0;

  /** Indices into the input cloud of the points that belong to this instance. */
  std::vector<int> point_indices;

  /** Indices of the keypoints (features) of this instance, in correspondence order: the k-th
    * feature of every instance of a set is the same feature of the urshape; -1 where this
    * instance has no counterpart of that feature (it dropped out). May be empty. */
  std::vector<int> feature_indices;

  /** Per-point residuals (metres, local units), parallel to point_indices; empty if unknown. */
  std::vector<float> residuals;

  /** Number of points when point_indices were not loaded (files keep the count only). */
  std::size_t num_points = 0;

  /** \return true when the transform mirrors (det of its linear part < 0). */
  bool
  isReflection () const;

  /** \return the uniform scale of the transform (1 for a rigid motion). */
  double
  scale () const;
};

/** \brief A class of mutually similar instances (windows, doors, ...): S^(i). */
struct PCL_SYMMETRY_EXPORT InstanceSet
{
  /** Set id, >= 1, unique in the symmetry set. */
  int id = 0;
  /** Optional human-readable name ("window_a", ...); ground truth fills it, detectors may not. */
  std::string name;
  /** The instances; by convention the first is the reference (identity transform). */
  std::vector<Instance> instances;
};

/** A parameter value recorded with a result: what produced it, with which settings. */
using ParameterValue = std::variant<bool, std::int64_t, double, std::string>;

/** \brief The result of symmetry detection and the input of everything downstream: the whole
  * collection of instance sets found in one cloud (thesis ch. 2.4.1: the symmetry set S).
  *
  * Invariants (checked by validate()): set ids and instance ids are >= 1 and unique, instance
  * transforms are similarities, instances are disjoint (no point or feature index in two
  * instances), and indices are within the cloud.
  *
  * \code
  * pcl_symmetry::SymmetrySet symmetry = pcl_symmetry::readSymmetryFile ("out/symmetry.json");
  * for (const auto& set : symmetry.instance_sets)
  *   for (const auto& instance : set.instances)
  *     std::cout << set.id << "/" << instance.id << (instance.isReflection () ? " mirrored" : "")
  *               << "\n" << instance.transform << "\n";
  * \endcode
  */
class PCL_SYMMETRY_EXPORT SymmetrySet
{
public:
  std::vector<InstanceSet> instance_sets;

  /** Local frame = file coordinates - offset. Georeferenced inputs are recentred on reading so
    * that float precision suffices; the offset takes them back. */
  Eigen::Vector3d offset = Eigen::Vector3d::Zero ();

  /** Number of points of the cloud this symmetry set refers to (0 if unknown). */
  std::size_t num_input_points = 0;

  /** What made this result ("pcl_symmetry_detect", "pcl_symmetry_generate facade", ...). */
  std::string producer;

  /** The parameters used, by name. Written to symmetry.json. */
  std::map<std::string, ParameterValue> parameters;

  /** Stage timings in milliseconds, by stage name. The only non-deterministic part. */
  std::map<std::string, double> timings_ms;

  /** \return the total number of instances over all sets. */
  std::size_t
  numInstances () const;

  /** \return the instance with global id \a id, or nullptr. */
  const Instance*
  findInstance (int id) const;

  /** \return the set that holds the instance with global id \a id, or nullptr. */
  const InstanceSet*
  findSetOfInstance (int instance_id) const;

  /** \brief Per-point global instance ids (0 = none) for a cloud of \a num_points points,
    * from the instances' point_indices.
    * \throws std::out_of_range when an index is outside [0, num_points). */
  std::vector<std::uint32_t>
  labels (std::size_t num_points) const;

  /** \brief Fill every instance's point_indices (and num_points) from per-point labels, the
    * inverse of labels(). Labels that name no instance are an error.
    * \throws std::invalid_argument naming the first unknown label and its point index. */
  void
  assignPointsFromLabels (const std::vector<std::uint32_t>& labels);

  /** \brief Check the invariants listed in the class documentation.
    * \param[in] num_points the size of the cloud indices refer to; 0 skips the range check.
    * \return an empty string when valid, else a one-line description of the first problem
    *         ("instance_sets[1].instances[0].id: 3 is used twice"). */
  std::string
  validate (std::size_t num_points = 0) const;

  /** \brief The transform of \a instance expressed in file coordinates:
    * T_file = Translate(offset) * T_local * Translate(-offset). */
  Eigen::Matrix4d
  toFileFrame (const Eigen::Matrix4d& local_transform) const;

  /** \brief The inverse of toFileFrame(). */
  Eigen::Matrix4d
  toLocalFrame (const Eigen::Matrix4d& file_transform) const;
};

/** Tolerance on the entries of R^T R / s^2 - I (and of the last row) below which a matrix
  * counts as a similarity transform; loose enough for matrices written with 6 digits. */
constexpr double kTransformTolerance = 1e-5;

/** \brief The linear part of \a transform is a similarity: R^T R = s^2 I, s > 0, within \a tol
  * per entry (after dividing by s^2), and the last row is (0 0 0 1) within \a tol.
  * \param[out] why when not, a short reason ("last row is not 0 0 0 1"). */
PCL_SYMMETRY_EXPORT bool
isSimilarityTransform (const Eigen::Matrix4d& transform, double tol = kTransformTolerance,
                       std::string* why = nullptr);

} // namespace pcl_symmetry
