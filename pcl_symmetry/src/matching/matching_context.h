#pragma once

/** \file matching_context.h  (private) What every RANSAC iteration of FeatureGraphMatcher
  * shares, read-only: the graph, the tolerances, an index of the edges, a position
  * index and the edges' importance (thesis ch. 2.4.5, initialisation). */

#include "edge_index.h"

#include <pcl_symmetry/features/point_kdtree.h>
#include <pcl_symmetry/graph/feature_graph.h>
#include <pcl_symmetry/matching/feature_graph_matcher.h>

#include <Eigen/Core>

#include <cstddef>
#include <memory>
#include <vector>

namespace pcl_symmetry {
namespace matching_detail {

/** Tolerances of dist_G; every normalised term must be <= epsilon. */
struct Tolerances
{
  double epsilon = 1.0;
  /** Position tolerance relative to the feature scale. */
  double position = 0.5;
  /** Normal tolerance (radians). */
  double normal = 0.5;
  /** Descriptor tolerance (descriptor distance units). */
  double descriptor = 1.0;
  /** Scale tolerance (octaves). */
  double scale_octaves = 0.75;
  bool allow_reflection = false;
};

/** Settings of the growth of one instance set. */
struct GrowthSettings
{
  int min_instances = 2;
  int min_features = 4;
  double feature_support = 0.5;
  int instance_search_edges = 8;
  /** Seed candidates: each feature's this many shortest edges (0 = every edge). */
  int seed_edges_per_feature = 1;
};

/** The shared, read-only state. Built once by buildContext (). */
struct Context
{
  const FeatureGraph* graph = nullptr;
  Tolerances tolerances;
  GrowthSettings growth;
  FeatureGraphMatcher::DescriptorDistance distance;
  const FeatureGraphMatcher::CandidateVerifier* verifier = nullptr;

  /** Per node: whether it has a valid descriptor. */
  std::vector<char> has_descriptor;
  /** The edges by rigid invariants and descriptors. */
  std::unique_ptr<EdgeIndex> edge_index;
  /** Node positions. */
  std::unique_ptr<PointKdTree> positions;
  /** Per edge of graph->edges (): its importance, sum of (epsilon - dist_G) over its matches. */
  std::vector<double> importance;
  /** Per node: the indices (into graph->edges ()) of its edges. */
  std::vector<std::vector<int>> incident_edges;
  /** Ordered (edge, matching edge) pairs found by the initialisation. */
  std::size_t candidate_pairs = 0;
};

/** A match of an edge (a, b) of the urshape onto (a2, b2). */
struct EdgeMatch
{
  int a2 = -1;
  int b2 = -1;
  Eigen::Matrix4d transform = Eigen::Matrix4d::Identity ();
  /** dist_G in [0, epsilon]. */
  double distance = 0.0;
};

/** The normalised node term of a correspondence a -> b (descriptor and scale), or a value
  * > epsilon when they are incompatible (no descriptor, too different). */
double
nodeTerm (const Context& context, int a, int b);

/** Angle (radians) between two unit vectors. */
double
angleBetween (const Eigen::Vector3d& u, const Eigen::Vector3d& v);

/** Which nodes are taken during one RANSAC iteration: used by a finished set, or claimed by
  * the set being grown (stamped with the growth's epoch, so clearing is O(1)). */
class Occupancy
{
public:
  explicit Occupancy (std::size_t nodes) : used_ (nodes, 0), claim_ (nodes, 0u) {}

  bool
  isFree (int i) const
  {
    return !used_[static_cast<std::size_t> (i)] && claim_[static_cast<std::size_t> (i)] != epoch_;
  }
  bool
  isUsed (int i) const
  {
    return used_[static_cast<std::size_t> (i)] != 0;
  }
  void
  claim (int i)
  {
    claim_[static_cast<std::size_t> (i)] = epoch_;
  }
  void
  release (int i)
  {
    claim_[static_cast<std::size_t> (i)] = 0u;
  }
  void
  markUsed (int i)
  {
    used_[static_cast<std::size_t> (i)] = 1;
  }
  /** Forget every claim. */
  void
  newEpoch ()
  {
    ++epoch_;
  }

private:
  std::vector<char> used_;
  std::vector<unsigned> claim_;
  unsigned epoch_ = 1u;
};

/** Every match of the edge (a, b) onto a graph edge (a2, b2) (a -> a2, b -> b2) sharing no
  * node with it and, when \a occupancy is given, with a2 and b2 free; with \a limit > 0 only
  * among the 2 limit + 2 edges of nearest key, and at most \a limit. Mirror-ambiguous fits give
  * both transforms. Appended to \a matches in the edge index's order (deterministic). */
void
findEdgeMatches (const Context& context, int a, int b, const Occupancy* occupancy,
                 std::vector<EdgeMatch>& matches, std::size_t limit = 0);

/** Matches counted per edge for its importance: edges recurring more often than this are
  * all equally important. */
constexpr std::size_t kImportanceMatches = 16;

/** Build the context: tolerances (derives the descriptor tolerance when
  * \a descriptor_tolerance is 0), edge index, position index, importance. Uses OpenMP. */
void
buildContext (const FeatureGraph& graph, const Tolerances& tolerances,
              double descriptor_tolerance, const GrowthSettings& growth, FeatureGraphMatcher::DescriptorDistance distance,
              const FeatureGraphMatcher::CandidateVerifier* verifier, Context& context);

/** The match of (a, b) onto (a2, b2) (a -> a2, b -> b2): false when any term exceeds
  * epsilon. Writes up to two matches (both mirror images when reflections are allowed and
  * the fit cannot tell them apart). */
int
matchEdge (const Context& context, int a, int b, int a2, int b2, EdgeMatch out[2]);

} // namespace matching_detail
} // namespace pcl_symmetry
