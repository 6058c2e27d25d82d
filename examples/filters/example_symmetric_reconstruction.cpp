/** \file example_symmetric_reconstruction.cpp  Fill the holes and occlusion shadows of a
  * generated facade from its symmetric instances (the code of SymmetricReconstruction's \code
  * block) and write the result.
  *
  *   example_symmetric_reconstruction OUT.pcd */

#include <pcl_symmetry/filters/symmetric_reconstruction.h>
#include <pcl_symmetry/generation/generate_scene.h>

#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <iostream>

int
main (int argc, char** argv)
{
  if (argc != 2) {
    std::cerr << "usage: " << argv[0] << " OUT.pcd\n";
    return 2;
  }
  pcl_symmetry::GenerateOptions options;
  options.num_points = 50000;
  const pcl_symmetry::GeneratedScene scene = pcl_symmetry::generateScene ("facade", options);
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud (
      new pcl::PointCloud<pcl::PointXYZ> (pcl_symmetry::toXYZ (*scene.cloud)));

  pcl_symmetry::SymmetricReconstruction<pcl::PointXYZ> reconstruction;
  reconstruction.setInputCloud (cloud);          // local frame
  reconstruction.setSymmetrySet (scene.truth);   // point_indices into cloud
  reconstruction.setMode (pcl_symmetry::ReconstructionMode::fill);
  const pcl_symmetry::ReconstructionResult<pcl::PointXYZ> result = reconstruction.reconstruct ();
  if (!result.success)
    return 1;
  if (pcl::io::savePCDFileBinary (argv[1], *result.cloud) != 0) {
    std::cerr << argv[1] << ": cannot write\n";
    return 1;
  }
  std::cout << cloud->size () << " points -> " << result.cloud->size () << " points: "
            << result.num_untouched << " untouched, " << result.num_new
            << " new (holes and shadows filled), " << result.num_outliers
            << " outliers dropped; spacing " << result.spacing << " m\n";
  return 0;
}
