#pragma once

/** \file feature_graph_matcher.h  RANSAC subgraph matching on a feature graph (thesis ch. 2.4):
  * recurring constellations of features and the transforms between them. */

#include <pcl_symmetry/common/symmetry_set.h>
#include <pcl_symmetry/exports.h>
#include <pcl_symmetry/graph/feature_graph.h>
#include <pcl_symmetry/matching/match_result.h>

#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

namespace pcl_symmetry {

/** \brief Finds instance sets of similar subgraphs of a FeatureGraph (thesis ch. 2.4.5).
  *
  * Subgraph distance dist_G (ch. 2.4.2): correspondences give the least-squares rigid transform
  * of the features' positions and normals (fitRigidTransform); a correspondence is similar when
  * every normalised term is at most epsilon: position residual / (position tolerance x feature
  * scale), normal angle / normal tolerance, descriptor distance / descriptor tolerance, scale
  * ratio / scale tolerance. dist_G is the mean of the terms (in [0, epsilon]).
  *
  * Algorithm, one RANSAC iteration:
  * 1. initialisation (once for all iterations): all pairs of edges whose end features and
  *    lengths match; each edge's importance = sum over its matches of (epsilon - dist_G)
  *    (over at most 16 matches: more frequent edges are equally important), for the seed
  *    candidates (each feature's shortest edge by default, setSeedEdgesPerFeature);
  * 2. a seed edge drawn by importance sampling among edges of unused features;
  * 3. instance expansion: every disjoint match of the seed edge (found through an index of all
  *    edges by rigid invariants and projected descriptors), each checked by the verifier if
  *    one is set (e.g. IcpCandidateVerifier: the ICP verification of ch. 2.4.5);
  * 4. feature expansion: the urshape is a list of sites (positions in the frame of the set's
  *    first instance). Candidates are the free graph neighbours of every instance's features,
  *    mapped into that frame; the candidate with counterparts (position, normal, descriptor)
  *    in the most instances becomes a site, as long as that is at least the feature support
  *    share of the instances matched beyond their seed edge (and 2). Transforms are refitted
  *    and missing counterparts searched again after each site; until nothing grows. A site
  *    may come from any instance, so the first instance can lack some sites: on scans a
  *    keypoint recurs in only about half the copies of a window;
  * 5. instance search: random edges between two sites of one instance are matched again
  *    among the free features and accepted when the urshape maps onto them (half the feature
  *    support share of the sites, and min features) where no instance is yet (recovers
  *    instances whose seed edge dropped out, ch. 2.4.5 "search for them in the remaining
  *    data");
  * 6. pattern expansion: steps 2-5 again on the features no set has used, until no seed is
  *    left or max consecutive seeds fail.
  * The iteration's score is sum over sets of (instances x their matched features, each
  * instance's weighted by the share of the urshape it matches); the best of the
  * iterations is kept. Instance expansion before feature expansion is the regularity rule of
  * ch. 2.4.4: the smallest building blocks with the most instances.
  *
  * Deterministic: the same graph, parameters and seed give the same result at any thread
  * count (iterations run in parallel, each with its own random stream).
  *
  * \code
  * auto graph = std::make_shared<pcl_symmetry::FeatureGraph> ();
  * graph->buildFromKeypoints (keypoints, descriptors);
  * pcl_symmetry::FeatureGraphMatcher matcher;
  * matcher.setInputGraph (graph);
  * matcher.setSeed (1);
  * pcl_symmetry::SymmetrySet symmetry;
  * if (matcher.match (symmetry))
  *   std::cout << symmetry.numInstances () << " instances\n";
  * \endcode
  */
class PCL_SYMMETRY_EXPORT FeatureGraphMatcher
{
public:
  using Ptr = std::shared_ptr<FeatureGraphMatcher>;
  using ConstPtr = std::shared_ptr<const FeatureGraphMatcher>;

  /** Distance between two nodes' descriptors (both valid, same length); default L2. */
  using DescriptorDistance = std::function<float (const FeatureNode&, const FeatureNode&)>;

  /** \brief Check of one candidate instance before it is taken: \a transform maps the
    * \a source nodes onto the \a target nodes. Return false to reject; may refine
    * \a transform. Called concurrently from several threads: must be thread safe. */
  using CandidateVerifier = std::function<bool (Eigen::Matrix4d& transform,
                                                const std::vector<int>& source,
                                                const std::vector<int>& target)>;

  /** Progress in [0, 1] after each RANSAC iteration; return false to cancel (match () then
    * returns false). Called from one thread at a time. */
  using ProgressCallback = std::function<bool (double)>;

  FeatureGraphMatcher () = default;

  void
  setInputGraph (std::shared_ptr<const FeatureGraph> graph)
  {
    graph_ = std::move (graph);
  }
  const std::shared_ptr<const FeatureGraph>&
  getInputGraph () const
  {
    return graph_;
  }

  /** Seed of the random streams (default 1). */
  void
  setSeed (std::uint32_t seed)
  {
    seed_ = seed;
  }
  std::uint32_t
  getSeed () const
  {
    return seed_;
  }

  /** Threshold of dist_G: scales every tolerance below together (default 1, > 0).
    * \throws ParameterError when not > 0. */
  void
  setEpsilon (double epsilon);
  double
  getEpsilon () const
  {
    return epsilon_;
  }

  /** Position tolerance relative to the feature's scale (default 0.5, so within half the
    * scale, the keypoint repeatability radius of #3). \throws ParameterError when not > 0. */
  void
  setPositionTolerance (double relative);
  double
  getPositionTolerance () const
  {
    return position_tolerance_;
  }

