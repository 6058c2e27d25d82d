/* Multi-scale slippage keypoints of a scan: read it, estimate normals, detect keypoints and
 * print how many there are at which scales.
 *
 *   example_slippage_keypoint <scan.{pcd,ply,obj,off,stl,xyz,...}>
 */
#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/features/slippage_keypoint.h>
#include <pcl_symmetry/io/scan_io.h>

#include <pcl/features/normal_3d_omp.h>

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
  pcl_symmetry::Scan scan;
  try
  {
    scan = pcl_symmetry::readScan (argv[1]);
  }
  catch (const pcl_symmetry::InputError& e)
  {
    std::cerr << e.what () << "\n";
    return (1);
  }
  using PointT = pcl_symmetry::Scan::Cloud::PointType;
  pcl::PointCloud<pcl::Normal>::Ptr normals (new pcl::PointCloud<pcl::Normal>);
  pcl::NormalEstimationOMP<PointT, pcl::Normal> estimation;
  estimation.setInputCloud (scan.cloud);
  estimation.setKSearch (20);
  estimation.compute (*normals);

  pcl_symmetry::SlippageKeypoint<PointT, pcl::Normal> detector;
  detector.setInputCloud (scan.cloud);
  detector.setNormals (normals);
  pcl::PointCloud<pcl_symmetry::PointKeypoint> keypoints;
  detector.compute (keypoints);

  std::printf ("%s: %zu points, %zu keypoints\nscales (m):", argv[1], scan.cloud->size (),
               keypoints.size ());
  for (const double eps : detector.getScales ())
    std::printf (" %.4f", eps);
  std::printf ("\n");
  for (std::size_t i = 0; i < keypoints.size () && i < 5; ++i)
    std::cout << "keypoint " << detector.getKeypointsIndices ()->indices[i] << ": "
              << keypoints[i] << "\n";
  return (0);
}
