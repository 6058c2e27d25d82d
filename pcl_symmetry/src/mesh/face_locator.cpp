#include "face_locator.h"

namespace pcl_symmetry {
namespace mesh_detail {

namespace {

std::vector<Eigen::Vector3f>
barycentresOf (const TriangleMesh& mesh)
{
  std::vector<Eigen::Vector3f> points;
  points.reserve (mesh.triangles.size ());
  for (const auto& corners : mesh.triangles)
    points.push_back (((mesh.vertices[static_cast<std::size_t> (corners[0])] +
                        mesh.vertices[static_cast<std::size_t> (corners[1])] +
                        mesh.vertices[static_cast<std::size_t> (corners[2])]) /
                       3.0)
                          .cast<float> ());
  return points;
}

} // namespace

FaceLocator::FaceLocator (const TriangleMesh& mesh, double tolerance)
  : mesh_ (mesh), tolerance_ (tolerance), barycentres_ (barycentresOf (mesh))
{}

int
FaceLocator::locate (int t, const Eigen::Matrix4d& transform) const
{
  const Eigen::Matrix3d rotation = transform.topLeftCorner<3, 3> ();
  const Eigen::Vector3d translation = transform.topRightCorner<3, 1> ();
  Eigen::Vector3d mapped[3];
  Eigen::Vector3d centre = Eigen::Vector3d::Zero ();
  for (int k = 0; k < 3; ++k) {
    mapped[k] = rotation * mesh_.vertices[static_cast<std::size_t> (
                               mesh_.triangles[static_cast<std::size_t> (t)][static_cast<std::size_t> (k)])] +
                translation;
    centre += mapped[k] / 3.0;
  }
  thread_local std::vector<PointKdTree::Match> found;
  // float barycentres: allow their rounding on top of the tolerance.
  barycentres_.radiusSearch (centre.cast<float> (), static_cast<float> (2.0 * tolerance_), found);
  const double tolerance2 = tolerance_ * tolerance_;
  for (const auto& match : found) {
    const auto& corners = mesh_.triangles[match.first];
    bool all = true;
    for (int k = 0; k < 3 && all; ++k) {
      bool any = false;
      for (const int v : corners)
        any = any || (mesh_.vertices[static_cast<std::size_t> (v)] - mapped[k]).squaredNorm () <= tolerance2;
      all = any;
    }
    if (all)
      return static_cast<int> (match.first);
  }
  return -1;
}

void
FaceLocator::cornerPairs (int t, int h, const Eigen::Matrix4d& transform,
                          std::vector<std::pair<int, int>>& pairs) const
{
  const Eigen::Matrix3d rotation = transform.topLeftCorner<3, 3> ();
  const Eigen::Vector3d translation = transform.topRightCorner<3, 1> ();
  for (const int v : mesh_.triangles[static_cast<std::size_t> (t)]) {
    const Eigen::Vector3d mapped = rotation * mesh_.vertices[static_cast<std::size_t> (v)] + translation;
    int best = -1;
    double best_distance = 0.0;
    for (const int w : mesh_.triangles[static_cast<std::size_t> (h)]) {
      const double d = (mesh_.vertices[static_cast<std::size_t> (w)] - mapped).squaredNorm ();
      if (best < 0 || d < best_distance) {
        best = w;
        best_distance = d;
      }
    }
    pairs.emplace_back (v, best);
  }
}

} // namespace mesh_detail
} // namespace pcl_symmetry