  /** Normal tolerance in degrees (default 30, in (0, 180]). \throws ParameterError. */
  void
  setNormalTolerance (double degrees);
  double
  getNormalTolerance () const
  {
    return normal_tolerance_deg_;
  }

  /** Descriptor tolerance in the units of the descriptor distance; 0 (default) derives it
    * from the data: 3 x the median distance of a descriptor to its nearest other descriptor.
    * \throws ParameterError when negative. */
  void
  setDescriptorTolerance (double tolerance);
  double
  getDescriptorTolerance () const
  {
    return descriptor_tolerance_;
  }

  /** Largest scale ratio between corresponding features, in octaves (default 0.75: ratio
    * 1.68). \throws ParameterError when negative. */
  void
  setScaleTolerance (double octaves);
  double
  getScaleTolerance () const
  {
    return scale_tolerance_octaves_;
  }

  /** Also find mirrored instances (det = -1; default false). */
  void
  setAllowReflections (bool allow)
  {
    allow_reflections_ = allow;
  }
  bool
  getAllowReflections () const
  {
    return allow_reflections_;
  }

  /** RANSAC iterations (default 10, >= 1; the thesis: "typically 10 are sufficient"). */
  void
  setNumberOfIterations (int iterations);
  int
  getNumberOfIterations () const
  {
    return iterations_;
  }

  /** Smallest instance set (default 2 instances, >= 2). */
  void
  setMinInstances (int count);
  int
  getMinInstances () const
  {
    return min_instances_;
  }

  /** Smallest instance (default 4 matched features, >= 2): three features plus normals
    * still match by chance under a wrong transform often enough to steal features from the
    * real instances (e.g. a proper rotation onto a mirrored copy). */
  void
  setMinFeatures (int count);
  int
  getMinFeatures () const
  {
    return min_features_;
  }

  /** Feature expansion adds a site when it has a counterpart in at least this share of the
    * instances matched beyond their seed edge (default 0.5, in (0, 1]; 1 is the strict rule
    * "in all subgraphs"). An instance is kept when it matches half this share of the sites
    * (and min features). */
  void
  setFeatureSupport (double share);
  double
  getFeatureSupport () const
  {
    return feature_support_;
  }

  /** Edges of a finished urshape tried by the instance search (default 64, >= 0). */
  void
  setInstanceSearchEdges (int count);
  int
  getInstanceSearchEdges () const
  {
    return instance_search_edges_;
  }

  /** Seed candidates: each feature's this many shortest edges (default 1; 0 = every edge, as
    * the thesis: slower on large graphs, where most edges join features of different
    * instances and make poor seeds anyway). */
  void
  setSeedEdgesPerFeature (int count);
  int
  getSeedEdgesPerFeature () const
  {
    return seed_edges_per_feature_;
  }

  /** Pattern expansion stops after this many seeds in a row that grow no set (default 50). */
  void
  setMaxSeedFailures (int count);
  int
  getMaxSeedFailures () const
  {
    return max_seed_failures_;
  }

  /** Distance between descriptors (default: L2). It must not be smaller than the L2 distance
    * of the descriptors' projection on their first principal components (any metric at
    * least as large as L2 is fine), which the edge index uses as a prefilter. */
  void
  setDescriptorDistance (DescriptorDistance distance)
  {
    descriptor_distance_ = std::move (distance);
  }

  /** Nodes the matching must leave alone (default none): no instance uses them, as if an
    * earlier match had taken them. A second match with fewer features per instance can so look
    * only where a first one found nothing. Indices outside the graph are ignored. */
  void
  setExcludedNodes (std::vector<int> nodes)
  {
    excluded_nodes_ = std::move (nodes);
  }
  const std::vector<int>&
  getExcludedNodes () const
  {
    return excluded_nodes_;
  }

  /** Optional check of every candidate instance (default none). */
  void
  setCandidateVerifier (CandidateVerifier verifier)
  {
    verifier_ = std::move (verifier);
  }

  void
  setProgressCallback (ProgressCallback callback)
  {
    progress_ = std::move (callback);
  }

  /** Threads for the RANSAC iterations and the initialisation (0 = OpenMP's default). */
  void
  setNumberOfThreads (unsigned int threads)
  {
    threads_ = threads;
  }

  /** \brief Run the matching.
    * \param[out] symmetry  one InstanceSet per matched set, Instance::feature_indices = the
    *   nodes' source_index (the keypoint index; -1 where an instance lacks that feature, see
    *   MatchedInstance::features), transforms urshape -> instance, score = share of the urshape
    *   matched; no point indices (region growing adds them). Empty when there is no repetition.
    * \return false (with a PCL_ERROR) when there is no input graph or match was cancelled. */
  bool
  match (SymmetrySet& symmetry);

  /** The full result of the last match (): correspondences, scores, diagnostics. */
  const MatchResult&
  getResult () const
  {
    return result_;
  }

private:
  std::shared_ptr<const FeatureGraph> graph_;
  std::vector<int> excluded_nodes_;
  std::uint32_t seed_ = 1;
  double epsilon_ = 1.0;
  double position_tolerance_ = 0.5;
  double normal_tolerance_deg_ = 30.0;
  double descriptor_tolerance_ = 0.0;
  double scale_tolerance_octaves_ = 0.75;
  bool allow_reflections_ = false;
  int iterations_ = 10;
  int min_instances_ = 2;
  int min_features_ = 4;
  double feature_support_ = 0.5;
  int instance_search_edges_ = 64;
  int max_seed_failures_ = 50;
  int seed_edges_per_feature_ = 1;
  DescriptorDistance descriptor_distance_;
  CandidateVerifier verifier_;
  ProgressCallback progress_;
  unsigned int threads_ = 0;
  MatchResult result_;
};

} // namespace pcl_symmetry
