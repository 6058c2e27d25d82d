/** \file example_icp_candidate_verifier.cpp  Check with ICP whether a scan repeats itself
  * under a translation: a feature at a scan point is mapped by the translation onto the
  * nearest scan point, and the candidate is verified as FeatureGraphMatcher would.
  *
  *   example_icp_candidate_verifier SCAN.pcd DX DY DZ [SCALE_M] [POINT_INDEX]
  */

#include <pcl_symmetry/graph/feature_graph.h>
#include <pcl_symmetry/matching/icp_candidate_verifier.h>

#include <pcl/io/pcd_io.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_types.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

int
main (int argc, char** argv)
{
  if (argc < 5 || argc > 7) {
    std::cerr << "usage: " << argv[0] << " SCAN.pcd DX DY DZ [SCALE_M] [POINT_INDEX]\n";
    return 2;
  }
  const Eigen::Vector3f shift (std::stof (argv[2]), std::stof (argv[3]), std::stof (argv[4]));
  const float scale = argc > 5 ? std::stof (argv[5]) : 0.2f;
  const int index = argc > 6 ? std::stoi (argv[6]) : 0;
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud (new pcl::PointCloud<pcl::PointXYZ>);
  if (pcl::io::loadPCDFile (argv[1], *cloud) < 0 || index < 0 ||
      index >= static_cast<int> (cloud->size ())) {
    std::cerr << argv[0] << ": " << argv[1] << ": cannot read a cloud with point " << index << "\n";
    return 1;
  }

  // Two features (in a pipeline: the keypoints): a scan point and the scan point nearest to
  // its translated position.
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud (cloud);
  pcl::PointXYZ moved = (*cloud)[index];
  moved.getVector3fMap () += shift;
  pcl::Indices nearest (1);
  std::vector<float> squared (1);
  tree.nearestKSearch (moved, 1, nearest, squared);
  std::vector<pcl_symmetry::FeatureNode> nodes (2);
  nodes[0].position = (*cloud)[index].getVector3fMap ();
  nodes[1].position = (*cloud)[nearest[0]].getVector3fMap ();
  nodes[0].scale = nodes[1].scale = scale;
  auto graph = std::make_shared<pcl_symmetry::FeatureGraph> ();
  graph->buildKnn (nodes, 1);

  const pcl_symmetry::IcpCandidateVerifier<pcl::PointXYZ> verifier (cloud, graph);
  Eigen::Matrix4d transform = Eigen::Matrix4d::Identity ();
  transform.topRightCorner<3, 1> () = shift.cast<double> ();
  const pcl_symmetry::IcpVerificationResult result = verifier.verify (transform, {0}, {1});
  std::cout << "candidate " << pcl_symmetry::toString (result.status) << ": "
            << result.source_points << " -> " << result.target_points << " points, RMS "
            << std::sqrt (result.fitness) << " m (limit " << std::sqrt (result.fitness_threshold)
            << " m)\nrefined transform:\n"
            << result.transform << "\n";
  return result.accepted () ? 0 : 3;
}
