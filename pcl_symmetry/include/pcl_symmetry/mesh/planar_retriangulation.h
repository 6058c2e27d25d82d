#pragma once

/** \file planar_retriangulation.h  Consistent retriangulation of the planar polygons of a mesh
  * (thesis ch. 2.7: "we detect polygons formed by triangles and retriangulate these
  * consistently, as this tends to be the main source of inconsistency even in perfect data"). */

#include <pcl_symmetry/exports.h>
#include <pcl_symmetry/mesh/triangle_mesh.h>

#include <cstddef>
#include <vector>

namespace pcl_symmetry {

/** \brief One retriangulated polygon: the input faces it was made of and its new triangles
  * (indices into TriangleMesh::triangles after the call). */
struct PlanarPolygon
{
  std::vector<int> input_faces;
  std::vector<int> triangles;
};

/** \brief Find every polygon made of two or more edge-adjacent coplanar triangles (same
  * oriented normal within \a angle_deg, corners within \a tolerance of the plane) and replace
  * its triangles by the fan from the polygon's area centroid (a new vertex) to each of its
  * boundary edges.
  *
  * The centroid fan depends on the polygon's shape only (not on how the input was
  * triangulated, nor on vertex order), so congruent polygons get congruent triangulations.
  * Polygons for which the fan is not a valid triangulation are kept as they are: several
  * boundary loops (holes), a boundary that touches itself, or a polygon that is not
  * star-shaped from its centroid. New triangles take the input face of the old triangle of
  * their boundary edge (TriangleMesh::triangle_face); the triangle order changes.
  * \param[in,out] mesh a welded mesh
  * \param[in] angle_deg largest angle (degrees, > 0) between coplanar triangles' normals
  * \param[in] tolerance largest distance (local units, > 0) of a corner to the polygon's plane
  * \param[out] polygons when not null, the retriangulated polygons
  * \return the number of polygons retriangulated */
PCL_SYMMETRY_EXPORT std::size_t
retriangulatePlanarPolygons (TriangleMesh& mesh, double angle_deg, double tolerance,
                             std::vector<PlanarPolygon>* polygons = nullptr);

} // namespace pcl_symmetry
