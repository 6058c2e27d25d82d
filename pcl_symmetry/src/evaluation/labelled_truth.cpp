#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/evaluation/labelled_truth.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <utility>
#include <vector>

namespace pcl_symmetry {

namespace {

std::string
scanName (const Scan& scan)
{
  return scan.path.empty () ? std::string ("<scan>") : scan.path;
}

/** The field \a name of \a scan, checked for presence and length. \a role says which argument
  * named it ("class field"). */
const std::vector<double>&
requireField (const Scan& scan, const std::string& name, const char* role)
{
  const std::vector<double>* field = scan.findScalarField (name);
  if (field == nullptr) {
    std::ostringstream message;
    message << scanName (scan) << ": no scalar field \"" << name << "\" (the " << role
            << "); the scan has ";
    if (scan.scalar_fields.empty ())
      message << "none";
    for (std::size_t i = 0; i < scan.scalar_fields.size (); ++i)
      message << (i > 0 ? ", " : "") << '"' << scan.scalar_fields[i].first << '"';
    throw InputError (message.str ());
  }
  if (field->size () != scan.cloud->size ()) {
    std::ostringstream message;
    message << scanName (scan) << ": scalar field \"" << name << "\" has " << field->size ()
            << " values for " << scan.cloud->size () << " points";
    throw InputError (message.str ());
  }
  return *field;
}

/** \a value as an int, or an InputError naming the point and the field. */
int
integerLabel (const Scan& scan, const std::string& field, std::size_t point, double value)
{
  const bool integral = std::isfinite (value) && value == std::floor (value) &&
                        value >= static_cast<double> (std::numeric_limits<int>::min ()) &&
                        value <= static_cast<double> (std::numeric_limits<int>::max ());
  if (!integral) {
    std::ostringstream message;
    message << scanName (scan) << ": point " << point << ": \"" << field << "\" is " << value
            << ", not an integer label";
    throw InputError (message.str ());
  }
  return static_cast<int> (value);
}

} // namespace

SymmetrySet
truthFromLabels (const Scan& scan, const std::string& class_field,
                 const std::string& instance_field, const std::map<int, std::string>& class_names)
{
  const std::vector<double>& classes = requireField (scan, class_field, "class field");
  const std::vector<double>& instances = requireField (scan, instance_field, "instance field");

  // class value -> instance label -> point indices; std::map keeps both in increasing order.
  std::map<int, std::map<int, std::vector<int>>> groups;
  const Scan::Cloud& cloud = *scan.cloud;
  for (std::size_t i = 0; i < cloud.size (); ++i) {
    const int class_value = integerLabel (scan, class_field, i, classes[i]);
    if (class_names.count (class_value) == 0)
      continue;
    const int instance_label = integerLabel (scan, instance_field, i, instances[i]);
    const pcl::PointXYZRGBNormal& p = cloud[i];
    if (!std::isfinite (p.x) || !std::isfinite (p.y) || !std::isfinite (p.z))
      continue;
    groups[class_value][instance_label].push_back (static_cast<int> (i));
  }

  SymmetrySet truth;
  truth.offset = scan.offset;
  truth.num_input_points = cloud.size ();
  truth.producer = "truthFromLabels " + scanName (scan);
  truth.parameters["class_field"] = class_field;
  truth.parameters["instance_field"] = instance_field;
  for (const auto& entry : class_names)
    truth.parameters["class." + std::to_string (entry.first)] = entry.second;

  int next_instance_id = 1;
  for (auto& group : groups) {
    InstanceSet set;
    set.id = static_cast<int> (truth.instance_sets.size ()) + 1;
    set.name = class_names.at (group.first);
    for (auto& labelled : group.second) {
      Instance instance;
      instance.id = next_instance_id++;
      instance.point_indices = std::move (labelled.second);
      instance.num_points = instance.point_indices.size ();
      set.instances.push_back (std::move (instance));
    }
    truth.instance_sets.push_back (std::move (set));
  }
  return truth;
}

} // namespace pcl_symmetry
