/** \file bench_matching.cpp  Issue #4 benchmark: feature graph construction and RANSAC subgraph
  * matching (FeatureGraphMatcher) on the keypoints of generated scenes.
  *
  * For each scene kind (facade, relief from pcl_symmetry_generate): the generated cloud with its
  * true normals -> SlippageKeypoint -> RingCurvatureHistogram -> the scene's keypoints. First
  * row per kind: the scene alone. To reach a given keypoint count (10k, 100k), the keypoints
  * (with their descriptors) of --variants generated scenes (seeds 1..V) are tiled: copies under
  * known rigid motions (a grid in x y, each copy turned by a random angle about z), each copy
  * jittered as a rescan would be (positions 1 mm, normals 0.5 degrees, descriptor entries
  * x (1 + 0.05 N(0, 1))) so that no two copies are bit-identical; the truth of every keypoint is
  * known: its tile and the generator's instance of the input point it sits on. Then, timed: FeatureGraph::buildFromKeypoints (k = 20)
  * and FeatureGraphMatcher::match. Quality: each pair (first instance of a set, another
  * instance) is labelled by its correspondences: the pair of truths (tile, generator instance)
  * that most of their corresponding features have; a pair of the same truth set has a true
  * transform, and the found transform is compared with it (rotation error in degrees,
  * translation error at the first instance's features relative to their extent).
  *
  *   bench_matching [--kinds facade,relief] [--keypoints 10000,100000] [--variants 4]
  *                  [--threads 2] [--seed 1]
  */

#include "bench_common.h"

#include <pcl_symmetry/features/ring_curvature_histogram.h>
#include <pcl_symmetry/features/slippage_keypoint.h>
#include <pcl_symmetry/generation/generate_scene.h>
#include <pcl_symmetry/graph/feature_graph.h>
#include <pcl_symmetry/matching/feature_graph_matcher.h>

#include <pcl/common/common.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <random>
#include <string>
#include <vector>

