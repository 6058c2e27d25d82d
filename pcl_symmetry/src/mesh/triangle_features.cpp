#include <pcl_symmetry/mesh/triangle_features.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace pcl_symmetry {

std::vector<FeatureNode>
triangleFeatures (const TriangleMesh& mesh, double min_area)
{
  std::vector<FeatureNode> nodes;
  nodes.reserve (mesh.triangles.size ());
  for (std::size_t t = 0; t < mesh.triangles.size (); ++t) {
    const Eigen::Vector3d& a = mesh.vertices[static_cast<std::size_t> (mesh.triangles[t][0])];
    const Eigen::Vector3d& b = mesh.vertices[static_cast<std::size_t> (mesh.triangles[t][1])];
    const Eigen::Vector3d& c = mesh.vertices[static_cast<std::size_t> (mesh.triangles[t][2])];
    const Eigen::Vector3d cross = (b - a).cross (c - a);
    const double area = 0.5 * cross.norm ();
    if (!(area > min_area) || !std::isfinite (area))
      continue;
    FeatureNode node;
    node.position = ((a + b + c) / 3.0).cast<float> ();
    node.normal = (cross / cross.norm ()).cast<float> ();
    node.scale = static_cast<float> (std::sqrt (area));
    std::array<double, 3> sides{(b - a).norm (), (c - b).norm (), (a - c).norm ()};
    std::sort (sides.begin (), sides.end ());
    node.descriptor.assign (sides.begin (), sides.end ());
    node.source_index = static_cast<int> (t);
    nodes.push_back (std::move (node));
  }
  return nodes;
}

} // namespace pcl_symmetry
