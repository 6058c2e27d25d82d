#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/segmentation/region_growing_parameters.h>

#include <cmath>
#include <sstream>

namespace pcl_symmetry {

namespace {

[[noreturn]] void
fail (const std::string& field, const std::string& rule, double value)
{
  std::ostringstream message;
  message << "growing." << field << ": " << rule << ", got " << value;
  throw ParameterError (message.str ());
}

void
checkShare (const std::string& field, double value)
{
  if (!(value >= 0.0 && value < 1.0))
    fail (field, "must be in [0, 1)", value);
}

void
checkLength (const std::string& field, double value)
{
  if (!(value >= 0.0) || !std::isfinite (value))
    fail (field, "must be a finite length >= 0 (0 = derived from the data)", value);
}

} // namespace

std::string
toString (GrowingMethod method)
{
  switch (method) {
  case GrowingMethod::point_wise:
    return "point_wise";
  case GrowingMethod::grid:
    return "grid";
  case GrowingMethod::automatic:
  default:
    return "automatic";
  }
}

GrowingMethod
growingMethodFromString (const std::string& name)
{
  if (name == "automatic")
    return GrowingMethod::automatic;
  if (name == "point_wise")
    return GrowingMethod::point_wise;
  if (name == "grid")
    return GrowingMethod::grid;
  throw ParameterError ("growing.method: expected \"automatic\", \"point_wise\" or \"grid\", got \"" +
                        name + "\"");
}

void
checkParameters (const RegionGrowingParameters& p)
{
  if (p.neighbours < 1 || p.neighbours > 100)
    fail ("neighbours", "must be in [1, 100]", p.neighbours);
  checkLength ("distance_tolerance", p.distance_tolerance);
  if (!(p.normal_tolerance_deg > 0.0 && p.normal_tolerance_deg <= 90.0))
    fail ("normal_tolerance_deg", "must be in (0, 90] degrees", p.normal_tolerance_deg);
  if (!(p.point_normal_tolerance_deg > 0.0 && p.point_normal_tolerance_deg <= 90.0))
    fail ("point_normal_tolerance_deg", "must be in (0, 90] degrees", p.point_normal_tolerance_deg);
  checkLength ("mls_sigma", p.mls_sigma);
  checkLength ("cell_size", p.cell_size);
  checkShare ("outlier_share", p.outlier_share);
  checkShare ("hole_share", p.hole_share);
  if (!(p.min_seed_support >= 0.0 && p.min_seed_support <= 1.0))
    fail ("min_seed_support", "must be in [0, 1]", p.min_seed_support);
  if (p.verify_below_seeds < 0 || p.verify_below_seeds > 1000)
    fail ("verify_below_seeds", "must be in [0, 1000] (0 = check no instance)", p.verify_below_seeds);
  if (p.min_hole_points < 3 || p.min_hole_points > 100)
    fail ("min_hole_points", "must be in [3, 100] (a plane needs 3 points)", p.min_hole_points);
}

} // namespace pcl_symmetry
