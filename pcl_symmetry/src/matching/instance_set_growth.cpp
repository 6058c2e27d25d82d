// One instance set from a seed edge (thesis ch. 2.4.5, "Expansion"): instance expansion first,
// then feature expansion until nothing grows, then the search for further instances of the
// finished urshape (ch. 2.4.5 "Robustness to noise", second stage).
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

/** The set while it grows: urshape nodes, and per further instance its counterpart of each
  * urshape node (-1 = none) and its transform urshape -> instance. */
struct Growth
{
  std::vector<int> reference;
  std::vector<std::vector<int>> maps;
  std::vector<Eigen::Matrix4d> transforms;
};

bool
matchLess (const EdgeMatch& x, const EdgeMatch& y)
{
  return std::tie (x.distance, x.a2, x.b2) < std::tie (y.distance, y.a2, y.b2);
}

std::size_t
countMatched (const std::vector<int>& map)
{
  return static_cast<std::size_t> (std::count_if (map.begin (), map.end (), [] (int v) { return v >= 0; }));
}

/** Smallest number of matched urshape features an instance needs. */
std::size_t
neededFeatures (const Context& context, std::size_t reference_size)
{
  const double share = context.growth.feature_support * static_cast<double> (reference_size);
  return std::max<std::size_t> (static_cast<std::size_t> (context.growth.min_features),
                                static_cast<std::size_t> (std::ceil (share - 1e-9)));
}

/** Least-squares transform of the urshape onto one instance (positions and normals), keeping
  * the handedness of \a current. */
