#pragma once

/** \file mesh_output.h  The files of pcl_symmetry_mesh (docs/mesh_symmetry.md):
  * face_labels.txt and instances.ply. symmetry.json is writeSymmetryFile (). */

#include <pcl_symmetry/common/symmetry_set.h>
#include <pcl_symmetry/exports.h>
#include <pcl_symmetry/mesh/triangle_mesh.h>

#include <cstdint>
#include <string>
#include <vector>

namespace pcl_symmetry {

/** \brief Write face_labels.txt: one line per input face, in input order, with the face's
  * global instance id (0 = none). Written atomically. \throws OutputError naming \a path. */
PCL_SYMMETRY_EXPORT void
writeFaceLabels (const std::string& path, const std::vector<std::uint32_t>& face_labels);

/** \brief Read face_labels.txt. \throws InputError "<path>: line N: ..." on anything but one
  * non-negative integer per line. */
PCL_SYMMETRY_EXPORT std::vector<std::uint32_t>
readFaceLabels (const std::string& path);

/** \brief Write instances.ply: the mesh with one colour per instance on its faces (ASCII PLY).
  *
  * Vertices: x y z in file coordinates (local + mesh.offset) as double. Faces: the triangles
  * of \a mesh (vertex_indices), uchar red green blue (instanceColour () of the instance's set
  * and position, kUncoveredColour when none), int set_id, int instance_id (0 when none).
  * Written atomically.
  * \param[in] mesh the mesh to write (the processed mesh: welded, retriangulated)
  * \param[in] triangle_labels per triangle of \a mesh: the global instance id, 0 = none
  * \param[in] symmetry the sets the ids refer to
  * \throws OutputError naming \a path; std::invalid_argument when the sizes differ or a label
  *   names no instance. */
PCL_SYMMETRY_EXPORT void
writeInstancesMeshPly (const std::string& path, const TriangleMesh& mesh,
                       const std::vector<std::uint32_t>& triangle_labels,
                       const SymmetrySet& symmetry);

} // namespace pcl_symmetry
