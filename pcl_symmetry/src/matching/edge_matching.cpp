// dist_G on edges (thesis ch. 2.4.2) and the initialisation of ch. 2.4.5: the edge index, all
// matching edge pairs, and each edge's importance.
#include "vector_kdtree.h"
#include "matching_context.h"

#include <pcl_symmetry/matching/rigid_fit.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl_symmetry {
namespace matching_detail {

namespace {

constexpr double kIncompatible = std::numeric_limits<double>::infinity ();

Eigen::Vector3d
toDouble (const Eigen::Vector3f& v)
{
  return v.cast<double> ();
}

/** Median of the distance of each descriptor to its nearest other descriptor. */
/** \a knn[s]: the nearest rows of query s (node queries[s]); a match equal to s is the query
  * itself, any other is described.size () + (row of described). */
double
medianNearestDistance (const Context& context, const std::vector<int>& queries,
                       const std::vector<int>& described,
                       const std::vector<std::vector<VectorKdTree::Match>>& knn)
{
  std::vector<double> nearest;
  nearest.reserve (queries.size ());
  for (std::size_t row = 0; row < queries.size (); ++row)
    for (const VectorKdTree::Match& match : knn[row])
      if (match.first != row) {
        const int other = described[match.first - described.size ()];
        const double d = context.distance (context.graph->node (static_cast<std::size_t> (queries[row])),
                                           context.graph->node (static_cast<std::size_t> (other)));
        nearest.push_back (d);
        break;
      }
  if (nearest.empty ())
    return 0.0;
  std::nth_element (nearest.begin (), nearest.begin () + static_cast<std::ptrdiff_t> (nearest.size () / 2),
                    nearest.end ());
  return nearest[nearest.size () / 2];
}

} // namespace

double
angleBetween (const Eigen::Vector3d& u, const Eigen::Vector3d& v)
{
  return std::atan2 (u.cross (v).norm (), u.dot (v));
}

double
nodeTerm (const Context& context, int a, int b)
{
  if (!context.has_descriptor[static_cast<std::size_t> (a)] ||
      !context.has_descriptor[static_cast<std::size_t> (b)])
    return kIncompatible;
  const FeatureNode& na = context.graph->node (static_cast<std::size_t> (a));
  const FeatureNode& nb = context.graph->node (static_cast<std::size_t> (b));
  const Tolerances& tol = context.tolerances;
  const double scale_term =
      tol.scale_octaves > 0.0
          ? std::abs (std::log2 (static_cast<double> (na.scale) / nb.scale)) / tol.scale_octaves
          : (na.scale == nb.scale ? 0.0 : kIncompatible);
  if (scale_term > tol.epsilon)
    return kIncompatible;
  const double descriptor_term = context.distance (na, nb) / tol.descriptor;
  if (!(descriptor_term <= tol.epsilon))
    return kIncompatible;
  return std::max (descriptor_term, scale_term);
}

int
matchEdge (const Context& context, int a, int b, int a2, int b2, EdgeMatch out[2])
{
  if (a2 == a || a2 == b || b2 == a || b2 == b || a2 == b2)
    return 0;
  const Tolerances& tol = context.tolerances;
  const FeatureGraph& graph = *context.graph;
  const FeatureNode& na = graph.node (static_cast<std::size_t> (a));
  const FeatureNode& nb = graph.node (static_cast<std::size_t> (b));
  const FeatureNode& na2 = graph.node (static_cast<std::size_t> (a2));
  const FeatureNode& nb2 = graph.node (static_cast<std::size_t> (b2));

  const double length = (na.position - nb.position).norm ();
  const double length2 = (na2.position - nb2.position).norm ();
  const double mean_scale = 0.5 * (na.scale + nb.scale);
  const double length_term = std::abs (length - length2) / (tol.position * mean_scale);
  if (length_term > tol.epsilon)
    return 0;
  const double term_a = nodeTerm (context, a, a2);
  if (term_a > tol.epsilon)
    return 0;
  const double term_b = nodeTerm (context, b, b2);
  if (term_b > tol.epsilon)
    return 0;

  Eigen::Matrix3Xd src (3, 2), dst (3, 2), src_normals (3, 2), dst_normals (3, 2);
  src << toDouble (na.position), toDouble (nb.position);
  dst << toDouble (na2.position), toDouble (nb2.position);
  src_normals << toDouble (na.normal), toDouble (nb.normal);
  dst_normals << toDouble (na2.normal), toDouble (nb2.normal);
  RigidFitOptions options;
  // The normals act like lever arms of half the edge length.
  options.normal_weight = std::max (0.25 * length * length, 1e-12);

  int found = 0;
  for (int mirrored = 0; mirrored < (tol.allow_reflection ? 2 : 1); ++mirrored) {
    options.force_reflection = mirrored == 1;
    const RigidFit fit = fitRigidTransform (src, dst, src_normals, dst_normals, options);
    if (!fit.valid)
      continue;
    const Eigen::Matrix3d rotation = fit.transform.topLeftCorner<3, 3> ();
    const Eigen::Vector3d translation = fit.transform.topRightCorner<3, 1> ();
    double position_term = 0.0, normal_term = 0.0;
    for (int k = 0; k < 2; ++k) {
      const double scale = k == 0 ? na.scale : nb.scale;
      position_term = std::max (position_term,
                                (rotation * src.col (k) + translation - dst.col (k)).norm () /
                                    (tol.position * scale));
      normal_term = std::max (normal_term,
                              angleBetween (rotation * src_normals.col (k), dst_normals.col (k)) /
                                  tol.normal);
    }
    if (position_term > tol.epsilon || normal_term > tol.epsilon)
      continue;
    EdgeMatch& match = out[found++];
    match.a2 = a2;
    match.b2 = b2;
    match.transform = fit.transform;
    match.distance = (length_term + 0.5 * (term_a + term_b) + position_term + normal_term) / 4.0;
  }
  // Both fit when the piece is mirror symmetric (a window): the proper motion comes first
  // unless the mirrored one is clearly closer.
  if (found == 2 && out[1].distance < 0.5 * out[0].distance)
    std::swap (out[0], out[1]);
  return found;
}

void
findEdgeMatches (const Context& context, int a, int b, const Occupancy* occupancy,
                 std::vector<EdgeMatch>& matches, std::size_t limit)
{
  if (!context.has_descriptor[static_cast<std::size_t> (a)] ||
      !context.has_descriptor[static_cast<std::size_t> (b)])
    return; // a feature without descriptor matches nothing
  thread_local std::vector<std::pair<int, int>> candidates;
  if (limit > 0)
    // Bounded work: the edges with the nearest keys (one more for the edge itself).
    context.edge_index->nearest (a, b, context.tolerances.allow_reflection, 2 * limit + 2, candidates);
  else
    context.edge_index->candidates (a, b, context.tolerances.allow_reflection, candidates);
  EdgeMatch found[2];
  std::size_t taken = 0;
  for (const auto& [a2, b2] : candidates) {
    if (occupancy && (!occupancy->isFree (a2) || !occupancy->isFree (b2)))
      continue;
    const int count = matchEdge (context, a, b, a2, b2, found);
    matches.insert (matches.end (), found, found + count);
    taken += count > 0;
    if (limit > 0 && taken >= limit)
      return;
  }
}

void
buildContext (const FeatureGraph& graph, const Tolerances& tolerances,
              double descriptor_tolerance, const GrowthSettings& growth,
              FeatureGraphMatcher::DescriptorDistance distance,
              const FeatureGraphMatcher::CandidateVerifier* verifier, Context& context)
{
  const std::size_t n = graph.numNodes ();
  context.graph = &graph;
  context.tolerances = tolerances;
  context.growth = growth;
  context.distance = std::move (distance);
  context.verifier = verifier;

  // Nodes with a valid descriptor of the common length.
  context.has_descriptor.assign (n, 0);
  std::size_t length = 0;
  for (std::size_t i = 0; i < n && length == 0; ++i)
    if (graph.node (i).hasDescriptor ())
      length = graph.node (i).descriptor.size ();
  std::vector<int> described;
  std::vector<float> rows;
  for (std::size_t i = 0; i < n; ++i) {
    const FeatureNode& node = graph.node (i);
    if (node.hasDescriptor () && node.descriptor.size () == length) {
      context.has_descriptor[i] = 1;
      described.push_back (static_cast<int> (i));
      rows.insert (rows.end (), node.descriptor.begin (), node.descriptor.end ());
    }
  }

  // The descriptor tolerance: 3 x the median distance to the nearest other descriptor.
  if (descriptor_tolerance > 0.0)
    context.tolerances.descriptor = descriptor_tolerance;
  else {
    // On at most kToleranceSamples evenly spread descriptors: a kd-tree in tens of dimensions
    // is close to a linear scan, and the median of that many samples is stable.
    constexpr std::size_t kToleranceSamples = 1000;
    const VectorKdTree tree (std::move (rows), length);
    const std::size_t stride = std::max<std::size_t> (1, described.size () / kToleranceSamples);
    std::vector<int> sampled;
    for (std::size_t row = 0; row < described.size (); row += stride)
      sampled.push_back (static_cast<int> (row));
    std::vector<std::vector<VectorKdTree::Match>> knn (sampled.size ());
#pragma omp parallel for schedule(dynamic, 16)
    for (std::ptrdiff_t s = 0; s < static_cast<std::ptrdiff_t> (sampled.size ()); ++s) {
      const std::size_t row = static_cast<std::size_t> (sampled[static_cast<std::size_t> (s)]);
      tree.nearestKSearch (graph.node (static_cast<std::size_t> (described[row])).descriptor.data (), 2,
                           knn[static_cast<std::size_t> (s)]);
      for (auto& match : knn[static_cast<std::size_t> (s)]) // rows -> positions in `sampled` order
        match.first = match.first == row ? static_cast<std::uint32_t> (s) : static_cast<std::uint32_t> (described.size () + match.first);
    }
    std::vector<int> nodes_of;
    for (const int row : sampled)
      nodes_of.push_back (described[static_cast<std::size_t> (row)]);
    context.tolerances.descriptor = 3.0 * medianNearestDistance (context, nodes_of, described, knn);
    if (!(context.tolerances.descriptor > 0.0))
      // Most descriptors have an exact copy (synthetic data): exact copies match.
      context.tolerances.descriptor = 1e-6;
  }

  std::vector<Eigen::Vector3f> positions (n);
  for (std::size_t i = 0; i < n; ++i)
    positions[i] = graph.node (i).position;
  context.positions.reset (new PointKdTree (std::move (positions)));
  context.edge_index.reset (new EdgeIndex (graph, context.has_descriptor, context.tolerances));

  const std::vector<std::pair<int, int>>& edges = graph.edges ();
  context.incident_edges.assign (n, {});
  for (std::size_t e = 0; e < edges.size (); ++e) {
    context.incident_edges[static_cast<std::size_t> (edges[e].first)].push_back (static_cast<int> (e));
    context.incident_edges[static_cast<std::size_t> (edges[e].second)].push_back (static_cast<int> (e));
  }

  // The seed candidates: every edge, or each feature's shortest edges (local edges, inside
  // one instance, are the regular seeds; every feature is the end of one).
  std::vector<int> seeds;
  if (growth.seed_edges_per_feature <= 0) {
    seeds.resize (edges.size ());
    for (std::size_t e = 0; e < edges.size (); ++e)
      seeds[e] = static_cast<int> (e);
  }
  else {
    for (std::size_t i = 0; i < n; ++i) {
      std::vector<std::pair<float, int>> by_length;
      for (const int e : context.incident_edges[i]) {
        const auto [a, b] = edges[static_cast<std::size_t> (e)];
        by_length.emplace_back ((graph.node (static_cast<std::size_t> (a)).position -
                                 graph.node (static_cast<std::size_t> (b)).position).norm (), e);
      }
      std::sort (by_length.begin (), by_length.end ());
      for (std::size_t k = 0; k < by_length.size () &&
                              k < static_cast<std::size_t> (growth.seed_edges_per_feature); ++k)
        seeds.push_back (by_length[k].second);
    }
    std::sort (seeds.begin (), seeds.end ());
    seeds.erase (std::unique (seeds.begin (), seeds.end ()), seeds.end ());
  }

  // Importance of each seed candidate (both orientations of its matches are found: the index
  // holds both directions of every edge); 0 for the other edges.
  context.importance.assign (edges.size (), 0.0);
  std::size_t pairs = 0;
#pragma omp parallel reduction(+ : pairs)
  {
    std::vector<EdgeMatch> matches;
#pragma omp for schedule(dynamic, 256)
    for (std::ptrdiff_t s = 0; s < static_cast<std::ptrdiff_t> (seeds.size ()); ++s) {
      const std::size_t e = static_cast<std::size_t> (seeds[static_cast<std::size_t> (s)]);
      const auto [a, b] = edges[e];
      matches.clear ();
      findEdgeMatches (context, a, b, nullptr, matches, kImportanceMatches);
      double importance = 0.0;
      for (const EdgeMatch& match : matches)
        importance += context.tolerances.epsilon - match.distance;
      context.importance[e] = importance;
      pairs += matches.size ();
    }
  }
  context.candidate_pairs = pairs;
}

} // namespace matching_detail
} // namespace pcl_symmetry
