/** \file example_ring_curvature_histogram.cpp  Describe points of a scan (PCD with normals,
  * e.g. the scan.pcd that example_facade_generator writes) with ring curvature histograms and
  * print, for the first one, its nearest descriptor.
  *
  *   example_ring_curvature_histogram SCAN.pcd [SCALE_M] [EVERY_NTH]
  */

#include <pcl_symmetry/features/ring_curvature_histogram.h>

#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <iostream>
#include <limits>
#include <string>
#include <vector>

int
main (int argc, char** argv)
{
  if (argc < 2 || argc > 4) {
    std::cerr << "usage: " << argv[0] << " SCAN.pcd [SCALE_M] [EVERY_NTH]\n";
    return 2;
  }
  const float scale = argc > 2 ? std::stof (argv[2]) : 0.2f;
  const int every = argc > 3 ? std::stoi (argv[3]) : 1000;
  pcl::PointCloud<pcl::PointNormal>::Ptr cloud (new pcl::PointCloud<pcl::PointNormal>);
  if (pcl::io::loadPCDFile (argv[1], *cloud) < 0 || cloud->empty ()) {
    std::cerr << argv[0] << ": " << argv[1] << ": cannot read a point cloud with normals\n";
    return 1;
  }

  // Describe every n-th point (in a pipeline: the keypoints, with their own scales).
  pcl::IndicesPtr queries (new pcl::Indices);
  for (std::size_t i = 0; i < cloud->size (); i += every)
    queries->push_back (static_cast<int> (i));

  pcl_symmetry::RingCurvatureHistogram<pcl::PointNormal, pcl::PointNormal> rch;
  rch.setInputCloud (cloud);
  rch.setInputNormals (cloud);
  rch.setIndices (queries);
  rch.setScales (std::vector<float> (queries->size (), scale));
  pcl::PointCloud<pcl_symmetry::RingCurvatureSignature56> descriptors;
  rch.compute (descriptors);
  if (descriptors.empty ())
    return 1; // compute() has logged why

  std::size_t nearest = 0;
  float best = std::numeric_limits<float>::infinity ();
  for (std::size_t i = 1; i < descriptors.size (); ++i) {
    const float d = pcl_symmetry::ringCurvatureDistance (descriptors[0], descriptors[i]);
    if (d < best) {
      best = d;
      nearest = i;
    }
  }
  std::cout << descriptors.size () << " descriptors at scale " << scale << " m\n"
            << "point " << (*queries)[0] << ": " << descriptors[0] << "\n"
            << "nearest: point " << (*queries)[nearest] << ", distance " << best << "\n";
  return 0;
}
