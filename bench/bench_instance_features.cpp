/** \file bench_instance_features.cpp  How well the detector's features see the repetitions of
  * a generated scene: keypoints per true instance, cross-instance repeatability (a keypoint of
  * one instance, carried into another by the true transforms, has a keypoint there) and
  * cross-instance descriptor precision (the nearest descriptor of such a keypoint is its true
  * counterpart in another instance). The matcher can find only what these allow, so this is
  * the figure to watch when changing keypoints or descriptors (issues #3, #5). Definitions:
  * bench/README.md, "Features across instances". */

#include "bench_common.h"

#include <pcl_symmetry/detection/symmetry_detector.h>
#include <pcl_symmetry/generation/generate_scene.h>
#include <pcl_symmetry/graph/feature_graph.h>
#include <pcl_symmetry/io/detection_config.h>
#include <pcl_symmetry/io/scan.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <iostream>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using pcl_symmetry::bench::splitCommas;

const char* const kUsage = R"(bench_instance_features: keypoints and descriptors across the true
instances of generated scenes (SymmetryDetector with default or --config parameters).

Usage: bench_instance_features [options]
  --scenes LIST   comma-separated: facade_250k, facade_1m, relief, relief_noise, parts
                  (default: all five)
  --seeds LIST    generator and detector seeds (default 1)
  --threads N     detector threads (default 2)
  --config FILE   detector parameters from a pcl_symmetry_detect config file
  --help          this text
)";

struct Options
{
  std::vector<std::string> scenes{"facade_250k", "facade_1m", "relief", "relief_noise", "parts"};
  std::vector<std::uint32_t> seeds{1};
  pcl_symmetry::DetectionParameters parameters;
  std::string config;
};

Options
parse (int argc, char** argv)
{
  Options o;
  int threads = 2;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto value = [&] () -> std::string {
      if (i + 1 >= argc)
        throw std::invalid_argument (arg + " needs a value");
      return argv[++i];
    };
    if (arg == "--help" || arg == "-h") {
      std::cout << kUsage;
      std::exit (0);
    }
    else if (arg == "--scenes")
      o.scenes = splitCommas (value ());
    else if (arg == "--seeds") {
      o.seeds.clear ();
      for (const std::string& s : splitCommas (value ()))
        o.seeds.push_back (static_cast<std::uint32_t> (std::stoul (s)));
    }
    else if (arg == "--threads")
      threads = std::stoi (value ());
    else if (arg == "--config") {
      o.config = value ();
      o.parameters = pcl_symmetry::readDetectionConfig (o.config);
    }
    else
      throw std::invalid_argument ("unknown option " + arg + " (see --help)");
  }
  if (o.seeds.empty ())
    throw std::invalid_argument ("--seeds: no seed given");
  if (threads < 1 || threads > 256)
    throw std::invalid_argument ("--threads: expected 1..256");
  o.parameters.threads = threads;
  return o;
}

/** The generator's kind and options of a scene name of this bench. */
std::string
sceneKind (const std::string& name, pcl_symmetry::GenerateOptions& generate)
{
  if (name == "facade_250k") {
    generate.num_points = 250000;
    return "facade";
  }
  if (name == "facade_1m") {
    generate.num_points = 1000000;
    return "facade";
  }
  if (name == "relief_noise") {
    generate.noise = 0.1;
    return "relief";
  }
  if (name == "relief" || name == "parts")
    return name;
  throw std::invalid_argument ("unknown scene " + name + " (see --help)");
}

/** A keypoint with the true instance it lies in. */
struct Feature
{
  Eigen::Vector3d position;
  double scale = 0.0;
  const std::vector<float>* descriptor = nullptr;
  int set = -1;       // index into truth.instance_sets, -1: in no instance
  int instance = -1;  // index into its set's instances
};

double
squaredDistance (const std::vector<float>& a, const std::vector<float>& b)
{
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size (); ++i) {
    const double d = static_cast<double> (a[i]) - static_cast<double> (b[i]);
    sum += d * d;
  }
  return sum;
}

/** Does feature \a f have a counterpart \a g in instance \a target of its set: \a g within half
  * f's scale of where the true transforms carry f, scales within \a octaves? */
bool
isCounterpart (const Feature& f, const Feature& g, const pcl_symmetry::SymmetrySet& truth,
               double octaves)
{
  if (g.set != f.set || g.instance == f.instance)
    return false;
  const auto& instances = truth.instance_sets[static_cast<std::size_t> (f.set)].instances;
  const Eigen::Matrix4d to_target = instances[static_cast<std::size_t> (g.instance)].transform *
                                    instances[static_cast<std::size_t> (f.instance)].transform.inverse ();
  const Eigen::Vector3d carried = (to_target * f.position.homogeneous ()).head<3> ();
  return (carried - g.position).norm () <= 0.5 * f.scale &&
         std::abs (std::log2 (g.scale / f.scale)) <= octaves;
}

