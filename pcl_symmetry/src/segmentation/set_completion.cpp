/** \file set_completion.cpp  After the first growing pass, each instance set looks for the
  * instances the feature matching missed (ch. 2.4.5, second stage: "we take random edges of
  * the found class members and search for them in the remaining data").
  *
  * The instances of a set are images of one urshape, so T_a T_b^-1 T_c, for members a, b, c,
  * is where the pattern a, b repeats from c: the next window of a row, the one below, a
  * mirror image's partner. Each such composition that puts most of the reference's seeds on
  * data no instance holds, and the seeds' centre away from every member's, is a candidate.
  * The reference's region near its seeds, mapped by it, is scored against all the data there
  * (inlier share, then capped residual after coarse-to-fine ICP; holes aside); a candidate
  * joins the set when it explains the data as well as the set's own members do
  * (kShareOfMembers, kResidualOfMembers of their medians).
  * A member that itself explains the reference region worse than that (a wrong rotation that
  * neither the seed alignment nor ICP undid) does not block candidates: one that lands on its
  * points and explains clearly more there (kReplaceShareGain) replaces its transform; one the
  * data there contradicts, and nothing replaced, is dropped (kContradictedResidual).
  * Sets of few seeds (a glyph's two keypoints) also try the reference carried onto every free
  * feature, a keypoint no instance took: each reference seed onto it, normal onto normal,
  * turned about it in kTurns steps (and mirrored). A glyph with one keypoint has no edge to
  * match, and irregularly placed glyphs are no composition of the others.
  * The second growing pass then grows it with the others. */

#include "growing_stages.h"
#include "region_alignment.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <numeric>
#include <vector>