namespace {

using pcl_symmetry::bench::splitCommas;

using Clock = std::chrono::steady_clock;
using Descriptor = pcl_symmetry::RingCurvatureHistogram<pcl::PointXYZ, pcl::Normal>::PointCloudOut::PointType;

double
millisecondsSince (Clock::time_point start)
{
  return std::chrono::duration<double, std::milli> (Clock::now () - start).count ();
}

/** One scene's keypoints with descriptors and per keypoint its truth: generator instance id
  * (0 = none). */
struct SceneFeatures
{
  pcl::PointCloud<pcl_symmetry::PointKeypoint> keypoints;
  pcl::PointCloud<Descriptor> descriptors;
  std::vector<int> truth_instance;
  pcl_symmetry::SymmetrySet truth;
  double extent = 1.0;      // scene bounding box diagonal (metres)
  double detect_ms = 0.0;
  std::size_t points = 0;
};

SceneFeatures
detectScene (const std::string& kind, std::uint32_t seed, unsigned threads)
{
  SceneFeatures scene;
  pcl_symmetry::GenerateOptions options;
  options.seed = seed;
  const pcl_symmetry::GeneratedScene generated = pcl_symmetry::generateScene (kind, options);
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud (new pcl::PointCloud<pcl::PointXYZ>);
  pcl::PointCloud<pcl::Normal>::Ptr normals (new pcl::PointCloud<pcl::Normal>);
  for (const pcl::PointNormal& p : *generated.cloud) {
    cloud->push_back (pcl::PointXYZ (p.x, p.y, p.z));
    normals->push_back (pcl::Normal (p.normal_x, p.normal_y, p.normal_z));
  }
  scene.points = cloud->size ();
  scene.truth = generated.truth;
  const auto start = Clock::now ();
  pcl_symmetry::SlippageKeypoint<pcl::PointXYZ, pcl::Normal> detector;
  detector.setInputCloud (cloud);
  detector.setNormals (normals);
  detector.setNumberOfThreads (threads);
  detector.compute (scene.keypoints);
  pcl::IndicesPtr indices (new pcl::Indices);
  for (const int i : detector.getKeypointsIndices ()->indices)
    indices->push_back (i);
  pcl_symmetry::RingCurvatureHistogram<pcl::PointXYZ, pcl::Normal> describer;
  describer.setInputCloud (cloud);
  describer.setInputNormals (normals);
  describer.setIndices (indices);
  describer.setScalesFromKeypoints (scene.keypoints);
  describer.setNumberOfThreads (threads);
  describer.compute (scene.descriptors);
  scene.detect_ms = millisecondsSince (start);

  const std::vector<std::uint32_t> labels = scene.truth.labels (cloud->size ());
  for (const int i : *indices)
    scene.truth_instance.push_back (static_cast<int> (labels[static_cast<std::size_t> (i)]));
  Eigen::Vector4f lo, hi;
  pcl::getMinMax3D (*cloud, lo, hi);
  scene.extent = (hi - lo).head<3> ().norm ();
  return scene;
}

/** The tiled keypoint set: copies of the scenes' keypoints under tile motions. */
struct Tiled
{
  pcl::PointCloud<pcl_symmetry::PointKeypoint> keypoints;
  pcl::PointCloud<Descriptor> descriptors;
  std::vector<int> tile, original;
  std::vector<Eigen::Affine3d> motions;
  std::vector<int> variant;  // per tile
};

/** \a wanted keypoints (0 = one untouched copy of the first scene). */
Tiled
tile (const std::vector<SceneFeatures>& scenes, std::size_t wanted, std::uint32_t seed)
{
  Tiled tiled;
  const bool alone = wanted == 0;
  const SceneFeatures& first = scenes.front ();
  if (alone)
    wanted = first.keypoints.size ();
  std::size_t smallest = first.keypoints.size ();
  for (const SceneFeatures& scene : scenes)
    smallest = std::min (smallest, scene.keypoints.size ());
  if (smallest == 0)
    return tiled; // a scene without keypoints: nothing to tile
  const std::size_t per_tile = smallest;
  const std::size_t tiles = std::max<std::size_t> (1, (wanted + per_tile - 1) / per_tile);
  const int columns = static_cast<int> (std::ceil (std::sqrt (static_cast<double> (tiles))));
  std::mt19937 rng (seed);
  std::uniform_real_distribution<double> angle (-M_PI, M_PI);
  std::normal_distribution<double> gauss;
  for (std::size_t t = 0; tiled.keypoints.size () < wanted; ++t) {
    const SceneFeatures& scene = scenes[t % scenes.size ()];
    tiled.variant.push_back (static_cast<int> (t % scenes.size ()));
    Eigen::Affine3d motion = Eigen::Affine3d::Identity ();
    motion.translation () = Eigen::Vector3d (1.5 * scene.extent * static_cast<double> (t % columns),
                                             1.5 * scene.extent * static_cast<double> (t / columns), 0.0);
    motion.linear () = Eigen::AngleAxisd (t == 0 ? 0.0 : angle (rng), Eigen::Vector3d::UnitZ ()).toRotationMatrix ();
    tiled.motions.push_back (motion);
    for (std::size_t i = 0; i < scene.keypoints.size () && tiled.keypoints.size () < wanted; ++i) {
      pcl_symmetry::PointKeypoint k = scene.keypoints[i];
      Descriptor descriptor = scene.descriptors[i];
      Eigen::Vector3d p = motion * k.getVector3fMap ().cast<double> ();
      Eigen::Vector3d n = motion.linear () * k.getNormalVector3fMap ().cast<double> ();
      if (!alone) {
        p += 0.001 * Eigen::Vector3d (gauss (rng), gauss (rng), gauss (rng));
        n = (n + 0.0087 * Eigen::Vector3d (gauss (rng), gauss (rng), gauss (rng))).normalized ();
        for (float& value : descriptor.histogram)
          value *= static_cast<float> (1.0 + 0.05 * gauss (rng));
      }
      k.getVector3fMap () = p.cast<float> ();
      k.getNormalVector3fMap () = n.cast<float> ();
      tiled.keypoints.push_back (k);
      tiled.descriptors.push_back (descriptor);
      tiled.tile.push_back (static_cast<int> (t));
      tiled.original.push_back (static_cast<int> (i));
    }
  }
  return tiled;
}

struct Quality
{
  std::size_t pairs = 0, labelled = 0;
  std::vector<double> rotation_deg, translation_rel;
};

/** Compare every found instance's transform with the truth of its majority label. */
Quality
evaluate (const std::vector<SceneFeatures>& scenes, const Tiled& tiled,
          const pcl_symmetry::FeatureGraph& graph, const pcl_symmetry::MatchResult& result)
{
  Quality quality;
  // Truth instance transforms (generator frame) and their set's name, per variant; a label is
  // (tile, instance id).
  std::vector<std::map<int, Eigen::Matrix4d>> truth_transform (scenes.size ());
  std::vector<std::map<int, std::string>> truth_set (scenes.size ());
  for (std::size_t v = 0; v < scenes.size (); ++v)
    for (const auto& set : scenes[v].truth.instance_sets)
      for (const auto& instance : set.instances) {
        truth_transform[v][instance.id] = instance.transform;
        truth_set[v][instance.id] = set.name;
      }
  const auto variant = [&] (int t) { return static_cast<std::size_t> (tiled.variant[static_cast<std::size_t> (t)]); };
  // The truth label (tile, generator instance) of a node; first < 0 when it has none.
  const auto label_of = [&] (int node) {
    const int k = graph.node (static_cast<std::size_t> (node)).source_index;
    const int t = tiled.tile[static_cast<std::size_t> (k)];
    const int truth = scenes[variant (t)].truth_instance[static_cast<std::size_t> (tiled.original[static_cast<std::size_t> (k)])];
    return truth > 0 ? std::make_pair (t, truth) : std::make_pair (-1, 0);
  };
  // A pair of instances is labelled by its correspondences: the (reference label, other label)
  // pair most urshape sites have. (Labelling each instance by its own majority goes wrong
  // when an instance spans several generator instances, e.g. a whole tile: the two majorities
  // may be different glyphs of the tile.)
  const auto pair_label = [&] (const std::vector<int>& reference, const std::vector<int>& other) {
    std::map<std::pair<std::pair<int, int>, std::pair<int, int>>, int> votes;
    for (std::size_t s = 0; s < reference.size () && s < other.size (); ++s)
      if (reference[s] >= 0 && other[s] >= 0) {
        const auto r = label_of (reference[s]);
        const auto o = label_of (other[s]);
        if (r.first >= 0 && o.first >= 0)
          ++votes[{r, o}];
      }
    std::pair<std::pair<int, int>, std::pair<int, int>> best ({-1, 0}, {-1, 0});
    int count = 0;
    for (const auto& [key, n] : votes)
      if (n > count) {
        best = key;
        count = n;
      }
    return best;
  };
  for (const auto& set : result.sets) {
    for (std::size_t j = 1; j < set.instances.size (); ++j) {
      ++quality.pairs;
      const auto [reference, other] = pair_label (set.instances.front ().features, set.instances[j].features);
      if (reference.first < 0 || other.first < 0 ||
          truth_set[variant (reference.first)][reference.second] != truth_set[variant (other.first)][other.second])
        continue;
      ++quality.labelled;
      const Eigen::Matrix4d truth =
          tiled.motions[static_cast<std::size_t> (other.first)].matrix () *
          truth_transform[variant (other.first)][other.second] *
          truth_transform[variant (reference.first)][reference.second].inverse () *
          tiled.motions[static_cast<std::size_t> (reference.first)].matrix ().inverse ();
      const Eigen::Matrix4d found = set.instances[j].transform;
      const Eigen::Matrix3d delta = found.topLeftCorner<3, 3> () * truth.topLeftCorner<3, 3> ().transpose ();
      quality.rotation_deg.push_back (
          std::acos (std::clamp ((delta.trace () - 1.0) / 2.0, -1.0, 1.0)) * 180.0 / M_PI);
      // Translation error at the reference features, relative to their extent.
      double error = 0.0, extent = 0.0;
      Eigen::Vector3d first = Eigen::Vector3d::Zero ();
      int n = 0;
      for (const int node : set.instances.front ().features) {
        if (node < 0) // a site the first instance lacks
          continue;
        const Eigen::Vector4d p (graph.node (static_cast<std::size_t> (node)).position.x (),
                                 graph.node (static_cast<std::size_t> (node)).position.y (),
                                 graph.node (static_cast<std::size_t> (node)).position.z (), 1.0);
        error = std::max (error, (found * p - truth * p).head<3> ().norm ());
        if (n++ == 0)
          first = p.head<3> ();
        extent = std::max (extent, (p.head<3> () - first).norm ());
      }
      quality.translation_rel.push_back (error / std::max (extent, 1e-9));
    }
  }
  return quality;
}

double
median (std::vector<double> values)
{
  if (values.empty ())
    return std::nan ("");
  std::nth_element (values.begin (), values.begin () + static_cast<std::ptrdiff_t> (values.size () / 2), values.end ());
  return values[values.size () / 2];
}

double
quantile90 (std::vector<double> values)
{
  if (values.empty ())
    return std::nan ("");
  const std::size_t k = std::min (values.size () - 1, static_cast<std::size_t> (0.9 * static_cast<double> (values.size ())));
  std::nth_element (values.begin (), values.begin () + static_cast<std::ptrdiff_t> (k), values.end ());
  return values[k];
}

} // namespace

