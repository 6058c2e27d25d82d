#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/detection/detection_parameters.h>
#include <pcl_symmetry/segmentation/region_growing_parameters.h>

#include <cmath>
#include <sstream>
#include <string>

namespace pcl_symmetry {

namespace {

[[noreturn]] void
fail (const std::string& field, const std::string& rule, double value)
{
  std::ostringstream message;
  message << field << ": " << rule << ", got " << value;
  throw ParameterError (message.str ());
}

void
atLeast (const std::string& field, double value, double minimum)
{
  if (!(value >= minimum) || !std::isfinite (value))
    fail (field, "must be >= " + std::to_string (static_cast<long long> (minimum)), value);
}

void
positive (const std::string& field, double value)
{
  if (!(value > 0.0) || !std::isfinite (value))
    fail (field, "must be a finite number > 0", value);
}

} // namespace

void
checkParameters (const DetectionParameters& p)
{
  atLeast ("normals.neighbours", p.normals.neighbours, 3);
  atLeast ("keypoints.smallest_scale", p.keypoints.smallest_scale, 0);
  positive ("keypoints.spacing_factor", p.keypoints.spacing_factor);
  if (!(p.keypoints.extent_factor >= 0.0 && p.keypoints.extent_factor < 1.0))
    fail ("keypoints.extent_factor", "must be in [0, 1)", p.keypoints.extent_factor);
  if (p.keypoints.number_of_scales < 1 || p.keypoints.number_of_scales > 12)
    fail ("keypoints.number_of_scales", "must be in [1, 12]", p.keypoints.number_of_scales);
  if (!(p.keypoints.min_measure >= 0.0 && p.keypoints.min_measure <= 1.0))
    fail ("keypoints.min_measure", "must be in [0, 1]", p.keypoints.min_measure);
  atLeast ("graph.neighbours", p.graph.neighbours, 1);
  positive ("matching.epsilon", p.matching.epsilon);
  positive ("matching.position_tolerance", p.matching.position_tolerance);
  if (!(p.matching.normal_tolerance > 0.0 && p.matching.normal_tolerance <= 180.0))
    fail ("matching.normal_tolerance", "must be in (0, 180] degrees", p.matching.normal_tolerance);
  atLeast ("matching.descriptor_tolerance", p.matching.descriptor_tolerance, 0);
  positive ("matching.scale_tolerance", p.matching.scale_tolerance);
  atLeast ("matching.iterations", p.matching.iterations, 1);
  atLeast ("matching.min_instances", p.matching.min_instances, 2);
  atLeast ("matching.min_features", p.matching.min_features, 2);
  if (p.matching.weak_min_features != 0 &&
      !(p.matching.weak_min_features >= 2 && p.matching.weak_min_features < p.matching.min_features))
    fail ("matching.weak_min_features", "must be 0 (no second match) or in [2, matching.min_features)",
          p.matching.weak_min_features);
  if (p.threads < 0 || p.threads > 256)
    fail ("threads", "must be in [0, 256] (0 = all cores)", p.threads);
  checkParameters (p.growing);
}

} // namespace pcl_symmetry
