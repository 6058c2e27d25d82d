#pragma once

/** \file feature_graph.h  The graph of features G = (K, E) of thesis ch. 2.3.2: nodes are
  * keypoints (or image corners, mesh triangles: any feature with a position, a normal, a scale
  * and a descriptor), edges connect each feature to its k nearest features. */

#include <pcl_symmetry/exports.h>

#include <pcl/point_cloud.h>

#include <Eigen/Core>
#include <boost/graph/adjacency_list.hpp>

#include <cstddef>
#include <memory>
#include <utility>
#include <vector>

namespace pcl_symmetry {

/** \brief A feature as the matcher sees it (thesis ch. 2.7: the feature representation is
  * encapsulated so that one matcher serves point clouds, images and meshes).
  *
  * - point clouds: a keypoint, its normal, its scale eps(k) and its ring curvature histogram;
  * - images: a corner at (u, v, 0) with normal (0, 0, 1);
  * - meshes: a triangle's centroid and normal, scale sqrt (area).
  */
struct PCL_SYMMETRY_EXPORT FeatureNode
{
  /** Position (metres, the cloud's local frame). Finite. */
  Eigen::Vector3f position = Eigen::Vector3f::Zero ();
  /** Unit normal. Finite. */
  Eigen::Vector3f normal = Eigen::Vector3f::UnitZ ();
  /** Feature scale (metres, > 0): the radius of the neighbourhood it describes. */
  float scale = 1.0f;
  /** Descriptor; empty or with a non-finite entry when the feature has none (such a node
    * never matches another). All valid descriptors of a graph have the same length. */
  std::vector<float> descriptor;
  /** Index of the feature in the caller's keypoint cloud (or mesh, image), -1 if none. */
  int source_index = -1;

  /** \return true when the descriptor is non-empty and finite. */
  bool
  hasDescriptor () const;
};

/** \brief An edge: its Euclidean length (metres). */
struct FeatureEdge
{
  float length = 0.0f;
};

/** \brief The feature graph, held in a Boost.Graph adjacency list (undirected, no parallel
  * edges, no self loops).
  *
  * \code
  * // keypoints: pcl::PointCloud<pcl_symmetry::PointKeypoint>, descriptors: one per keypoint
  * pcl_symmetry::FeatureGraph graph;
  * graph.buildFromKeypoints (keypoints, descriptors);   // k = 20 nearest neighbours
  * std::cout << graph.numNodes () << " nodes, " << graph.numEdges () << " edges\n";
  * \endcode
  */
class PCL_SYMMETRY_EXPORT FeatureGraph
{
public:
  using Ptr = std::shared_ptr<FeatureGraph>;
  using ConstPtr = std::shared_ptr<const FeatureGraph>;
  using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, FeatureNode,
                                      FeatureEdge>;
  using Vertex = Graph::vertex_descriptor;

  /** Default number of nearest neighbours per feature (thesis: "typically k = 20"). */
  static constexpr int kDefaultNeighbours = 20;

  FeatureGraph () = default;

  /** \brief The k-nearest-neighbour graph: every node is joined to its k nearest nodes (by
    * position; ties by index), symmetrised, so a node may have more than k edges.
    * \throws ParameterError when k < 1 or a node's position, normal or scale is invalid
    *   (the message names the node). */
  void
  buildKnn (std::vector<FeatureNode> nodes, int k = kDefaultNeighbours);

  /** \brief A graph with given connectivity (e.g. a triangle mesh's adjacency, #9).
    * Duplicate and reversed pairs are merged.
    * \throws ParameterError when an edge names a node outside [0, nodes.size ()) or joins a node
    *   to itself, or a node is invalid. */
  void
  buildFromEdges (std::vector<FeatureNode> nodes,
                  const std::vector<std::pair<int, int>>& edges);

  /** \brief Nodes from a keypoint cloud (x y z, normal_x.., scale: pcl_symmetry::PointKeypoint)
    * and one descriptor per keypoint (any registered PCL feature type with a point
    * representation: RingCurvatureSignature56, FPFHSignature33, SHOT352, ...), then buildKnn.
    * Keypoints with a non-finite position or normal are skipped (their source_index is
    * absent from the graph); a NaN descriptor gives a node without descriptor.
    * \throws ParameterError when the two clouds differ in size or k < 1. */
  template <typename KeypointT, typename DescriptorT>
  void
  buildFromKeypoints (const pcl::PointCloud<KeypointT>& keypoints,
                      const pcl::PointCloud<DescriptorT>& descriptors,
                      int k = kDefaultNeighbours);

  std::size_t
  numNodes () const
  {
    return boost::num_vertices (graph_);
  }

  std::size_t
  numEdges () const
  {
    return boost::num_edges (graph_);
  }

  const FeatureNode&
  node (std::size_t i) const
  {
    return graph_[static_cast<Vertex> (i)];
  }

  /** The neighbours of node i, in increasing index order. */
  const std::vector<int>&
  neighbours (std::size_t i) const
  {
    return neighbours_[i];
  }

  /** Every edge once, as (i, j) with i < j, sorted. */
  const std::vector<std::pair<int, int>>&
  edges () const
  {
    return edges_;
  }

  /** The Boost.Graph representation (for BGL algorithms). */
  const Graph&
  graph () const
  {
    return graph_;
  }

  /** Median node scale (metres); 0 for an empty graph. */
  float
  medianScale () const
  {
    return median_scale_;
  }

private:
  void
  assign (std::vector<FeatureNode> nodes, std::vector<std::pair<int, int>> edges);

  Graph graph_;
  std::vector<std::vector<int>> neighbours_;
  std::vector<std::pair<int, int>> edges_;
  float median_scale_ = 0.0f;
};

} // namespace pcl_symmetry

#if defined(PCL_NO_PRECOMPILE) || defined(PCL_SYMMETRY_NO_PRECOMPILE)
#include <pcl_symmetry/graph/impl/feature_graph.hpp>
#endif