int
main (int argc, char** argv)
{
  std::vector<std::string> kinds{"facade", "relief"};
  std::vector<std::size_t> counts{10000, 100000};
  unsigned threads = 2;
  std::uint32_t seed = 1;
  std::size_t variants = 4;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto value = [&] () -> std::string {
      if (i + 1 >= argc) {
        std::cerr << argv[0] << ": " << arg << " needs a value\n";
        std::exit (2);
      }
      return argv[++i];
    };
    if (arg == "--kinds")
      kinds = splitCommas (value ());
    else if (arg == "--keypoints") {
      counts.clear ();
      for (const std::string& c : splitCommas (value ()))
        counts.push_back (static_cast<std::size_t> (std::stoul (c)));
    }
    else if (arg == "--variants")
      variants = std::max<std::size_t> (1, std::stoul (value ()));
    else if (arg == "--threads")
      threads = static_cast<unsigned> (std::stoul (value ()));
    else if (arg == "--seed")
      seed = static_cast<std::uint32_t> (std::stoul (value ()));
    else {
      std::cerr << "usage: " << argv[0]
                << " [--kinds facade,relief] [--keypoints 10000,100000] [--variants V] [--threads N] [--seed S]\n";
      return arg == "--help" ? 0 : 2;
    }
  }

  std::printf ("| scene | tiles | keypoints | edges | graph ms | matching ms (init + RANSAC) | sets | "
               "instances | instance pairs with truth | rotation error deg (median / 90%%) | "
               "translation error / extent (median / 90%%) |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const std::string& kind : kinds) {
    std::vector<SceneFeatures> scenes;
    for (std::size_t v = 0; v < variants; ++v) {
      scenes.push_back (detectScene (kind, static_cast<std::uint32_t> (v + 1), threads));
      std::fprintf (stderr, "%s seed %zu: %zu points, %zu keypoints (detection + description %.0f ms)\n",
                    kind.c_str (), v + 1, scenes.back ().points, scenes.back ().keypoints.size (),
                    scenes.back ().detect_ms);
    }
    std::vector<std::size_t> rows{0};
    rows.insert (rows.end (), counts.begin (), counts.end ());
    for (const std::size_t count : rows) {
      const Tiled tiled = tile (scenes, count, seed);
      auto start = Clock::now ();
      auto graph = std::make_shared<pcl_symmetry::FeatureGraph> ();
      graph->buildFromKeypoints (tiled.keypoints, tiled.descriptors);
      const double graph_ms = millisecondsSince (start);

      pcl_symmetry::FeatureGraphMatcher matcher;
      matcher.setInputGraph (graph);
      matcher.setSeed (seed);
      matcher.setNumberOfThreads (threads);
      pcl_symmetry::SymmetrySet symmetry;
      start = Clock::now ();
      matcher.match (symmetry);
      const double match_ms = millisecondsSince (start);
      const Quality quality = evaluate (scenes, tiled, *graph, matcher.getResult ());
      std::printf ("| %s | %zu | %zu | %zu | %.0f | %.0f (%.0f + %.0f) | %zu | %zu | %zu of %zu | %.2f / %.2f | %.3f / %.3f |\n",
                   kind.c_str (), tiled.motions.size (), graph->numNodes (), graph->numEdges (), graph_ms,
                   match_ms, symmetry.timings_ms["matching_initialisation"], symmetry.timings_ms["matching_ransac"],
                   symmetry.instance_sets.size (), symmetry.numInstances (), quality.labelled, quality.pairs,
                   median (quality.rotation_deg), quantile90 (quality.rotation_deg),
                   median (quality.translation_rel), quantile90 (quality.translation_rel));
      std::fflush (stdout);
    }
  }
  return 0;
}
