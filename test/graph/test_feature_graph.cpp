#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/graph/feature_graph.h>
#include <pcl_symmetry/point_types.h>

#include <gtest/gtest.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

using pcl_symmetry::FeatureGraph;
using pcl_symmetry::FeatureNode;
using pcl_symmetry::ParameterError;

namespace {

const float kNaN = std::numeric_limits<float>::quiet_NaN ();

/** n nodes at random positions in [0, 1]^3, random unit normals, scale 0.05 + i / 1000,
  * a 4-D descriptor (i, 2i, 3i, 4i) and source_index 100 + i. */
std::vector<FeatureNode>
randomNodes (int n, std::uint32_t seed)
{
  std::mt19937 rng (seed);
  std::uniform_real_distribution<float> uniform (0.0f, 1.0f);
  std::normal_distribution<float> gauss (0.0f, 1.0f);
  std::vector<FeatureNode> nodes (static_cast<std::size_t> (n));
  for (int i = 0; i < n; ++i) {
    FeatureNode& node = nodes[static_cast<std::size_t> (i)];
    node.position = Eigen::Vector3f (uniform (rng), uniform (rng), uniform (rng));
    node.normal = Eigen::Vector3f (gauss (rng), gauss (rng), gauss (rng)).normalized ();
    node.scale = 0.05f + 0.001f * static_cast<float> (i);
    node.descriptor = {float (i), 2.0f * i, 3.0f * i, 4.0f * i};
    node.source_index = 100 + i;
  }
  return nodes;
}

/** The brute-force k-nearest-neighbour edge set, symmetrised, as sorted (i < j) pairs. */
std::vector<std::pair<int, int>>
bruteForceKnnEdges (const std::vector<FeatureNode>& nodes, int k)
{
  const int n = static_cast<int> (nodes.size ());
  std::set<std::pair<int, int>> edges;
  for (int i = 0; i < n; ++i) {
    std::vector<std::pair<float, int>> by_distance;
    for (int j = 0; j < n; ++j)
      if (j != i)
        by_distance.emplace_back ((nodes[i].position - nodes[j].position).squaredNorm (), j);
    std::sort (by_distance.begin (), by_distance.end ());
    for (int r = 0; r < std::min<int> (k, static_cast<int> (by_distance.size ())); ++r) {
      const int j = by_distance[r].second;
      edges.emplace (std::min (i, j), std::max (i, j));
    }
  }
  return {edges.begin (), edges.end ()};
}

/** The structural invariants every FeatureGraph keeps. */
void
expectConsistent (const FeatureGraph& graph)
{
  const std::size_t n = graph.numNodes ();
  ASSERT_EQ (boost::num_vertices (graph.graph ()), n);
  EXPECT_EQ (graph.numEdges (), graph.edges ().size ());
  EXPECT_TRUE (std::is_sorted (graph.edges ().begin (), graph.edges ().end ()));
  EXPECT_EQ (std::adjacent_find (graph.edges ().begin (), graph.edges ().end ()), graph.edges ().end ())
      << "duplicate edge";

  std::size_t degree_sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::vector<int>& list = graph.neighbours (i);
    degree_sum += list.size ();
    EXPECT_TRUE (std::is_sorted (list.begin (), list.end ()));
    EXPECT_EQ (std::adjacent_find (list.begin (), list.end ()), list.end ());
    EXPECT_EQ (list.size (), boost::out_degree (static_cast<FeatureGraph::Vertex> (i), graph.graph ()));
    for (const int j : list) {
      ASSERT_GE (j, 0);
      ASSERT_LT (static_cast<std::size_t> (j), n);
      EXPECT_NE (static_cast<std::size_t> (j), i) << "self loop at node " << i;
      const std::vector<int>& back = graph.neighbours (static_cast<std::size_t> (j));
      EXPECT_TRUE (std::binary_search (back.begin (), back.end (), static_cast<int> (i)))
          << "edge " << i << " -> " << j << " is not symmetric";
    }
  }
  EXPECT_EQ (degree_sum, 2 * graph.numEdges ());

  for (const auto& [a, b] : graph.edges ()) {
    EXPECT_LT (a, b);
    const std::vector<int>& list = graph.neighbours (static_cast<std::size_t> (a));
    EXPECT_TRUE (std::binary_search (list.begin (), list.end (), b));
  }

