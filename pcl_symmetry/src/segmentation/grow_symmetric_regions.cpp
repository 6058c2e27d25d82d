/** \file grow_symmetric_regions.cpp  The growing core: derive the tolerances from the data, set
  * up the instances and their seeds, grow (point-wise or on the grid), refine the transforms
  * with ICP and grow again, then gather regions and residuals. */

#include "growing_stages.h"

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/features/point_spacing.h>
#include <pcl_symmetry/segmentation/symmetric_region_growing.h>

#include <pcl/console/print.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace pcl_symmetry {

namespace {

using growing_detail::Context;
using growing_detail::GrowInstance;
using growing_detail::GrowSet;
using growing_detail::kUnlabelled;

constexpr double kPi = 3.14159265358979323846;

void
deriveTolerances (Context& context)
{
  const RegionGrowingParameters& p = context.parameters;
  GrowingStatistics& s = context.statistics;
  s.spacing = context.spacing > 0.0 ? context.spacing : medianPointSpacing (context.tree ());
  s.noise = growing_detail::estimateNoise (context.tree (), p.neighbours);
  s.distance_tolerance = p.distance_tolerance > 0.0 ? p.distance_tolerance
                                                    : std::max (2.0 * s.spacing, 4.0 * s.noise);
  s.mls_sigma = p.mls_sigma > 0.0 ? p.mls_sigma : 2.0 * s.spacing + 2.0 * s.noise;
  s.cell_size = p.cell_size > 0.0 ? p.cell_size : 3.0 * s.spacing;
  // Grid cells are keyed by 21-bit coordinates: keep the extent within 2^19 cells.
  const auto& points = *context.points;
  if (!points.empty ()) {
    Eigen::Vector3f lo = points.front (), hi = points.front ();
    for (const auto& q : points) {
      lo = lo.cwiseMin (q);
      hi = hi.cwiseMax (q);
    }
    const double extent = std::max ((hi - lo).maxCoeff (), hi.cwiseAbs ().maxCoeff () + lo.cwiseAbs ().maxCoeff ());
    s.cell_size = std::max (s.cell_size, extent / static_cast<double> (1 << 19));
  }
  auto& t = context.tolerances;
  t.distance = static_cast<float> (s.distance_tolerance);
  t.normal_cos = static_cast<float> (std::cos (p.normal_tolerance_deg * kPi / 180.0));
  t.point_normal_cos = static_cast<float> (std::cos (p.point_normal_tolerance_deg * kPi / 180.0));
  t.mls_sigma = static_cast<float> (std::max (s.mls_sigma, 1e-9));
  t.cell_size = static_cast<float> (std::max (s.cell_size, 1e-9));
  t.comparison_radius = 2.0f * std::sqrt (3.0f) * t.cell_size;
}

/** Seeds of an instance: its features' points, as indices into context.points. */
std::vector<int>
seedPoints (const Instance& instance, const std::vector<int>& feature_points,
            const std::vector<int>& cloud_to_internal)
{
  std::vector<int> seeds;
  for (const int f : instance.feature_indices) {
    if (f < 0)
      continue;
    int cloud_index = f;
    if (!feature_points.empty ()) {
      if (static_cast<std::size_t> (f) >= feature_points.size ())
        throw ParameterError ("seeds: instance " + std::to_string (instance.id) + " names feature " +
                              std::to_string (f) + " but only " + std::to_string (feature_points.size ()) +
                              " feature points were given");
      cloud_index = feature_points[static_cast<std::size_t> (f)];
    }
    if (cloud_index < 0 || static_cast<std::size_t> (cloud_index) >= cloud_to_internal.size ())
      throw ParameterError ("seeds: instance " + std::to_string (instance.id) + " has a seed point " +
                            std::to_string (cloud_index) + " outside the cloud (" +
                            std::to_string (cloud_to_internal.size ()) + " points)");
    const int internal = cloud_to_internal[static_cast<std::size_t> (cloud_index)];
    if (internal >= 0)
      seeds.push_back (internal);
  }
  std::sort (seeds.begin (), seeds.end ());
  seeds.erase (std::unique (seeds.begin (), seeds.end ()), seeds.end ());
  return seeds;
}

/** The largest scale of \a instance's features (0 when \a feature_scales is empty). */
float
seedRadius (const Instance& instance, const std::vector<float>& feature_scales)
{
  float radius = 0.0f;
  for (const int f : instance.feature_indices)
    if (f >= 0 && static_cast<std::size_t> (f) < feature_scales.size () &&
        std::isfinite (feature_scales[static_cast<std::size_t> (f)]))
      radius = std::max (radius, feature_scales[static_cast<std::size_t> (f)]);
  return radius;
}

bool
grow (Context& context, const GrowingProgress& progress, double from, double to)
{
  std::fill (context.labels.begin (), context.labels.end (), kUnlabelled);
  const GrowingProgress scaled = progress ? GrowingProgress ([&] (double f) { return progress (from + (to - from) * f); })
                                          : GrowingProgress ();
  ++context.statistics.passes;
  return context.statistics.method == GrowingMethod::grid ? growing_detail::growOnGrid (context, scaled)
                                                          : growing_detail::growPointWise (context, scaled);
}

/** The seed-support check: drop (from their sets' growing) the instances of which fewer than
  * min_seed_support of the seed points joined the region; sets left with one instance stop
  * growing. \return whether anything was dropped. */
bool
dropUnsupported (Context& context)
{
  const double share = context.parameters.min_seed_support;
  if (share <= 0.0)
    return false;
  bool dropped = false;
  for (GrowSet& set : context.sets) {
    std::vector<int> kept;
    for (const int member : set.members) {
      const GrowInstance& instance = context.instances[static_cast<std::size_t> (member)];
      std::size_t joined = 0;
      for (const int s : instance.seeds)
        joined += context.labels[static_cast<std::size_t> (s)] == member ? 1 : 0;
      if (!instance.seeds.empty () &&
          static_cast<double> (joined) >= share * static_cast<double> (instance.seeds.size ()) - 1e-9)
        kept.push_back (member);
      else {
        ++context.statistics.unsupported_instances;
        dropped = true;
      }
    }
    if (kept.size () < 2)
      kept.clear ();
    for (const int member : set.members)
      context.instances[static_cast<std::size_t> (member)].active =
          std::find (kept.begin (), kept.end (), member) != kept.end ();
    set.members = kept;
  }
  return dropped;
}

/** The sets the weak-instance check split off (context sets past \a set_origin): each becomes
  * a new set of \a symmetry, named after its origin, and its instances move there; \a origin
  * and \a set_origin follow. */
void
moveToSplitSets (const Context& context, std::vector<std::pair<std::size_t, std::size_t>>& origin,
                 std::vector<std::size_t>& set_origin, SymmetrySet& symmetry)
{
  if (set_origin.size () >= context.sets.size ())
    return;
  int next_set_id = 0;
  for (const InstanceSet& set : symmetry.instance_sets)
    next_set_id = std::max (next_set_id, set.id);
  std::vector<std::vector<char>> moved (symmetry.instance_sets.size ());
  for (std::size_t s = 0; s < moved.size (); ++s)
    moved[s].assign (symmetry.instance_sets[s].instances.size (), 0);
  for (std::size_t cs = set_origin.size (); cs < context.sets.size (); ++cs) {
    const std::size_t from = origin[static_cast<std::size_t> (context.sets[cs].members.front ())].first;
    InstanceSet split;
    split.id = ++next_set_id;
    split.name = symmetry.instance_sets[from].name;
    for (const int k : context.sets[cs].members) {
      const auto [s, i] = origin[static_cast<std::size_t> (k)];
      split.instances.push_back (symmetry.instance_sets[s].instances[i]);
      moved[s][i] = 1;
      origin[static_cast<std::size_t> (k)] = {symmetry.instance_sets.size (), split.instances.size () - 1};
    }
    symmetry.instance_sets.push_back (std::move (split));
    set_origin.push_back (symmetry.instance_sets.size () - 1);
  }
  // Close the gaps the moved instances left, and renumber the origins that pointed past them.
  std::vector<std::vector<std::size_t>> renumbered (moved.size ());
  for (std::size_t s = 0; s < moved.size (); ++s) {
    std::vector<Instance> rest;
    for (std::size_t i = 0; i < moved[s].size (); ++i) {
      renumbered[s].push_back (rest.size ());
      if (!moved[s][i])
        rest.push_back (std::move (symmetry.instance_sets[s].instances[i]));
    }
    symmetry.instance_sets[s].instances = std::move (rest);
  }
  for (auto& [s, i] : origin)
    if (s < moved.size ())
      i = renumbered[s][i];
}

} // namespace

