#include <pcl_symmetry/mesh/planar_retriangulation.h>
#include <pcl_symmetry/mesh/triangle_adjacency.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

namespace pcl_symmetry {

namespace {

Eigen::Vector3d
corner (const TriangleMesh& mesh, std::size_t t, int k)
{
  return mesh.vertices[static_cast<std::size_t> (mesh.triangles[t][static_cast<std::size_t> (k)])];
}

/** Twice the area vector of triangle t (right-hand rule). */
Eigen::Vector3d
areaVector (const TriangleMesh& mesh, std::size_t t)
{
  return (corner (mesh, t, 1) - corner (mesh, t, 0)).cross (corner (mesh, t, 2) - corner (mesh, t, 0));
}

/** The boundary of a region as directed edges (from, to) in the triangles' orientation, or
  * false when it is not one simple loop. */
bool
singleBoundaryLoop (const TriangleMesh& mesh, const std::vector<int>& region,
                    std::vector<std::pair<int, int>>& loop, std::vector<int>& loop_faces)
{
  std::map<std::pair<int, int>, int> directed; // edge -> triangle
  for (const int t : region)
    for (int k = 0; k < 3; ++k)
      directed[{mesh.triangles[static_cast<std::size_t> (t)][static_cast<std::size_t> (k)],
                mesh.triangles[static_cast<std::size_t> (t)][static_cast<std::size_t> ((k + 1) % 3)]}] = t;
  std::map<int, std::pair<int, int>> next; // from -> (to, triangle)
  for (const auto& [edge, t] : directed)
    if (directed.find ({edge.second, edge.first}) == directed.end ()) {
      if (next.count (edge.first))
        return false; // the boundary touches itself at a vertex
      next[edge.first] = {edge.second, t};
    }
  if (next.size () < 3)
    return false;
  loop.clear ();
  loop_faces.clear ();
  int v = next.begin ()->first;
  for (std::size_t steps = 0; steps < next.size (); ++steps) {
    const auto it = next.find (v);
    if (it == next.end ())
      return false;
    loop.emplace_back (v, it->second.first);
    loop_faces.push_back (it->second.second);
    v = it->second.first;
    if (v == next.begin ()->first)
      break;
  }
  return loop.size () == next.size () && v == next.begin ()->first;
}

} // namespace

std::size_t
retriangulatePlanarPolygons (TriangleMesh& mesh, double angle_deg, double tolerance,
                             std::vector<PlanarPolygon>* polygons)
{
  if (polygons)
    polygons->clear ();
  const std::size_t n = mesh.triangles.size ();
  const double cos_angle = std::cos (angle_deg * M_PI / 180.0);
  std::vector<Eigen::Vector3d> normals (n);
  std::vector<char> valid (n, 0);
  for (std::size_t t = 0; t < n; ++t) {
    const Eigen::Vector3d a = areaVector (mesh, t);
    const double norm = a.norm ();
    if (norm > tolerance * tolerance && std::isfinite (norm)) {
      normals[t] = a / norm;
      valid[t] = 1;
    }
  }
  std::vector<std::vector<int>> neighbours (n);
  for (const auto& [s, t] : triangleAdjacency (mesh)) {
    neighbours[static_cast<std::size_t> (s)].push_back (t);
    neighbours[static_cast<std::size_t> (t)].push_back (s);
  }

  std::vector<int> region_of (n, -1);
  std::vector<char> replaced (n, 0);
  std::vector<std::array<int, 3>> new_triangles;
  std::vector<int> new_faces;
  std::vector<std::vector<int>> new_of_polygon;
  std::vector<std::vector<int>> faces_of_polygon;
  int regions = 0;
  for (std::size_t seed = 0; seed < n; ++seed) {
    if (!valid[seed] || region_of[seed] >= 0)
      continue;
    // The coplanar region of the seed.
    const Eigen::Vector3d normal = normals[seed];
    const Eigen::Vector3d origin = corner (mesh, seed, 0);
    std::vector<int> region{static_cast<int> (seed)};
    region_of[seed] = regions;
    for (std::size_t head = 0; head < region.size (); ++head)
      for (const int u : neighbours[static_cast<std::size_t> (region[head])]) {
        const std::size_t t = static_cast<std::size_t> (u);
        if (!valid[t] || region_of[t] >= 0 || normals[t].dot (normal) < cos_angle)
          continue;
        bool on_plane = true;
        for (int k = 0; k < 3; ++k)
          on_plane = on_plane && std::abs ((corner (mesh, t, k) - origin).dot (normal)) <= tolerance;
        if (!on_plane)
          continue;
        region_of[t] = regions;
        region.push_back (u);
      }
    ++regions;
    if (region.size () < 2)
      continue;
    std::vector<std::pair<int, int>> loop;
    std::vector<int> loop_faces;
    if (!singleBoundaryLoop (mesh, region, loop, loop_faces))
      continue;
    // The area centroid; the fan from it must have positive, non-degenerate triangles.
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero ();
    double area = 0.0;
    for (const int t : region) {
      const double a = 0.5 * areaVector (mesh, static_cast<std::size_t> (t)).norm ();
      centroid += a * (corner (mesh, static_cast<std::size_t> (t), 0) + corner (mesh, static_cast<std::size_t> (t), 1) +
                       corner (mesh, static_cast<std::size_t> (t), 2)) / 3.0;
      area += a;
    }
    centroid /= area;
    bool star = true;
    for (const auto& [a, b] : loop) {
      const Eigen::Vector3d twice = (mesh.vertices[static_cast<std::size_t> (a)] - centroid)
                                        .cross (mesh.vertices[static_cast<std::size_t> (b)] - centroid);
      star = star && twice.dot (normal) > tolerance * tolerance;
    }
    if (!star)
      continue;
    const int centre = static_cast<int> (mesh.vertices.size ());
    mesh.vertices.push_back (centroid);
    std::vector<int> created;
    std::vector<int> faces;
    for (std::size_t k = 0; k < loop.size (); ++k) {
      created.push_back (static_cast<int> (new_triangles.size ()));
      new_triangles.push_back ({centre, loop[k].first, loop[k].second});
      new_faces.push_back (mesh.triangle_face[static_cast<std::size_t> (loop_faces[k])]);
    }
    for (const int t : region) {
      replaced[static_cast<std::size_t> (t)] = 1;
      faces.push_back (mesh.triangle_face[static_cast<std::size_t> (t)]);
    }
    std::sort (faces.begin (), faces.end ());
    faces.erase (std::unique (faces.begin (), faces.end ()), faces.end ());
    new_of_polygon.push_back (std::move (created));
    faces_of_polygon.push_back (std::move (faces));
  }

  // Rebuild: the kept triangles in order, then the fans.
  std::vector<std::array<int, 3>> triangles;
  std::vector<int> triangle_face;
  for (std::size_t t = 0; t < n; ++t)
    if (!replaced[t]) {
      triangles.push_back (mesh.triangles[t]);
      triangle_face.push_back (mesh.triangle_face[t]);
    }
  const int first_new = static_cast<int> (triangles.size ());
  triangles.insert (triangles.end (), new_triangles.begin (), new_triangles.end ());
  triangle_face.insert (triangle_face.end (), new_faces.begin (), new_faces.end ());
  mesh.triangles = std::move (triangles);
  mesh.triangle_face = std::move (triangle_face);
  if (polygons)
    for (std::size_t p = 0; p < new_of_polygon.size (); ++p) {
      PlanarPolygon polygon;
      polygon.input_faces = faces_of_polygon[p];
      for (const int t : new_of_polygon[p])
        polygon.triangles.push_back (first_new + t);
      polygons->push_back (std::move (polygon));
    }
  return new_of_polygon.size ();
}

} // namespace pcl_symmetry
