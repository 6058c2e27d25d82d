/** \file mesh.cpp  pcl_symmetry_mesh: find the repeated parts of a "perfect" triangle mesh
  * (thesis ch. 2.7; docs/mesh_symmetry.md).
  *
  *   pcl_symmetry_mesh INPUT.{stl,off,obj,ply} [--output DIR] [--within-parts] [--seed N] ...
  *
  * writes DIR/face_labels.txt (one global instance id per input face, 0 = none),
  * DIR/instances.ply (the processed mesh, face colours by instance) and DIR/symmetry.json. */

#include "common/app_main.h"
#include "common/output_staging.h"

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/io/atomic_file.h>
#include <pcl_symmetry/io/symmetry_json.h>
#include <pcl_symmetry/mesh/mesh_output.h>
#include <pcl_symmetry/mesh/mesh_symmetry_detector.h>
#include <pcl_symmetry/mesh/triangle_mesh.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

int
main (int argc, char** argv)
{
  const char* const app = "pcl_symmetry_mesh";
  CLI::App cli{"Find repeated parts (rigid and mirrored copies) in a perfect triangle mesh: one "
               "feature per triangle, the mesh connectivity as the feature graph, the RANSAC "
               "subgraph matcher. Writes DIR/face_labels.txt, DIR/instances.ply and "
               "DIR/symmetry.json (docs/mesh_symmetry.md).",
               app};
  std::string input;
  std::string output = "mesh_output";
  pcl_symmetry::MeshSymmetryParameters parameters;
  bool no_retriangulation = false, no_reflections = false, allow_non_manifold = false;
  int threads = 0;
  cli.add_option ("INPUT", input, "Mesh: .stl (ASCII or binary), .off, .obj, .ply")->required ();
  cli.add_option ("-o,--output", output, "Output directory, created when missing")
      ->capture_default_str ();
  cli.add_flag ("--within-parts,--teeth", parameters.within_parts,
                "Report the repetition inside parts too (the teeth of a gear): the matcher's "
                "instances as found, instead of whole parts");
  cli.add_flag ("--no-retriangulation", no_retriangulation,
                "Keep the input triangulation of planar polygons");
  cli.add_flag ("--no-reflections", no_reflections, "Do not look for mirrored copies");
  cli.add_flag ("--allow-non-manifold", allow_non_manifold,
                "Accept edges shared by more than two triangles (they join nothing)");
  cli.add_option ("--exact-tolerance", parameters.exact_tolerance,
                  "Distance under which points coincide, relative to the bounding box diagonal")
      ->check (pcl_symmetry::apps::finitePositive ())
      ->capture_default_str ();
  cli.add_option ("--planar-angle", parameters.planar_angle_deg,
                  "Angle (degrees) under which adjacent triangles are coplanar")
      ->check (pcl_symmetry::apps::finitePositive () & CLI::Range (0.0, 90.0))
      ->capture_default_str ();
  cli.add_option ("--min-triangles", parameters.min_triangles, "Smallest instance, in triangles")
      ->check (CLI::Range (2, 1 << 30))
      ->capture_default_str ();
  cli.add_option ("--iterations", parameters.iterations, "RANSAC iterations of the matcher")
      ->check (CLI::Range (1, 10000))
      ->capture_default_str ();
  cli.add_option ("--seed", parameters.seed, "Random seed of the matcher")->capture_default_str ();
  pcl_symmetry::apps::addThreadsOption (cli, threads);

  return pcl_symmetry::apps::runApp (app, cli, argc, argv, [&] () {
    parameters.retriangulate_planar = !no_retriangulation;
    parameters.allow_reflections = !no_reflections;
    parameters.require_manifold = !allow_non_manifold;
    parameters.threads = static_cast<unsigned> (threads > 0 ? threads : 0);
    pcl_symmetry::MeshSymmetryDetector detector;
    detector.setParameters (parameters);
    const fs::path created_root = pcl_symmetry::apps::checkOutputDirectory (output);
    const std::vector<std::string> names = {"face_labels.txt", "instances.ply", "symmetry.json"};
    pcl_symmetry::apps::checkOutputTargets (output, names);
    for (const std::string& name : names)
      pcl_symmetry::checkNotSameFile (input, (fs::path (output) / name).string ());

    pcl_symmetry::apps::StageTimer timer;
    const pcl_symmetry::TriangleMesh mesh = pcl_symmetry::readTriangleMesh (input);
    std::cout << "Input: " << input << "\nRead ";
    timer.done (mesh.num_input_faces);
    std::cout << "Mesh: " << mesh.vertices.size () << " vertices, " << mesh.num_input_faces
              << " faces (" << mesh.triangles.size () << " triangles)" << std::endl;

    pcl_symmetry::MeshSymmetryResult result;
    pcl_symmetry::apps::stopGentlyOnInterrupt ();
    detector.setCancelCallback (pcl_symmetry::apps::interrupted);
    {
      pcl_symmetry::apps::LibraryLog log;
      result = detector.detect (mesh);
      const std::string messages = log.release ();
      if (pcl_symmetry::apps::interrupted ())
        return pcl_symmetry::apps::reportInterrupted (app, output);
      if (!result.success)
        throw pcl_symmetry::InputError (input + ": " + result.error);
      std::cerr << messages;
    }
    std::cout << "Detected ";
    timer.done (mesh.num_input_faces);
    for (const auto& [stage, ms] : result.symmetry.timings_ms) {
      std::string label = "  " + stage;
      label.resize (std::max<std::size_t> (label.size (), 26), ' ');
      std::printf ("%s%.1f ms\n", label.c_str (), ms);
    }
    std::printf ("Welded %zu vertices; %zu planar polygons retriangulated; %zu triangles, %zu "
                 "graph edges\n",
                 result.welded_vertices, result.planar_polygons,
                 result.processed.triangles.size (), result.graph_edges);
    std::size_t labelled = 0;
    for (const std::uint32_t label : result.face_labels)
      labelled += label != 0u;
    std::printf ("Found %zu instance sets, %zu instances; %zu of %zu faces in an instance\n",
                 result.symmetry.instance_sets.size (), result.symmetry.numInstances (), labelled,
                 result.face_labels.size ());
    for (std::size_t s = 0; s < result.symmetry.instance_sets.size (); ++s) {
      const auto& set = result.symmetry.instance_sets[s];
      std::size_t mirrored = 0;
      std::string faces;
      for (std::size_t i = 0; i < set.instances.size (); ++i) {
        mirrored += set.instances[i].isReflection ();
        if (i < 12)
          faces += (faces.empty () ? "" : " ") + std::to_string (set.instances[i].point_indices.size ());
        else if (i == 12)
          faces += " ...";
      }
      std::printf ("  set %d: %zu instances (%zu mirrored), faces: %s; max vertex error %.3g\n",
                   set.id, set.instances.size (), mirrored, faces.c_str (),
                   result.max_vertex_error[s]);
    }
    std::fflush (stdout);

    timer = pcl_symmetry::apps::StageTimer ();
    // All three files, or none: staged, then committed with one rename.
    pcl_symmetry::SymmetrySet symmetry = result.symmetry;
    symmetry.producer = app;
    pcl_symmetry::apps::OutputStaging staging (output, created_root, app);
    staging.write ([&] () {
      pcl_symmetry::writeFaceLabels (staging.path ("face_labels.txt"), result.face_labels);
      pcl_symmetry::writeInstancesMeshPly (staging.path ("instances.ply"), result.processed,
                                           result.triangle_labels, symmetry);
      pcl_symmetry::writeSymmetryFile (staging.path ("symmetry.json"), symmetry, true);
    });
    // The last moment to stop without a trace; once committed, the new result stands.
    if (pcl_symmetry::apps::interrupted ())
      return pcl_symmetry::apps::reportInterrupted (app, output);
    staging.commit (names);
    std::cout << "Wrote " << output << " ";
    timer.done (mesh.num_input_faces);
    return 0;
  });
}
