/** \file weak_instance_check.cpp  After the seed alignment, the instances matched by only a few
  * features are checked on the data around their seeds (thesis ch. 2.4.5: "Only if ICP
  * converges there, the edge is taken").
  *
  * Two features match between many pieces that are not repetitions: two like bumps of two
  * different glyphs, two corners of a wall. Such an instance (fewer seeds than
  * verify_below_seeds) is kept only when the reference's surface near its seeds, carried over
  * by the transform, lies on the data there:
  *   - covered: data under at least kMinCovered of it (occlusion holes aside);
  *   - close: capped residual within kResidualNoise x (2 noise^2 + (kSampling spacing)^2), what
  *     two noisy samplings of one surface leave;
  *   - distinct: shifted by half the seed scale along the surface, it fits at least kDistinct
  *     times worse (a wall or a plane fits anywhere).
  * The compared surface reaches kRadiusScales seed scales from the seeds: the features' own
  * neighbourhoods, which are alike by construction, and the ring around them, which is where
  * two different glyphs differ; farther out a neighbouring glyph may differ.
  *
  * Where the transform fails, ICP on these neighbourhoods is tried from it, from the matcher's
  * transform (the seed alignment may have been pulled by a neighbour) and, with three or more
  * matched seeds, from the seeds' own least-squares motions, proper and mirrored; each start
  * also composed with the motions the matched seeds leave roughly open (a half turn and two
  * reflections: a mirrored glyph whose bumps a proper motion matched within the tolerances).
  * ICP pairs points within a whole seed scale at first (not half, as the seed alignment does):
  * two seeds fix the turn about them only to their positions' error. The best start that
  * passes becomes the instance's transform.
  *
  * A set of such instances must then hold as much evidence as the smallest set of well
  * matched ones, two instances of verify_below_seeds features: with two features per instance,
  * four instances. Fewer, and the set is dropped. */

#include "growing_stages.h"
#include "region_alignment.h"

#include <pcl/console/print.h>

#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

