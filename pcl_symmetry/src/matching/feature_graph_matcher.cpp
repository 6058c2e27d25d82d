#include "importance_sampler.h"
#include "instance_set_growth.h"
#include "matching_context.h"

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/matching/feature_graph_matcher.h>

#include <pcl/console/print.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace pcl_symmetry {

namespace {

void
requireRange (bool ok, const std::string& what)
{
  if (!ok)
    throw ParameterError ("FeatureGraphMatcher: " + what);
}

float
l2Distance (const FeatureNode& a, const FeatureNode& b)
{
  double sum = 0.0;
  for (std::size_t i = 0; i < a.descriptor.size (); ++i) {
    const double d = static_cast<double> (a.descriptor[i]) - b.descriptor[i];
    sum += d * d;
  }
  return static_cast<float> (std::sqrt (sum));
}

/** One RANSAC iteration's solution. */
struct Solution
{
  std::vector<MatchedSet> sets;
  double score = 0.0;
};

/** The thesis' RANSAC score (ch. 2.4.5): per set, the number of instances times the features
  * of its instances, each instance's features weighted by the share of the urshape it matches
  * (so partial instances, e.g. cells split across two lattice cells, count less). */
double
solutionScore (const std::vector<MatchedSet>& sets)
{
  double score = 0.0;
  for (const MatchedSet& set : sets) {
    const double size = static_cast<double> (set.instances.front ().features.size ());
    double features = 0.0;
    for (const MatchedInstance& instance : set.instances)
      features += static_cast<double> (instance.num_matched) * static_cast<double> (instance.num_matched) / size;
    score += static_cast<double> (set.instances.size ()) * features;
  }
  return score;
}

/** Pattern expansion: sets grown from importance-sampled seed edges among the unused
  * features (\a excluded are used from the start), until no seed is left or max_failures
  * seeds in a row grow nothing. */
Solution
runIteration (const matching_detail::Context& context, const std::vector<int>& excluded,
              std::uint32_t seed, int iteration, int max_failures, const std::atomic<bool>& cancelled)
{
  using namespace matching_detail;
  std::seed_seq sequence{seed, static_cast<std::uint32_t> (iteration), 0x5eedu};
  std::mt19937 rng (sequence);
  Occupancy occupancy (context.graph->numNodes ());
  ImportanceSampler sampler (context.importance);
  const auto use = [&] (int node) {
    occupancy.markUsed (node);
    for (const int e : context.incident_edges[static_cast<std::size_t> (node)])
      sampler.kill (static_cast<std::size_t> (e));
  };
  for (const int node : excluded)
    if (node >= 0 && static_cast<std::size_t> (node) < context.graph->numNodes ())
      use (node);
  Solution solution;
  int failures = 0;
  while (sampler.alive () > 0 && failures < max_failures && !cancelled.load ()) {
    const std::size_t edge = sampler.draw (rng);
    sampler.kill (edge);
    MatchedSet set;
    if (!growInstanceSet (context, static_cast<int> (edge), occupancy, rng, set)) {
      ++failures;
      continue;
    }
    failures = 0;
    for (const MatchedInstance& instance : set.instances)
      for (const int node : instance.features)
        if (node >= 0)
          use (node);
    solution.sets.push_back (std::move (set));
  }
  solution.score = solutionScore (solution.sets);
  return solution;
}

} // namespace

void
FeatureGraphMatcher::setEpsilon (double epsilon)
{
  requireRange (std::isfinite (epsilon) && epsilon > 0.0,
                "epsilon = " + std::to_string (epsilon) + " (must be > 0)");
  epsilon_ = epsilon;
}

void
FeatureGraphMatcher::setPositionTolerance (double relative)
{
  requireRange (std::isfinite (relative) && relative > 0.0,
                "position tolerance = " + std::to_string (relative) + " (must be > 0)");
  position_tolerance_ = relative;
}

void
FeatureGraphMatcher::setNormalTolerance (double degrees)
{
  requireRange (std::isfinite (degrees) && degrees > 0.0 && degrees <= 180.0,
                "normal tolerance = " + std::to_string (degrees) + " degrees (must be in (0, 180])");
  normal_tolerance_deg_ = degrees;
}

