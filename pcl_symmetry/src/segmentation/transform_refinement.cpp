/** \file transform_refinement.cpp  Ch. 2.5, "Improving the accuracy": once the regions have
  * grown, the transforms of the discrete matches are re-estimated by ICP.
  *
  * First, mirrored instances of mirror-symmetric pieces get the proper motion that explains
  * their region as well (preferProperMotions below).
  *
  * Then a pose graph per set (instance_pose_graph.h): every instance's region (with
  * RefinementReach::surroundings also the data around it) is aligned by point-to-plane ICP
  * onto its set's reference and onto its nearest instances, and all pairs are solved together
  * for one correction per instance (the reference keeps its transform). Aligning onto the
  * reference alone leaves the slide along a wall where the discrete match put it whenever the
  * two regions share nothing that fixes it (a far window shows the other jamb); its neighbours
  * do. The corrections are proper rigid motions applied after the (possibly mirroring)
  * transforms, so reflections survive. The linearised steps are damped (Levenberg): directions
  * no pair constrains stay put instead of making the systems singular. */

#include "growing_stages.h"
#include "region_alignment.h"

#include <pcl_symmetry/segmentation/instance_pose_graph.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

namespace pcl_symmetry {
namespace growing_detail {

namespace {

constexpr std::size_t kMaxSourcePoints = 4000;
constexpr std::size_t kMaxTargetPoints = 20000;
/** Each instance is aligned with the reference and with this many nearest instances of its set
  * (by region centroid); the pose graph then solves all of a set's pairs together. */
constexpr std::size_t kPoseNeighbours = 4;
/** Rounds of pairwise ICP and pose-graph solve. */
constexpr int kPoseRounds = 2;

/** The points of the cloud within the bounding sphere of \a region, grown by twice the distance
  * tolerance, ascending. */
std::vector<int>
dataAround (const Context& context, const std::vector<int>& region)
{
  const auto& points = *context.points;
  Eigen::Vector3f centre = Eigen::Vector3f::Zero ();
  for (const int p : region)
    centre += points[static_cast<std::size_t> (p)];
  centre /= static_cast<float> (std::max<std::size_t> (1, region.size ()));
  float radius = 0.0f;
  for (const int p : region)
    radius = std::max (radius, (points[static_cast<std::size_t> (p)] - centre).norm ());
  std::vector<PointKdTree::Match> found;
  context.tree ().radiusSearch (centre, radius + 2.0f * context.tolerances.distance, found);
  std::vector<int> out;
  out.reserve (found.size ());
  for (const auto& match : found)
    out.push_back (static_cast<int> (match.first));
  std::sort (out.begin (), out.end ());
  return out;
}

/** A mirrored instance of a set whose other instances are mostly proper motions, most of them
  * with one linear part, is replaced by the proper motion (with that linear part) that explains the data around it
  * at least kProperShare as well, within kProperResidual: a mirror-symmetric piece (a window)
  * fits both ways, and the keypoints, which recur in only half the copies, cannot tell which
  * one is meant. The candidates put one seed point of the reference onto one of the
  * instance's, or keep the centre of the mapped seeds; the best is aligned by ICP, coarse to
  * fine. */
constexpr double kProperShare = 0.9;
/** Proper instances share a linear part when their rotations differ by at most this (degrees):
  * a row of windows matched within a degree or two; glyphs turned every way do not. */
constexpr float kSameLinearPartDeg = 10.0f;
/** ... and lays the surfaces nearly as closely: cappedResidual () at most this many times the
  * mirrored transform's. A street scan sees a window left of the scanner like the mirror
  * image of one on its right (the reveals shadow the other way), so the proper motion of such
  * a window fits 2-6 times worse (generated facade, 250k points); a glyph on a relief given the
  * wrong handedness fits 50-200 times worse, though nearly every point is an inlier either way. */
constexpr double kProperResidual = 8.0;
constexpr std::size_t kScoringPoints = 1000;
constexpr std::size_t kMaxDataPoints = 60000;
constexpr std::size_t kCandidateScoringPoints = 200;
constexpr std::size_t kMaxSeeds = 32;

void
preferProperMotions (Context& context, const std::vector<std::vector<int>>& region, std::size_t min_points)
{
  const auto& points = *context.points;
  for (const GrowSet& set : context.sets) {
    if (set.members.size () < 2)
      continue;
    const int reference = set.members.front ();
    // The most common proper linear part (the reference's identity included).
    std::vector<Eigen::Matrix3f> proper;
    std::vector<int> mirrored;
    for (const int m : set.members) {
      const Eigen::Matrix3f linear = context.relative (reference, m).linear ();
      if (linear.determinant () > 0.0f)
        proper.push_back (linear);
      else if (region[static_cast<std::size_t> (m)].size () >= min_points)
        mirrored.push_back (m);
    }
    if (mirrored.empty () || region[static_cast<std::size_t> (reference)].size () < min_points)
      continue;
    const float angle_cos = std::cos (kSameLinearPartDeg * static_cast<float> (M_PI) / 180.0f);
    std::size_t best_votes = 0;
    Eigen::Matrix3f consensus = Eigen::Matrix3f::Identity ();
    for (const Eigen::Matrix3f& candidate : proper) {
      std::size_t votes = 0;
      for (const Eigen::Matrix3f& other : proper)
        votes += ((candidate * other.transpose ()).trace () - 1.0f) / 2.0f >= angle_cos;
      if (votes > best_votes) {
        best_votes = votes;
        consensus = candidate;
      }
    }
    // Only where the proper instances share one linear part (a row of windows): copies turned
    // every way (glyphs on a relief) have no common motion to prefer.
    if (2 * best_votes <= proper.size ())
      continue;
    const std::vector<int> source = subsample (region[static_cast<std::size_t> (reference)], kScoringPoints);
    const std::vector<int> quick = subsample (source, kCandidateScoringPoints);
    const GrowInstance& reference_instance = context.instances[static_cast<std::size_t> (reference)];
    const std::vector<int> reference_seeds = subsample (reference_instance.seeds, kMaxSeeds);
    Eigen::Vector3f seed_centre = Eigen::Vector3f::Zero ();
    for (const int a : reference_instance.seeds)
      seed_centre += points[static_cast<std::size_t> (a)];
    seed_centre /= static_cast<float> (std::max<std::size_t> (1, reference_instance.seeds.size ()));
    const float scale = reference_instance.seed_radius > 0.0f ? reference_instance.seed_radius
                                                               : 8.0f * static_cast<float> (context.statistics.spacing);
    std::vector<Eigen::Affine3f> switched (mirrored.size ());
    std::vector<char> better (mirrored.size (), 0);
#pragma omp parallel for schedule(dynamic, 1) num_threads (context.threads)
    for (long k = 0; k < static_cast<long> (mirrored.size ()); ++k) {
      const int m = mirrored[static_cast<std::size_t> (k)];
      // All the data around the instance, not only its region: the regions of a flat wall's
      // windows end where the neighbours' begin, mirror images of each other.
      const std::vector<int> target = subsample (dataAround (context, region[static_cast<std::size_t> (m)]), kMaxDataPoints);
      std::vector<Eigen::Vector3f> target_points;
      for (const int t : target)
        target_points.push_back (points[static_cast<std::size_t> (t)]);
      const PointKdTree tree (target_points);
      const double current = inlierShare (context, source, target, tree, context.relative (reference, m));
      const double current_residual = cappedResidual (context, source, target, tree, context.relative (reference, m));
      double best_quick = -1.0;
      Eigen::Affine3f best_map = Eigen::Affine3f::Identity ();
      const std::vector<int> seeds = subsample (context.instances[static_cast<std::size_t> (m)].seeds, kMaxSeeds);
      for (const int a : reference_seeds)
        for (const int b : seeds) {
          Eigen::Affine3f map = Eigen::Affine3f::Identity ();
          map.linear () = consensus;
          map.translation () = points[static_cast<std::size_t> (b)] - consensus * points[static_cast<std::size_t> (a)];
          const double share = inlierShare (context, quick, target, tree, map);
          if (share > best_quick) {
            best_quick = share;
            best_map = map;
          }
        }
      // Or the proper motion that keeps the centre of the mapped reference seeds (of a piece
      // mirror-symmetric about its middle, the seeds' centre is near that middle).
      {
        Eigen::Affine3f map = Eigen::Affine3f::Identity ();
        map.linear () = consensus;
        map.translation () = context.relative (reference, m) * seed_centre - consensus * seed_centre;
        const double share = inlierShare (context, quick, target, tree, map);
        if (share > best_quick) {
          best_quick = share;
          best_map = map;
        }
      }
      if (best_quick < 0.0)
        continue;
      const Eigen::Affine3f map = alignCoarseToFine (context, subsample (source, kMaxSourcePoints), target,
                                                     best_map, scale, seed_centre);
      const double share = inlierShare (context, source, target, tree, map);
      const double residual = cappedResidual (context, source, target, tree, map);
      if (share >= kProperShare * current && share > 0.0 && residual <= kProperResidual * current_residual) {
        switched[static_cast<std::size_t> (k)] =
            map * context.instances[static_cast<std::size_t> (reference)].from_urshape;
        better[static_cast<std::size_t> (k)] = 1;
      }
    }
    for (std::size_t k = 0; k < mirrored.size (); ++k)
      if (better[k]) {
        GrowInstance& instance = context.instances[static_cast<std::size_t> (mirrored[k])];
        instance.from_urshape = switched[k];
        instance.refined = true;
        updateInverse (instance);
      }
  }
}

/** The pose graph over every set (see the file comment): each instance aligned with its set's
  * reference and with its nearest instances, all pairs of a set solved together, kPoseRounds
  * times. ICP sees each region, with RefinementReach::surroundings also the data within its
  * reach (twice the distance tolerance) around it. */
void
solvePoseGraphs (Context& context, const std::vector<std::vector<int>>& region, std::size_t min_points,
                 RefinementReach reach_of)
{
  const auto& points = *context.points;
  const float max_sweep = 2.0f * context.tolerances.distance;

  // Per instance: the centroid and radius of its region (its twist is taken about the centroid).
  std::vector<Eigen::Vector3d> centre (context.instances.size (), Eigen::Vector3d::Zero ());
  std::vector<double> radius (context.instances.size (), 0.0);
  for (std::size_t k = 0; k < context.instances.size (); ++k) {
    if (region[k].empty ())
      continue;
    for (const int p : region[k])
      centre[k] += points[static_cast<std::size_t> (p)].cast<double> ();
    centre[k] /= static_cast<double> (region[k].size ());
    for (const int p : region[k])
      radius[k] = std::max (radius[k], (points[static_cast<std::size_t> (p)].cast<double> () - centre[k]).norm ());
  }

  // The pairs: each instance with the reference and with its nearest instances.
  struct Job
  {
    int set;
    int from;
    int to;
  };
  std::vector<Job> jobs;
  for (std::size_t s = 0; s < context.sets.size (); ++s) {
    const GrowSet& set = context.sets[s];
    std::vector<int> usable;
    for (const int member : set.members)
      if (region[static_cast<std::size_t> (member)].size () >= min_points)
        usable.push_back (member);
    if (usable.size () < 2 || usable.front () != set.members.front ())
      continue;
    std::set<std::pair<int, int>> chosen;
    for (const int a : usable) {
      std::vector<std::pair<double, int>> by_distance;
      for (const int b : usable)
        if (b != a)
          by_distance.emplace_back ((centre[static_cast<std::size_t> (a)] - centre[static_cast<std::size_t> (b)]).norm (), b);
      std::sort (by_distance.begin (), by_distance.end ());
      if (by_distance.size () > kPoseNeighbours)
        by_distance.resize (kPoseNeighbours);
      if (a != usable.front ())
        by_distance.emplace_back (0.0, usable.front ());
      for (const auto& [distance, b] : by_distance)
        chosen.emplace (std::min (a, b), std::max (a, b));
    }
    for (const auto& [a, b] : chosen)
      jobs.push_back ({static_cast<int> (s), a, b});
  }
  if (jobs.empty ())
    return;
  std::vector<std::vector<int>> reach (context.instances.size ());
  for (const Job& job : jobs)
    for (const int k : {job.from, job.to})
      if (reach[static_cast<std::size_t> (k)].empty ())
        reach[static_cast<std::size_t> (k)] =
            reach_of == RefinementReach::regions
                ? region[static_cast<std::size_t> (k)]
                : neighbourhood (context, subsample (region[static_cast<std::size_t> (k)], kMaxSourcePoints), max_sweep);

  for (int round = 0; round < kPoseRounds; ++round) {
    std::vector<PairAlignment> alignments (jobs.size ());
    std::vector<char> usable (jobs.size (), 0);
#pragma omp parallel for schedule(dynamic, 1) num_threads (context.threads)
    for (long j = 0; j < static_cast<long> (jobs.size ()); ++j) {
      const Job& job = jobs[static_cast<std::size_t> (j)];
      const Eigen::Affine3f map = context.relative (job.from, job.to);
      bool ok = false;
      AlignmentInformation information;
      const Eigen::Affine3f correction =
          alignRegion (context, subsample (reach[static_cast<std::size_t> (job.from)], kMaxSourcePoints),
                       subsample (reach[static_cast<std::size_t> (job.to)], kMaxTargetPoints), map,
                       max_sweep, ok, &information);
      if (!ok)
        continue;
      PairAlignment& pair = alignments[static_cast<std::size_t> (j)];
      pair.from = job.from;
      pair.to = job.to;
      pair.map = map.cast<double> ();
      pair.centre = information.centre;
      pair.correction = motionTwist (correction.cast<double> (), information.centre);
      pair.information = information.hessian;
      // A correction that moves the region by more than twice the tolerance would mean ICP slid onto
      // other geometry: the displacement of the centre plus the rotation's sweep over the
      // region's radius, so that it does not depend on where the origin is.
      const double sweep = pair.correction.tail<3> ().norm () +
                           pair.correction.head<3> ().norm () * radius[static_cast<std::size_t> (job.from)];
      usable[static_cast<std::size_t> (j)] = sweep <= max_sweep;
    }

    for (std::size_t s = 0; s < context.sets.size (); ++s) {
      std::vector<PairAlignment> pairs;
      for (std::size_t j = 0; j < jobs.size (); ++j)
        if (usable[j] && jobs[j].set == static_cast<int> (s))
          pairs.push_back (alignments[j]);
      if (pairs.empty ())
        continue;
      const int reference = context.sets[s].members.front ();
      const std::vector<Twist> deltas = solveInstancePoseGraph (centre, reference, pairs);
      for (const int member : context.sets[s].members) {
        const auto m = static_cast<std::size_t> (member);
        const Twist& delta = deltas[m];
        if (member == reference || delta.isZero (0.0))
          continue;
        if (delta.tail<3> ().norm () + delta.head<3> ().norm () * radius[m] > max_sweep)
          continue;
        GrowInstance& instance = context.instances[m];
        instance.from_urshape = twistMotion (delta, centre[m]).cast<float> () * instance.from_urshape;
        instance.refined = true;
        updateInverse (instance);
      }
    }
  }
}

} // namespace

void
refineTransforms (Context& context, RefinementReach reach)
{
  const std::vector<std::vector<int>> region = regionsOf (context);
  const std::size_t min_points = std::max<std::size_t> (context.parameters.refine_min_points, 10);
  // Proper motions first, so that the pose graph refines the motions that stay.
  preferProperMotions (context, region, min_points);
  solvePoseGraphs (context, region, min_points, reach);
}

} // namespace growing_detail
} // namespace pcl_symmetry