Eigen::Matrix4d
refit (const Context& context, const std::vector<int>& reference, const std::vector<int>& map,
       const Eigen::Matrix4d& current)
{
  const FeatureGraph& graph = *context.graph;
  const Eigen::Index count = static_cast<Eigen::Index> (countMatched (map));
  Eigen::Matrix3Xd src (3, count), dst (3, count), src_normals (3, count), dst_normals (3, count);
  double scale_sum = 0.0;
  Eigen::Index k = 0;
  for (std::size_t i = 0; i < reference.size (); ++i) {
    if (map[i] < 0)
      continue;
    const FeatureNode& from = graph.node (static_cast<std::size_t> (reference[i]));
    const FeatureNode& to = graph.node (static_cast<std::size_t> (map[i]));
    src.col (k) = from.position.cast<double> ();
    dst.col (k) = to.position.cast<double> ();
    src_normals.col (k) = from.normal.cast<double> ();
    dst_normals.col (k) = to.normal.cast<double> ();
    scale_sum += from.scale;
    ++k;
  }
  RigidFitOptions options;
  const double mean_scale = count > 0 ? scale_sum / static_cast<double> (count) : 0.0;
  options.normal_weight = std::max (0.25 * mean_scale * mean_scale, 1e-12);
  options.force_reflection = current.topLeftCorner<3, 3> ().determinant () < 0.0;
  const RigidFit fit = fitRigidTransform (src, dst, src_normals, dst_normals, options);
  return fit.valid ? fit.transform : current;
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

/** Whether \a transform maps the urshape where an instance of \a growth already is (the same
  * copy found twice, e.g. once per half): rotation within the normal tolerance and the
  * urshape's centre within the position tolerance of its median feature scale. */
bool
duplicatesInstance (const Context& context, const Growth& growth, const Eigen::Matrix4d& transform)
{
  const FeatureGraph& graph = *context.graph;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero ();
  std::vector<float> scales;
  for (const int node : growth.reference) {
    centre += graph.node (static_cast<std::size_t> (node)).position.cast<double> ();
    scales.push_back (graph.node (static_cast<std::size_t> (node)).scale);
  }
  centre /= static_cast<double> (std::max<std::size_t> (growth.reference.size (), 1));
  std::nth_element (scales.begin (), scales.begin () + static_cast<std::ptrdiff_t> (scales.size () / 2), scales.end ());
  const double reach = context.tolerances.epsilon * context.tolerances.position * scales[scales.size () / 2];
  const auto apply = [&] (const Eigen::Matrix4d& t) {
    return Eigen::Vector3d (t.topLeftCorner<3, 3> () * centre + t.topRightCorner<3, 1> ());
  };
  std::vector<Eigen::Matrix4d> all (growth.transforms);
  all.push_back (Eigen::Matrix4d::Identity ());
  for (const Eigen::Matrix4d& other : all) {
    const Eigen::Matrix3d delta = transform.topLeftCorner<3, 3> () * other.topLeftCorner<3, 3> ().transpose ();
    const double angle = std::acos (std::clamp ((delta.trace () - 1.0) / 2.0, -1.0, 1.0));
    if (delta.determinant () > 0.0 && angle <= context.tolerances.epsilon * context.tolerances.normal &&
        (apply (transform) - apply (other)).norm () <= reach)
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

/** Feature expansion: add the urshape's free graph neighbours that have counterparts in enough
  * instances, nearest to the seed first; refit; until nothing grows. */
void
expandFeatures (const Context& context, const Eigen::Vector3f& centre, Occupancy& occupancy,
                Growth& growth)
{
  const FeatureGraph& graph = *context.graph;
  const std::size_t instances = growth.maps.size ();
  const std::size_t needed = std::max<std::size_t> (
      1, static_cast<std::size_t> (std::ceil (context.growth.feature_support *
                                              static_cast<double> (instances) - 1e-9)));
  std::vector<int> chosen (instances);
  for (;;) {
    std::vector<std::pair<float, int>> frontier;
    for (const int node : growth.reference)
      for (const int neighbour : graph.neighbours (static_cast<std::size_t> (node)))
        if (occupancy.isFree (neighbour))
          frontier.emplace_back ((graph.node (static_cast<std::size_t> (neighbour)).position - centre).norm (),
                                 neighbour);
    std::sort (frontier.begin (), frontier.end ());
    frontier.erase (std::unique (frontier.begin (), frontier.end ()), frontier.end ());

    std::size_t added = 0;
    for (const auto& [distance, feature] : frontier) {
      (void) distance;
      if (!occupancy.isFree (feature))
        continue;
      occupancy.claim (feature); // so that no instance takes it as its counterpart
      std::size_t support = 0;
      for (std::size_t j = 0; j < instances; ++j) {
        chosen[j] = findCounterpart (context, occupancy, true, feature, growth.transforms[j]);
        if (chosen[j] >= 0) {
          occupancy.claim (chosen[j]);
          ++support;
        }
      }
      if (support >= needed) {
        growth.reference.push_back (feature);
        for (std::size_t j = 0; j < instances; ++j)
          growth.maps[j].push_back (chosen[j]);
        ++added;
      }
      else {
        occupancy.release (feature);
        for (std::size_t j = 0; j < instances; ++j)
          if (chosen[j] >= 0)
            occupancy.release (chosen[j]);
      }
    }
    if (added == 0)
      return;
    for (std::size_t j = 0; j < instances; ++j)
      growth.transforms[j] = refit (context, growth.reference, growth.maps[j], growth.transforms[j]);
  }
}

/** Drop instances that match too little of the urshape, then urshape features no instance
  * shares. \return false when the set is too small. */
bool
prune (const Context& context, Occupancy& occupancy, Growth& growth)
{
  const std::size_t needed = neededFeatures (context, growth.reference.size ());
  std::size_t kept = 0;
  for (std::size_t j = 0; j < growth.maps.size (); ++j) {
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
  for (std::size_t i = 0; i < growth.reference.size (); ++i) {
    bool shared = false;
    for (const auto& map : growth.maps)
      shared = shared || map[i] >= 0;
    if (!shared) {
      occupancy.release (growth.reference[i]);
      continue;
    }
    growth.reference[column] = growth.reference[i];
    for (auto& map : growth.maps)
      map[column] = map[i];
    ++column;
  }
  growth.reference.resize (column);
  for (auto& map : growth.maps)
    map.resize (column);
  for (std::size_t j = 0; j < growth.maps.size (); ++j)
    growth.transforms[j] = refit (context, growth.reference, growth.maps[j], growth.transforms[j]);

  return growth.reference.size () >= static_cast<std::size_t> (context.growth.min_features) &&
         growth.maps.size () + 1 >= static_cast<std::size_t> (context.growth.min_instances);
}

/** Search further instances of the finished urshape from random urshape edges among the free
  * nodes; accept a candidate when the whole urshape maps onto it. */
void
searchInstances (const Context& context, Occupancy& occupancy, std::mt19937& rng, Growth& growth)
{
  const FeatureGraph& graph = *context.graph;
  std::map<int, std::size_t> column_of;
  for (std::size_t i = 0; i < growth.reference.size (); ++i)
    column_of[growth.reference[i]] = i;
  std::vector<std::pair<std::size_t, std::size_t>> urshape_edges;
  for (std::size_t i = 0; i < growth.reference.size (); ++i)
    for (const int neighbour : graph.neighbours (static_cast<std::size_t> (growth.reference[i]))) {
      const auto found = column_of.find (neighbour);
      if (found != column_of.end () && found->second > i)
        urshape_edges.emplace_back (i, found->second);
    }
  if (urshape_edges.empty ())
    return;

  const std::size_t needed = neededFeatures (context, growth.reference.size ());
  std::vector<EdgeMatch> matches;
  std::vector<int> mapping (growth.reference.size ());
  for (int attempt = 0; attempt < context.growth.instance_search_edges; ++attempt) {
    std::uniform_int_distribution<std::size_t> pick (0, urshape_edges.size () - 1);
    const auto [iu, iv] = urshape_edges[pick (rng)];
    const int u = growth.reference[iu];
    const int v = growth.reference[iv];
    matches.clear ();
    findEdgeMatches (context, u, v, &occupancy, matches);
    std::sort (matches.begin (), matches.end (), matchLess);

    for (const EdgeMatch& match : matches) {
      if (!occupancy.isFree (match.a2) || !occupancy.isFree (match.b2))
        continue;
      std::size_t count = 0;
      for (std::size_t i = 0; i < growth.reference.size (); ++i) {
        mapping[i] = findCounterpart (context, occupancy, true, growth.reference[i], match.transform);
        if (mapping[i] >= 0) {
          occupancy.claim (mapping[i]);
          ++count;
        }
      }
      bool accepted = count >= needed;
      Eigen::Matrix4d transform = match.transform;
      if (accepted) {
        transform = refit (context, growth.reference, mapping, transform);
        accepted = !duplicatesInstance (context, growth, transform);
      }
      if (accepted) {
        std::vector<int> source, target;
        for (std::size_t i = 0; i < growth.reference.size (); ++i)
          if (mapping[i] >= 0) {
            source.push_back (growth.reference[i]);
            target.push_back (mapping[i]);
          }
        accepted = verify (context, transform, source, target);
      }
      if (accepted) {
        growth.maps.push_back (mapping);
        growth.transforms.push_back (transform);
      }
      else
        for (const int node : mapping)
          if (node >= 0)
            occupancy.release (node);
    }
  }
}

} // namespace

int
findCounterpart (const Context& context, const Occupancy& occupancy, bool require_free,
                 int feature, const Eigen::Matrix4d& transform)
{
  const FeatureGraph& graph = *context.graph;
  const Tolerances& tol = context.tolerances;
  const FeatureNode& from = graph.node (static_cast<std::size_t> (feature));
  const Eigen::Vector3d position =
      transform.topLeftCorner<3, 3> () * from.position.cast<double> () + transform.topRightCorner<3, 1> ();
  const Eigen::Vector3d normal = transform.topLeftCorner<3, 3> () * from.normal.cast<double> ();
  const double reach = tol.position * from.scale;
  thread_local std::vector<PointKdTree::Match> found;
  context.positions->radiusSearch (position.cast<float> (), static_cast<float> (tol.epsilon * reach), found);
  int best = -1;
  double best_term = std::numeric_limits<double>::infinity ();
  for (const PointKdTree::Match& match : found) {
    const int candidate = static_cast<int> (match.first);
    if (candidate == feature || (require_free && !occupancy.isFree (candidate)))
      continue;
    const double node_term = nodeTerm (context, feature, candidate);
    if (node_term > tol.epsilon)
      continue;
    const double normal_term =
        angleBetween (normal, graph.node (static_cast<std::size_t> (candidate)).normal.cast<double> ()) / tol.normal;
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
  growth.reference = {a, b};
  expandInstances (context, a, b, occupancy, growth);
  if (growth.maps.size () + 1 < static_cast<std::size_t> (context.growth.min_instances))
    return false;
  const Eigen::Vector3f centre = 0.5f * (context.graph->node (static_cast<std::size_t> (a)).position +
                                         context.graph->node (static_cast<std::size_t> (b)).position);
  expandFeatures (context, centre, occupancy, growth);
  if (!prune (context, occupancy, growth))
    return false;
  searchInstances (context, occupancy, rng, growth);

  set = MatchedSet ();
  set.seed_a = a;
  set.seed_b = b;
  MatchedInstance first;
  first.features = growth.reference;
  first.num_matched = growth.reference.size ();
  set.instances.push_back (std::move (first));
  for (std::size_t j = 0; j < growth.maps.size (); ++j) {
    MatchedInstance instance;
    instance.transform = growth.transforms[j];
    instance.features = growth.maps[j];
    instance.num_matched = countMatched (growth.maps[j]);
    double sum = 0.0;
    for (std::size_t i = 0; i < growth.reference.size (); ++i) {
      if (growth.maps[j][i] < 0)
        continue;
      const Eigen::Vector3d p = context.graph->node (static_cast<std::size_t> (growth.reference[i])).position.cast<double> ();
      const Eigen::Vector3d q = context.graph->node (static_cast<std::size_t> (growth.maps[j][i])).position.cast<double> ();
      sum += (instance.transform.topLeftCorner<3, 3> () * p + instance.transform.topRightCorner<3, 1> () - q).squaredNorm ();
    }
    instance.rms = instance.num_matched ? std::sqrt (sum / static_cast<double> (instance.num_matched)) : 0.0;
    set.instances.push_back (std::move (instance));
  }
  return true;
}

} // namespace matching_detail
} // namespace pcl_symmetry
