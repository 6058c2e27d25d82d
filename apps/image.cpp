/** \file image.cpp  pcl_symmetry_image: find the repeated, rotated and mirrored sub-images of
  * a bitmap (thesis ch. 2.7; docs/image_symmetry.md).
  *
  *   pcl_symmetry_image INPUT.{png,jpg} [--output DIR] [--seed N] [--no-reflections] ...
  *   pcl_symmetry_image --demo circuit [--demo-seed N] [--output DIR]
  *
  * writes DIR/labels.png (16-bit grey, the pixel's global instance id, 0 = none),
  * DIR/instances.png (one colour per instance), DIR/overlay.png (the input with the instances
  * outlined) and DIR/symmetry.json (2D motions embedded as 4x4 matrices). */

#include "common/app_main.h"
#include "common/output_staging.h"

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/evaluation/image_instance_evaluation.h>
#include <pcl_symmetry/generation/circuit_image.h>
#include <pcl_symmetry/image/image_io.h>
#include <pcl_symmetry/image/image_output.h>
#include <pcl_symmetry/image/image_symmetry_detector.h>
#include <pcl_symmetry/io/atomic_file.h>
#include <pcl_symmetry/io/symmetry_json.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

int
main (int argc, char** argv)
{
  const char* const app = "pcl_symmetry_image";
  CLI::App cli{"Find repeated sub-images (symbols, characters), also quarter-turned and "
               "mirrored, in a PNG or JPEG image: Harris corners with colour ring histograms, "
               "the RANSAC subgraph matcher of the point clouds, region growing on the pixel "
               "grid. Writes DIR/labels.png, DIR/instances.png, DIR/overlay.png and "
               "DIR/symmetry.json (docs/image_symmetry.md).",
               app};
  std::string input;
  std::string output = "image_output";
  std::string demo;
  pcl_symmetry::ImageSymmetryParameters parameters;
  bool no_reflections = false, no_snap = false;
  int threads = 0;
  cli.add_option ("INPUT", input, "Image: .png (8 or 16 bit, grey or colour) or .jpg/.jpeg");
  cli.add_option ("--demo", demo,
                  "Run on a built-in generated scene instead of INPUT and score the result "
                  "against its truth (also written: DIR/input.png)")
      ->check (CLI::IsMember ({"circuit"}));
  std::uint32_t demo_seed = 1;
  cli.add_option ("--demo-seed", demo_seed, "Seed of the generated --demo scene")
      ->capture_default_str ();
  cli.add_option ("-o,--output", output, "Output directory, created when missing")
      ->capture_default_str ();
  cli.add_flag ("--no-reflections", no_reflections, "Do not look for mirrored copies");
  cli.add_flag ("--no-snap", no_snap,
                "Keep the fitted motions instead of snapping them to quarter turns and whole "
                "pixels");
  cli.add_option ("--descriptor-radius", parameters.descriptor.radius,
                  "Radius (pixels) of the colour histogram disc around a corner")
      ->check (pcl_symmetry::apps::finitePositive () & CLI::Range (1.0, 100.0))
      ->capture_default_str ();
  cli.add_option ("--rings", parameters.descriptor.rings,
                  "Concentric rings of the colour histogram (1 = the plain disc histogram)")
      ->check (CLI::Range (1, 16))
      ->capture_default_str ();
  cli.add_option ("--position-tolerance", parameters.position_tolerance,
                  "Largest distance (pixels) between corresponding corners")
      ->check (pcl_symmetry::apps::finitePositive () & CLI::Range (0.01, 100.0))
      ->capture_default_str ();
  cli.add_option ("--descriptor-tolerance", parameters.descriptor_tolerance,
                  "Largest L2 distance between corresponding corners' histograms")
      ->check (pcl_symmetry::apps::finitePositive ())
      ->capture_default_str ();
  cli.add_option ("--colour-tolerance", parameters.colour_tolerance,
                  "Largest channel difference (0-255) of pixels that agree")
      ->check (CLI::Range (0, 255))
      ->capture_default_str ();
  cli.add_option ("--background-margin", parameters.background_margin,
                  "Background pixels join an instance only this close (pixels) to its "
                  "drawing; -1: no limit")
      ->check (CLI::Range (-1, 1000))
      ->capture_default_str ();
  cli.add_option ("--iterations", parameters.iterations, "RANSAC iterations of the matcher")
      ->check (CLI::Range (1, 10000))
      ->capture_default_str ();
  cli.add_option ("--passes", parameters.passes,
                  "Matching passes: the next runs on the corners no instance took")
      ->check (CLI::Range (1, 100))
      ->capture_default_str ();
  cli.add_option ("--seed", parameters.seed, "Random seed of the matcher")->capture_default_str ();
  pcl_symmetry::apps::addThreadsOption (cli, threads);

  return pcl_symmetry::apps::runApp (app, cli, argc, argv, [&] () {
    if (input.empty () == demo.empty ())
      throw pcl_symmetry::apps::UsageError (demo.empty () ? "INPUT is required (or --demo circuit)"
                                                            : "give INPUT or --demo, not both");
    parameters.allow_reflections = !no_reflections;
    parameters.snap_to_pixel_grid = !no_snap;
    parameters.threads = static_cast<unsigned> (threads > 0 ? threads : 0);
    pcl_symmetry::ImageSymmetryDetector detector;
    detector.setParameters (parameters);

    const fs::path created_root = pcl_symmetry::apps::checkOutputDirectory (output);
    std::vector<std::string> names = {"labels.png", "instances.png", "overlay.png",
                                      "symmetry.json"};
    if (!demo.empty ())
      names.push_back ("input.png");
    pcl_symmetry::apps::checkOutputTargets (output, names);
    if (!input.empty ())
      for (const std::string& name : names)
        pcl_symmetry::checkNotSameFile (input, (fs::path (output) / name).string ());

    pcl_symmetry::apps::StageTimer timer;
    pcl_symmetry::CircuitImage circuit;
    pcl_symmetry::RgbImage image;
    if (demo.empty ()) {
      image = pcl_symmetry::readImage (input);
      std::cout << "Input: " << input << "\nRead ";
    }
    else {
      pcl_symmetry::CircuitImageParameters scene;
      scene.seed = demo_seed;
      circuit = pcl_symmetry::generateCircuitImage (scene);
      image = circuit.image;
      input = "demo circuit";
      std::cout << "Input: the generated circuit diagram (" << circuit.stamps.size ()
                << " stamped symbols of " << circuit.symbol_names.size () << " types)\nGenerated ";
    }
    timer.done (image.size ());
    std::cout << "Image: " << image.width << " x " << image.height << " pixels" << std::endl;

    pcl_symmetry::ImageSymmetryResult result;
    pcl_symmetry::apps::stopGentlyOnInterrupt ();
    detector.setCancelCallback (pcl_symmetry::apps::interrupted);
    {
      pcl_symmetry::apps::LibraryLog log;
      result = detector.detect (image);
      const std::string messages = log.release ();
      if (pcl_symmetry::apps::interrupted ())
        return pcl_symmetry::apps::reportInterrupted (app, output);
      if (!result.success)
        throw pcl_symmetry::InputError (input + ": " + result.error);
      std::cerr << messages;
    }
    std::cout << "Detected ";
    timer.done (image.size ());
    for (const auto& [stage, ms] : result.symmetry.timings_ms) {
      std::string label = "  " + stage;
      label.resize (std::max<std::size_t> (label.size (), 26), ' ');
      std::printf ("%s%.1f ms\n", label.c_str (), ms);
    }
    std::size_t labelled = 0;
    for (const std::uint32_t label : result.pixel_labels)
      labelled += label != 0u;
    std::printf ("%zu corners, %zu graph edges\nFound %zu instance sets, %zu instances; %zu of "
                 "%zu pixels in an instance\n",
                 result.corners.size (), result.graph_edges,
                 result.symmetry.instance_sets.size (), result.symmetry.numInstances (), labelled,
                 result.pixel_labels.size ());
    for (const auto& set : result.symmetry.instance_sets) {
      std::size_t mirrored = 0;
      for (const auto& instance : set.instances)
        mirrored += instance.isReflection ();
      std::printf ("  set %d: %zu instances (%zu mirrored), %zu pixels each at most\n", set.id,
                   set.instances.size (), mirrored, set.instances.front ().point_indices.size ());
    }
    if (!demo.empty ()) {
      std::vector<std::uint32_t> set_of_instance (result.symmetry.numInstances () + 1, 0);
      for (const auto& set : result.symmetry.instance_sets)
        for (const auto& instance : set.instances)
          set_of_instance[static_cast<std::size_t> (instance.id)] =
              static_cast<std::uint32_t> (set.id);
      const pcl_symmetry::ImageInstanceScore score =
          pcl_symmetry::evaluateImageInstances (circuit, result.pixel_labels, set_of_instance);
      std::cout << "Against the truth: " << score.summary () << std::endl;
    }
    std::fflush (stdout);

    timer = pcl_symmetry::apps::StageTimer ();
    // All files, or none: staged, then committed with one rename.
    pcl_symmetry::SymmetrySet symmetry = result.symmetry;
    symmetry.producer = demo.empty () ? app : std::string (app) + " --demo " + demo;
    pcl_symmetry::apps::OutputStaging staging (output, created_root, app);
    staging.write ([&] () {
      pcl_symmetry::writeGrey16Png (
          staging.path ("labels.png"),
          pcl_symmetry::labelImage (result.pixel_labels, image.width, image.height));
      pcl_symmetry::writePng (staging.path ("instances.png"),
                              pcl_symmetry::instancesImage (image, result.pixel_labels, symmetry));
      pcl_symmetry::writePng (staging.path ("overlay.png"),
                              pcl_symmetry::overlayImage (image, result.pixel_labels, symmetry));
      pcl_symmetry::writeSymmetryFile (staging.path ("symmetry.json"), symmetry, true);
      if (!demo.empty ())
        pcl_symmetry::writePng (staging.path ("input.png"), image);
    });
    // The last moment to stop without a trace; once committed, the new result stands.
    if (pcl_symmetry::apps::interrupted ())
      return pcl_symmetry::apps::reportInterrupted (app, output);
    staging.commit (names);
    std::cout << "Wrote " << output << " ";
    timer.done (image.size ());
    return 0;
  });
}