void
FeatureGraphMatcher::setDescriptorTolerance (double tolerance)
{
  requireRange (std::isfinite (tolerance) && tolerance >= 0.0,
                "descriptor tolerance = " + std::to_string (tolerance) + " (must be >= 0; 0 = derived)");
  descriptor_tolerance_ = tolerance;
}

void
FeatureGraphMatcher::setScaleTolerance (double octaves)
{
  requireRange (std::isfinite (octaves) && octaves >= 0.0,
                "scale tolerance = " + std::to_string (octaves) + " octaves (must be >= 0)");
  scale_tolerance_octaves_ = octaves;
}

void
FeatureGraphMatcher::setNumberOfIterations (int iterations)
{
  requireRange (iterations >= 1, "iterations = " + std::to_string (iterations) + " (must be >= 1)");
  iterations_ = iterations;
}

void
FeatureGraphMatcher::setMinInstances (int count)
{
  requireRange (count >= 2, "min instances = " + std::to_string (count) + " (must be >= 2)");
  min_instances_ = count;
}

void
FeatureGraphMatcher::setMinFeatures (int count)
{
  requireRange (count >= 2, "min features = " + std::to_string (count) + " (must be >= 2)");
  min_features_ = count;
}

void
FeatureGraphMatcher::setFeatureSupport (double share)
{
  requireRange (std::isfinite (share) && share > 0.0 && share <= 1.0,
                "feature support = " + std::to_string (share) + " (must be in (0, 1])");
  feature_support_ = share;
}

void
FeatureGraphMatcher::setInstanceSearchEdges (int count)
{
  requireRange (count >= 0, "instance search edges = " + std::to_string (count) + " (must be >= 0)");
  instance_search_edges_ = count;
}

void
FeatureGraphMatcher::setSeedEdgesPerFeature (int count)
{
  requireRange (count >= 0, "seed edges per feature = " + std::to_string (count) + " (must be >= 0)");
  seed_edges_per_feature_ = count;
}

void
FeatureGraphMatcher::setMaxSeedFailures (int count)
{
  requireRange (count >= 1, "max seed failures = " + std::to_string (count) + " (must be >= 1)");
  max_seed_failures_ = count;
}

