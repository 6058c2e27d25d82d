#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/io/scan_io.h>
#include <pcl_symmetry/mesh/triangle_mesh.h>

#include <cmath>

namespace pcl_symmetry {

double
TriangleMesh::boundingBoxDiagonal () const
{
  if (vertices.empty ())
    return 0.0;
  Eigen::Vector3d low = vertices.front (), high = vertices.front ();
  for (const Eigen::Vector3d& v : vertices) {
    low = low.cwiseMin (v);
    high = high.cwiseMax (v);
  }
  return (high - low).norm ();
}

TriangleMesh
readTriangleMesh (const std::string& path)
{
  const Scan scan = readScan (path);
  if (scan.polygons.empty ())
    throw InputError (path + ": no faces (" + std::to_string (scan.cloud->size ()) +
                      " vertices): a triangle mesh is needed");
  TriangleMesh mesh;
  mesh.path = path;
  mesh.offset = scan.offset;
  mesh.num_input_faces = scan.polygons.size ();
  mesh.vertices.reserve (scan.cloud->size ());
  for (const auto& p : *scan.cloud)
    mesh.vertices.emplace_back (p.x, p.y, p.z);
  for (std::size_t f = 0; f < scan.polygons.size (); ++f) {
    const auto& corners = scan.polygons[f].vertices;
    for (const auto v : corners)
      if (!mesh.vertices[v].allFinite ())
        throw InputError (path + ": face " + std::to_string (f) + " uses vertex " +
                          std::to_string (v) + ", which is not finite");
    // The readers guarantee >= 3 corners within range; larger polygons become fans.
    for (std::size_t k = 1; k + 1 < corners.size (); ++k) {
      mesh.triangles.push_back ({static_cast<int> (corners[0]), static_cast<int> (corners[k]),
                                 static_cast<int> (corners[k + 1])});
      mesh.triangle_face.push_back (static_cast<int> (f));
    }
  }
  return mesh;
}

} // namespace pcl_symmetry