namespace pcl_symmetry {
namespace growing_detail {

namespace {

constexpr std::size_t kSourcePoints = 1500;
constexpr std::size_t kTargetPoints = 8000;
/** ICP of the retries aligns this many of the source points (the verdict uses all). */
constexpr std::size_t kIcpPoints = 400;
constexpr float kDefaultRadiusSpacings = 8.0f;
/** The compared surface: within this many seed scales of the reference's seeds. */
constexpr float kRadiusScales = 1.5f;
/** Data under at least this share of it (holes aside). */
constexpr double kMinCovered = 0.5;
/** Its capped residual at most kResidualNoise x (2 noise^2 + (kSampling spacing)^2): two
  * noisy samplings of one surface, plus what the sampling alone leaves on a curved one. */
constexpr double kResidualNoise = 4.0;
constexpr double kSampling = 0.05;
/** Shifted by half the seed scale along the surface, it fits at least this many times worse. */
constexpr double kDistinct = 2.0;
/** New references tried per set among the instances its reference does not confirm. */
constexpr int kMaxSplits = 3;
/** Members checked against a reference before the rest, which are checked only when one of
  * these confirms it. */
constexpr std::size_t kFirstChecks = 8;

/** The reference's surface near its seeds and the data around an instance's seeds. */
struct Neighbourhoods
{
  std::vector<int> source;
  std::vector<int> target;
  std::unique_ptr<PointKdTree> tree;
};

Neighbourhoods
neighbourhoodsOf (const Context& context, const GrowInstance& reference, const GrowInstance& instance,
                  float scale)
{
  const auto& points = *context.points;
  Neighbourhoods n;
  const float radius = kRadiusScales * scale;
  n.source = subsample (neighbourhood (context, reference.seeds, radius), kSourcePoints);
  n.target = subsample (neighbourhood (context, instance.seeds, radius + 0.5f * scale + 2.0f * context.tolerances.distance),
                        kTargetPoints);
  std::vector<Eigen::Vector3f> target_points;
  target_points.reserve (n.target.size ());
  for (const int t : n.target)
    target_points.push_back (points[static_cast<std::size_t> (t)]);
  n.tree = std::make_unique<PointKdTree> (std::move (target_points));
  return n;
}

/** Pairs (reference seed, instance seed): for each of \a instance's seeds, the reference's
  * seed nearest to its image under \a to_reference. An instance may lack features of the
  * urshape; the pairs are the features that fixed its transform. */
std::vector<std::pair<int, int>>
seedPairs (const Context& context, const GrowInstance& reference, const GrowInstance& instance,
           const Eigen::Affine3f& to_reference)
{
  const auto& points = *context.points;
  std::vector<std::pair<int, int>> pairs;
  for (const int seed : instance.seeds) {
    const Eigen::Vector3f image = to_reference * points[static_cast<std::size_t> (seed)];
    int nearest = reference.seeds.front ();
    for (const int candidate : reference.seeds)
      if ((points[static_cast<std::size_t> (candidate)] - image).squaredNorm () <
          (points[static_cast<std::size_t> (nearest)] - image).squaredNorm ())
        nearest = candidate;
    pairs.emplace_back (nearest, seed);
  }
  return pairs;
}

/** The least-squares motion of the reference seeds of \a pairs onto the instance seeds,
  * normals included (each seed also as its point one \a scale along its normal, so the
  * surface's side is kept), proper or \a improper (det -1: the mirror image). Identity when
  * fewer than 3 pairs. */
Eigen::Affine3f
fitSeedPairs (const Context& context, const std::vector<std::pair<int, int>>& pairs, float scale, bool improper)
{
  const auto& points = *context.points;
  std::vector<Eigen::Vector3f> from, to;
  for (const auto& [r, m] : pairs) {
    const auto rr = static_cast<std::size_t> (r), mm = static_cast<std::size_t> (m);
    Eigen::Vector3f nr = context.normals[rr], nm = context.normals[mm];
    if (nr.dot (context.normals[static_cast<std::size_t> (pairs.front ().first)]) < 0.0f)
      nr = -nr;  // one side for the whole piece, the first seed's
    if (nm.dot (context.normals[static_cast<std::size_t> (pairs.front ().second)]) < 0.0f)
      nm = -nm;
    from.push_back (points[rr]);
    to.push_back (points[mm]);
    from.push_back (points[rr] + scale * nr);
    to.push_back (points[mm] + scale * nm);
  }
  Eigen::Affine3f fit = Eigen::Affine3f::Identity ();
  if (pairs.size () < 3)
    return fit;
  Eigen::Vector3f from_mean = Eigen::Vector3f::Zero (), to_mean = Eigen::Vector3f::Zero ();
  for (std::size_t i = 0; i < from.size (); ++i) {
    from_mean += from[i];
    to_mean += to[i];
  }
  from_mean /= static_cast<float> (from.size ());
  to_mean /= static_cast<float> (to.size ());
  Eigen::Matrix3f covariance = Eigen::Matrix3f::Zero ();
  for (std::size_t i = 0; i < from.size (); ++i)
    covariance += (to[i] - to_mean) * (from[i] - from_mean).transpose ();
  const Eigen::JacobiSVD<Eigen::Matrix3f> svd (covariance, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Vector3f signs = Eigen::Vector3f::Ones ();
  const float handedness = (svd.matrixU () * svd.matrixV ().transpose ()).determinant ();
  if ((handedness < 0.0f) != improper)
    signs.z () = -1.0f;  // the smallest singular direction flips
  fit.linear () = svd.matrixU () * signs.asDiagonal () * svd.matrixV ().transpose ();
  fit.translation () = to_mean - fit.linear () * from_mean;
  return fit;
}

/** How \a map lays the source on the target (fit), and the best residual shifted by half
  * \a scale along the surface (\a normal: the seeds' mean normal in the source's frame),
  * computed only when the fit itself passes (covered and residual within \a max_residual). */
struct Probe
{
  DataFit fit;
  double shifted = 0.0;
  bool passes = false;
};

Probe
probe (const Context& context, const Neighbourhoods& n, const Eigen::Affine3f& map, float scale,
       const Eigen::Vector3f& normal, double max_residual)
{
  Probe out;
  out.fit = fitToData (context, n.source, n.target, *n.tree, map);
  if (out.fit.covered < kMinCovered || out.fit.residual > max_residual)
    return out;
  out.shifted = shiftedResidual (context, n.source, n.target, *n.tree, map, map.linear () * normal, 0.5f * scale);
  out.passes = out.shifted >= kDistinct * out.fit.residual;
  return out;
}

/** What the check derives once per reference instance. */
struct ReferenceFrame
{
  int index = 0;
  float scale = 0.0f;
  /** The seeds' centre and mean normal (signs aligned with the first seed's). */
  Eigen::Vector3f anchor = Eigen::Vector3f::Zero ();
  Eigen::Vector3f normal = Eigen::Vector3f::Zero ();
};

ReferenceFrame
frameOf (const Context& context, int r)
{
  const auto& points = *context.points;
  const GrowInstance& reference = context.instances[static_cast<std::size_t> (r)];
  const float fallback = kDefaultRadiusSpacings * static_cast<float> (context.statistics.spacing);
  ReferenceFrame frame;
  frame.index = r;
  frame.scale = std::max (reference.seed_radius > 0.0f ? reference.seed_radius : fallback,
                          2.0f * context.tolerances.distance);
  const Eigen::Vector3f first = context.normals[static_cast<std::size_t> (reference.seeds.front ())];
  for (const int seed : reference.seeds) {
    frame.anchor += points[static_cast<std::size_t> (seed)];
    const Eigen::Vector3f n = context.normals[static_cast<std::size_t> (seed)];
    frame.normal += n.dot (first) < 0.0f ? -n : n;
  }
  frame.anchor /= static_cast<float> (reference.seeds.size ());
  return frame;
}

/** The starts of the retries (see the file comment): \a given, the matcher's transform when
  * it differs, and with three or more matched seeds their least-squares fits, proper and
  * (when allowed) mirrored, each composed with the motions the matched seeds leave roughly
  * open (the identity first). */
std::vector<Eigen::Affine3f>
retryStarts (const Context& context, const GrowInstance& reference, const GrowInstance& instance,
             const Eigen::Affine3f& given, float scale)
{
  const Eigen::Affine3f matched =
      Eigen::Affine3f (instance.given.cast<float> ()) * Eigen::Affine3f (reference.given.cast<float> ()).inverse ();
  const std::vector<std::pair<int, int>> pairs = seedPairs (context, reference, instance, given.inverse ());
  std::vector<int> matched_seeds;
  for (const auto& pair : pairs)
    matched_seeds.push_back (pair.first);
  std::sort (matched_seeds.begin (), matched_seeds.end ());
  matched_seeds.erase (std::unique (matched_seeds.begin (), matched_seeds.end ()), matched_seeds.end ());
  std::vector<Eigen::Affine3f> motions{Eigen::Affine3f::Identity ()};
  for (const Eigen::Affine3f& motion : seedAmbiguities (context, matched_seeds, context.allow_reflections, false))
    motions.push_back (motion);
  std::vector<Eigen::Affine3f> bases{given};
  if (!matched.isApprox (given, 1e-4f))
    bases.push_back (matched);
  if (matched_seeds.size () >= 3) {
    bases.push_back (fitSeedPairs (context, pairs, scale, false));
    if (context.allow_reflections)
      bases.push_back (fitSeedPairs (context, pairs, scale, true));
  }
  std::vector<Eigen::Affine3f> starts;
  for (const Eigen::Affine3f& base : bases)
    for (const Eigen::Affine3f& motion : motions)
      starts.push_back (base * motion);
  return starts;
}

/** Whether instance \a m lies on the data as the reference of \a frame does (see the file
  * comment). Where the given transform fails and \a retries, ICP from each of retryStarts ();
  * the passing alignment of least residual becomes the instance's transform. \a max_residual:
  * the residual limit. */
bool
confirms (Context& context, const ReferenceFrame& frame, int m, double max_residual, bool retries)
{
  const GrowInstance& reference = context.instances[static_cast<std::size_t> (frame.index)];
  GrowInstance& instance = context.instances[static_cast<std::size_t> (m)];
  if (instance.seeds.empty ())
    return false;
  const Neighbourhoods n = neighbourhoodsOf (context, reference, instance, frame.scale);
  if (n.source.size () < 10 || n.target.size () < 10)
    return false;
  const Eigen::Affine3f given = context.relative (frame.index, m);
  Probe p = probe (context, n, given, frame.scale, frame.normal, max_residual);
  bool ok = p.passes;
  if (!ok && retries) {
    const std::vector<int> icp_source = subsample (n.source, kIcpPoints);
    Eigen::Affine3f best = given;
    for (const Eigen::Affine3f& start : retryStarts (context, reference, instance, given, frame.scale)) {
      // Pairs within a whole seed scale at first (the anchor may move as far).
      const Eigen::Affine3f aligned =
          alignCoarseToFine (context, icp_source, n.target, start, 2.0f * frame.scale, frame.anchor);
      const Probe q = probe (context, n, aligned, frame.scale, frame.normal, max_residual);
      if (q.passes && (!ok || q.fit.residual < p.fit.residual)) {
        ok = true;
        p = q;
        best = aligned;
      }
    }
    if (ok) {
      instance.from_urshape = best * reference.from_urshape;
      updateInverse (instance);
      instance.refined = true;
    }
  }
  PCL_DEBUG ("[pcl_symmetry::growSymmetricRegions] instance at seed %d (%zu seeds) against seed %d: covered "
             "%.2f, residual %.3g (at most %.3g), shifted %.3g: %s\n",
             instance.seeds.front (), instance.seeds.size (), reference.seeds.front (), p.fit.covered,
             p.fit.residual, max_residual, p.shifted, ok ? "kept" : "dropped");
  return ok;
}

/** The members of \a pool that confirm reference \a r, removed from \a pool; \a r first. */
std::vector<int>
confirmedGroup (Context& context, int r, std::vector<int>& pool, double max_residual, bool retries)
{
  const ReferenceFrame frame = frameOf (context, r);
  std::vector<char> confirmed (pool.size (), 0);
  // The first kFirstChecks members, then the rest only if one of them confirmed: a reference
  // that none of them confirms leads no set (and junk sets of many members cost no more).
  // Each check changes only its own instance's transform.
  const auto check = [&] (std::size_t from, std::size_t to) {
#pragma omp parallel for schedule(dynamic, 1) num_threads (context.threads)
    for (long k = static_cast<long> (from); k < static_cast<long> (to); ++k)
      confirmed[static_cast<std::size_t> (k)] = confirms (context, frame, pool[static_cast<std::size_t> (k)], max_residual, retries);
  };
  const std::size_t first = std::min (pool.size (), kFirstChecks);
  check (0, first);
  if (std::find (confirmed.begin (), confirmed.begin () + static_cast<std::ptrdiff_t> (first), 1) ==
      confirmed.begin () + static_cast<std::ptrdiff_t> (first))
    return {r};  // pool unchanged
  check (first, pool.size ());
  std::vector<int> group{r}, rest;
  for (std::size_t k = 0; k < pool.size (); ++k)
    (confirmed[k] ? group : rest).push_back (pool[k]);
  pool = std::move (rest);
  return group;
}

} // namespace

std::size_t
checkWeakInstances (Context& context)
{
  const int below = context.parameters.verify_below_seeds;
  if (below <= 0)
    return 0;
  const double noise = context.statistics.noise, spacing = context.statistics.spacing;
  const double max_residual = kResidualNoise * (2.0 * noise * noise + kSampling * kSampling * spacing * spacing);
  std::size_t dropped = 0;
  std::vector<GrowSet> split;
  for (GrowSet& set : context.sets) {
    if (set.members.size () < 2)
      continue;
    const GrowInstance& reference = context.instances[static_cast<std::size_t> (set.members.front ())];
    if (reference.seeds.empty () || static_cast<int> (reference.seeds.size ()) >= below)
      continue;
    // As much evidence as the smallest set of well-matched instances: two instances of
    // `below` features each (two-feature instances: four of them).
    const std::size_t needed = std::max<std::size_t> (
        2, (2 * static_cast<std::size_t> (below) + reference.seeds.size () - 1) / reference.seeds.size ());
    std::vector<int> pool (set.members.begin () + 1, set.members.end ());
    std::vector<int> kept = confirmedGroup (context, set.members.front (), pool, max_residual, true);
    if (kept.size () < needed)
      kept.clear ();
    // A match of few features may gather copies of different pieces that share two features
    // (like bumps on different glyphs): those the reference does not confirm may confirm each
    // other, and become sets of their own.
    for (int round = 0; round < kMaxSplits && pool.size () >= needed; ++round) {
      const int r = pool.front ();
      pool.erase (pool.begin ());
      if (context.instances[static_cast<std::size_t> (r)].seeds.empty ())
        continue;
      GrowSet group;
      group.members = confirmedGroup (context, r, pool, max_residual, true);
      if (group.members.size () >= needed)
        split.push_back (std::move (group));
    }
    std::vector<char> keep (context.instances.size (), 0);
    for (const int member : kept)
      keep[static_cast<std::size_t> (member)] = 1;
    for (const GrowSet& group : split)
      for (const int member : group.members)
        keep[static_cast<std::size_t> (member)] = 1;
    for (const int member : set.members) {
      context.instances[static_cast<std::size_t> (member)].active = keep[static_cast<std::size_t> (member)] != 0;
      dropped += keep[static_cast<std::size_t> (member)] ? 0 : 1;
    }
    set.members = std::move (kept);
  }
  for (GrowSet& group : split) {
    for (const int member : group.members)
      context.instances[static_cast<std::size_t> (member)].set = static_cast<int> (context.sets.size ());
    context.sets.push_back (std::move (group));
  }
  context.statistics.split_sets += split.size ();
  return dropped;
}

} // namespace growing_detail
} // namespace pcl_symmetry