bool
FeatureGraphMatcher::match (SymmetrySet& symmetry)
{
  result_ = MatchResult ();
  symmetry = SymmetrySet ();
  if (!graph_) {
    PCL_ERROR ("[pcl_symmetry::FeatureGraphMatcher::match] no input graph (call setInputGraph)\n");
    return false;
  }
  const auto start = std::chrono::steady_clock::now ();
  const FeatureGraph& graph = *graph_;
  symmetry.num_input_points = 0;
  symmetry.producer = "pcl_symmetry::FeatureGraphMatcher";

#ifdef _OPENMP
  const int threads = threads_ > 0 ? static_cast<int> (threads_) : omp_get_max_threads ();
#else
  const int threads = 1;
#endif

  matching_detail::Tolerances tolerances;
  tolerances.epsilon = epsilon_;
  tolerances.position = position_tolerance_;
  tolerances.normal = normal_tolerance_deg_ * M_PI / 180.0;
  tolerances.scale_octaves = scale_tolerance_octaves_;
  tolerances.allow_reflection = allow_reflections_;
  matching_detail::GrowthSettings growth;
  growth.min_instances = min_instances_;
  growth.min_features = min_features_;
  growth.feature_support = feature_support_;
  growth.instance_search_edges = instance_search_edges_;
  growth.seed_edges_per_feature = seed_edges_per_feature_;

  matching_detail::Context context;
  {
#ifdef _OPENMP
    const int previous = omp_get_max_threads ();
    omp_set_num_threads (threads);
#endif
    matching_detail::buildContext (graph, tolerances, descriptor_tolerance_, growth, descriptor_distance_ ? descriptor_distance_ : l2Distance,
                                   verifier_ ? &verifier_ : nullptr, context);
#ifdef _OPENMP
    omp_set_num_threads (previous);
#endif
  }
  result_.candidate_edge_pairs = context.candidate_pairs;
  result_.descriptor_tolerance = context.tolerances.descriptor;
  const auto initialised = std::chrono::steady_clock::now ();

  std::vector<Solution> solutions (static_cast<std::size_t> (iterations_));
  std::atomic<bool> cancelled (false);
  int done = 0;
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (int iteration = 0; iteration < iterations_; ++iteration) {
    if (cancelled.load ())
      continue;
    solutions[static_cast<std::size_t> (iteration)] =
        runIteration (context, excluded_nodes_, seed_, iteration, max_seed_failures_, cancelled);
#pragma omp critical(pcl_symmetry_matcher_progress)
    {
      ++done;
      if (progress_ && !progress_ (static_cast<double> (done) / iterations_))
        cancelled.store (true);
    }
  }
  if (cancelled.load ()) {
    PCL_ERROR ("[pcl_symmetry::FeatureGraphMatcher::match] cancelled by the progress callback\n");
    result_ = MatchResult ();
    return false;
  }

  int best = 0;
  for (int iteration = 0; iteration < iterations_; ++iteration) {
    result_.iteration_scores.push_back (solutions[static_cast<std::size_t> (iteration)].score);
    if (solutions[static_cast<std::size_t> (iteration)].score > solutions[static_cast<std::size_t> (best)].score)
      best = iteration;
  }
  result_.best_iteration = best;
  result_.score = solutions[static_cast<std::size_t> (best)].score;
  result_.sets = std::move (solutions[static_cast<std::size_t> (best)].sets);
  result_.converged = true;

  // The symmetry set: one InstanceSet per matched set, features by their source index.
  int instance_id = 0;
  for (std::size_t s = 0; s < result_.sets.size (); ++s) {
    const MatchedSet& matched = result_.sets[s];
    InstanceSet set;
    set.id = static_cast<int> (s) + 1;
    const double size = static_cast<double> (matched.instances.front ().features.size ());
    for (const MatchedInstance& m : matched.instances) {
      Instance instance;
      instance.id = ++instance_id;
      instance.transform = m.transform;
      instance.score = static_cast<double> (m.num_matched) / size;
      for (const int node : m.features) {
        if (node < 0) {
          instance.feature_indices.push_back (-1);
          continue;
        }
        const int source = graph.node (static_cast<std::size_t> (node)).source_index;
        instance.feature_indices.push_back (source >= 0 ? source : node);
      }
      set.instances.push_back (std::move (instance));
    }
    symmetry.instance_sets.push_back (std::move (set));
  }

  const auto end = std::chrono::steady_clock::now ();
  const auto ms = [] (auto from, auto to) {
    return std::chrono::duration<double, std::milli> (to - from).count ();
  };
  symmetry.timings_ms["matching_initialisation"] = ms (start, initialised);
  symmetry.timings_ms["matching_ransac"] = ms (initialised, end);
  symmetry.parameters["matching_epsilon"] = epsilon_;
  symmetry.parameters["matching_position_tolerance"] = position_tolerance_;
  symmetry.parameters["matching_normal_tolerance_deg"] = normal_tolerance_deg_;
  symmetry.parameters["matching_descriptor_tolerance"] = context.tolerances.descriptor;
  symmetry.parameters["matching_scale_tolerance_octaves"] = scale_tolerance_octaves_;
  symmetry.parameters["matching_allow_reflections"] = allow_reflections_;
  symmetry.parameters["matching_iterations"] = static_cast<std::int64_t> (iterations_);
  symmetry.parameters["matching_seed"] = static_cast<std::int64_t> (seed_);
  symmetry.parameters["matching_feature_support"] = feature_support_;
  PCL_DEBUG ("[pcl_symmetry::FeatureGraphMatcher::match] %zu nodes, %zu edges, %zu candidate "
             "pairs, %zu sets, score %g (iteration %d), %.1f ms + %.1f ms\n",
             graph.numNodes (), graph.numEdges (), context.candidate_pairs, result_.sets.size (),
             result_.score, best, ms (start, initialised), ms (initialised, end));
  return true;
}

} // namespace pcl_symmetry
