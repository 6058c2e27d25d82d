#include <pcl_symmetry/common/symmetry_set.h>

#include <Eigen/LU>

#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

namespace pcl_symmetry {

bool
Instance::isReflection () const
{
  return transform.topLeftCorner<3, 3> ().determinant () < 0.0;
}

double
Instance::scale () const
{
  return std::cbrt (std::abs (transform.topLeftCorner<3, 3> ().determinant ()));
}

std::size_t
SymmetrySet::numInstances () const
{
  std::size_t count = 0;
  for (const auto& set : instance_sets)
    count += set.instances.size ();
  return count;
}

const Instance*
SymmetrySet::findInstance (int id) const
{
  for (const auto& set : instance_sets)
    for (const auto& instance : set.instances)
      if (instance.id == id)
        return &instance;
  return nullptr;
}

const InstanceSet*
SymmetrySet::findSetOfInstance (int instance_id) const
{
  for (const auto& set : instance_sets)
    for (const auto& instance : set.instances)
      if (instance.id == instance_id)
        return &set;
  return nullptr;
}

std::vector<std::uint32_t>
SymmetrySet::labels (std::size_t num_points) const
{
  std::vector<std::uint32_t> result (num_points, 0u);
  for (const auto& set : instance_sets)
    for (const auto& instance : set.instances)
      for (const int index : instance.point_indices) {
        if (index < 0 || static_cast<std::size_t> (index) >= num_points) {
          std::ostringstream message;
          message << "instance " << instance.id << ": point index " << index
                  << " is outside the cloud of " << num_points << " points";
          throw std::out_of_range (message.str ());
        }
        result[index] = static_cast<std::uint32_t> (instance.id);
      }
  return result;
}

void
SymmetrySet::assignPointsFromLabels (const std::vector<std::uint32_t>& labels)
{
  std::unordered_map<std::uint32_t, Instance*> by_id;
  for (auto& set : instance_sets)
    for (auto& instance : set.instances) {
      instance.point_indices.clear ();
      instance.residuals.clear ();
      by_id[static_cast<std::uint32_t> (instance.id)] = &instance;
    }
  for (std::size_t i = 0; i < labels.size (); ++i) {
    if (labels[i] == 0)
      continue;
    const auto found = by_id.find (labels[i]);
    if (found == by_id.end ()) {
      std::ostringstream message;
      message << "point " << i << " has label " << labels[i]
              << ", which is not an instance id of the symmetry set";
      throw std::invalid_argument (message.str ());
    }
    found->second->point_indices.push_back (static_cast<int> (i));
  }
  for (auto& entry : by_id)
    entry.second->num_points = entry.second->point_indices.size ();
}

namespace {

std::string
instanceField (std::size_t set_index, std::size_t instance_index, const char* field)
{
  std::ostringstream path;
  path << "instance_sets[" << set_index << "].instances[" << instance_index << "]." << field;
  return path.str ();
}

} // namespace

std::string
SymmetrySet::validate (std::size_t num_points) const
{
  std::set<int> set_ids, instance_ids;
  std::set<int> used_points, used_features;
  for (std::size_t s = 0; s < instance_sets.size (); ++s) {
    const InstanceSet& set = instance_sets[s];
    std::ostringstream set_path;
    set_path << "instance_sets[" << s << "].id";
    if (set.id < 1)
      return set_path.str () + ": " + std::to_string (set.id) + " is not >= 1";
    if (!set_ids.insert (set.id).second)
      return set_path.str () + ": " + std::to_string (set.id) + " is used twice";
    for (std::size_t i = 0; i < set.instances.size (); ++i) {
      const Instance& instance = set.instances[i];
      if (instance.id < 1)
        return instanceField (s, i, "id") + ": " + std::to_string (instance.id) +
               " is not >= 1";
      if (!instance_ids.insert (instance.id).second)
        return instanceField (s, i, "id") + ": " + std::to_string (instance.id) +
               " is used twice";
      std::string why;
      if (!isSimilarityTransform (instance.transform, kTransformTolerance, &why))
        return instanceField (s, i, "transform") + ": " + why;
      if (!instance.residuals.empty () &&
          instance.residuals.size () != instance.point_indices.size ())
        return instanceField (s, i, "residuals") + ": " +
               std::to_string (instance.residuals.size ()) + " residuals for " +
               std::to_string (instance.point_indices.size ()) + " points";
      for (const int index : instance.point_indices) {
        if (index < 0 || (num_points > 0 && static_cast<std::size_t> (index) >= num_points))
          return instanceField (s, i, "point_indices") + ": " + std::to_string (index) +
                 " is outside the cloud of " + std::to_string (num_points) + " points";
        if (!used_points.insert (index).second)
          return instanceField (s, i, "point_indices") + ": point " + std::to_string (index) +
                 " belongs to two instances";
      }
      for (const int index : instance.feature_indices) {
        if (index == -1)
          continue; // this urshape feature has no counterpart in this instance
        if (index < 0)
          return instanceField (s, i, "feature_indices") + ": " + std::to_string (index) +
                 " is negative (only -1, \"no counterpart\", is allowed)";
        if (!used_features.insert (index).second)
          return instanceField (s, i, "feature_indices") + ": feature " +
                 std::to_string (index) + " belongs to two instances";
      }
    }
  }
  return {};
}

Eigen::Matrix4d
SymmetrySet::toFileFrame (const Eigen::Matrix4d& local_transform) const
{
  Eigen::Matrix4d to_file = Eigen::Matrix4d::Identity ();
  to_file.topRightCorner<3, 1> () = offset;
  Eigen::Matrix4d to_local = Eigen::Matrix4d::Identity ();
  to_local.topRightCorner<3, 1> () = -offset;
  return to_file * local_transform * to_local;
}

Eigen::Matrix4d
SymmetrySet::toLocalFrame (const Eigen::Matrix4d& file_transform) const
{
  Eigen::Matrix4d to_file = Eigen::Matrix4d::Identity ();
  to_file.topRightCorner<3, 1> () = offset;
  Eigen::Matrix4d to_local = Eigen::Matrix4d::Identity ();
  to_local.topRightCorner<3, 1> () = -offset;
  return to_local * file_transform * to_file;
}

bool
isSimilarityTransform (const Eigen::Matrix4d& transform, double tol, std::string* why)
{
  const auto fail = [why] (const char* reason) {
    if (why)
      *why = reason;
    return false;
  };
  if (!transform.allFinite ())
    return fail ("has a non-finite entry");
  if ((transform.row (3) - Eigen::RowVector4d (0, 0, 0, 1)).cwiseAbs ().maxCoeff () > tol)
    return fail ("last row is not 0 0 0 1");
  const Eigen::Matrix3d linear = transform.topLeftCorner<3, 3> ();
  const double det = linear.determinant ();
  if (std::abs (det) < 1e-12)
    return fail ("linear part is singular");
  const double scale_squared = std::pow (std::abs (det), 2.0 / 3.0);
  const Eigen::Matrix3d gram = linear.transpose () * linear / scale_squared;
  if ((gram - Eigen::Matrix3d::Identity ()).cwiseAbs ().maxCoeff () > tol)
    return fail ("linear part is not a rotation times a uniform scale");
  return true;
}

} // namespace pcl_symmetry
