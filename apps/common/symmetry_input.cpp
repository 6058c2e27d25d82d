#include "symmetry_input.h"

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/io/detection_output.h>
#include <pcl_symmetry/io/symmetry_json.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace fs = std::filesystem;

namespace pcl_symmetry {
namespace apps {

SymmetrySet
readSymmetryWithPoints (const std::string& path)
{
  SymmetrySet symmetry = readSymmetryFile (path);
  bool missing = false;
  for (const auto& set : symmetry.instance_sets)
    for (const auto& instance : set.instances)
      missing = missing || (instance.point_indices.empty () && instance.num_points > 0);
  if (!missing)
    return symmetry;
  const fs::path dir = fs::path (path).parent_path ();
  std::error_code error;
  if (fs::path (path).filename () != "symmetry.json" || !fs::exists (dir / "labels.pcd", error))
    throw InputError (path + ": instances list no \"points\" and there is no labels.pcd beside it to "
                             "give them");
  return readDetectionOutput (dir.empty () ? "." : dir.string ()).symmetry;
}

SymmetrySet
readSymmetryForScan (const std::string& path, const std::string& input, const Scan& scan)
{
  SymmetrySet symmetry = readSymmetryWithPoints (path);
  const std::size_t points = scan.cloud->size ();
  const std::string problem = symmetry.validate (points);
  if (!problem.empty ())
    throw InputError (path + ": " + problem + " (for " + input + " of " + std::to_string (points) + " points)");
  if (symmetry.num_input_points != 0 && symmetry.num_input_points != points)
    throw InputError (path + ": num_input_points is " + std::to_string (symmetry.num_input_points) + " but " +
                      input + " has " + std::to_string (points) + " points");
  if (symmetry.offset != scan.offset) {
    for (auto& set : symmetry.instance_sets)
      for (auto& instance : set.instances)
        instance.transform = symmetry.toFileFrame (instance.transform);
    symmetry.offset = scan.offset;
    for (auto& set : symmetry.instance_sets)
      for (auto& instance : set.instances)
        instance.transform = symmetry.toLocalFrame (instance.transform);
  }
  return symmetry;
}

} // namespace apps
} // namespace pcl_symmetry