GrowingOutput
growSymmetricRegions (const GrowingInput& input, const SymmetrySet& seeds,
                      const std::vector<int>& feature_points,
                      const RegionGrowingParameters& parameters, const GrowingProgress& progress)
{
  checkParameters (parameters);
  if (input.cloud_indices.size () != input.points.size ())
    throw ParameterError ("GrowingInput: cloud_indices and points differ in size");
  if (!input.feature_scales.empty () && input.feature_scales.size () != feature_points.size ())
    throw ParameterError ("GrowingInput: " + std::to_string (input.feature_scales.size ()) +
                          " feature_scales for " + std::to_string (feature_points.size ()) +
                          " feature points");
  GrowingOutput output;
  output.symmetry = seeds;
  output.point_residuals.assign (input.cloud_size, std::numeric_limits<float>::quiet_NaN ());

  Context context;
  context.points = &input.points;
  context.parameters = parameters;
  if (input.tree && input.tree->size () == input.points.size ()) {
    context.search = input.tree;
    context.spacing = input.spacing;
  }
  else
    context.search = std::make_shared<const PointKdTree> (input.points);
  deriveTolerances (context);
  context.statistics.method = parameters.method;
  if (parameters.method == GrowingMethod::automatic)
    context.statistics.method = input.points.size () <= parameters.grid_threshold ? GrowingMethod::point_wise
                                                                                 : GrowingMethod::grid;

#ifdef _OPENMP
  context.threads = input.threads > 0 ? input.threads : omp_get_max_threads ();
#endif
  context.allow_reflections = input.allow_reflections;
  if (input.normals.size () == input.points.size ())
    context.normals = input.normals;
  growing_detail::repairNormals (context.tree (), parameters.neighbours, context.threads, context.normals);

  std::vector<int> cloud_to_internal (input.cloud_size, -1);
  for (std::size_t i = 0; i < input.cloud_indices.size (); ++i) {
    const int c = input.cloud_indices[i];
    if (c < 0 || static_cast<std::size_t> (c) >= input.cloud_size)
      throw ParameterError ("GrowingInput: cloud index " + std::to_string (c) + " outside the cloud");
    cloud_to_internal[static_cast<std::size_t> (c)] = static_cast<int> (i);
  }

  for (std::size_t f = 0; f < feature_points.size (); ++f) {
    const int c = feature_points[f];
    context.feature_points.push_back (c >= 0 && static_cast<std::size_t> (c) < cloud_to_internal.size ()
                                          ? cloud_to_internal[static_cast<std::size_t> (c)]
                                          : -1);
    const float scale = f < input.feature_scales.size () ? input.feature_scales[f] : 0.0f;
    context.feature_scales.push_back (std::isfinite (scale) && scale > 0.0f ? scale : 0.0f);
  }

  // Instances and their seeds; sets with fewer than two instances cannot be compared.
  std::vector<std::pair<std::size_t, std::size_t>> origin;  // (set, instance) in seeds
  std::vector<std::size_t> set_origin;                      // context set -> set in seeds
  for (std::size_t s = 0; s < seeds.instance_sets.size (); ++s) {
    const InstanceSet& set = seeds.instance_sets[s];
    if (set.instances.size () < 2)
      continue;
    GrowSet grow_set;
    for (std::size_t i = 0; i < set.instances.size (); ++i) {
      GrowInstance instance;
      instance.set = static_cast<int> (context.sets.size ());
      instance.given = set.instances[i].transform;
      instance.from_urshape = Eigen::Affine3f (set.instances[i].transform.cast<float> ());
      growing_detail::updateInverse (instance);
      instance.seeds = seedPoints (set.instances[i], feature_points, cloud_to_internal);
      instance.seed_radius = seedRadius (set.instances[i], input.feature_scales);
      grow_set.members.push_back (static_cast<int> (context.instances.size ()));
      context.instances.push_back (std::move (instance));
      origin.emplace_back (s, i);
    }
    context.sets.push_back (std::move (grow_set));
    set_origin.push_back (s);
  }
  context.labels.assign (input.points.size (), kUnlabelled);

  if (context.instances.empty ())
    PCL_DEBUG ("[pcl_symmetry::growSymmetricRegions] no instance set with two instances to grow\n");
  if (!context.instances.empty () && input.points.size () >= 3) {
    if (parameters.align_seeds)
      growing_detail::alignSeeds (context);
    context.statistics.unverified_instances = growing_detail::checkWeakInstances (context);
    moveToSplitSets (context, origin, set_origin, output.symmetry);
    const bool ok = grow (context, progress, 0.0, 0.45);
    const bool dropped = ok && dropUnsupported (context);
    if (ok && parameters.refine_transforms)
      growing_detail::refineTransforms (context, growing_detail::RefinementReach::regions);
    if (ok && parameters.remove_nested_sets)
      context.statistics.nested_sets = growing_detail::removeNestedSets (context, growing_detail::regionsOf (context));
    if (ok && parameters.complete_sets)
      context.statistics.completed_instances = growing_detail::completeSets (context, growing_detail::regionsOf (context));
    bool grown = ok;
    if (ok && (dropped || parameters.refine_transforms || context.statistics.completed_instances > 0 ||
               context.statistics.replaced_transforms > 0 || context.statistics.nested_sets > 0 ||
               context.statistics.contradicted_instances > 0))
      grown = grow (context, progress, 0.5, 0.9);  // a cancelled growing keeps what it has
    // The final regions hold what the first pass could not (completed instances, pieces the
    // refined transforms let grow): refine once more on them; the regions stay as grown.
    if (grown && parameters.refine_transforms)
      growing_detail::refineTransforms (context, growing_detail::RefinementReach::surroundings);
  }
  const std::vector<float> residuals = growing_detail::pointResiduals (context);

  // Instances the set completion added join their sets in the result, with new ids.
  int next_id = 0;
  for (const auto& set : seeds.instance_sets)
    for (const auto& instance : set.instances)
      next_id = std::max (next_id, instance.id);
  for (std::size_t k = origin.size (); k < context.instances.size (); ++k) {
    const std::size_t s = set_origin[static_cast<std::size_t> (context.instances[k].set)];
    Instance instance;
    instance.id = ++next_id;
    output.symmetry.instance_sets[s].instances.push_back (instance);
    origin.emplace_back (s, output.symmetry.instance_sets[s].instances.size () - 1);
  }

  // Gather: per instance its cloud indices (ascending) and residuals.
  const std::vector<std::vector<int>> regions = growing_detail::regionsOf (context);
  SymmetrySet& result = output.symmetry;
  for (auto& set : result.instance_sets)
    for (auto& instance : set.instances) {
      instance.point_indices.clear ();
      instance.residuals.clear ();
      instance.num_points = 0;
    }
  for (std::size_t k = 0; k < context.instances.size (); ++k) {
    Instance& instance = result.instance_sets[origin[k].first].instances[origin[k].second];
    if (context.instances[k].refined) {
      instance.transform = context.instances[k].from_urshape.matrix ().cast<double> ();
      instance.transform.row (3) << 0.0, 0.0, 0.0, 1.0;
    }
    for (const int p : regions[k]) {
      const int cloud_index = input.cloud_indices[static_cast<std::size_t> (p)];
      instance.point_indices.push_back (cloud_index);
      instance.residuals.push_back (residuals[static_cast<std::size_t> (p)]);
    }
    std::vector<std::size_t> order (instance.point_indices.size ());
    for (std::size_t i = 0; i < order.size (); ++i)
      order[i] = i;
    std::sort (order.begin (), order.end (), [&] (std::size_t a, std::size_t b) {
      return instance.point_indices[a] < instance.point_indices[b];
    });
    std::vector<int> sorted_points;
    std::vector<float> sorted_residuals;
    for (const std::size_t i : order) {
      sorted_points.push_back (instance.point_indices[i]);
      sorted_residuals.push_back (instance.residuals[i]);
    }
    instance.point_indices = std::move (sorted_points);
    instance.residuals = std::move (sorted_residuals);
    instance.num_points = instance.point_indices.size ();
  }

  // Drop instances that grew too little, then sets left with fewer than two instances.
  std::vector<InstanceSet> kept;
  for (auto& set : result.instance_sets) {
    if (set.instances.size () < 2)
      continue;
    std::vector<Instance> instances;
    for (auto& instance : set.instances)
      if (instance.point_indices.size () >= parameters.min_instance_points)
        instances.push_back (std::move (instance));
    if (instances.size () < 2)
      continue;
    set.instances = std::move (instances);
    kept.push_back (std::move (set));
  }
  result.instance_sets = std::move (kept);
  std::size_t covered = 0;
  for (const auto& set : result.instance_sets)
    for (const auto& instance : set.instances) {
      covered += instance.point_indices.size ();
      for (std::size_t k = 0; k < instance.point_indices.size (); ++k)
        output.point_residuals[static_cast<std::size_t> (instance.point_indices[k])] = instance.residuals[k];
    }
  context.statistics.points_covered = covered;
  output.statistics = context.statistics;
  return output;
}

} // namespace pcl_symmetry