  // Boost's edge properties: the Euclidean length of every edge.
  std::size_t boost_edges = 0;
  for (auto [it, end] = boost::edges (graph.graph ()); it != end; ++it) {
    const auto a = boost::source (*it, graph.graph ());
    const auto b = boost::target (*it, graph.graph ());
    EXPECT_NE (a, b);
    const float expected = (graph.node (a).position - graph.node (b).position).norm ();
    EXPECT_NEAR (graph.graph ()[*it].length, expected, 1e-6f);
    ++boost_edges;
  }
  EXPECT_EQ (boost_edges, graph.numEdges ());
}

pcl_symmetry::PointKeypoint
makeKeypoint (float x, float y, float z, float scale)
{
  pcl_symmetry::PointKeypoint p;
  p.x = x;
  p.y = y;
  p.z = z;
  p.normal_x = 0.0f;
  p.normal_y = 0.0f;
  p.normal_z = 2.0f;   // not unit: buildFromKeypoints normalises
  p.scale = scale;
  p.measure = 1.0f;
  return p;
}

} // namespace

TEST (FeatureGraph, DefaultIsEmpty)
{
  const FeatureGraph graph;
  EXPECT_EQ (graph.numNodes (), 0u);
  EXPECT_EQ (graph.numEdges (), 0u);
  EXPECT_TRUE (graph.edges ().empty ());
  EXPECT_EQ (graph.medianScale (), 0.0f);
  EXPECT_EQ (FeatureGraph::kDefaultNeighbours, 20);
}

TEST (FeatureGraph, KnnIsTheExactSymmetrisedKNearestGraph)
{
  const std::vector<FeatureNode> nodes = randomNodes (300, 1);
  for (const int k : {1, 5, 20}) {
    FeatureGraph graph;
    graph.buildKnn (nodes, k);
    ASSERT_EQ (graph.numNodes (), nodes.size ());
    expectConsistent (graph);
    for (std::size_t i = 0; i < nodes.size (); ++i)
      EXPECT_GE (graph.neighbours (i).size (), static_cast<std::size_t> (k)) << "node " << i;
    EXPECT_EQ (graph.edges (), bruteForceKnnEdges (nodes, k)) << "k = " << k;
    // Symmetrised: between n k / 2 and n k edges.
    EXPECT_GE (graph.numEdges (), nodes.size () * k / 2);
    EXPECT_LE (graph.numEdges (), nodes.size () * k);
  }
}

TEST (FeatureGraph, KnnKeepsNodesInOrder)
{
  const std::vector<FeatureNode> nodes = randomNodes (50, 2);
  FeatureGraph graph;
  graph.buildKnn (nodes, 4);
  ASSERT_EQ (graph.numNodes (), nodes.size ());
  for (std::size_t i = 0; i < nodes.size (); ++i) {
    EXPECT_EQ (graph.node (i).position, nodes[i].position);
    EXPECT_EQ (graph.node (i).normal, nodes[i].normal);
    EXPECT_EQ (graph.node (i).scale, nodes[i].scale);
    EXPECT_EQ (graph.node (i).descriptor, nodes[i].descriptor);
    EXPECT_EQ (graph.node (i).source_index, nodes[i].source_index);
    EXPECT_TRUE (graph.node (i).hasDescriptor ());
  }
  // Scales 0.050 .. 0.099: the median is the 26th (index 25) smallest = 0.075.
  EXPECT_NEAR (graph.medianScale (), 0.075f, 1e-6f);
}

TEST (FeatureGraph, KnnOnALineHasTheExpectedEdges)
{
  // Nodes at x = 0, 1, 3, 6, 10: gaps grow, so each node's nearest neighbour is known.
  const float xs[] = {0.0f, 1.0f, 3.0f, 6.0f, 10.0f};
  std::vector<FeatureNode> nodes;
  for (const float x : xs) {
    FeatureNode node;
    node.position = Eigen::Vector3f (x, 0.0f, 0.0f);
    nodes.push_back (node);
  }
  FeatureGraph graph;
  graph.buildKnn (nodes, 1);
  const std::vector<std::pair<int, int>> expected = {{0, 1}, {1, 2}, {2, 3}, {3, 4}};
  EXPECT_EQ (graph.edges (), expected);
  EXPECT_EQ (graph.neighbours (1), (std::vector<int>{0, 2}));
  expectConsistent (graph);
  for (auto [it, end] = boost::edges (graph.graph ()); it != end; ++it) {
    const auto a = std::min (boost::source (*it, graph.graph ()), boost::target (*it, graph.graph ()));
    EXPECT_FLOAT_EQ (graph.graph ()[*it].length, xs[a + 1] - xs[a]);
  }
}

