/** \file generate.cpp  pcl_symmetry_generate: scenes with known answers.
  *
  *   pcl_symmetry_generate KIND --output DIR [--seed N] [--noise X] [--points N] [--normals]
  *                         [--threads N]
  *
  * writes DIR/scan.pcd (the points a scanner would see) and the ground truth in the detection
  * output format, DIR/symmetry.json and DIR/labels.pcd. KIND is facade, relief, parts or none
  * (docs/generators.md). */

#include "common/app_main.h"

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/generation/generate_scene.h>
#include <pcl_symmetry/io/atomic_file.h>

#include <cstdint>
#include <filesystem>
#include <iostream>
#include <string>
#include <system_error>

namespace {

/** The command line option behind a generator's ParameterError \a message, with its value. */
std::string
optionOf (const std::string& message, const std::string& kind, std::size_t points, double noise)
{
  if (message.find ("num_points") != std::string::npos)
    return "--points " + std::to_string (points);
  if (message.find ("noise") != std::string::npos)
    return "--noise " + std::to_string (noise);
  return kind;
}

} // namespace

int
main (int argc, char** argv)
{
  CLI::App cli{"Generate a synthetic scene with known repeated structure: writes scan.pcd and "
               "the ground truth (symmetry.json, labels.pcd)."};
  std::string kind;
  std::string output;
  std::uint32_t seed = 1;
  double noise = 0.0;
  std::size_t points = 200000;
  bool normals = false;
  int threads = 1;

  std::string kinds;
  for (const std::string& name : pcl_symmetry::sceneKinds ())
    kinds += (kinds.empty () ? "" : ", ") + name;
  cli.add_option ("kind", kind, "Scene kind: " + kinds)
      ->required ()
      ->check (CLI::IsMember (pcl_symmetry::sceneKinds ()));
  cli.add_option ("-o,--output", output, "Output directory (created when missing)")->required ();
  cli.add_option ("--seed", seed, "Random seed (default 1)");
  CLI::Option* noise_option = cli.add_option (
      "--noise", noise,
      "Noise; facade: range std in metres (default 0.003); relief, none: height std as a "
      "fraction of the glyph amplitude (default 0); parts: point std in metres (default 0)");
  cli.add_option ("--points", points, "Number of points wanted (default 200000)")
      ->check (pcl_symmetry::apps::wholeNumber ());
  cli.add_flag ("--normals", normals, "Write scan.pcd with the true normals (PointNormal)");
  pcl_symmetry::apps::addThreadsOption (cli, threads);

  return pcl_symmetry::apps::runApp ("pcl_symmetry_generate", cli, argc, argv, [&] () {
    pcl_symmetry::apps::applyThreads (threads);
    pcl_symmetry::GenerateOptions options;
    options.seed = seed;
    options.num_points = points;
    if (noise_option->count () > 0)
      options.noise = noise;

    // Fail on an unusable output directory before the work, not after it, without creating
    // anything yet: a run that fails leaves no directory behind.
    const std::filesystem::path created = pcl_symmetry::apps::checkOutputDirectory (output);
    std::cout << "Generating a " << kind << " scene (seed " << seed << ", " << points
              << " points wanted)" << std::endl;
    pcl_symmetry::apps::StageTimer timer;
    pcl_symmetry::GeneratedScene scene;
    try {
      scene = pcl_symmetry::generateScene (kind, options);
    }
    catch (const pcl_symmetry::ParameterError& e) {
      throw pcl_symmetry::apps::UsageError (optionOf (e.what (), kind, points, noise) + ": " +
                                            e.what ());
    }
    timer.done (scene.cloud->size ());

    std::cout << "Writing " << output << std::endl;
    pcl_symmetry::GeneratedFiles files;
    try {
      files = pcl_symmetry::writeGeneratedScene (output, scene, normals);
    }
    catch (...) {
      std::error_code error;
      if (!created.empty ())
        std::filesystem::remove_all (created, error);
      throw;
    }
    timer.done (scene.cloud->size ());

    std::cout << "Wrote " << files.scan << " (" << scene.cloud->size () << " points, "
              << (normals ? "PointNormal" : "PointXYZ") << ")\n"
              << "Wrote " << files.symmetry << " (" << scene.truth.instance_sets.size ()
              << " instance sets, " << scene.truth.numInstances () << " instances)\n"
              << "Wrote " << files.labels << "\n";
    for (const auto& set : scene.truth.instance_sets) {
      std::size_t mirrored = 0;
      for (const auto& instance : set.instances)
        mirrored += instance.isReflection () ? 1 : 0;
      std::cout << "  set " << set.id << " " << set.name << ": " << set.instances.size ()
                << " instances (" << mirrored << " mirrored)\n";
    }
    return 0;
  });
}