void
run (const std::string& name, std::uint32_t seed, const Options& o)
{
  pcl_symmetry::GenerateOptions generate;
  generate.seed = seed;
  const std::string kind = sceneKind (name, generate);
  const pcl_symmetry::GeneratedScene scene = pcl_symmetry::generateScene (kind, generate);
  const pcl_symmetry::SymmetrySet& truth = scene.truth;

  pcl_symmetry::DetectionParameters parameters = o.parameters;
  parameters.seed = seed;
  pcl_symmetry::SymmetryDetector detector;
  detector.setParameters (parameters);
  const pcl_symmetry::DetectionResult result = detector.detect (
      pcl_symmetry::bench::scanWithoutNormals (pcl_symmetry::toXYZ (*scene.cloud), "generated scene"));
  const double octaves = parameters.matching.scale_tolerance;

  // Point -> (set, instance) of the truth.
  std::vector<std::pair<int, int>> owner (scene.cloud->size (), {-1, -1});
  for (std::size_t s = 0; s < truth.instance_sets.size (); ++s)
    for (std::size_t i = 0; i < truth.instance_sets[s].instances.size (); ++i)
      for (const int p : truth.instance_sets[s].instances[i].point_indices)
        owner[static_cast<std::size_t> (p)] = {static_cast<int> (s), static_cast<int> (i)};

  // Graph nodes carry the descriptors; source_index is the keypoint index.
  std::vector<const std::vector<float>*> descriptor_of (result.keypoints.size (), nullptr);
  if (result.graph)
    for (std::size_t n = 0; n < result.graph->numNodes (); ++n) {
      const pcl_symmetry::FeatureNode& node = result.graph->node (n);
      if (node.source_index >= 0 && node.hasDescriptor ())
        descriptor_of[static_cast<std::size_t> (node.source_index)] = &node.descriptor;
    }
  std::vector<Feature> features;
  for (std::size_t k = 0; k < result.keypoints.size (); ++k) {
    const auto& q = result.keypoints[k];
    Feature f;
    f.position = Eigen::Vector3d (q.x, q.y, q.z);
    f.scale = q.scale;
    f.descriptor = descriptor_of[k];
    std::tie (f.set, f.instance) = owner[static_cast<std::size_t> (result.keypoint_indices[k])];
    features.push_back (f);
  }

  std::size_t outside = 0;
  for (const Feature& f : features)
    outside += f.set < 0 ? 1 : 0;
  std::printf ("\n### %s, seed %u: %zu keypoints, %zu in no instance; scales", name.c_str (), seed,
               features.size (), outside);
  for (const double s : result.resolved.keypoint_scales)
    std::printf (" %.3f", s);
  std::printf (" m\n\n");
  std::printf ("| set | instances | keypoints per instance, mean / min / max | repeatability %% | "
               "descriptor precision %% | nearest descriptor in the same set %% |\n"
               "|---|---:|---|---:|---:|---:|\n");

  for (std::size_t s = 0; s < truth.instance_sets.size (); ++s) {
    const std::size_t instances = truth.instance_sets[s].instances.size ();
    std::vector<std::size_t> per_instance (instances, 0);
    for (const Feature& f : features)
      if (f.set == static_cast<int> (s))
        ++per_instance[static_cast<std::size_t> (f.instance)];
    // Repeatability: pairs (keypoint, other instance) with a counterpart there.
    std::size_t pairs = 0, repeated = 0, described = 0, correct = 0, same_set = 0;
    for (const Feature& f : features) {
      if (f.set != static_cast<int> (s))
        continue;
      for (std::size_t b = 0; b < instances; ++b) {
        if (static_cast<int> (b) == f.instance)
          continue;
        ++pairs;
        for (const Feature& g : features)
          if (static_cast<std::size_t> (g.instance) == b && isCounterpart (f, g, truth, octaves)) {
            ++repeated;
            break;
          }
      }
      // Descriptor precision: the nearest other descriptor is a counterpart.
      if (f.descriptor == nullptr)
        continue;
      const Feature* nearest = nullptr;
      double best = std::numeric_limits<double>::infinity ();
      for (const Feature& g : features)
        if (&g != &f && g.descriptor != nullptr) {
          const double d = squaredDistance (*f.descriptor, *g.descriptor);
          if (d < best) {
            best = d;
            nearest = &g;
          }
        }
      ++described;
      if (nearest != nullptr && isCounterpart (f, *nearest, truth, octaves))
        ++correct;
      if (nearest != nullptr && nearest->set == f.set)
        ++same_set;
    }
    const auto share = [] (std::size_t a, std::size_t b) {
      return b > 0 ? 100.0 * static_cast<double> (a) / static_cast<double> (b)
                   : std::numeric_limits<double>::quiet_NaN ();
    };
    std::size_t total = 0;
    for (const std::size_t c : per_instance)
      total += c;
    std::printf ("| %s | %zu | %.1f / %zu / %zu | %.1f | %.1f | %.1f |\n",
                 truth.instance_sets[s].name.c_str (), instances,
                 static_cast<double> (total) / static_cast<double> (std::max<std::size_t> (1, instances)),
                 *std::min_element (per_instance.begin (), per_instance.end ()),
                 *std::max_element (per_instance.begin (), per_instance.end ()),
                 share (repeated, pairs), share (correct, described), share (same_set, described));
  }
  std::fflush (stdout);
}

} // namespace

int
main (int argc, char** argv)
{
  Options o;
  try {
    o = parse (argc, argv);
  }
  catch (const std::exception& e) {
    std::cerr << "bench_instance_features: error: " << e.what () << "\n";
    return 2;
  }
  std::printf ("```\n");
  for (int i = 0; i < argc; ++i)
    std::printf ("%s%s", i > 0 ? " " : "", argv[i]);
  std::printf ("\n```\n");
  try {
    for (const std::string& name : o.scenes)
      for (const std::uint32_t seed : o.seeds)
        run (name, seed, o);
  }
  catch (const std::exception& e) {
    std::cerr << "bench_instance_features: error: " << e.what () << "\n";
    return 1;
  }
  return 0;
}