TEST (FeatureGraph, KnnWithKAtLeastNIsComplete)
{
  const std::vector<FeatureNode> nodes = randomNodes (7, 3);
  FeatureGraph graph;
  graph.buildKnn (nodes, 20);
  EXPECT_EQ (graph.numEdges (), 7u * 6u / 2u);
  for (std::size_t i = 0; i < 7; ++i)
    EXPECT_EQ (graph.neighbours (i).size (), 6u);
  expectConsistent (graph);
}

TEST (FeatureGraph, KnnOfTinyInputs)
{
  FeatureGraph graph;
  graph.buildKnn ({}, 5);
  EXPECT_EQ (graph.numNodes (), 0u);
  EXPECT_EQ (graph.numEdges (), 0u);
  EXPECT_EQ (graph.medianScale (), 0.0f);

  graph.buildKnn (randomNodes (1, 4), 5);
  EXPECT_EQ (graph.numNodes (), 1u);
  EXPECT_EQ (graph.numEdges (), 0u);
  EXPECT_TRUE (graph.neighbours (0).empty ());
}

TEST (FeatureGraph, KnnCoincidentNodesGetNoSelfLoop)
{
  // Several nodes at the same position: joined to each other, never to themselves.
  std::vector<FeatureNode> nodes = randomNodes (10, 5);
  for (int i = 1; i < 4; ++i)
    nodes[i].position = nodes[0].position;
  FeatureGraph graph;
  graph.buildKnn (nodes, 3);
  expectConsistent (graph);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      if (i != j) {
        const std::vector<int>& list = graph.neighbours (static_cast<std::size_t> (i));
        EXPECT_TRUE (std::binary_search (list.begin (), list.end (), j)) << i << " - " << j;
      }
  EXPECT_EQ (graph.edges (), bruteForceKnnEdges (nodes, 3));
}

TEST (FeatureGraph, RebuildReplacesTheGraph)
{
  FeatureGraph graph;
  graph.buildKnn (randomNodes (40, 6), 6);
  graph.buildKnn (randomNodes (10, 7), 2);
  EXPECT_EQ (graph.numNodes (), 10u);
  expectConsistent (graph);
  EXPECT_EQ (graph.edges (), bruteForceKnnEdges (randomNodes (10, 7), 2));
}

TEST (FeatureGraph, KnnRejectsBadParameters)
{
  const std::vector<FeatureNode> nodes = randomNodes (10, 8);
  FeatureGraph graph;
  EXPECT_THROW (graph.buildKnn (nodes, 0), ParameterError);
  EXPECT_THROW (graph.buildKnn (nodes, -3), ParameterError);

  std::vector<FeatureNode> bad = nodes;
  bad[4].position.y () = kNaN;
  EXPECT_THROW (graph.buildKnn (bad, 3), ParameterError);
  bad = nodes;
  bad[2].normal = Eigen::Vector3f (0.0f, 0.0f, 2.0f);   // not unit
  EXPECT_THROW (graph.buildKnn (bad, 3), ParameterError);
  bad = nodes;
  bad[2].normal = Eigen::Vector3f (kNaN, 0.0f, 1.0f);
  EXPECT_THROW (graph.buildKnn (bad, 3), ParameterError);
  bad = nodes;
  bad[7].scale = 0.0f;
  EXPECT_THROW (graph.buildKnn (bad, 3), ParameterError);
  bad[7].scale = -0.1f;
  EXPECT_THROW (graph.buildKnn (bad, 3), ParameterError);
  bad[7].scale = kNaN;
  EXPECT_THROW (graph.buildKnn (bad, 3), ParameterError);

  // The message names the node.
  bad = nodes;
  bad[6].position.x () = kNaN;
  try {
    graph.buildKnn (bad, 3);
    FAIL () << "no exception";
  }
  catch (const ParameterError& e) {
    EXPECT_NE (std::string (e.what ()).find ("node 6"), std::string::npos) << e.what ();
  }

  // A node without descriptor is valid (it just never matches).
  bad = nodes;
  bad[1].descriptor.clear ();
  bad[3].descriptor[2] = kNaN;
  EXPECT_NO_THROW (graph.buildKnn (bad, 3));
  EXPECT_FALSE (graph.node (1).hasDescriptor ());
  EXPECT_FALSE (graph.node (3).hasDescriptor ());
  EXPECT_TRUE (graph.node (0).hasDescriptor ());
}

