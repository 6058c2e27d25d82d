#include "symmetry_input.h"

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/io/detection_output.h>
#include <pcl_symmetry/io/symmetry_json.h>

#include <filesystem>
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

} // namespace apps
} // namespace pcl_symmetry
