#pragma once

/** \file triangle_mesh.h  The triangle mesh of the mesh variant of symmetry detection (thesis
  * ch. 2.7): vertices, triangles, and which input face each triangle comes from. */

#include <pcl_symmetry/exports.h>

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace pcl_symmetry {

/** \brief A triangle mesh in a local frame (file coordinates = vertex + offset).
  *
  * Input polygons with more than 3 vertices are split into a fan of triangles; every triangle
  * remembers its input face, so that results can be reported per input face.
  */
struct PCL_SYMMETRY_EXPORT TriangleMesh
{
  /** Vertex positions (file units, local frame), double precision. */
  std::vector<Eigen::Vector3d> vertices;
  /** Triangles: three indices into vertices each. */
  std::vector<std::array<int, 3>> triangles;
  /** Per triangle: the index of the input face it was made from. */
  std::vector<int> triangle_face;
  /** Number of faces of the input file (>= number of distinct triangle_face values). */
  std::size_t num_input_faces = 0;
  /** file coordinates = local + offset. */
  Eigen::Vector3d offset = Eigen::Vector3d::Zero ();
  /** The file this came from. */
  std::string path;

  /** Length of the diagonal of the vertices' bounding box (0 for an empty mesh). */
  double
  boundingBoxDiagonal () const;
};

/** \brief Read a mesh (.stl, .off, .obj, .ply: the readers of readScan ()) as a TriangleMesh.
  * Faces with more than 3 vertices become triangle fans; vertices are kept as the file has
  * them (an STL is a soup: 3 vertices per facet; see weldVertices ()).
  * \throws InputError "<path>: ..." when the file cannot be read (readScan ()'s errors), has no
  *   faces (a point cloud or an empty mesh), or has a vertex used by a face that is not finite. */
PCL_SYMMETRY_EXPORT TriangleMesh
readTriangleMesh (const std::string& path);

} // namespace pcl_symmetry
