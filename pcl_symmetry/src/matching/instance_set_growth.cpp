// One instance set from a seed edge (thesis ch. 2.4.5, "Expansion"): instance expansion first,
// then feature expansion until nothing grows, then the search for further instances of the
// finished urshape (ch. 2.4.5 "Robustness to noise", second stage).
//
// The urshape is a list of sites: positions (with a normal and a describing node) in the frame
// of the set's first instance. A site comes from any instance's feature, so a feature that the
// first instance lacks (keypoints repeat across instances only about half the time on scans)
// still joins the urshape when enough other instances have it.
#include "instance_set_growth.h"

#include <pcl_symmetry/matching/rigid_fit.h>

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>

namespace pcl_symmetry {
namespace matching_detail {

namespace {

/** One urshape feature: where it is in the urshape frame and which node describes it
  * (descriptor, scale). */
struct Site
{
  Eigen::Vector3d position = Eigen::Vector3d::Zero ();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ ();
  int representative = -1;
};

/** The set while it grows. Instance 0 is the first instance (the urshape frame, identity
  * transform); maps[j][s] is instance j's node at site s (-1 = none). */
struct Growth
{
  std::vector<Site> sites;
  std::vector<std::vector<int>> maps;
  std::vector<Eigen::Matrix4d> transforms;
};

/** A total order on matches (best first; of a proper and a mirrored fit of one target edge at
  * the same distance, the proper one), so that no result depends on the candidates' order. */
bool
matchLess (const EdgeMatch& x, const EdgeMatch& y)
{
  const bool x_mirrored = x.transform.topLeftCorner<3, 3> ().determinant () < 0.0;
  const bool y_mirrored = y.transform.topLeftCorner<3, 3> ().determinant () < 0.0;
  return std::tie (x.distance, x.a2, x.b2, x_mirrored) < std::tie (y.distance, y.a2, y.b2, y_mirrored);
}

std::size_t
countMatched (const std::vector<int>& map)
{
  return static_cast<std::size_t> (std::count_if (map.begin (), map.end (), [] (int v) { return v >= 0; }));
}

Eigen::Vector3d
apply (const Eigen::Matrix4d& t, const Eigen::Vector3d& p)
{
  return t.topLeftCorner<3, 3> () * p + t.topRightCorner<3, 1> ();
}

Eigen::Vector3d
position (const Context& context, int node)
{
  return context.graph->node (static_cast<std::size_t> (node)).position.cast<double> ();
}

Eigen::Vector3d
normal (const Context& context, int node)
{
  return context.graph->node (static_cast<std::size_t> (node)).normal.cast<double> ();
}

/** Smallest number of matched sites an instance needs: min features, and the instance share
  * of the sites (half the feature support: a site is seen in about that share of the real
  * instances). */
std::size_t
neededSites (const Context& context, std::size_t sites)
{
  const double share = 0.5 * context.growth.feature_support * static_cast<double> (sites);
  return std::max<std::size_t> (static_cast<std::size_t> (context.growth.min_features),
                                static_cast<std::size_t> (std::ceil (share - 1e-9)));
}

/** The free node that best corresponds to a site seen through \a transform (position, normal,
  * and the descriptor and scale of \a representative); -1 when none. */
int
findSiteCounterpart (const Context& context, const Occupancy& occupancy, bool require_free,
                     const Eigen::Vector3d& site_position, const Eigen::Vector3d& site_normal,
                     int representative, const Eigen::Matrix4d& transform)
{
  const FeatureGraph& graph = *context.graph;
  const Tolerances& tol = context.tolerances;
  const FeatureNode& from = graph.node (static_cast<std::size_t> (representative));
  const Eigen::Vector3d where = apply (transform, site_position);
  const Eigen::Vector3d direction = transform.topLeftCorner<3, 3> () * site_normal;
  const double reach = tol.position * from.scale;
  thread_local std::vector<PointKdTree::Match> found;
  context.positions->radiusSearch (where.cast<float> (), static_cast<float> (tol.epsilon * reach), found);
  int best = -1;
  double best_term = std::numeric_limits<double>::infinity ();
  for (const PointKdTree::Match& match : found) {
    const int candidate = static_cast<int> (match.first);
    if (candidate == representative || (require_free && !occupancy.isFree (candidate)))
      continue;
    const double node_term = nodeTerm (context, representative, candidate);
    if (node_term > tol.epsilon)
      continue;
    const double normal_term = angleBetween (direction, normal (context, candidate)) / tol.normal;
    if (normal_term > tol.epsilon)
      continue;
    const double term = (node_term + normal_term + std::sqrt (static_cast<double> (match.second)) / reach) / 3.0;
    if (term < best_term || (term == best_term && candidate < best)) {
      best_term = term;
      best = candidate;
    }
  }
  return best;
}

int
findSiteCounterpart (const Context& context, const Occupancy& occupancy, bool require_free,
                     const Site& site, const Eigen::Matrix4d& transform)
{
  return findSiteCounterpart (context, occupancy, require_free, site.position, site.normal,
                              site.representative, transform);
}

/** Least-squares transform of the sites onto one instance's nodes (positions and normals),
  * keeping the handedness of \a current. */
Eigen::Matrix4d
refit (const Context& context, const std::vector<Site>& sites, const std::vector<int>& map,
       const Eigen::Matrix4d& current)
{
  const Eigen::Index count = static_cast<Eigen::Index> (countMatched (map));
  if (count < 2)
    return current;
  Eigen::Matrix3Xd src (3, count), dst (3, count), src_normals (3, count), dst_normals (3, count);
  double scale_sum = 0.0;
  Eigen::Index k = 0;
  for (std::size_t i = 0; i < sites.size (); ++i) {
    if (map[i] < 0)
      continue;
    src.col (k) = sites[i].position;
    dst.col (k) = position (context, map[i]);
    src_normals.col (k) = sites[i].normal;
    dst_normals.col (k) = normal (context, map[i]);
    scale_sum += context.graph->node (static_cast<std::size_t> (sites[i].representative)).scale;
    ++k;
  }
  RigidFitOptions options;
  const double mean_scale = scale_sum / static_cast<double> (count);
  options.normal_weight = std::max (0.25 * mean_scale * mean_scale, 1e-12);
  options.force_reflection = current.topLeftCorner<3, 3> ().determinant () < 0.0;
  const RigidFit fit = fitRigidTransform (src, dst, src_normals, dst_normals, options);
  return fit.valid ? fit.transform : current;
}

/** Refit every instance but the first, then move each site to the mean of its instances'
  * nodes mapped back into the urshape frame (a site the first instance has stays on its node). */
void
refitAll (const Context& context, Growth& growth)
{
  for (std::size_t j = 1; j < growth.maps.size (); ++j)
    growth.transforms[j] = refit (context, growth.sites, growth.maps[j], growth.transforms[j]);
  std::vector<Eigen::Matrix4d> inverse (growth.transforms.size ());
  for (std::size_t j = 0; j < growth.transforms.size (); ++j)
    inverse[j] = growth.transforms[j].inverse ();
  for (std::size_t s = 0; s < growth.sites.size (); ++s) {
    if (growth.maps[0][s] >= 0)
      continue;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero (), normals = Eigen::Vector3d::Zero ();
    int count = 0;
    for (std::size_t j = 1; j < growth.maps.size (); ++j)
      if (growth.maps[j][s] >= 0) {
        sum += apply (inverse[j], position (context, growth.maps[j][s]));
        normals += inverse[j].topLeftCorner<3, 3> () * normal (context, growth.maps[j][s]);
        ++count;
      }
    if (count > 0 && normals.norm () > 1e-9) {
      growth.sites[s].position = sum / count;
      growth.sites[s].normal = normals.normalized ();
    }
  }
}

/** Number of graph neighbours of a and b that have some counterpart under \a transform: how
  * well a seed match's transform explains the surroundings (decides mirror ambiguities). */
int
localSupport (const Context& context, const Occupancy& occupancy, int a, int b,
              const Eigen::Matrix4d& transform)
{
  int support = 0;
  for (const int end : {a, b})
    for (const int neighbour : context.graph->neighbours (static_cast<std::size_t> (end)))
      if (neighbour != a && neighbour != b && !occupancy.isUsed (neighbour) &&
          findCounterpart (context, occupancy, false, neighbour, transform) >= 0)
        ++support;
  return support;
}

/** Keep, of each group of matches onto the same target edge (mirror alternatives), the one with
  * the best local support; \a matches sorted by matchLess on return. */
void
resolveMirrorAlternatives (const Context& context, const Occupancy& occupancy, int a, int b,
                           std::vector<EdgeMatch>& matches)
{
  if (!context.tolerances.allow_reflection) {
    std::sort (matches.begin (), matches.end (), matchLess);
    return;
  }
  std::map<std::pair<int, int>, std::vector<std::size_t>> by_target;
  for (std::size_t m = 0; m < matches.size (); ++m)
    by_target[{matches[m].a2, matches[m].b2}].push_back (m);
  std::vector<EdgeMatch> kept;
  kept.reserve (by_target.size ());
  for (const auto& entry : by_target) {
    std::size_t best = entry.second.front ();
    if (entry.second.size () > 1) {
      // Most local support wins; on a tie (a mirror-symmetric piece such as a window fits
      // both ways) the proper rotation, then the smaller distance.
      int best_support = -1;
      bool best_mirrored = true;
      for (const std::size_t m : entry.second) {
        const int support = localSupport (context, occupancy, a, b, matches[m].transform);
        const bool mirrored = matches[m].transform.topLeftCorner<3, 3> ().determinant () < 0.0;
        const bool better = support > best_support ||
                            (support == best_support && best_mirrored && !mirrored) ||
                            (support == best_support && mirrored == best_mirrored &&
                             matches[m].distance < matches[best].distance);
        if (better) {
          best_support = support;
          best_mirrored = mirrored;
          best = m;
        }
      }
    }
    kept.push_back (matches[best]);
  }
  std::sort (kept.begin (), kept.end (), matchLess);
  matches.swap (kept);
}

/** The centre of the sites and their median scale. */
std::pair<Eigen::Vector3d, double>
urshapeExtent (const Context& context, const Growth& growth)
{
  Eigen::Vector3d centre = Eigen::Vector3d::Zero ();
  std::vector<float> scales;
  for (const Site& site : growth.sites) {
    centre += site.position;
    scales.push_back (context.graph->node (static_cast<std::size_t> (site.representative)).scale);
  }
  centre /= static_cast<double> (std::max<std::size_t> (growth.sites.size (), 1));
  const std::size_t middle = scales.size () / 2;
  std::nth_element (scales.begin (), scales.begin () + static_cast<std::ptrdiff_t> (middle), scales.end ());
  return {centre, scales.empty () ? 0.0 : static_cast<double> (scales[middle])};
}

/** Whether \a transform maps the urshape where an instance of \a growth already is (the same
  * copy found twice, e.g. once per half): rotation within the normal tolerance and the
  * urshape's centre within the position tolerance of its median feature scale. */
bool
duplicatesInstance (const Context& context, const Growth& growth, const Eigen::Matrix4d& transform)
{
  const auto [centre, scale] = urshapeExtent (context, growth);
  const double reach = context.tolerances.epsilon * context.tolerances.position * scale;
  for (const Eigen::Matrix4d& other : growth.transforms) {
    const Eigen::Matrix3d delta = transform.topLeftCorner<3, 3> () * other.topLeftCorner<3, 3> ().transpose ();
    const double angle = std::acos (std::clamp ((delta.trace () - 1.0) / 2.0, -1.0, 1.0));
    if (delta.determinant () > 0.0 && angle <= context.tolerances.epsilon * context.tolerances.normal &&
        (apply (transform, centre) - apply (other, centre)).norm () <= reach)
      return true;
  }
  return false;
}

bool
verify (const Context& context, Eigen::Matrix4d& transform, const std::vector<int>& source,
        const std::vector<int>& target)
{
  return !context.verifier || !*context.verifier || (*context.verifier) (transform, source, target);
}

/** Instance expansion: every free match of the seed edge (a, b), best first. */
void
expandInstances (const Context& context, int a, int b, Occupancy& occupancy, Growth& growth)
{
  std::vector<EdgeMatch> matches;
  findEdgeMatches (context, a, b, &occupancy, matches);
  resolveMirrorAlternatives (context, occupancy, a, b, matches);
  for (EdgeMatch& match : matches) {
    if (!occupancy.isFree (match.a2) || !occupancy.isFree (match.b2))
      continue;
    if (!verify (context, match.transform, {a, b}, {match.a2, match.b2}))
      continue;
    occupancy.claim (match.a2);
    occupancy.claim (match.b2);
    growth.maps.push_back ({match.a2, match.b2});
    growth.transforms.push_back (match.transform);
  }
}

/** Instances that have matched more than the seed edge: the ones feature expansion counts
  * support among. */
std::size_t
confirmedInstances (const Growth& growth)
{
  std::size_t confirmed = 0;
  for (const auto& map : growth.maps)
    confirmed += countMatched (map) > 2;
  return confirmed;
}

/** At most \a count instance indices of [0, instances), evenly spread, 0 first; all of them
  * when there are no more than \a count. */
std::vector<std::size_t>
spreadInstances (std::size_t instances, std::size_t count)
{
  std::vector<std::size_t> picked;
  const std::size_t taken = std::min (instances, count);
  for (std::size_t k = 0; k < taken; ++k)
    picked.push_back (k * instances / taken);
  return picked;
}

/** Instances whose graph neighbourhoods propose the next site: a site that recurs in the
  * feature support share of the instances is near almost surely one of this many. */
constexpr std::size_t kFrontierSources = 16;
/** Instances a proposed site is first tried against; the best few proposals are then tried
  * against every instance. With no more instances than these the expansion is exact. */
constexpr std::size_t kSupportProbes = 32;
constexpr std::size_t kFullyCounted = 4;

/** One proposed site and its counterparts. */
struct Proposal
{
  Site site;
  int owner = -1;
  std::size_t support = 0;
  double distance = 0.0;
};

/** Counterparts of \a proposal.site in the instances \a which (all when empty), written to
  * chosen (the owner keeps its own node); \return how many instances have one. Counterparts
  * are claimed while counting, so that no two sites take one node, and released after. */
std::size_t
countSupport (const Context& context, Occupancy& occupancy, const Growth& growth,
              const Proposal& proposal, const std::vector<std::size_t>& which, std::vector<int>& chosen)
{
  const std::size_t instances = growth.maps.size ();
  chosen.assign (instances, -1);
  const int feature = proposal.site.representative;
  occupancy.claim (feature); // so that no instance takes it as its counterpart
  std::size_t support = 0;
  const auto count = [&] (std::size_t j) {
    chosen[j] = static_cast<int> (j) == proposal.owner
                    ? feature
                    : findSiteCounterpart (context, occupancy, true, proposal.site, growth.transforms[j]);
    if (chosen[j] >= 0 && static_cast<int> (j) != proposal.owner)
      occupancy.claim (chosen[j]);
    support += chosen[j] >= 0;
  };
  if (which.empty ())
    for (std::size_t j = 0; j < instances; ++j)
      count (j);
  else {
    for (const std::size_t j : which)
      count (j);
    if (std::find (which.begin (), which.end (), static_cast<std::size_t> (proposal.owner)) == which.end ())
      count (static_cast<std::size_t> (proposal.owner));
  }
  for (std::size_t j = 0; j < instances; ++j)
    if (chosen[j] >= 0)
      occupancy.release (chosen[j]);
  occupancy.release (feature);
  return support;
}

bool
betterProposal (const Proposal& x, const Proposal& y)
{
  return x.support > y.support || (x.support == y.support && x.distance < y.distance) ||
         (x.support == y.support && x.distance == y.distance && x.site.representative < y.site.representative);
}

/** Feature expansion: of the free graph neighbours of the instances' nodes, the candidate site
  * with counterparts in the most instances is added (ties: nearest to the seed, then the
  * smaller node), the transforms refitted and the missing counterparts searched again; until
  * no candidate has counterparts in at least the feature support share of the confirmed
  * instances (and in 2 at least).
  *
  * Trying every neighbour of every instance against every instance costs instances^2 per site
  * (hundreds of thousands of node searches per step on a large lattice), so with many instances
  * the candidates come from kFrontierSources instances, are ranked on kSupportProbes, and the
  * kFullyCounted best are counted on all. */
void
expandFeatures (const Context& context, const Eigen::Vector3d& centre, Occupancy& occupancy,
                Growth& growth)
{
  const FeatureGraph& graph = *context.graph;
  const std::size_t instances = growth.maps.size ();
  const std::vector<std::size_t> probes = spreadInstances (instances, kSupportProbes);
  const bool exact = probes.size () == instances;
  const std::vector<std::size_t> sources = exact ? probes : spreadInstances (instances, kFrontierSources);
  std::vector<int> chosen, best_chosen;
  std::vector<std::pair<int, int>> frontier; // (node, instance it is seen from)
  std::vector<Proposal> proposals;
  std::vector<unsigned> covered (exact ? 0 : graph.numNodes (), 0u);
  unsigned covered_epoch = 0;
  for (;;) {
    frontier.clear ();
    for (const std::size_t j : sources)
      for (const int node : growth.maps[j])
        if (node >= 0)
          for (const int neighbour : graph.neighbours (static_cast<std::size_t> (node)))
            if (occupancy.isFree (neighbour))
              frontier.emplace_back (neighbour, static_cast<int> (j));
    std::sort (frontier.begin (), frontier.end ());
    frontier.erase (std::unique (frontier.begin (), frontier.end (),
                                 [] (const auto& x, const auto& y) { return x.first == y.first; }),
                    frontier.end ());

    const std::size_t needed = std::max<std::size_t> (
        2, static_cast<std::size_t> (std::ceil (context.growth.feature_support *
                                                static_cast<double> (confirmedInstances (growth)) - 1e-9)));
    // With many instances, a node that an earlier proposal found as its counterpart proposes
    // the same site again (seen from another instance): it is not tried twice.
    proposals.clear ();
    ++covered_epoch;
    for (const auto& [feature, owner] : frontier) {
      if (!exact && covered[static_cast<std::size_t> (feature)] == covered_epoch)
        continue;
      const Eigen::Matrix4d inverse = growth.transforms[static_cast<std::size_t> (owner)].inverse ();
      Proposal proposal;
      proposal.owner = owner;
      proposal.site.representative = feature;
      proposal.site.position = apply (inverse, position (context, feature));
      proposal.site.normal = inverse.topLeftCorner<3, 3> () * normal (context, feature);
      proposal.distance = (proposal.site.position - centre).norm ();
      proposal.support = countSupport (context, occupancy, growth, proposal, exact ? std::vector<std::size_t> () : probes, chosen);
      if (!exact)
        for (const int node : chosen)
          if (node >= 0)
            covered[static_cast<std::size_t> (node)] = covered_epoch;
      proposals.push_back (proposal);
    }
    if (proposals.empty ())
      return;
    // Exact: the best proposal, counted again for its counterparts. Sampled: the
    // kFullyCounted best by probed support, each counted on every instance.
    std::size_t best_support = 0;
    Proposal best;
    if (exact) {
      best = *std::min_element (proposals.begin (), proposals.end (), betterProposal);
      best_support = countSupport (context, occupancy, growth, best, {}, best_chosen);
    }
    else {
      const std::size_t kept = std::min (kFullyCounted, proposals.size ());
      std::partial_sort (proposals.begin (), proposals.begin () + static_cast<std::ptrdiff_t> (kept),
                         proposals.end (), betterProposal);
      for (std::size_t k = 0; k < kept; ++k) {
        Proposal counted = proposals[k];
        counted.support = countSupport (context, occupancy, growth, counted, {}, chosen);
        if (k == 0 || betterProposal (counted, best)) {
          best = counted;
          best_support = counted.support;
          best_chosen = chosen;
        }
      }
    }
    if (best_support < needed)
      return;
    growth.sites.push_back (best.site);
    for (std::size_t j = 0; j < instances; ++j) {
      growth.maps[j].push_back (best_chosen[j]);
      if (best_chosen[j] >= 0)
        occupancy.claim (best_chosen[j]);
    }
    refitAll (context, growth);
    // Counterparts missed before the refit.
    for (std::size_t s = 0; s < growth.sites.size (); ++s)
      for (std::size_t j = 0; j < instances; ++j)
        if (growth.maps[j][s] < 0) {
          const int found = findSiteCounterpart (context, occupancy, true, growth.sites[s], growth.transforms[j]);
          if (found >= 0) {
            occupancy.claim (found);
            growth.maps[j][s] = found;
          }
        }
  }
}

/** Sites of \a growth with a counterpart under \a transform among the free nodes, written to
  * \a mapping (-1 = none; found nodes are left claimed). */
std::size_t
mapSites (const Context& context, Occupancy& occupancy, const Growth& growth,
          const Eigen::Matrix4d& transform, std::vector<int>& mapping)
{
  mapping.assign (growth.sites.size (), -1);
  std::size_t count = 0;
  for (std::size_t s = 0; s < growth.sites.size (); ++s) {
    mapping[s] = findSiteCounterpart (context, occupancy, true, growth.sites[s], transform);
    if (mapping[s] >= 0) {
      occupancy.claim (mapping[s]);
      ++count;
    }
  }
  return count;
}

void
releaseAll (Occupancy& occupancy, const std::vector<int>& nodes)
{
  for (const int node : nodes)
    if (node >= 0)
      occupancy.release (node);
}

/** Drop instances that match too little of the urshape (the first instance is kept: it is the
  * frame), then sites fewer than two instances share. \return false when the set is too
  * small. */
bool
prune (const Context& context, Occupancy& occupancy, Growth& growth)
{
  const std::size_t needed = neededSites (context, growth.sites.size ());
  std::size_t kept = 1;
  for (std::size_t j = 1; j < growth.maps.size (); ++j) {
    if (countMatched (growth.maps[j]) >= needed) {
      if (kept != j) { // (a self move-assignment would empty the vector)
        growth.maps[kept] = std::move (growth.maps[j]);
        growth.transforms[kept] = growth.transforms[j];
      }
      ++kept;
    }
    else
      for (const int node : growth.maps[j])
        if (node >= 0)
          occupancy.release (node);
  }
  growth.maps.resize (kept);
  growth.transforms.resize (kept);

  std::size_t column = 0;
  for (std::size_t s = 0; s < growth.sites.size (); ++s) {
    std::size_t shared = 0;
    for (const auto& map : growth.maps)
      shared += map[s] >= 0;
    if (shared < 2) {
      for (const auto& map : growth.maps)
        if (map[s] >= 0)
          occupancy.release (map[s]);
      continue;
    }
    growth.sites[column] = growth.sites[s];
    for (auto& map : growth.maps)
      map[column] = map[s];
    ++column;
  }
  growth.sites.resize (column);
  for (auto& map : growth.maps)
    map.resize (column);
  refitAll (context, growth);

  return growth.sites.size () >= static_cast<std::size_t> (context.growth.min_features) &&
         countMatched (growth.maps[0]) >= neededSites (context, growth.sites.size ()) &&
         growth.maps.size () >= static_cast<std::size_t> (context.growth.min_instances);
}

/** Search further instances of the finished urshape: edges between two sites in one instance
  * are matched among the free nodes; a candidate is accepted when enough sites map onto it. */
void
searchInstances (const Context& context, Occupancy& occupancy, std::mt19937& rng, Growth& growth)
{
  const FeatureGraph& graph = *context.graph;
  struct SourceEdge
  {
    std::size_t instance, s, t;
  };
  std::vector<SourceEdge> edges;
  for (std::size_t j = 0; j < growth.maps.size (); ++j) {
    std::map<int, std::size_t> site_of;
    for (std::size_t s = 0; s < growth.sites.size (); ++s)
      if (growth.maps[j][s] >= 0)
        site_of[growth.maps[j][s]] = s;
    for (const auto& [node, s] : site_of)
      for (const int neighbour : graph.neighbours (static_cast<std::size_t> (node))) {
        const auto found = site_of.find (neighbour);
        if (found != site_of.end () && found->second > s)
          edges.push_back ({j, s, found->second});
      }
  }
  if (edges.empty ())
    return;

  const std::size_t needed = neededSites (context, growth.sites.size ());
  std::vector<EdgeMatch> matches;
  std::vector<int> mapping (growth.sites.size ());
  std::uniform_int_distribution<std::size_t> pick (0, edges.size () - 1);
  for (int attempt = 0; attempt < context.growth.instance_search_edges; ++attempt) {
    const SourceEdge edge = edges[pick (rng)];
    const int u = growth.maps[edge.instance][edge.s];
    const int v = growth.maps[edge.instance][edge.t];
    matches.clear ();
    findEdgeMatches (context, u, v, &occupancy, matches);
    std::sort (matches.begin (), matches.end (), matchLess);

    for (const EdgeMatch& match : matches) {
      if (!occupancy.isFree (match.a2) || !occupancy.isFree (match.b2))
        continue;
      // urshape -> source instance -> candidate
      const Eigen::Matrix4d guess = match.transform * growth.transforms[edge.instance];
      const std::size_t count = mapSites (context, occupancy, growth, guess, mapping);
      bool accepted = count >= needed;
      Eigen::Matrix4d transform = guess;
      if (accepted) {
        transform = refit (context, growth.sites, mapping, transform);
        accepted = !duplicatesInstance (context, growth, transform);
      }
      if (accepted) {
        std::vector<int> source, target;
        for (std::size_t s = 0; s < growth.sites.size (); ++s)
          if (mapping[s] >= 0 && growth.maps[0][s] >= 0) {
            source.push_back (growth.maps[0][s]);
            target.push_back (mapping[s]);
          }
        accepted = source.size () < 2 || verify (context, transform, source, target);
      }
      if (accepted) {
        growth.maps.push_back (mapping);
        growth.transforms.push_back (transform);
      }
      else
        releaseAll (occupancy, mapping);
    }
  }
}

} // namespace

int
findCounterpart (const Context& context, const Occupancy& occupancy, bool require_free,
                 int feature, const Eigen::Matrix4d& transform)
{
  return findSiteCounterpart (context, occupancy, require_free, position (context, feature),
                              normal (context, feature), feature, transform);
}

bool
growInstanceSet (const Context& context, int seed_edge, Occupancy& occupancy, std::mt19937& rng,
                 MatchedSet& set)
{
  occupancy.newEpoch ();
  const auto [a, b] = context.graph->edges ()[static_cast<std::size_t> (seed_edge)];
  if (!occupancy.isFree (a) || !occupancy.isFree (b))
    return false;
  occupancy.claim (a);
  occupancy.claim (b);
  Growth growth;
  for (const int node : {a, b}) {
    Site site;
    site.position = position (context, node);
    site.normal = normal (context, node);
    site.representative = node;
    growth.sites.push_back (site);
  }
  growth.maps.push_back ({a, b});
  growth.transforms.push_back (Eigen::Matrix4d::Identity ());
  expandInstances (context, a, b, occupancy, growth);
  if (growth.maps.size () < static_cast<std::size_t> (context.growth.min_instances))
    return false;
  const Eigen::Vector3d centre = 0.5 * (position (context, a) + position (context, b));
  expandFeatures (context, centre, occupancy, growth);
  if (!prune (context, occupancy, growth))
    return false;
  searchInstances (context, occupancy, rng, growth);

  set = MatchedSet ();
  set.seed_a = a;
  set.seed_b = b;
  for (std::size_t j = 0; j < growth.maps.size (); ++j) {
    MatchedInstance instance;
    instance.transform = growth.transforms[j];
    instance.features = growth.maps[j];
    instance.num_matched = countMatched (growth.maps[j]);
    double sum = 0.0;
    for (std::size_t s = 0; s < growth.sites.size (); ++s)
      if (growth.maps[j][s] >= 0)
        sum += (apply (instance.transform, growth.sites[s].position) - position (context, growth.maps[j][s])).squaredNorm ();
    instance.rms = instance.num_matched ? std::sqrt (sum / static_cast<double> (instance.num_matched)) : 0.0;
    set.instances.push_back (std::move (instance));
  }
  return true;
}

} // namespace matching_detail
} // namespace pcl_symmetry
