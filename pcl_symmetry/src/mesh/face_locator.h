#pragma once

/** \file face_locator.h  (private) Finds the triangle of a mesh that a transformed triangle
  * lands on exactly: the cheap exact check of the mesh variant's completion. */

#include <pcl_symmetry/features/point_kdtree.h>
#include <pcl_symmetry/mesh/triangle_mesh.h>

#include <Eigen/Core>

#include <vector>

namespace pcl_symmetry {
namespace mesh_detail {

class FaceLocator
{
public:
  /** \param[in] mesh the mesh (kept by reference) \param[in] tolerance distance (local units)
    * under which two points coincide */
  FaceLocator (const TriangleMesh& mesh, double tolerance);

  /** \return the triangle whose three corners are, in some order, the corners of triangle
    * \a t mapped by \a transform (each within the tolerance), or -1. */
  int
  locate (int t, const Eigen::Matrix4d& transform) const;

  /** The corners of triangle \a t mapped by \a transform, matched to the corners of triangle
    * \a h: (source vertex, target vertex) pairs appended to \a pairs. */
  void
  cornerPairs (int t, int h, const Eigen::Matrix4d& transform,
               std::vector<std::pair<int, int>>& pairs) const;

private:
  const TriangleMesh& mesh_;
  double tolerance_;
  PointKdTree barycentres_;
};

} // namespace mesh_detail
} // namespace pcl_symmetry