namespace pcl_symmetry {
namespace growing_detail {

namespace {

constexpr std::size_t kScoringPoints = 1000;
constexpr std::size_t kQuickPoints = 200;
constexpr std::size_t kMaxTargetPoints = 20000;
/** The scored part of the reference region: within this many seed scales of its seeds. */
constexpr float kSourceScales = 3.0f;
/** Members whose transforms are composed. */
constexpr std::size_t kComposedMembers = 24;
/** Reference seeds that probe whether a candidate lands on free data. */
constexpr std::size_t kProbeSeeds = 8;
/** Candidates aligned and scored in full per set, per member. */
constexpr std::size_t kFullPerMember = 4;
/** A candidate must explain this share of the members' median inlier share ... */
constexpr double kShareOfMembers = 0.9;
/** ... with at most this multiple of their median capped residual. */
constexpr double kResidualOfMembers = 2.0;
/** A candidate shifted by half the seed scale along the surface must fit at least this many
  * times worse than in place. */
constexpr double kDistinct = 2.0;
/** Turns about the normal tried when the reference is carried onto a free feature. */
constexpr int kTurns = 16;
/** Only a set whose reference has fewer seeds is carried onto free features: an instance of
  * more features keeps two of them free when it was missed, and the matching's instance search
  * finds it by an edge between them. */
constexpr std::size_t kFewSeeds = 4;
/** Reference seeds carried onto each free feature, and candidates of free features per set. */
constexpr std::size_t kFeatureSeeds = 4;
constexpr std::size_t kMaxFeatureCandidates = 8192;
/** A free feature and a reference seed pair up when their scales differ by at most this factor. */
constexpr float kFeatureScaleRatio = 1.5f;
/** A member's transform is replaced only by a candidate that explains at least this much more
  * of the reference region (inlier share), with no larger residual. */
constexpr double kReplaceShareGain = 0.2;
/** A member that explains the reference region worse than the set's members (see above) and
  * that no composition replaced is dropped when the data lies under at least kMinCovered of
  * the region mapped by it but far from it: a capped residual above kContradictedResidual
  * times the members' median and, as a root mean square, above kContradictedDistance
  * distance tolerances (noise-free data leave tiny residuals whose ratios mean nothing). Not
  * a hole but other geometry: on the 1M-point facade (seed 1), a copy turned by 90 degrees on
  * the wall between two top-floor windows, 15 times the median and 0.71 tolerances (inlier
  * share 0.41 against 0.96); a window turned and put between two (test) 10 times and 0.48
  * tolerances; the true members above 5 times their set's median in the tests, at most 0.19
  * tolerances (a window of the detector test's facade, 5.6 times) and 0.08 (a relief glyph,
  * 66 times). An occluded member finds little data there and stays. */
constexpr double kContradictedResidual = 5.0;
constexpr double kContradictedDistance = 0.25;
/** Holes (occlusion shadows) aside, but a candidate must find data under this share of the
  * reference region. */
constexpr double kMinCovered = 0.5;
/** The seed scale when no feature scale was given, in point spacings. */
constexpr float kDefaultScaleSpacings = 8.0f;

double
median (std::vector<double> values)
{
  if (values.empty ())
    return 0.0;
  const std::size_t middle = values.size () / 2;
  std::nth_element (values.begin (), values.begin () + static_cast<std::ptrdiff_t> (middle), values.end ());
  return values[middle];
}

struct Candidate
{
  Eigen::Affine3f from_urshape = Eigen::Affine3f::Identity ();
  Eigen::Vector3f anchor = Eigen::Vector3f::Zero ();
  double quick_share = 0.0;
  /** The free feature the candidate was carried onto, -1 for a composition. */
  int feature = -1;
};

/** The rigid motions that carry point \a from (normal \a from_normal) onto \a to (normal
  * \a to_normal): turned about the normal in kTurns steps, and mirrored across a plane holding
  * the normal when \a mirrored. */
std::vector<Eigen::Affine3f>
motionsOnto (const Eigen::Vector3f& from, const Eigen::Vector3f& from_normal, const Eigen::Vector3f& to,
             const Eigen::Vector3f& to_normal, bool mirrored)
{
  std::vector<Eigen::Affine3f> motions;
  const Eigen::Matrix3f onto = Eigen::Quaternionf::FromTwoVectors (from_normal, to_normal).toRotationMatrix ();
  Eigen::Vector3f tangent = from_normal.unitOrthogonal ();
  const Eigen::Matrix3f mirror = Eigen::Matrix3f::Identity () - 2.0f * tangent * tangent.transpose ();
  for (const bool mirror_it : {false, true}) {
    if (mirror_it && !mirrored)
      break;
    const Eigen::Matrix3f base = mirror_it ? Eigen::Matrix3f (onto * mirror) : onto;
    for (int turn = 0; turn < kTurns; ++turn) {
      const float angle = 6.28318530718f * static_cast<float> (turn) / static_cast<float> (kTurns);
      Eigen::Affine3f motion = Eigen::Affine3f::Identity ();
      motion.linear () = Eigen::AngleAxisf (angle, to_normal).toRotationMatrix () * base;
      motion.translation () = to - motion.linear () * from;
      motions.push_back (motion);
    }
  }
  return motions;
}

/** Drops from set \a s the members still \a replaceable (by member index, the instance or -1)
  * whose reference region, mapped by their transform, lies on data (\a covered) but far from
  * it (\a residuals): see kContradictedResidual. Their points are free for the second pass. */
void
dropContradicted (Context& context, std::size_t s, const std::vector<int>& replaceable,
                  const std::vector<double>& covered, const std::vector<double>& residuals)
{
  const double tolerance = context.tolerances.distance;
  const double far = kContradictedDistance * kContradictedDistance * tolerance * tolerance;
  const double bound = std::max (kContradictedResidual * median (residuals), far);
  std::vector<int> contradicted;
  for (std::size_t i = 0; i < replaceable.size (); ++i)
    if (replaceable[i] >= 0 && covered[i] >= kMinCovered && residuals[i] > bound)
      contradicted.push_back (replaceable[i]);
  if (contradicted.empty ())
    return;
  std::vector<int>& kept = context.sets[s].members;
  const std::vector<int> before = kept;
  kept.erase (std::remove_if (kept.begin (), kept.end (),
                              [&] (int m) { return std::find (contradicted.begin (), contradicted.end (), m) != contradicted.end (); }),
              kept.end ());
  if (kept.size () < 2)
    kept.clear ();  // a set of one instance is no set
  for (const int m : before)
    if (std::find (kept.begin (), kept.end (), m) == kept.end ())
      context.instances[static_cast<std::size_t> (m)].active = false;
  context.statistics.contradicted_instances += contradicted.size ();
}

} // namespace

std::size_t
completeSets (Context& context, const std::vector<std::vector<int>>& region)
{
  const auto& points = *context.points;
  std::vector<int> all (points.size ());
  std::iota (all.begin (), all.end (), 0);
  const PointKdTree& tree = context.tree ();
  std::vector<PointKdTree::Match> found;
  std::size_t added = 0;
  // Seeds of every instance (no free feature), and each feature point's scale.
  std::vector<int> all_seeds;
  for (const GrowInstance& instance : context.instances)
    all_seeds.insert (all_seeds.end (), instance.seeds.begin (), instance.seeds.end ());
  std::sort (all_seeds.begin (), all_seeds.end ());
  std::vector<std::pair<int, float>> scale_of;  // (point, scale), ascending
  for (std::size_t f = 0; f < context.feature_points.size (); ++f)
    if (context.feature_points[f] >= 0)
      scale_of.emplace_back (context.feature_points[f], context.feature_scales[f]);
  std::sort (scale_of.begin (), scale_of.end ());
  const auto scaleAt = [&scale_of] (int point) {
    const auto found_scale = std::lower_bound (scale_of.begin (), scale_of.end (), std::make_pair (point, -1.0f));
    return found_scale != scale_of.end () && found_scale->first == point ? found_scale->second : 0.0f;
  };

  const std::size_t num_sets = context.sets.size ();
  for (std::size_t s = 0; s < num_sets; ++s) {
    const std::vector<int> members = context.sets[s].members;
    if (members.size () < 2)
      continue;
    const int reference = members.front ();
    // A copy: accepted candidates are appended to context.instances below.
    const GrowInstance ref = context.instances[static_cast<std::size_t> (reference)];
    const std::vector<int>& ref_region = region[static_cast<std::size_t> (reference)];
    if (ref.seeds.empty () || ref_region.size () < 10)
      continue;
    const float scale = ref.seed_radius > 0.0f ? ref.seed_radius
                                               : kDefaultScaleSpacings * static_cast<float> (context.statistics.spacing);
    // Scored on the region near the seeds, where the pattern is distinctive (a glyph's region
    // reaches far over the flat wall around it, which fits anywhere).
    // (both ascending)
    const std::vector<int> around = neighbourhood (context, ref.seeds, kSourceScales * scale);
    std::vector<int> near_seeds;
    std::set_intersection (ref_region.begin (), ref_region.end (), around.begin (), around.end (),
                           std::back_inserter (near_seeds));
    if (near_seeds.size () < 10)
      near_seeds = ref_region;
    const std::vector<int> source = subsample (near_seeds, kScoringPoints);
    const std::vector<int> quick = subsample (source, kQuickPoints);

    // The reference seeds' centre (in the cloud and in the urshape frame), where each member
    // puts it, and the sphere around the reference region.
    Eigen::Vector3f seed_centre = Eigen::Vector3f::Zero ();
    for (const int seed : ref.seeds)
      seed_centre += points[static_cast<std::size_t> (seed)];
    seed_centre /= static_cast<float> (ref.seeds.size ());
    const Eigen::Vector3f centre = ref.to_urshape * seed_centre;
    Eigen::Vector3f seed_normal = Eigen::Vector3f::Zero ();
    for (const int seed : ref.seeds) {
      const Eigen::Vector3f n = context.normals[static_cast<std::size_t> (seed)];
      seed_normal += n.dot (context.normals[static_cast<std::size_t> (ref.seeds.front ())]) < 0.0f ? -n : n;
    }
    if (seed_normal.norm () < 1e-6f)
      seed_normal = Eigen::Vector3f::UnitZ ();
    seed_normal.normalize ();
    Eigen::Vector3f region_centre = Eigen::Vector3f::Zero ();
    for (const int p : ref_region)
      region_centre += points[static_cast<std::size_t> (p)];
    region_centre /= static_cast<float> (ref_region.size ());
    float region_radius = 0.0f;
    for (const int p : ref_region)
      region_radius = std::max (region_radius, (points[static_cast<std::size_t> (p)] - region_centre).norm ());
    std::vector<Eigen::Vector3f> anchors;
    std::vector<double> covered, shares, residuals;
    for (const int m : members) {
      const GrowInstance& member = context.instances[static_cast<std::size_t> (m)];
      anchors.push_back (member.from_urshape * centre);
      const Eigen::Affine3f map = context.relative (reference, m);
      const DataFit fit = fitToData (context, source, all, tree, map);
      covered.push_back (fit.covered);
      shares.push_back (fit.share);
      residuals.push_back (fit.residual);
    }
    // Instances closer than half the typical distance between a member and its nearest other
    // member are the same instance (the median: a matched set may hold a near duplicate).
    std::vector<double> nearest;
    for (std::size_t a = 0; a < anchors.size (); ++a) {
      double best = std::numeric_limits<double>::max ();
      for (std::size_t b = 0; b < anchors.size (); ++b)
        if (a != b)
          best = std::min (best, static_cast<double> ((anchors[a] - anchors[b]).norm ()));
      nearest.push_back (best);
    }
    const float apart = 0.5f * std::min (static_cast<float> (median (nearest)), 4.0f * scale);
    const double min_share = kShareOfMembers * median (shares);
    // (plus a floor for noise-free data, where two samplings of one surface differ by little
    // more than rounding: a fiftieth of the distance tolerance, squared)
    const double floor = 4e-4 * context.tolerances.distance * context.tolerances.distance;
    const double max_residual = kResidualOfMembers * median (residuals) + floor;
    // Members whose transform explains the reference region clearly worse than the set's do
    // (a wrong rotation the alignment could not undo): a composition that explains their
    // place as well as the members do replaces their transform. Their anchors and points do
    // not block candidates.
    std::vector<int> replaceable;  // by member index, the instance, or -1
    std::vector<Eigen::Vector3f> kept_anchors;
    for (std::size_t i = 0; i < members.size (); ++i) {
      const bool bad = i > 0 && (shares[i] < min_share || residuals[i] > max_residual);
      replaceable.push_back (bad ? members[i] : -1);
      if (!bad)
        kept_anchors.push_back (anchors[i]);
    }
    const auto isReplaceable = [&] (int label) {
      return label != kUnlabelled && std::find (replaceable.begin (), replaceable.end (), label) != replaceable.end ();
    };
    const auto isNew = [&] (const Eigen::Vector3f& where, const std::vector<Eigen::Vector3f>& taken) {
      for (const Eigen::Vector3f& t : taken)
        if ((t - where).norm () < apart)
          return false;
      return true;
    };

    // Does a map put most of the reference seeds on data no instance holds?
    const std::vector<int> probe_seeds = subsample (ref.seeds, kProbeSeeds);
    const auto onFreeData = [&] (const Eigen::Affine3f& map) {
      std::size_t free = 0;
      for (const int seed : probe_seeds) {
        tree.nearestKSearch (map * points[static_cast<std::size_t> (seed)], 1, found);
        free += !found.empty () && std::sqrt (found.front ().second) <= 2.0f * context.tolerances.distance &&
                (context.labels[found.front ().first] == kUnlabelled ||
                 isReplaceable (context.labels[found.front ().first]));
      }
      return 2 * free >= probe_seeds.size ();
    };

    // Compositions T_a T_b^-1 T_c that land on free data (of at most kComposedMembers members,
    // spread over the set, so that a large set costs no more than n^3 of a small one).
    std::vector<int> composed;
    const std::size_t stride = (members.size () + kComposedMembers - 1) / kComposedMembers;
    for (std::size_t m = 0; m < members.size (); m += stride)
      composed.push_back (members[m]);
    std::vector<Candidate> candidates;
    std::vector<Eigen::Vector3f> proposed = kept_anchors;
    for (const int a : composed)
      for (const int b : composed) {
        if (a == b)
          continue;
        const Eigen::Affine3f step = context.instances[static_cast<std::size_t> (a)].from_urshape *
                                     context.instances[static_cast<std::size_t> (b)].to_urshape;
        for (const int c : composed) {
          Candidate candidate;
          candidate.from_urshape = step * context.instances[static_cast<std::size_t> (c)].from_urshape;
          candidate.anchor = candidate.from_urshape * centre;
          if (!isNew (candidate.anchor, proposed))
            continue;
          if (!onFreeData (candidate.from_urshape * ref.to_urshape))
            continue;
          proposed.push_back (candidate.anchor);
          candidates.push_back (candidate);
        }
      }
    // The reference carried onto each free feature (on data no instance holds, no seed),
    // turned about the normals (and mirrored): the instances whose features found no partner
    // to match with (a glyph with one keypoint).
    const std::size_t compositions = candidates.size ();
    const std::vector<int> carried_seeds = subsample (ref.seeds, kFeatureSeeds);
    const bool few_seeds = ref.seeds.size () < kFewSeeds;
    for (std::size_t f = 0; few_seeds && f < context.feature_points.size () &&
                            candidates.size () - compositions < kMaxFeatureCandidates; ++f) {
      const int q = context.feature_points[f];
      if (q < 0 || context.labels[static_cast<std::size_t> (q)] != kUnlabelled ||
          std::binary_search (all_seeds.begin (), all_seeds.end (), q))
        continue;
      const float q_scale = context.feature_scales[f];
      for (const int r : carried_seeds) {
        const float r_scale = scaleAt (r);
        if (q_scale > 0.0f && r_scale > 0.0f &&
            (q_scale > kFeatureScaleRatio * r_scale || r_scale > kFeatureScaleRatio * q_scale))
          continue;
        for (const Eigen::Affine3f& motion :
             motionsOnto (points[static_cast<std::size_t> (r)], context.normals[static_cast<std::size_t> (r)],
                          points[static_cast<std::size_t> (q)], context.normals[static_cast<std::size_t> (q)],
                          context.allow_reflections)) {
          Candidate candidate;
          candidate.from_urshape = motion * ref.from_urshape;
          candidate.anchor = candidate.from_urshape * centre;
          candidate.feature = static_cast<int> (f);
          if (!isNew (candidate.anchor, kept_anchors) || !onFreeData (motion))
            continue;
          candidates.push_back (candidate);
        }
      }
    }
    if (candidates.empty ()) {
      dropContradicted (context, s, replaceable, covered, residuals);
      continue;
    }

#pragma omp parallel for schedule(dynamic, 16) num_threads (context.threads)
    for (long k = 0; k < static_cast<long> (candidates.size ()); ++k) {
      Candidate& candidate = candidates[static_cast<std::size_t> (k)];
      const DataFit fit = fitToData (context, quick, all, tree, candidate.from_urshape * ref.to_urshape);
      candidate.quick_share = fit.covered >= kMinCovered ? fit.share : 0.0;
    }
    std::vector<std::size_t> order (candidates.size ());
    std::iota (order.begin (), order.end (), 0);
    std::stable_sort (order.begin (), order.end (), [&] (std::size_t x, std::size_t y) {
      return candidates[x].quick_share > candidates[y].quick_share;
    });
    const std::size_t full = std::min (order.size (), kFullPerMember * members.size ());

    // Align and score the best in full; accept the good ones, best first, apart from each other.
    std::vector<Eigen::Affine3f> aligned (full);
    std::vector<double> share (full, 0.0), residual (full, 0.0);
#pragma omp parallel for schedule(dynamic, 1) num_threads (context.threads)
    for (long k = 0; k < static_cast<long> (full); ++k) {
      std::vector<PointKdTree::Match> found_k;
      const Candidate& candidate = candidates[order[static_cast<std::size_t> (k)]];
      const Eigen::Affine3f map = candidate.from_urshape * ref.to_urshape;
      if (candidate.quick_share < min_share * kShareOfMembers) {
        aligned[static_cast<std::size_t> (k)] = map;
        continue;
      }
      // ICP onto the data around the candidate's image of the reference region.
      tree.radiusSearch (map * region_centre, region_radius + 2.0f * context.tolerances.distance, found_k);
      std::vector<int> target;
      target.reserve (found_k.size ());
      for (const auto& match : found_k)
        target.push_back (static_cast<int> (match.first));
      std::sort (target.begin (), target.end ());
      const Eigen::Affine3f fitted = alignCoarseToFine (context, source, subsample (target, kMaxTargetPoints),
                                                        map, scale, seed_centre);
      aligned[static_cast<std::size_t> (k)] = fitted;
      const DataFit fit = fitToData (context, source, all, tree, fitted);
      if (fit.covered < kMinCovered)
        continue;
      // Distinct: shifted by half the seed scale along the surface, the pattern fits clearly
      // worse (on a plain wall, which fits anywhere, it does not).
      const double shifted =
          shiftedResidual (context, source, all, tree, fitted, fitted.linear () * seed_normal, 0.5f * scale);
      if (shifted < kDistinct * fit.residual + floor)
        continue;
      share[static_cast<std::size_t> (k)] = fit.share;
      residual[static_cast<std::size_t> (k)] = fit.residual;
    }
    std::vector<Eigen::Vector3f> accepted_anchors = kept_anchors;
    std::vector<int> accepted_features;
    for (std::size_t k = 0; k < full; ++k) {
      if (share[k] < min_share || residual[k] > max_residual)
        continue;
      const int feature = candidates[order[k]].feature;
      if (feature >= 0 &&
          std::find (accepted_features.begin (), accepted_features.end (), feature) != accepted_features.end ())
        continue;
      const Eigen::Affine3f from_urshape = aligned[k] * ref.from_urshape;
      const Eigen::Vector3f anchor = from_urshape * centre;
      if (!isNew (anchor, accepted_anchors))
        continue;
      // The replaceable member at that place, if any: the one holding at least half the
      // points the reference's seeds land on.
      int replaced = -1;
      {
        std::vector<std::size_t> hits (members.size (), 0);
        std::size_t landed = 0;
        for (const int seed : ref.seeds) {
          tree.nearestKSearch (aligned[k] * points[static_cast<std::size_t> (seed)], 1, found);
          if (found.empty () || std::sqrt (found.front ().second) > context.tolerances.distance)
            continue;
          ++landed;
          for (std::size_t i = 0; i < members.size (); ++i)
            hits[i] += replaceable[i] >= 0 && context.labels[found.front ().first] == replaceable[i];
        }
        const auto most = std::max_element (hits.begin (), hits.end ());
        if (most != hits.end () && *most > 0 && 2 * *most >= landed) {
          // The member's place: taken over only by a clearly better explanation (an occluded
          // member explains little, and so does any transform there).
          const std::size_t i = static_cast<std::size_t> (most - hits.begin ());
          if (share[k] < shares[i] + kReplaceShareGain || residual[k] > residuals[i])
            continue;
          replaced = replaceable[i];
          replaceable[i] = -1;
        }
      }
      // Its seeds: the free points nearest to the images of the reference's seeds.
      GrowInstance instance;
      instance.set = static_cast<int> (s);
      instance.from_urshape = from_urshape;
      updateInverse (instance);
      instance.seed_radius = ref.seed_radius;
      instance.refined = true;
      instance.given = from_urshape.matrix ().cast<double> ();
      for (const int seed : ref.seeds) {
        tree.nearestKSearch (aligned[k] * points[static_cast<std::size_t> (seed)], 1, found);
        const int label = found.empty () ? kUnlabelled : context.labels[found.front ().first];
        if (!found.empty () && std::sqrt (found.front ().second) <= context.tolerances.distance &&
            (label == kUnlabelled || (replaced >= 0 && label == replaced)))
          instance.seeds.push_back (static_cast<int> (found.front ().first));
      }
      std::sort (instance.seeds.begin (), instance.seeds.end ());
      instance.seeds.erase (std::unique (instance.seeds.begin (), instance.seeds.end ()), instance.seeds.end ());
      if (instance.seeds.empty ())
        continue;
      accepted_anchors.push_back (anchor);
      if (feature >= 0)
        accepted_features.push_back (feature);
      if (replaced >= 0) {
        // The member keeps its place in the set (and its id) with the new transform.
        GrowInstance& member = context.instances[static_cast<std::size_t> (replaced)];
        member.from_urshape = instance.from_urshape;
        updateInverse (member);
        member.given = instance.given;
        member.refined = true;
        member.seeds = std::move (instance.seeds);
        ++context.statistics.replaced_transforms;
        continue;
      }
      context.sets[s].members.push_back (static_cast<int> (context.instances.size ()));
      context.instances.push_back (std::move (instance));
      ++added;
    }

    dropContradicted (context, s, replaceable, covered, residuals);
  }
  return added;
}

} // namespace growing_detail
} // namespace pcl_symmetry
