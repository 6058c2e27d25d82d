#pragma once

/** \file triangle_features.h  One feature per triangle (thesis ch. 2.7): at its barycentre,
  * with the vector of its sorted side lengths as descriptor. */

#include <pcl_symmetry/exports.h>
#include <pcl_symmetry/graph/feature_graph.h>
#include <pcl_symmetry/mesh/triangle_mesh.h>

#include <vector>

namespace pcl_symmetry {

/** \brief The feature of every non-degenerate triangle, in triangle order: position = the
  * barycentre, normal = the unit face normal (right-hand rule over the corner order), scale =
  * sqrt (area), descriptor = the three side lengths in increasing order (file units),
  * source_index = the triangle index.
  * \param[in] mesh the mesh (local frame)
  * \param[in] min_area triangles of smaller area (file units^2) are degenerate and get no
  *   feature (their normal is undefined) */
PCL_SYMMETRY_EXPORT std::vector<FeatureNode>
triangleFeatures (const TriangleMesh& mesh, double min_area);

} // namespace pcl_symmetry
