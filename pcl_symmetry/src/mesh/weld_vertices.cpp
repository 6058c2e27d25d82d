#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/mesh/weld_vertices.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <unordered_map>

namespace pcl_symmetry {

namespace {

/** A cell of the hash grid of cell size = tolerance. */
struct CellKey
{
  std::int64_t x, y, z;
  bool
  operator== (const CellKey& other) const
  {
    return x == other.x && y == other.y && z == other.z;
  }
};

struct CellHash
{
  std::size_t
  operator() (const CellKey& key) const
  {
    // In unsigned arithmetic, which wraps (a signed product overflows: undefined).
    return static_cast<std::size_t> (static_cast<std::uint64_t> (key.x) * 73856093ULL ^
                                     static_cast<std::uint64_t> (key.y) * 19349663ULL ^
                                     static_cast<std::uint64_t> (key.z) * 83492791ULL);
  }
};

} // namespace

std::size_t
weldVertices (TriangleMesh& mesh, double tolerance)
{
  if (!(std::isfinite (tolerance) && tolerance >= 0.0))
    throw ParameterError ("weldVertices: tolerance = " + std::to_string (tolerance) +
                          " (must be >= 0)");
  const std::size_t n = mesh.vertices.size ();
  // Exact duplicates: a cell of the size of the smallest double step is the point itself.
  const double cell = tolerance > 0.0 ? tolerance : 0.0;
  const auto keyOf = [cell] (const Eigen::Vector3d& p) {
    if (cell == 0.0) {
      CellKey key{0, 0, 0};
      std::memcpy (&key.x, &p.x (), sizeof (double));
      std::memcpy (&key.y, &p.y (), sizeof (double));
      std::memcpy (&key.z, &p.z (), sizeof (double));
      return key;
    }
    // Cells beyond +-4.6e18 (a tolerance tiny against the coordinates) share the last cell, so
    // that neither the conversion nor the neighbours' key + 1 overflows.
    const auto index = [cell] (double v) {
      const double limit = 4.6e18;
      return static_cast<std::int64_t> (std::clamp (std::floor (v / cell), -limit, limit));
    };
    return CellKey{index (p.x ()), index (p.y ()), index (p.z ())};
  };
  std::unordered_map<CellKey, std::vector<int>, CellHash> grid;
  grid.reserve (n);
  std::vector<int> representative (n, -1);
  const double tolerance2 = tolerance * tolerance;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d& p = mesh.vertices[i];
    const CellKey key = keyOf (p);
    int found = -1;
    const int reach = cell == 0.0 ? 0 : 1;
    for (int dx = -reach; dx <= reach && found < 0; ++dx)
      for (int dy = -reach; dy <= reach && found < 0; ++dy)
        for (int dz = -reach; dz <= reach && found < 0; ++dz) {
          const auto cell_it = grid.find (CellKey{key.x + dx, key.y + dy, key.z + dz});
          if (cell_it == grid.end ())
            continue;
          for (const int j : cell_it->second)
            if (cell == 0.0 ? mesh.vertices[static_cast<std::size_t> (j)] == p
                            : (mesh.vertices[static_cast<std::size_t> (j)] - p).squaredNorm () <=
                                  tolerance2) {
              found = j;
              break;
            }
        }
    if (found >= 0)
      representative[i] = found;
    else {
      representative[i] = static_cast<int> (i);
      grid[key].push_back (static_cast<int> (i));
    }
  }

  // Re-index the triangles, drop those made degenerate, then the unused vertices.
  std::vector<std::array<int, 3>> triangles;
  std::vector<int> triangle_face;
  for (std::size_t t = 0; t < mesh.triangles.size (); ++t) {
    std::array<int, 3> corners;
    for (int k = 0; k < 3; ++k)
      corners[static_cast<std::size_t> (k)] =
          representative[static_cast<std::size_t> (mesh.triangles[t][static_cast<std::size_t> (k)])];
    if (corners[0] == corners[1] || corners[1] == corners[2] || corners[0] == corners[2])
      continue;
    triangles.push_back (corners);
    triangle_face.push_back (mesh.triangle_face[t]);
  }
  std::vector<int> new_index (n, -1);
  for (const auto& corners : triangles)
    for (const int v : corners)
      new_index[static_cast<std::size_t> (v)] = 0;
  std::vector<Eigen::Vector3d> vertices;
  for (std::size_t i = 0; i < n; ++i)
    if (new_index[i] == 0) {
      new_index[i] = static_cast<int> (vertices.size ());
      vertices.push_back (mesh.vertices[i]);
    }
  for (auto& corners : triangles)
    for (int& v : corners)
      v = new_index[static_cast<std::size_t> (v)];
  const std::size_t removed = n - vertices.size ();
  mesh.vertices = std::move (vertices);
  mesh.triangles = std::move (triangles);
  mesh.triangle_face = std::move (triangle_face);
  return removed;
}

} // namespace pcl_symmetry
