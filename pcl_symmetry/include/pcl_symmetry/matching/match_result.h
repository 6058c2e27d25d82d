#pragma once

/** \file match_result.h  What FeatureGraphMatcher returns: instance sets of corresponding
  * subgraphs with their transforms (thesis ch. 2.4.1). */

#include <pcl_symmetry/common/symmetry_set.h>

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace pcl_symmetry {

/** \brief One subgraph S_j^(i): its features in correspondence with the set's urshape. */
struct MatchedInstance
{
  /** Urshape (the set's first instance) -> this instance; identity for the first. */
  Eigen::Matrix4d transform = Eigen::Matrix4d::Identity ();
  /** Graph node of each urshape feature in this instance, -1 where this instance has no
    * counterpart (a keypoint that dropped out). Same length in every instance of a set; the
    * first instance may have -1 too (a site found in other instances only). */
  std::vector<int> features;
  /** Number of entries of features that are not -1. */
  std::size_t num_matched = 0;
  /** Root mean square distance (metres) between the transformed urshape features and their
    * counterparts; 0 for the first instance. */
  double rms = 0.0;
};

/** \brief One instance set S^(i). */
struct MatchedSet
{
  std::vector<MatchedInstance> instances;
  /** The seed edge (graph nodes) the set was grown from, in the urshape. */
  int seed_a = -1;
  int seed_b = -1;
};

/** \brief The result of FeatureGraphMatcher::match (). */
struct MatchResult
{
  /** false when match () could not run (no graph, bad parameters): nothing else is set. */
  bool converged = false;
  /** The best supported maximal solution, sets in the order they were found. */
  std::vector<MatchedSet> sets;
  /** RANSAC score of that solution: sum over sets of instances x sum over its instances of
    * matched features x matched share of the urshape. */
  double score = 0.0;
  /** Index of the RANSAC iteration that produced it, and every iteration's score. */
  int best_iteration = -1;
  std::vector<double> iteration_scores;
  /** Edge pairs that match under dist_G (the initialisation's candidate correspondences). */
  std::size_t candidate_edge_pairs = 0;
  /** The descriptor tolerance used (given or derived from the data). */
  double descriptor_tolerance = 0.0;
};

} // namespace pcl_symmetry
