/** \file seed_alignment.cpp  Before the first growing pass, every instance's transform is
  * checked on the data around its seeds (thesis ch. 2.4.5, "Robustness to noise": "we use the
  * transformation matrix to copy a small piece of geometry to the target edge. Only if ICP
  * converges there, the edge is taken").
  *
  * For each instance m other than its set's reference r: the points within kRadiusScales
  * feature scales of r's seeds are mapped by T_m T_r^-1 and aligned by point-to-plane ICP,
  * coarse to fine, onto the points around m's seeds. The aligned transform replaces the given
  * one when it lays the surfaces at least as closely (cappedResidual ()).
  *
  * Features alone leave the motion open when r's seeds lie on a line (two features on a
  * relief glyph, say): a half turn about their mean normal, the reflection in the plane of the
  * line and that normal, and the reflection across the line fit the features about as well as
  * the identity, and the matcher cannot tell them apart. Here each of them (the reflections
  * only when reflections are allowed) is composed onto the transform and aligned as well; it
  * wins when it brings the residual down to at most kClearlyBetter of the transform's (a piece
  * symmetric under it fits both ways and keeps its transform). */

#include "growing_stages.h"
#include "region_alignment.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace pcl_symmetry {
namespace growing_detail {

namespace {

constexpr std::size_t kSourcePoints = 1500;
constexpr std::size_t kTargetPoints = 8000;
/** The compared neighbourhoods reach this many feature scales from the seeds: a feature's
  * scale is what its descriptor saw, and two features on a relief glyph see one bump each,
  * equal under a mirror or a half turn; three scales hold the glyph around them. */
constexpr float kRadiusScales = 3.0f;
/** The seed scale when no feature scale was given, in point spacings. */
constexpr float kDefaultRadiusSpacings = 8.0f;
/** The target neighbourhood reaches this much farther than the source's, for misalignment. */
constexpr float kTargetMargin = 1.5f;
/** An alternative motion must bring the residual down to this share of the transform's. */
constexpr double kClearlyBetter = 0.5;

struct Job
{
  int reference = 0;
  int instance = 0;
  /** The seeds' feature scale, and the radius of the compared neighbourhoods. */
  float scale = 0.0f;
  float radius = 0.0f;
  /** The reference's self-motions its seeds leave open (seedAmbiguities ()). */
  const std::vector<Eigen::Affine3f>* alternatives = nullptr;
  const std::vector<int>* source = nullptr;
  Eigen::Vector3f anchor = Eigen::Vector3f::Zero ();
};

} // namespace

void
alignSeeds (Context& context)
{
  const auto& points = *context.points;
  const float fallback = kDefaultRadiusSpacings * static_cast<float> (context.statistics.spacing);
  std::vector<std::vector<int>> sources (context.sets.size ());
  std::vector<std::vector<Eigen::Affine3f>> alternatives (context.sets.size ());
  std::vector<Job> jobs;
  for (std::size_t s = 0; s < context.sets.size (); ++s) {
    const GrowSet& set = context.sets[s];
    if (set.members.size () < 2)
      continue;
    const GrowInstance& reference = context.instances[static_cast<std::size_t> (set.members.front ())];
    if (reference.seeds.empty ())
      continue;
    Job job;
    job.reference = set.members.front ();
    job.scale = std::max (reference.seed_radius > 0.0f ? reference.seed_radius : fallback,
                          2.0f * context.tolerances.distance);
    job.radius = kRadiusScales * job.scale;
    sources[s] = subsample (neighbourhood (context, reference.seeds, job.radius), kSourcePoints);
    job.source = &sources[s];
    alternatives[s] = seedAmbiguities (context, reference.seeds, context.allow_reflections);
    job.alternatives = &alternatives[s];
    for (const int seed : reference.seeds)
      job.anchor += points[static_cast<std::size_t> (seed)];
    job.anchor /= static_cast<float> (reference.seeds.size ());
    for (std::size_t m = 1; m < set.members.size (); ++m)
      if (!context.instances[static_cast<std::size_t> (set.members[m])].seeds.empty ()) {
        job.instance = set.members[m];
        jobs.push_back (job);
      }
  }

  std::vector<Eigen::Affine3f> chosen (jobs.size ());
  std::vector<char> changed (jobs.size (), 0), mirrored (jobs.size (), 0);
#pragma omp parallel for schedule(dynamic, 1) num_threads (context.threads)
  for (long j = 0; j < static_cast<long> (jobs.size ()); ++j) {
    const Job& job = jobs[static_cast<std::size_t> (j)];
    const std::vector<int>& source = *job.source;
    const std::vector<int> target = subsample (
        neighbourhood (context, context.instances[static_cast<std::size_t> (job.instance)].seeds,
                       kTargetMargin * job.radius),
        kTargetPoints);
    if (source.size () < 10 || target.size () < 10)
      continue;
    std::vector<Eigen::Vector3f> target_points;
    target_points.reserve (target.size ());
    for (const int t : target)
      target_points.push_back (points[static_cast<std::size_t> (t)]);
    const PointKdTree tree (std::move (target_points));

    const Eigen::Affine3f given = context.relative (job.reference, job.instance);
    const double given_residual = cappedResidual (context, source, target, tree, given);
    double best_residual = given_residual;
    Eigen::Affine3f best = given;
    const Eigen::Affine3f aligned = alignCoarseToFine (context, source, target, given, job.scale, job.anchor);
    const double aligned_residual = cappedResidual (context, source, target, tree, aligned);
    if (aligned_residual <= best_residual) {
      best_residual = aligned_residual;
      best = aligned;
    }
    // An alternative replaces it when clearly better: at most half the residual (a piece
    // symmetric under the alternative keeps its transform).
    double alternative_residual = best_residual;
    for (const Eigen::Affine3f& motion : *job.alternatives) {
      const Eigen::Affine3f image = given * motion;
      const Eigen::Affine3f image_aligned = alignCoarseToFine (context, source, target, image, job.scale, job.anchor);
      const double residual = cappedResidual (context, source, target, tree, image_aligned);
      if (residual <= kClearlyBetter * best_residual && residual < alternative_residual) {
        alternative_residual = residual;
        best = image_aligned;
        mirrored[static_cast<std::size_t> (j)] = motion.linear ().determinant () < 0.0f;
      }
    }
    if (!best.isApprox (given)) {
      chosen[static_cast<std::size_t> (j)] = best * context.instances[static_cast<std::size_t> (job.reference)].from_urshape;
      changed[static_cast<std::size_t> (j)] = 1;
    }
  }
  for (std::size_t j = 0; j < jobs.size (); ++j)
    if (changed[j]) {
      GrowInstance& instance = context.instances[static_cast<std::size_t> (jobs[j].instance)];
      instance.from_urshape = chosen[j];
      instance.refined = true;
      updateInverse (instance);
      ++context.statistics.seed_aligned;
      context.statistics.seed_mirrored += mirrored[j] ? 1 : 0;
    }
}

} // namespace growing_detail
} // namespace pcl_symmetry
