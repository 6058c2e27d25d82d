#include "pixel_grid_motion.h"

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/graph/feature_graph.h>
#include <pcl_symmetry/image/image_symmetry_detector.h>
#include <pcl_symmetry/image/pixel_region_growing.h>
#include <pcl_symmetry/matching/feature_graph_matcher.h>

#include <pcl/console/print.h>

#include <Eigen/LU>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

namespace pcl_symmetry {

namespace {

using detail::pixelsNearSeeds;
using detail::refineOnPixelGrid;
using detail::snapToPixelGrid;

double
msSince (std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double, std::milli> (std::chrono::steady_clock::now () - start)
      .count ();
}

/** The 2D motion (3 x 3, homogeneous (u, v)) in \a transform, which must leave z alone;
  * false when it does not (a fit that flipped the image plane). */
bool
planarPart (const Eigen::Matrix4d& transform, Eigen::Matrix3d& motion)
{
  if (std::abs (transform (2, 2) - 1.0) > 1e-3 || std::abs (transform (2, 3)) > 1e-2)
    return false;
  motion.setIdentity ();
  motion.topLeftCorner<2, 2> () = transform.topLeftCorner<2, 2> ();
  motion.block<2, 1> (0, 2) = transform.block<2, 1> (0, 3);
  return true;
}

Eigen::Matrix4d
embed (const Eigen::Matrix3d& motion)
{
  Eigen::Matrix4d transform = Eigen::Matrix4d::Identity ();
  transform.topLeftCorner<2, 2> () = motion.topLeftCorner<2, 2> ();
  transform.block<2, 1> (0, 3) = motion.block<2, 1> (0, 2);
  return transform;
}

/** The centroids of the \a corners that the instances \a from and \a to both have (their
  * feature_indices, -1 where missing), in \a centre and \a target; unchanged when they have
  * none in common. */
void
matchedCentroids (const std::vector<HarrisCorner>& corners, const std::vector<int>& from,
                  const std::vector<int>& to, Eigen::Vector2d& centre, Eigen::Vector2d& target)
{
  Eigen::Vector2d a = Eigen::Vector2d::Zero (), b = a;
  int pairs = 0;
  for (std::size_t f = 0; f < std::min (from.size (), to.size ()); ++f)
    if (from[f] >= 0 && to[f] >= 0) {
      const HarrisCorner& p = corners[static_cast<std::size_t> (from[f])];
      const HarrisCorner& q = corners[static_cast<std::size_t> (to[f])];
      a += Eigen::Vector2d (p.u, p.v);
      b += Eigen::Vector2d (q.u, q.v);
      ++pairs;
    }
  if (pairs == 0)
    return;
  centre = a / pairs;
  target = b / pairs;
}

/** Once grown, the reference instance holds its symbol without the clutter around its corners
  * (wires that pass by) that may have decided close calls between nearly symmetric motions:
  * each of \a motions (reference -> instance, the first the identity) is refined again on the
  * reference's pixels and 2 pixels around them (which also holds what the wrong motions kept
  * from growing: the '+' of an op-amp, whose '-' a mirror puts there); the ICP step of ch. 2.5.
  * When a motion changed, the set is grown again from \a seeds into \a pixels. */
void
refineOnGrownReference (PixelRegionGrowing& growing, int width, int height,
                        const std::vector<std::array<int, 2>>& seeds, bool mirrors,
                        std::vector<Eigen::Matrix3d>& motions,
                        std::vector<std::vector<int>>& pixels)
{
  if (pixels.empty () || pixels.front ().empty ())
    return;
  std::vector<std::array<int, 2>> grown;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero ();
  for (const int q : pixels.front ()) {
    grown.push_back ({q % width, q / width});
    centre += Eigen::Vector2d (q % width, q / width);
  }
  centre /= static_cast<double> (grown.size ());
  const std::vector<int> around = pixelsNearSeeds (grown, 2, width, height);
  bool changed = false;
  for (std::size_t g = 1; g < motions.size (); ++g) {
    long agreement = 0;
    const Eigen::Matrix3d motion =
        refineOnPixelGrid (growing, around, motions[g], centre,
                           (motions[g] * centre.homogeneous ()).head<2> (), 2, mirrors, agreement);
    changed = changed || (motion - motions[g]).cwiseAbs ().maxCoeff () > 0.5;
    motions[g] = motion;
  }
  if (!changed)
    return;
  for (const auto& list : pixels)
    growing.release (list);
  pixels = growing.grow (motions, seeds);
}

/** Instances of one set that touch each other are parts of one object when the set's motif
  * recurs inside the object (the two bars of a diode: the triangle's base and the cathode).
  * The components of touching instances become the instances when the largest has two or
  * more parts: a component joins when the motion of one of its members grows the whole largest
  * component (80 % of it) onto it; then all are grown again from the whole largest component,
  * which now also takes what lies between the parts, if that covers at least the parts of the
  * components that joined (else the parts are grown again as they were, from
  * \a seeds_of_parts). \a motions (first instance -> instance; then the largest component's
  * first member -> instance), \a pixels and \a members (per instance, the matcher's instance
  * it stands for) are replaced then; \return whether that happened. */
bool
mergeTouchingInstances (PixelRegionGrowing& growing, int width, int height,
                        const std::vector<std::array<int, 2>>& seeds_of_parts,
                        std::vector<Eigen::Matrix3d>& motions, std::vector<std::vector<int>>& pixels,
                        std::vector<std::size_t>& members)
{
  const std::size_t n = pixels.size ();
  std::vector<int> owner (static_cast<std::size_t> (width) * height, -1);
  for (std::size_t i = 0; i < n; ++i)
    for (const int p : pixels[i])
      owner[static_cast<std::size_t> (p)] = static_cast<int> (i);
  std::vector<std::size_t> parent (n);
  for (std::size_t i = 0; i < n; ++i)
    parent[i] = i;
  const auto root = [&parent] (std::size_t i) {
    while (parent[i] != i)
      i = parent[i] = parent[parent[i]];
    return i;
  };
  // Touching: within 3 pixels (Chebyshev) of each other, so that two parts whose margins
  // stop just short of each other still touch.
  const int reach = 3;
  for (std::size_t i = 0; i < n; ++i)
    for (const int p : pixels[i]) {
      const int u = p % width, v = p / width;
      for (int nv = std::max (0, v - reach); nv <= std::min (height - 1, v + reach); ++nv)
        for (int nu = std::max (0, u - reach); nu <= std::min (width - 1, u + reach); ++nu) {
          const int other = owner[static_cast<std::size_t> (nv) * width + nu];
          if (other >= 0 && static_cast<std::size_t> (other) != i)
            parent[root (i)] = root (static_cast<std::size_t> (other));
        }
    }
  // The components, in the order of their first instance.
  std::vector<std::vector<std::size_t>> components;
  std::vector<int> component_of_root (n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    if (pixels[i].empty ())
      continue;
    int& c = component_of_root[root (i)];
    if (c < 0) {
      c = static_cast<int> (components.size ());
      components.emplace_back ();
    }
    components[static_cast<std::size_t> (c)].push_back (i);
  }
  // The reference: the first of the largest components, seen from its first member.
  std::size_t first = 0;
  for (std::size_t c = 1; c < components.size (); ++c)
    if (components[c].size () > components[first].size ())
      first = c;
  if (components.size () < 2 || components[first].size () < 2)
    return false;
  const std::size_t reference = components[first].front ();
  const Eigen::Matrix3d to_reference = motions[reference].inverse ();

  // Free the set's pixels; a component joins the merged set when one of its members' motions
  // grows the whole reference component onto it, in a trial growth of the pair.
  std::vector<std::array<int, 2>> seeds;
  for (const std::size_t i : components[first])
    for (const int p : pixels[i])
      seeds.push_back ({p % width, p / width});
  for (const auto& list : pixels)
    growing.release (list);
  std::vector<Eigen::Matrix3d> merged_motions{Eigen::Matrix3d::Identity ()};
  std::vector<std::size_t> merged_members{members[reference]};
  std::size_t covered = seeds.size ();
  for (std::size_t c = 0; c < components.size (); ++c) {
    if (c == first)
      continue;
    std::size_t best_size = 0;
    Eigen::Matrix3d best_motion = Eigen::Matrix3d::Identity ();
    std::size_t best = 0;
    for (const std::size_t x : components[c]) {
      const Eigen::Matrix3d motion = motions[x] * to_reference;
      const std::size_t size = growing.trial ({Eigen::Matrix3d::Identity (), motion}, seeds)[1];
      if (size > best_size) {
        best_size = size;
        best_motion = motion;
        best = x;
      }
    }
    if (best_size < 0.8 * static_cast<double> (seeds.size ()))
      continue;
    for (const std::size_t i : components[c])
      covered += pixels[i].size ();
    merged_motions.push_back (best_motion);
    merged_members.push_back (members[best]);
  }

  // Keep the merged instances when they hold at least what their parts held.
  std::size_t after = 0;
  for (const std::size_t size : growing.trial (merged_motions, seeds))
    after += size;
  if (merged_motions.size () < 2 || after < covered) {
    pixels = growing.grow (motions, seeds_of_parts);
    return false;
  }
  pixels = growing.grow (merged_motions, seeds);
  motions = merged_motions;
  members = merged_members;
  return true;
}

void
checkParameters (const ImageSymmetryParameters& p)
{
  const auto fail = [] (const std::string& what) {
    throw ParameterError ("ImageSymmetryDetector: " + what);
  };
  // The feature stages check their own parameters; a probe call reports them here.
  RgbImage probe (3, 3, pcl::RGB ());
  detectHarrisCorners (probe, p.corners);
  colourRingHistogram (probe, 1.0, 1.0, p.descriptor);
  if (p.graph_neighbours < 1 || p.graph_neighbours > 1000)
    fail ("graph_neighbours " + std::to_string (p.graph_neighbours) + " is not in [1, 1000]");
  if (!(p.position_tolerance > 0.0 && p.position_tolerance <= 100.0))
    fail ("position_tolerance " + std::to_string (p.position_tolerance) +
          " is not in (0, 100] pixels");
  if (!(p.descriptor_tolerance > 0.0 && std::isfinite (p.descriptor_tolerance)))
    fail ("descriptor_tolerance " + std::to_string (p.descriptor_tolerance) + " is not > 0");
  if (p.iterations < 1 || p.iterations > 10000)
    fail ("iterations " + std::to_string (p.iterations) + " is not in [1, 10000]");
  if (p.passes < 1 || p.passes > 100)
    fail ("passes " + std::to_string (p.passes) + " is not in [1, 100]");
  if (p.min_features < 2)
    fail ("min_features " + std::to_string (p.min_features) + " is not >= 2");
  if (p.colour_tolerance < 0 || p.colour_tolerance > 255)
    fail ("colour_tolerance " + std::to_string (p.colour_tolerance) + " is not in [0, 255]");
  if (!(p.agreement_share > 0.0 && p.agreement_share <= 1.0))
    fail ("agreement_share " + std::to_string (p.agreement_share) + " is not in (0, 1]");
  if (p.background_margin > 1000)
    fail ("background_margin " + std::to_string (p.background_margin) + " is above 1000");
  if (p.threads > 1024)
    fail ("threads " + std::to_string (p.threads) + " is above 1024");
}

} // namespace

void
ImageSymmetryDetector::setParameters (const ImageSymmetryParameters& parameters)
{
  checkParameters (parameters);
  parameters_ = parameters;
}

ImageSymmetryResult
ImageSymmetryDetector::detect (const RgbImage& image) const
{
  ImageSymmetryResult result;
  const auto fail = [&result] (const std::string& why) {
    result.success = false;
    result.error = why;
    return result;
  };
  const ImageSymmetryParameters& p = parameters_;
  const std::size_t width = image.width, height = image.height;
  if (image.empty () || height < 1 || width * height != image.size ())
    return fail ("the image is empty or not organised (width x height != pixels)");
  const auto cancelled = [this] { return cancelled_ && cancelled_ (); };

  SymmetrySet& symmetry = result.symmetry;
  symmetry.num_input_points = image.size ();
  symmetry.producer = "pcl_symmetry_image";
  symmetry.parameters["harris_sigma"] = p.corners.sigma;
  symmetry.parameters["harris_k"] = p.corners.k;
  symmetry.parameters["harris_relative_threshold"] = p.corners.relative_threshold;
  symmetry.parameters["harris_suppression_radius"] = std::int64_t (p.corners.suppression_radius);
  symmetry.parameters["descriptor_radius"] = p.descriptor.radius;
  symmetry.parameters["descriptor_rings"] = std::int64_t (p.descriptor.rings);
  symmetry.parameters["descriptor_bins_per_channel"] = std::int64_t (p.descriptor.bins_per_channel);
  symmetry.parameters["graph_neighbours"] = std::int64_t (p.graph_neighbours);
  symmetry.parameters["position_tolerance"] = p.position_tolerance;
  symmetry.parameters["descriptor_tolerance"] = p.descriptor_tolerance;
  symmetry.parameters["allow_reflections"] = p.allow_reflections;
  symmetry.parameters["iterations"] = std::int64_t (p.iterations);
  symmetry.parameters["min_features"] = std::int64_t (p.min_features);
  symmetry.parameters["passes"] = std::int64_t (p.passes);
  symmetry.parameters["snap_to_pixel_grid"] = p.snap_to_pixel_grid;
  symmetry.parameters["colour_tolerance"] = std::int64_t (p.colour_tolerance);
  symmetry.parameters["agreement_share"] = p.agreement_share;
  symmetry.parameters["background_margin"] = std::int64_t (p.background_margin);
  symmetry.parameters["min_instance_pixels"] = std::int64_t (p.min_instance_pixels);
  symmetry.parameters["seed"] = std::int64_t (p.seed);
  result.pixel_labels.assign (image.size (), 0);

  // 1. Corners and their descriptors.
  auto start = std::chrono::steady_clock::now ();
  std::vector<FeatureNode> nodes;
  try {
    result.corners = detectHarrisCorners (image, p.corners);
    nodes.reserve (result.corners.size ());
    for (std::size_t i = 0; i < result.corners.size (); ++i) {
      FeatureNode node;
      node.position = Eigen::Vector3f (static_cast<float> (result.corners[i].u),
                                       static_cast<float> (result.corners[i].v), 0.0f);
      node.normal = Eigen::Vector3f::UnitZ ();
      node.scale = static_cast<float> (p.descriptor.radius);
      node.descriptor =
          colourRingHistogram (image, result.corners[i].u, result.corners[i].v, p.descriptor);
      node.source_index = static_cast<int> (i);
      nodes.push_back (std::move (node));
    }
  }
  catch (const std::exception& e) {
    return fail (std::string ("features: ") + e.what ());
  }
  symmetry.timings_ms["features"] = msSince (start);
  if (cancelled ())
    return fail ("cancelled");

  PixelGrowingParameters growing_parameters;
  growing_parameters.colour_tolerance = p.colour_tolerance;
  growing_parameters.agreement_share = p.agreement_share;
  growing_parameters.background_margin = p.background_margin;
  growing_parameters.min_instance_pixels = p.min_instance_pixels;
  PixelRegionGrowing growing (image, growing_parameters);
  result.background = growing.getBackground ();
  if (nodes.size () < 2 * static_cast<std::size_t> (p.min_features)) {
    result.success = true; // too few corners for two instances: no repetition to find
    return result;
  }

  const auto cornerAt = [&result] (int index) {
    const HarrisCorner& c = result.corners[static_cast<std::size_t> (index)];
    return Eigen::Vector2d (c.u, c.v);
  };
  int next_instance_id = 1;
  const std::vector<FeatureNode> all_nodes = std::move (nodes);
  for (int pass = 0; pass < p.passes; ++pass) {
    // 2. The feature graph of the corners no instance has taken yet.
    start = std::chrono::steady_clock::now ();
    std::vector<FeatureNode> free_nodes;
    for (const FeatureNode& node : all_nodes) {
      const Eigen::Vector2d at = cornerAt (node.source_index);
      const std::size_t pixel = static_cast<std::size_t> (std::lround (at.y ())) * width +
                                static_cast<std::size_t> (std::lround (at.x ()));
      if (result.pixel_labels[pixel] == 0)
        free_nodes.push_back (node);
    }
    if (free_nodes.size () < 2 * static_cast<std::size_t> (p.min_features))
      break;
    auto graph = std::make_shared<FeatureGraph> ();
    try {
      graph->buildKnn (std::move (free_nodes), p.graph_neighbours);
    }
    catch (const std::exception& e) {
      return fail (std::string ("cannot build the feature graph: ") + e.what ());
    }
    if (pass == 0)
      result.graph_edges = graph->numEdges ();
    symmetry.timings_ms["graph"] += msSince (start);

    // 3. The matcher of the point clouds, with pixel tolerances.
    start = std::chrono::steady_clock::now ();
    FeatureGraphMatcher matcher;
    matcher.setInputGraph (graph);
    matcher.setSeed (p.seed + static_cast<std::uint32_t> (pass));
    matcher.setNumberOfThreads (p.threads);
    matcher.setNumberOfIterations (p.iterations);
    matcher.setAllowReflections (p.allow_reflections);
    matcher.setPositionTolerance (p.position_tolerance / p.descriptor.radius);
    matcher.setDescriptorTolerance (p.descriptor_tolerance);
    matcher.setScaleTolerance (0.01); // every corner has the descriptor's radius
    matcher.setMinFeatures (p.min_features);
    matcher.setProgressCallback ([&cancelled] (double) { return !cancelled (); });
    SymmetrySet matched;
    if (!matcher.match (matched))
      return fail (cancelled () ? "cancelled" : "the matcher did not run");
    symmetry.timings_ms["matching"] += msSince (start);

    // 4.-5. Motions checked on the pixels, growing on the pixel grid, set after set, those
    // with more instances first: a pixel joins when most instances agree, so the larger set
    // grows the cleaner instances (two copies of a symbol agree also on the wiring both happen
    // to have), and the smaller sets the matcher found besides it would take pixels that
    // belong to it.
    start = std::chrono::steady_clock::now ();
    const std::size_t sets_before = symmetry.instance_sets.size ();
    std::vector<const InstanceSet*> by_size;
    for (const InstanceSet& found : matched.instance_sets)
      by_size.push_back (&found);
    std::stable_sort (by_size.begin (), by_size.end (),
                      [] (const InstanceSet* a, const InstanceSet* b) {
                        return a->instances.size () > b->instances.size ();
                      });
    for (const InstanceSet* found_set : by_size) {
      const InstanceSet& found = *found_set;
      if (cancelled ())
        return fail ("cancelled");
      if (found.instances.size () < 2)
        continue;
      // Motions from the first instance to each, skipping fits that left the image plane.
      const Eigen::Matrix4d to_first = found.instances.front ().transform.inverse ();
      std::vector<Eigen::Matrix3d> motions;
      std::vector<const Instance*> instances;
      for (const Instance& instance : found.instances) {
        Eigen::Matrix3d motion;
        if (!planarPart (instance.transform * to_first, motion))
          continue;
        motions.push_back (motion);
        instances.push_back (&instance);
      }
      if (instances.size () < 2 || instances.front () != &found.instances.front ())
        continue;
      const std::vector<int>& reference = instances.front ()->feature_indices;
      if (p.snap_to_pixel_grid)
        for (std::size_t i = 1; i < instances.size (); ++i) {
          std::vector<Eigen::Vector2d> from, to;
          const std::vector<int>& features = instances[i]->feature_indices;
          for (std::size_t k = 0; k < std::min (features.size (), reference.size ()); ++k)
            if (features[k] >= 0 && reference[k] >= 0) {
              from.push_back (cornerAt (reference[k]));
              to.push_back (cornerAt (features[k]));
            }
          motions[i] = snapToPixelGrid (motions[i], from, to);
        }
      // Seeds: the first instance's corners, and those it lacks brought back from another.
      std::vector<std::array<int, 2>> seeds;
      const auto addSeed = [] (const Eigen::Vector2d& at, std::vector<std::array<int, 2>>& to) {
        to.push_back ({static_cast<int> (std::lround (at.x ())),
                       static_cast<int> (std::lround (at.y ()))});
      };
      for (std::size_t k = 0; k < reference.size (); ++k) {
        if (reference[k] >= 0) {
          addSeed (cornerAt (reference[k]), seeds);
          continue;
        }
        for (std::size_t i = 1; i < instances.size (); ++i) {
          const std::vector<int>& features = instances[i]->feature_indices;
          if (k < features.size () && features[k] >= 0) {
            const Eigen::Vector3d back = motions[i].inverse () *
                                         cornerAt (features[k]).homogeneous ();
            addSeed (back.head<2> (), seeds);
            break;
          }
        }
      }
      // The matcher's set may join copies of different symbols that share a small motif
      // (the smallest building block, ch. 2.4.4): split it into groups of instances that agree
      // beyond it. Around the corners of the first remaining instance, each other's motion is
      // refined on the pixel grid, and those that agree there at least half as well as the
      // best form a group with it; the rest is split again.
      std::vector<std::size_t> remaining (instances.size ());
      for (std::size_t i = 0; i < remaining.size (); ++i)
        remaining[i] = i;
      const int radius = static_cast<int> (std::ceil (p.descriptor.radius));
      const int reach = 2 * radius;
      while (remaining.size () >= 2) {
        const std::size_t reference_index = remaining.front ();
        const Eigen::Matrix3d to_reference = motions[reference_index].inverse ();
        std::vector<std::array<int, 2>> reference_seeds;
        for (const auto& [u, v] : seeds)
          addSeed ((motions[reference_index] * Eigen::Vector3d (u, v, 1.0)).head<2> (),
                   reference_seeds);
        const std::vector<int> near_seeds = pixelsNearSeeds (
            reference_seeds, radius, static_cast<int> (width), static_cast<int> (height));
        std::vector<Eigen::Matrix3d> relative (remaining.size (), Eigen::Matrix3d::Identity ());
        std::vector<long> agreement (remaining.size (), 0);
        std::vector<bool> is_reference (remaining.size (), false);
        long best = 0;
        for (std::size_t k = 1; k < remaining.size (); ++k) {
          relative[k] = motions[remaining[k]] * to_reference;
          if (p.snap_to_pixel_grid) {
            Eigen::Vector2d centre (reference_seeds.front ()[0], reference_seeds.front ()[1]);
            Eigen::Vector2d target = (relative[k] * centre.homogeneous ()).head<2> ();
            matchedCentroids (result.corners, instances[reference_index]->feature_indices,
                              instances[remaining[k]]->feature_indices, centre, target);
            relative[k] = refineOnPixelGrid (growing, near_seeds, relative[k], centre, target,
                                             reach, p.allow_reflections, agreement[k]);
          }
          else
            agreement[k] = growing.agreements ({relative[k]}, near_seeds).front ();
          // The reference itself again (the matcher took a symbol once more under a wrong
          // motion, which the refinement corrected): not a copy.
          is_reference[k] =
              (relative[k] - Eigen::Matrix3d::Identity ()).cwiseAbs ().maxCoeff () < 0.5;
          if (!is_reference[k])
            best = std::max (best, agreement[k]);
        }
        std::vector<std::size_t> group{reference_index}, rest;
        std::vector<Eigen::Matrix3d> group_motions{Eigen::Matrix3d::Identity ()};
        for (std::size_t k = 1; k < remaining.size (); ++k) {
          if (is_reference[k])
            continue;
          if (!(agreement[k] > 0 && 2 * agreement[k] >= best)) {
            rest.push_back (remaining[k]);
            continue;
          }
          // The same copy twice: keep the first.
          bool repeated = false;
          for (const Eigen::Matrix3d& other : group_motions)
            repeated = repeated || (relative[k] - other).cwiseAbs ().maxCoeff () < 0.5;
          if (repeated)
            continue;
          group.push_back (remaining[k]);
          group_motions.push_back (relative[k]);
        }
        remaining = rest;
        if (group.size () < 2)
          continue;

        std::vector<std::vector<int>> pixels = growing.grow (group_motions, reference_seeds);
        if (p.snap_to_pixel_grid)
          refineOnGrownReference (growing, static_cast<int> (width), static_cast<int> (height),
                                  reference_seeds, p.allow_reflections, group_motions, pixels);
        mergeTouchingInstances (growing, static_cast<int> (width), static_cast<int> (height),
                                reference_seeds, group_motions, pixels, group);
        InstanceSet set;
        set.id = static_cast<int> (symmetry.instance_sets.size ()) + 1;
        for (std::size_t g = 0; g < group.size (); ++g) {
          if (pixels[g].empty ())
            continue;
          Instance instance;
          instance.id = next_instance_id + static_cast<int> (set.instances.size ());
          instance.transform = embed (group_motions[g]);
          instance.score = instances[group[g]]->score;
          instance.point_indices = pixels[g];
          instance.num_points = pixels[g].size ();
          instance.feature_indices = instances[group[g]]->feature_indices;
          set.instances.push_back (std::move (instance));
        }
        if (set.instances.size () < 2)
          continue;
        // The first kept instance is the reference (identity); the others relative to it.
        const Eigen::Matrix4d first_inverse = set.instances.front ().transform.inverse ();
        for (Instance& instance : set.instances) {
          instance.transform = instance.transform * first_inverse;
          Eigen::Matrix3d motion; // exact again after the products, when snapped
          if (p.snap_to_pixel_grid && planarPart (instance.transform, motion))
            instance.transform = embed (snapToPixelGrid (motion, {}, {}));
        }
        set.instances.front ().transform = Eigen::Matrix4d::Identity ();
        for (const Instance& instance : set.instances)
          for (const int pixel : instance.point_indices)
            result.pixel_labels[static_cast<std::size_t> (pixel)] =
                static_cast<std::uint32_t> (instance.id);
        next_instance_id += static_cast<int> (set.instances.size ());
        symmetry.instance_sets.push_back (std::move (set));
      }
    }
    symmetry.timings_ms["growing"] += msSince (start);
    if (symmetry.instance_sets.size () == sets_before)
      break; // this pass grew nothing: the next would match the same corners
  }
  result.success = true;
  return result;
}

} // namespace pcl_symmetry
