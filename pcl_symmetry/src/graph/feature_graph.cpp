#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/features/point_kdtree.h>
#include <pcl_symmetry/graph/feature_graph.h>
#include <pcl_symmetry/graph/impl/feature_graph.hpp>
#include <pcl_symmetry/point_types.h>

#include <pcl/point_types.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace pcl_symmetry {

bool
FeatureNode::hasDescriptor () const
{
  if (descriptor.empty ())
    return false;
  for (const float value : descriptor)
    if (!std::isfinite (value))
      return false;
  return true;
}

namespace {

void
checkNodes (const std::vector<FeatureNode>& nodes, const char* method)
{
  for (std::size_t i = 0; i < nodes.size (); ++i) {
    const FeatureNode& node = nodes[i];
    std::string problem;
    if (!node.position.allFinite ())
      problem = "position is not finite";
    else if (!node.normal.allFinite () || std::abs (node.normal.norm () - 1.0f) > 1e-3f)
      problem = "normal is not a finite unit vector";
    else if (!std::isfinite (node.scale) || !(node.scale > 0.0f))
      problem = "scale " + std::to_string (node.scale) + " is not positive";
    if (!problem.empty ())
      throw ParameterError (std::string ("FeatureGraph::") + method + ": node " +
                            std::to_string (i) + ": " + problem);
  }
}

} // namespace

void
FeatureGraph::buildKnn (std::vector<FeatureNode> nodes, int k)
{
  if (k < 1)
    throw ParameterError ("FeatureGraph::buildKnn: k = " + std::to_string (k) +
                          " (must be >= 1)");
  checkNodes (nodes, "buildKnn");
  std::vector<Eigen::Vector3f> positions (nodes.size ());
  for (std::size_t i = 0; i < nodes.size (); ++i)
    positions[i] = nodes[i].position;
  const PointKdTree tree (positions);

  std::vector<std::vector<std::pair<int, int>>> per_node (nodes.size ());
  const std::size_t wanted = static_cast<std::size_t> (k) + 1;
#pragma omp parallel for schedule(dynamic, 256)
  for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t> (nodes.size ()); ++i) {
    std::vector<PointKdTree::Match> found;
    tree.nearestKSearch (positions[static_cast<std::size_t> (i)], wanted, found);
    int taken = 0;
    for (const PointKdTree::Match& match : found) {
      const int j = static_cast<int> (match.first);
      if (j == i || taken == k)
        continue;
      ++taken;
      per_node[static_cast<std::size_t> (i)].emplace_back (std::min<int> (i, j), std::max<int> (i, j));
    }
  }
  std::vector<std::pair<int, int>> edges;
  for (const auto& list : per_node)
    edges.insert (edges.end (), list.begin (), list.end ());
  assign (std::move (nodes), std::move (edges));
}

void
FeatureGraph::buildFromEdges (std::vector<FeatureNode> nodes,
                              const std::vector<std::pair<int, int>>& edges)
{
  checkNodes (nodes, "buildFromEdges");
  const int n = static_cast<int> (nodes.size ());
  std::vector<std::pair<int, int>> normalised;
  normalised.reserve (edges.size ());
  for (std::size_t e = 0; e < edges.size (); ++e) {
    const auto [a, b] = edges[e];
    if (a < 0 || a >= n || b < 0 || b >= n)
      throw ParameterError ("FeatureGraph::buildFromEdges: edge " + std::to_string (e) + " (" +
                            std::to_string (a) + ", " + std::to_string (b) +
                            ") names a node outside [0, " + std::to_string (n) + ")");
    if (a == b)
      throw ParameterError ("FeatureGraph::buildFromEdges: edge " + std::to_string (e) +
                            " joins node " + std::to_string (a) + " to itself");
    normalised.emplace_back (std::min (a, b), std::max (a, b));
  }
  assign (std::move (nodes), std::move (normalised));
}

void
FeatureGraph::assign (std::vector<FeatureNode> nodes, std::vector<std::pair<int, int>> edges)
{
  std::sort (edges.begin (), edges.end ());
  edges.erase (std::unique (edges.begin (), edges.end ()), edges.end ());

  graph_ = Graph (nodes.size ());
  neighbours_.assign (nodes.size (), {});
  std::vector<float> scales (nodes.size ());
  for (std::size_t i = 0; i < nodes.size (); ++i) {
    scales[i] = nodes[i].scale;
    graph_[static_cast<Vertex> (i)] = std::move (nodes[i]);
  }
  for (const auto& [a, b] : edges) {
    FeatureEdge edge;
    edge.length = (graph_[static_cast<Vertex> (a)].position -
                   graph_[static_cast<Vertex> (b)].position).norm ();
    boost::add_edge (static_cast<Vertex> (a), static_cast<Vertex> (b), edge, graph_);
    neighbours_[static_cast<std::size_t> (a)].push_back (b);
    neighbours_[static_cast<std::size_t> (b)].push_back (a);
  }
  for (auto& list : neighbours_)
    std::sort (list.begin (), list.end ());
  edges_ = std::move (edges);

  median_scale_ = 0.0f;
  if (!scales.empty ()) {
    std::nth_element (scales.begin (), scales.begin () + static_cast<std::ptrdiff_t> (scales.size () / 2),
                      scales.end ());
    median_scale_ = scales[scales.size () / 2];
  }
}

} // namespace pcl_symmetry

PCL_SYMMETRY_INSTANTIATE_FeatureGraphFromKeypoints (pcl_symmetry::PointKeypoint,
                                                    pcl_symmetry::RingCurvatureSignature56)
PCL_SYMMETRY_INSTANTIATE_FeatureGraphFromKeypoints (pcl_symmetry::PointKeypoint, pcl::FPFHSignature33)
PCL_SYMMETRY_INSTANTIATE_FeatureGraphFromKeypoints (pcl_symmetry::PointKeypoint, pcl::SHOT352)
