#pragma once

/** \file triangle_adjacency.h  Which triangles share an edge: the initial feature graph of the
  * mesh variant (thesis ch. 2.7: "the triangle mesh connectivity"). */

#include <pcl_symmetry/exports.h>
#include <pcl_symmetry/mesh/triangle_mesh.h>

#include <string>
#include <utility>
#include <vector>

namespace pcl_symmetry {

/** \brief The pairs (i, j), i < j, of triangles that share an edge (two vertex indices), sorted.
  * \param[in] mesh a welded mesh
  * \param[out] non_manifold when not null, receives a description of the first edge shared by
  *   more than two triangles ("edge (3, 7) is shared by 3 triangles: 0, 5, 9"), or stays empty.
  *   Such an edge joins none of its triangles. */
PCL_SYMMETRY_EXPORT std::vector<std::pair<int, int>>
triangleAdjacency (const TriangleMesh& mesh, std::string* non_manifold = nullptr);

} // namespace pcl_symmetry
