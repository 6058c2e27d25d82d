#include <pcl_symmetry/mesh/triangle_adjacency.h>

#include <algorithm>
#include <cstdint>
#include <tuple>

namespace pcl_symmetry {

std::vector<std::pair<int, int>>
triangleAdjacency (const TriangleMesh& mesh, std::string* non_manifold)
{
  if (non_manifold)
    non_manifold->clear ();
  // (smaller vertex, larger vertex, triangle) for every side, sorted: equal sides are adjacent.
  std::vector<std::tuple<int, int, int>> sides;
  sides.reserve (3 * mesh.triangles.size ());
  for (std::size_t t = 0; t < mesh.triangles.size (); ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.triangles[t][static_cast<std::size_t> (k)];
      const int b = mesh.triangles[t][static_cast<std::size_t> ((k + 1) % 3)];
      sides.emplace_back (std::min (a, b), std::max (a, b), static_cast<int> (t));
    }
  std::sort (sides.begin (), sides.end ());
  std::vector<std::pair<int, int>> edges;
  for (std::size_t begin = 0; begin < sides.size ();) {
    std::size_t end = begin + 1;
    while (end < sides.size () && std::get<0> (sides[end]) == std::get<0> (sides[begin]) &&
           std::get<1> (sides[end]) == std::get<1> (sides[begin]))
      ++end;
    if (end - begin == 2) {
      const int s = std::get<2> (sides[begin]), t = std::get<2> (sides[begin + 1]);
      if (s != t)
        edges.emplace_back (std::min (s, t), std::max (s, t));
    }
    else if (end - begin > 2 && non_manifold && non_manifold->empty ()) {
      *non_manifold = "edge (" + std::to_string (std::get<0> (sides[begin])) + ", " +
                      std::to_string (std::get<1> (sides[begin])) + ") is shared by " +
                      std::to_string (end - begin) + " triangles:";
      for (std::size_t k = begin; k < end && k < begin + 4; ++k)
        *non_manifold += " " + std::to_string (std::get<2> (sides[k]));
      if (end - begin > 4)
        *non_manifold += " ...";
    }
    begin = end;
  }
  std::sort (edges.begin (), edges.end ());
  edges.erase (std::unique (edges.begin (), edges.end ()), edges.end ());
  return edges;
}

} // namespace pcl_symmetry