TEST (FeatureGraph, FromEdgesMergesDuplicatesAndReversedPairs)
{
  const std::vector<FeatureNode> nodes = randomNodes (5, 9);
  FeatureGraph graph;
  graph.buildFromEdges (nodes, {{0, 1}, {1, 0}, {0, 1}, {3, 2}, {2, 3}, {4, 0}, {1, 2}});
  const std::vector<std::pair<int, int>> expected = {{0, 1}, {0, 4}, {1, 2}, {2, 3}};
  EXPECT_EQ (graph.edges (), expected);
  EXPECT_EQ (graph.numEdges (), 4u);
  EXPECT_EQ (graph.neighbours (0), (std::vector<int>{1, 4}));
  EXPECT_EQ (graph.neighbours (1), (std::vector<int>{0, 2}));
  EXPECT_EQ (graph.neighbours (2), (std::vector<int>{1, 3}));
  EXPECT_EQ (graph.neighbours (3), (std::vector<int>{2}));
  EXPECT_EQ (graph.neighbours (4), (std::vector<int>{0}));
  expectConsistent (graph);

  // No edges at all: isolated nodes.
  graph.buildFromEdges (nodes, {});
  EXPECT_EQ (graph.numNodes (), 5u);
  EXPECT_EQ (graph.numEdges (), 0u);
}

TEST (FeatureGraph, FromEdgesRejectsBadEdgesAndNodes)
{
  const std::vector<FeatureNode> nodes = randomNodes (5, 10);
  FeatureGraph graph;
  EXPECT_THROW (graph.buildFromEdges (nodes, {{0, 1}, {1, 5}}), ParameterError);
  EXPECT_THROW (graph.buildFromEdges (nodes, {{-1, 2}}), ParameterError);
  EXPECT_THROW (graph.buildFromEdges (nodes, {{2, 2}}), ParameterError);
  EXPECT_THROW (graph.buildFromEdges ({}, {{0, 1}}), ParameterError);

  std::vector<FeatureNode> bad = nodes;
  bad[3].scale = -1.0f;
  EXPECT_THROW (graph.buildFromEdges (bad, {{0, 1}}), ParameterError);
  bad = nodes;
  bad[0].position.z () = std::numeric_limits<float>::infinity ();
  EXPECT_THROW (graph.buildFromEdges (bad, {{0, 1}}), ParameterError);

  try {
    graph.buildFromEdges (nodes, {{0, 1}, {3, 3}});
    FAIL () << "no exception";
  }
  catch (const ParameterError& e) {
    EXPECT_NE (std::string (e.what ()).find ("edge 1"), std::string::npos) << e.what ();
  }
}

