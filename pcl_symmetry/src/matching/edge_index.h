#pragma once

/** \file edge_index.h  (private) All directed edges of a feature graph indexed by rigid
  * invariants (length, normal-edge angles, dihedral) and projected end descriptors, so that the
  * edges that may match a given edge are found by one radius search instead of comparing all
  * pairs of edges (thesis ch. 2.4.5, initialisation). */

#include "vector_kdtree.h"

#include <pcl_symmetry/graph/feature_graph.h>

#include <Eigen/Core>

#include <memory>
#include <utility>
#include <vector>

namespace pcl_symmetry {
namespace matching_detail {

struct Tolerances;

class EdgeIndex
{
public:
  /** Index the edges of \a graph whose two nodes have a descriptor (has_descriptor), both
    * directions; \a tolerances (descriptor tolerance resolved) set the key's units. */
  EdgeIndex (const FeatureGraph& graph, const std::vector<char>& has_descriptor,
             const Tolerances& tolerances);
  ~EdgeIndex ();

  /** Directed edges (a2, b2) whose key is near that of (a, b), i.e. the superset of the edges
    * dist_G may accept; with \a mirrored also those near its mirror image. Unique, in a
    * deterministic order (sorted when \a mirrored). */
  void
  candidates (int a, int b, bool mirrored, std::vector<std::pair<int, int>>& found) const;

  /** The \a k directed edges with the nearest keys (and k near the mirror image with
    * \a mirrored), as candidates; unique, in a deterministic order. */
  void
  nearest (int a, int b, bool mirrored, std::size_t k, std::vector<std::pair<int, int>>& found) const;

private:
  void
  key (int a, int b, bool mirrored, float* out) const;
  /** Whether entry e's key lies in the box of per-component bounds around \a query (length
    * bound \a length_bound, every other component 1): the ball search's candidates, filtered
    * by the tighter box. */
  bool
  inBox (std::size_t e, const float* query, float length_bound) const;

  const FeatureGraph& graph_;
  std::size_t dimension_ = 0;
  Eigen::MatrixXf projection_;  // k x descriptor length, orthonormal rows (PCA)
  Eigen::VectorXf mean_;
  std::vector<float> projected_; // per node: its descriptor projected and scaled (components)
  float length_unit_ = 1.0f, angle_unit_ = 1.0f, descriptor_unit_ = 1.0f, median_scale_ = 1.0f;
  std::vector<std::pair<int, int>> entries_;
  std::unique_ptr<VectorKdTree> tree_;
};

} // namespace matching_detail
} // namespace pcl_symmetry
