#pragma once

/** \file symmetry_input.h  Reading a symmetry.json for the apps that work on a detected (or
  * given) symmetry: pcl_symmetry_compress, pcl_symmetry_reconstruct. */

#include <pcl_symmetry/common/symmetry_set.h>

#include <string>

namespace pcl_symmetry {
namespace apps {

/** The symmetry set of \a path with point_indices: from its "points" lists, else from the
  * labels.pcd beside it (the output directory of pcl_symmetry_detect).
  * \throws pcl_symmetry::InputError naming the file. */
SymmetrySet
readSymmetryWithPoints (const std::string& path);

} // namespace apps
} // namespace pcl_symmetry