TEST (FeatureGraph, FromKeypointsSkipsInvalidKeypoints)
{
  pcl::PointCloud<pcl_symmetry::PointKeypoint> keypoints;
  pcl::PointCloud<pcl_symmetry::RingCurvatureSignature56> descriptors;
  for (int i = 0; i < 12; ++i) {
    keypoints.push_back (makeKeypoint (0.1f * i + 0.007f * i * i, 0.03f * std::sin (1.7f * i),
                                      0.0f, 0.02f + 0.01f * i));
    pcl_symmetry::RingCurvatureSignature56 d;
    for (int b = 0; b < pcl_symmetry::RingCurvatureSignature56::descriptorSize (); ++b)
      d.histogram[b] = static_cast<float> (i * 100 + b);
    descriptors.push_back (d);
  }
  keypoints[3].y = kNaN;          // no position
  keypoints[7].normal_x = kNaN;   // no normal
  keypoints[9].normal_x = keypoints[9].normal_y = keypoints[9].normal_z = 0.0f;   // zero normal
  keypoints[10].scale = 0.0f;     // no scale
  descriptors[5].histogram[4] = kNaN;   // a node without descriptor, but kept

  FeatureGraph graph;
  graph.buildFromKeypoints (keypoints, descriptors, 3);
  const std::vector<int> kept = {0, 1, 2, 4, 5, 6, 8, 11};
  ASSERT_EQ (graph.numNodes (), kept.size ());
  for (std::size_t n = 0; n < kept.size (); ++n) {
    const FeatureNode& node = graph.node (n);
    const int i = kept[n];
    EXPECT_EQ (node.source_index, i);
    EXPECT_EQ (node.position, keypoints[i].getVector3fMap ());
    EXPECT_NEAR ((node.normal - Eigen::Vector3f::UnitZ ()).norm (), 0.0f, 1e-6f);
    EXPECT_FLOAT_EQ (node.scale, keypoints[i].scale);
    ASSERT_EQ (node.descriptor.size (), static_cast<std::size_t> (pcl_symmetry::RingCurvatureSignature56::descriptorSize ()));
    if (i == 5) {
      EXPECT_FALSE (node.hasDescriptor ());
      continue;
    }
    EXPECT_TRUE (node.hasDescriptor ());
    for (int b = 0; b < pcl_symmetry::RingCurvatureSignature56::descriptorSize (); ++b)
      EXPECT_EQ (node.descriptor[b], static_cast<float> (i * 100 + b));
  }
  expectConsistent (graph);
  for (std::size_t n = 0; n < graph.numNodes (); ++n)
    EXPECT_GE (graph.neighbours (n).size (), 3u);
  // The kNN graph is the one of the kept nodes.
  std::vector<FeatureNode> nodes;
  for (std::size_t n = 0; n < graph.numNodes (); ++n)
    nodes.push_back (graph.node (n));
  EXPECT_EQ (graph.edges (), bruteForceKnnEdges (nodes, 3));
}

TEST (FeatureGraph, FromKeypointsWithFpfh)
{
  pcl::PointCloud<pcl_symmetry::PointKeypoint> keypoints;
  pcl::PointCloud<pcl::FPFHSignature33> descriptors;
  std::mt19937 rng (11);
  std::uniform_real_distribution<float> uniform (0.0f, 1.0f);
  for (int i = 0; i < 40; ++i) {
    keypoints.push_back (makeKeypoint (uniform (rng), uniform (rng), uniform (rng), 0.1f));
    pcl::FPFHSignature33 d;
    for (int b = 0; b < 33; ++b)
      d.histogram[b] = static_cast<float> (i + b);
    descriptors.push_back (d);
  }
  FeatureGraph graph;
  graph.buildFromKeypoints (keypoints, descriptors);   // default k = 20
  ASSERT_EQ (graph.numNodes (), 40u);
  expectConsistent (graph);
  for (std::size_t n = 0; n < 40; ++n) {
    EXPECT_GE (graph.neighbours (n).size (), 20u);
    ASSERT_EQ (graph.node (n).descriptor.size (), 33u);
    EXPECT_EQ (graph.node (n).descriptor[32], static_cast<float> (n + 32));
    EXPECT_EQ (graph.node (n).source_index, static_cast<int> (n));
  }
  EXPECT_FLOAT_EQ (graph.medianScale (), 0.1f);
}

TEST (FeatureGraph, FromKeypointsRejectsMismatchedSizesAndBadK)
{
  pcl::PointCloud<pcl_symmetry::PointKeypoint> keypoints;
  pcl::PointCloud<pcl_symmetry::RingCurvatureSignature56> descriptors;
  for (int i = 0; i < 5; ++i)
    keypoints.push_back (makeKeypoint (float (i), 0.0f, 0.0f, 0.1f));
  descriptors.resize (4);
  FeatureGraph graph;
  EXPECT_THROW (graph.buildFromKeypoints (keypoints, descriptors, 3), ParameterError);
  descriptors.resize (5);
  EXPECT_THROW (graph.buildFromKeypoints (keypoints, descriptors, 0), ParameterError);
  EXPECT_NO_THROW (graph.buildFromKeypoints (keypoints, descriptors, 2));
  EXPECT_EQ (graph.numNodes (), 5u);

  // Empty clouds: an empty graph.
  keypoints.clear ();
  descriptors.clear ();
  EXPECT_NO_THROW (graph.buildFromKeypoints (keypoints, descriptors));
  EXPECT_EQ (graph.numNodes (), 0u);
}
