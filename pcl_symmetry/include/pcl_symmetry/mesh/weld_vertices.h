#pragma once

/** \file weld_vertices.h  Merge coincident vertices of a triangle soup (an STL file) so that
  * the mesh has connectivity. */

#include <pcl_symmetry/exports.h>
#include <pcl_symmetry/mesh/triangle_mesh.h>

#include <cstddef>

namespace pcl_symmetry {

/** \brief Merge every group of vertices closer than \a tolerance (file units) into its first
  * vertex (in index order), drop the vertices no triangle uses, and remove the triangles that
  * become degenerate by the merge (two equal corners). Vertex order is otherwise kept.
  * \param[in,out] mesh the mesh; its triangles are re-indexed
  * \param[in] tolerance distance (file units, >= 0) under which two vertices are the same
  *   point; 0 merges exact duplicates only
  * \return the number of vertices removed
  * \throws ParameterError when \a tolerance is negative or not finite. */
PCL_SYMMETRY_EXPORT std::size_t
weldVertices (TriangleMesh& mesh, double tolerance);

} // namespace pcl_symmetry
