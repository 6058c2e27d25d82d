#pragma once

/** \file mesh_scenes.h  Triangle meshes with known repetition for the mesh tests: copies of
  * an irregular prism placed by known rigid (and mirrored) transforms, a gear-like prism with
  * N identical teeth, writers for STL (a soup) and OFF. */

#include <pcl_symmetry/mesh/triangle_mesh.h>

#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

namespace pcl_symmetry {
namespace test {

/** Append the prism over the convex polygon \a outline (counter-clockwise in xy) from z = 0
  * to z = height, mapped by \a placement (mirrored placements keep the faces outward); the
  * top is the outline scaled by \a top_scale about its vertex mean (a frustum: no mirror
  * symmetry between top and bottom when != 1). The caps are fans from outline vertex
  * \a fan_start. Every triangle gets a new input face. */
inline void
appendPrism (TriangleMesh& mesh, const std::vector<Eigen::Vector2d>& outline, double height,
             const Eigen::Matrix4d& placement, std::size_t fan_start = 0, double top_scale = 1.0)
{
  const int base = static_cast<int> (mesh.vertices.size ());
  const int n = static_cast<int> (outline.size ());
  Eigen::Vector2d centre = Eigen::Vector2d::Zero ();
  for (const Eigen::Vector2d& p : outline)
    centre += p / static_cast<double> (n);
  for (const double z : {0.0, height})
    for (const Eigen::Vector2d& p : outline) {
      const Eigen::Vector2d q = z == 0.0 ? p : Eigen::Vector2d (centre + top_scale * (p - centre));
      mesh.vertices.push_back ((placement * Eigen::Vector4d (q.x (), q.y (), z, 1.0)).head<3> ());
    }
  const bool mirrored = placement.topLeftCorner<3, 3> ().determinant () < 0.0;
  const auto add = [&] (int a, int b, int c) {
    if (mirrored)
      std::swap (b, c);
    mesh.triangles.push_back ({base + a, base + b, base + c});
    mesh.triangle_face.push_back (static_cast<int> (mesh.num_input_faces++));
  };
  const int s = static_cast<int> (fan_start) % n;
  for (int k = 1; k + 1 < n; ++k) {
    const int b = (s + k) % n, c = (s + k + 1) % n;
    add (s, c, b);                 // bottom, facing -z
    add (n + s, n + b, n + c);     // top, facing +z
  }
  for (int k = 0; k < n; ++k) {
    const int a = k, b = (k + 1) % n;
    add (a, b, n + b);
    add (a, n + b, n + a);
  }
}

/** The irregular convex hexagon of the prism copies (no symmetry of its own). */
inline std::vector<Eigen::Vector2d>
irregularOutline ()
{
  return {{0.0, 0.0}, {3.0, 0.0}, {4.0, 1.5}, {3.2, 3.0}, {1.0, 3.5}, {-0.5, 1.8}};
}

/** A rigid placement: rotation by \a angle (radians) about \a axis, then \a translation. */
inline Eigen::Matrix4d
placement (const Eigen::Vector3d& axis, double angle, const Eigen::Vector3d& translation,
           bool mirror = false)
{
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity ();
  m.topLeftCorner<3, 3> () = Eigen::AngleAxisd (angle, axis.normalized ()).toRotationMatrix ();
  if (mirror)
    m.topLeftCorner<3, 3> () = m.topLeftCorner<3, 3> () * Eigen::Vector3d (-1.0, 1.0, 1.0).asDiagonal ();
  m.topRightCorner<3, 1> () = translation;
  return m;
}

/** The placements of the five prism copies: four rigid, the last mirrored. */
inline std::vector<Eigen::Matrix4d>
prismPlacements ()
{
  return {placement (Eigen::Vector3d::UnitZ (), 0.0, Eigen::Vector3d (0, 0, 0)),
          placement (Eigen::Vector3d (1, 2, 3), 0.7, Eigen::Vector3d (10, 0, 0)),
          placement (Eigen::Vector3d (0, 1, 0), 2.1, Eigen::Vector3d (0, 10, 1)),
          placement (Eigen::Vector3d (1, -1, 0.5), -1.3, Eigen::Vector3d (10, 10, -2)),
          placement (Eigen::Vector3d (0.3, 0.2, 1), 0.4, Eigen::Vector3d (-10, 3, 0), true)};
}

/** The top scale of the prism copies: an irregular frustum, without any symmetry. */
constexpr double kTopScale = 0.8;

/** Five copies of the irregular prism (prismPlacements ()) and a box (a distractor, 12
  * triangles, faces 100..111). \a inconsistent_caps: copies 1 and 3 fan their caps from
  * another vertex, as a CAD exporter might. Faces 20 c .. 20 c + 19 are copy c. */
inline TriangleMesh
prismScene (bool inconsistent_caps = false)
{
  TriangleMesh mesh;
  const auto placements = prismPlacements ();
  for (std::size_t c = 0; c < placements.size (); ++c)
    appendPrism (mesh, irregularOutline (), 1.3, placements[c],
                 inconsistent_caps && (c == 1 || c == 3) ? 2 : 0, kTopScale);
  appendPrism (mesh, {{0, 0}, {0.7, 0}, {0.7, 0.9}, {0, 0.9}}, 2.1,
               placement (Eigen::Vector3d::UnitX (), 0.3, Eigen::Vector3d (-8, -8, 0)));
  return mesh;
}

/** A gear-like prism: \a teeth identical trapezoidal teeth around a disc, caps as fans from
  * the centre vertex (so exactly \a teeth-fold symmetric). */
inline TriangleMesh
gearPrism (int teeth, double height = 1.0)
{
  TriangleMesh mesh;
  std::vector<Eigen::Vector2d> outline;
  for (int k = 0; k < teeth; ++k) {
    const double step = 2.0 * M_PI / teeth;
    const double a = k * step;
    for (const auto& [f, r] : std::vector<std::pair<double, double>>{{0.0, 4.0}, {0.3, 4.0}, {0.42, 5.0}, {0.58, 5.0}, {0.7, 4.0}})
      outline.emplace_back (r * std::cos (a + f * step), r * std::sin (a + f * step));
  }
  const int n = static_cast<int> (outline.size ());
  for (const double z : {0.0, height}) {
    mesh.vertices.emplace_back (0.0, 0.0, z);
    for (const Eigen::Vector2d& p : outline)
      mesh.vertices.emplace_back (p.x (), p.y (), z);
  }
  const int top = n + 1;
  const auto add = [&mesh] (int a, int b, int c) {
    mesh.triangles.push_back ({a, b, c});
    mesh.triangle_face.push_back (static_cast<int> (mesh.num_input_faces++));
  };
  for (int k = 0; k < n; ++k) {
    const int a = 1 + k, b = 1 + (k + 1) % n;
    add (0, b, a);
    add (top, top + a, top + b);
    add (a, b, top + b);
    add (a, top + b, top + a);
  }
  return mesh;
}

/** Write \a mesh as an ASCII STL (a triangle soup: every facet has its own 3 vertices). */
inline void
writeStl (const std::string& path, const TriangleMesh& mesh)
{
  std::ofstream out (path);
  out.precision (17);
  out << "solid test\n";
  for (const auto& t : mesh.triangles) {
    out << "  facet normal 0 0 0\n    outer loop\n";
    for (const int v : t) {
      const Eigen::Vector3d& p = mesh.vertices[static_cast<std::size_t> (v)];
      out << "      vertex " << p.x () << ' ' << p.y () << ' ' << p.z () << "\n";
    }
    out << "    endloop\n  endfacet\n";
  }
  out << "endsolid test\n";
}

/** Write \a mesh as OFF (its vertices shared). */
inline void
writeOff (const std::string& path, const TriangleMesh& mesh)
{
  std::ofstream out (path);
  out.precision (17);
  out << "OFF\n" << mesh.vertices.size () << ' ' << mesh.triangles.size () << " 0\n";
  for (const Eigen::Vector3d& p : mesh.vertices)
    out << p.x () << ' ' << p.y () << ' ' << p.z () << "\n";
  for (const auto& t : mesh.triangles)
    out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << "\n";
}

} // namespace test
} // namespace pcl_symmetry
