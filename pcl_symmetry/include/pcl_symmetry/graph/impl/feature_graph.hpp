#pragma once

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/graph/feature_graph.h>

#include <pcl/point_representation.h>

#include <cmath>
#include <string>

namespace pcl_symmetry {

template <typename KeypointT, typename DescriptorT>
void
FeatureGraph::buildFromKeypoints (const pcl::PointCloud<KeypointT>& keypoints,
                                  const pcl::PointCloud<DescriptorT>& descriptors, int k)
{
  if (keypoints.size () != descriptors.size ())
    throw ParameterError ("FeatureGraph::buildFromKeypoints: " +
                          std::to_string (keypoints.size ()) + " keypoints but " +
                          std::to_string (descriptors.size ()) + " descriptors");
  if (k < 1)
    throw ParameterError ("FeatureGraph::buildFromKeypoints: k = " + std::to_string (k) +
                          " (must be >= 1)");
  const pcl::DefaultPointRepresentation<DescriptorT> representation;
  const int dimension = representation.getNumberOfDimensions ();

  std::vector<FeatureNode> nodes;
  nodes.reserve (keypoints.size ());
  for (std::size_t i = 0; i < keypoints.size (); ++i) {
    const KeypointT& keypoint = keypoints[i];
    FeatureNode node;
    node.position = keypoint.getVector3fMap ();
    node.normal = keypoint.getNormalVector3fMap ();
    node.scale = keypoint.scale;
    if (!node.position.allFinite () || !node.normal.allFinite () || !(node.normal.norm () > 0.0f) ||
        !std::isfinite (node.scale) || !(node.scale > 0.0f))
      continue;
    node.normal.normalize ();
    node.descriptor.resize (static_cast<std::size_t> (dimension));
    representation.copyToFloatArray (descriptors[i], node.descriptor.data ());
    node.source_index = static_cast<int> (i);
    nodes.push_back (std::move (node));
  }
  buildKnn (std::move (nodes), k);
}

} // namespace pcl_symmetry

#define PCL_SYMMETRY_INSTANTIATE_FeatureGraphFromKeypoints(KeypointT, DescriptorT)             \
  template PCL_SYMMETRY_EXPORT void pcl_symmetry::FeatureGraph::buildFromKeypoints<            \
      KeypointT, DescriptorT> (const pcl::PointCloud<KeypointT>&,                              \
                               const pcl::PointCloud<DescriptorT>&, int);
