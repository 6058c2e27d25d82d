/* Read a point cloud or mesh with pcl_symmetry::readScan () and print what it holds.
 *
 *   example_read_scan <scan.{pcd,ply,obj,off,stl,xyz,txt,asc,pts}>
 */
#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/io/scan_io.h>

#include <cstdio>
#include <iostream>

int
main (int argc, char** argv)
{
  if (argc != 2)
  {
    std::cerr << "usage: " << argv[0] << " <scan file>\n";
    return (1);
  }
  try
  {
    const pcl_symmetry::Scan scan = pcl_symmetry::readScan (argv[1]);
    std::printf ("%s: %zu points (%u x %u), %zu polygons%s\n", scan.path.c_str (),
                 scan.cloud->size (), scan.cloud->width, scan.cloud->height,
                 scan.polygons.size (), scan.cloud->is_dense ? "" : ", some points not finite");
    std::printf ("offset (file = local + offset): %.3f %.3f %.3f\n", scan.offset.x (),
                 scan.offset.y (), scan.offset.z ());
    std::printf ("normals: %s, colour: %s\n", scan.has_normals ? "yes" : "no",
                 scan.has_color ? "yes" : "no");
    for (const auto& field : scan.scalar_fields)
      std::printf ("field %s: first value %g\n", field.first.c_str (),
                   field.second.empty () ? 0.0 : field.second.front ());
    if (!scan.cloud->empty ())
    {
      const Eigen::Vector3d p = scan.filePoint (0);
      std::printf ("first point in file coordinates: %.6f %.6f %.6f\n", p.x (), p.y (), p.z ());
    }
  }
  catch (const pcl_symmetry::InputError& e)
  {
    std::cerr << e.what () << "\n";
    return (1);
  }
  return (0);
}
