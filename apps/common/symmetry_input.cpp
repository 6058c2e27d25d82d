#include "symmetry_input.h"

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/io/detection_output.h>
#include <pcl_symmetry/io/output_commit.h>
#include <pcl_symmetry/io/symmetry_json.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <string>
#include <system_error>

namespace fs = std::filesystem;

namespace pcl_symmetry {
namespace apps {

SymmetrySet
readSymmetryWithPoints (const std::string& path)
{
  // A writer killed after its commit point left the new result half moved: finish it.
  const fs::path folder = fs::path (path).parent_path ();
  if (fs::path (path).filename () == "symmetry.json")
    finishInterruptedCommitBeforeReading (folder.empty () ? "." : folder.string ());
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
  // The point count first: it says plainly that the file belongs to another cloud.
  if (symmetry.num_input_points != 0 && symmetry.num_input_points != points)
    throw InputError (path + ": num_input_points is " + std::to_string (symmetry.num_input_points) + " but " +
                      input + " has " + std::to_string (points) + " points");
  const std::string problem = symmetry.validate (points);
  if (!problem.empty ())
    throw InputError (path + ": " + problem + " (for " + input + " of " + std::to_string (points) + " points)");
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

void
checkScanExtent (const Scan& scan, const std::string& input)
{
  Eigen::Vector3d lo = Eigen::Vector3d::Constant (std::numeric_limits<double>::infinity ());
  Eigen::Vector3d hi = -lo;
  for (const auto& p : *scan.cloud)
    if (std::isfinite (p.x) && std::isfinite (p.y) && std::isfinite (p.z)) {
      const Eigen::Vector3d q (p.x, p.y, p.z);
      lo = lo.cwiseMin (q);
      hi = hi.cwiseMax (q);
    }
  if (!(lo.array () <= hi.array ()).all ())
    return;  // no finite point: the filters say so themselves
  const double extent = (hi - lo).maxCoeff ();
  if (!(extent <= kMaxScanExtent)) {
    char text[160];
    std::snprintf (text, sizeof (text),
                   ": coordinates too large: the points span %.3g (file units), more than "
                   "the %.0e that float arithmetic handles",
                   extent, kMaxScanExtent);
    throw InputError (input + text);
  }
}

} // namespace apps
} // namespace pcl_symmetry
