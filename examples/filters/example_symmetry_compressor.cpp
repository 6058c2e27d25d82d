/** \file example_symmetry_compressor.cpp  Compress a generated facade by its ground-truth
  * symmetry into a .psym file and restore it (the code of SymmetryCompressor's \code block).
  *
  *   example_symmetry_compressor OUT.psym */

#include <pcl_symmetry/filters/psym_format.h>
#include <pcl_symmetry/filters/symmetry_compressor.h>
#include <pcl_symmetry/generation/generate_scene.h>

#include <pcl/point_types.h>

#include <iostream>

int
main (int argc, char** argv)
{
  if (argc != 2) {
    std::cerr << "usage: " << argv[0] << " OUT.psym\n";
    return 2;
  }
  pcl_symmetry::GenerateOptions options;
  options.num_points = 50000;
  const pcl_symmetry::GeneratedScene scene = pcl_symmetry::generateScene ("facade", options);
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud (
      new pcl::PointCloud<pcl::PointXYZ> (pcl_symmetry::toXYZ (*scene.cloud)));

  pcl_symmetry::SymmetryCompressor<pcl::PointXYZ> compressor;
  compressor.setInputCloud (cloud);        // the scan, local frame
  compressor.setSymmetrySet (scene.truth); // with point_indices, same frame
  compressor.setTolerance (0.0);           // urshape spacing (m); 0 = point spacing
  const pcl_symmetry::CompressionResult result = compressor.compress ();
  if (!result.success)
    return 1;
  pcl_symmetry::writePsymFile (argv[1], result.data);

  const pcl_symmetry::DecompressionResult<pcl::PointXYZ> restored =
      pcl_symmetry::SymmetryCompressor<pcl::PointXYZ>::decompress (
          pcl_symmetry::readPsymFile (argv[1]));
  std::cout << cloud->size () << " points -> " << result.data.urshapes.size () << " urshapes ("
            << result.num_urshape_points << " points), " << result.data.instances.size ()
            << " transforms, " << result.data.numUncovered () << " uncovered points\n"
            << "restored " << restored.cloud->size () << " points ("
            << restored.num_uncovered << " uncovered, bit-identical)\n";
  return restored.success ? 0 : 1;
}
