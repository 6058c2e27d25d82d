/** \file example_facade_generator.cpp  Generate a scanned building front with its ground truth
  * and print what it contains.
  *
  *   example_facade_generator OUTPUT_DIR [POINTS] [SEED]
  */

#include <pcl_symmetry/generation/facade_generator.h>
#include <pcl_symmetry/generation/generate_scene.h>

#include <cstdint>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>

int
main (int argc, char** argv)
{
  if (argc < 2 || argc > 4) {
    std::cerr << "usage: " << argv[0] << " OUTPUT_DIR [POINTS] [SEED]\n";
    return 2;
  }
  try {
    pcl_symmetry::FacadeParameters parameters;
    if (argc > 2)
      parameters.num_points = std::stoul (argv[2]);
    if (argc > 3)
      parameters.seed = static_cast<std::uint32_t> (std::stoul (argv[3]));
    parameters.range_noise = 0.002; // a good scanner: 2 mm
    parameters.wall_margin = 0.1;   // count 10 cm of wall around each window as the window's

    const pcl_symmetry::GeneratedScene scene = pcl_symmetry::generateFacade (parameters);
    std::cout << scene.cloud->size () << " points\n";
    for (const auto& set : scene.truth.instance_sets) {
      std::cout << "set " << set.id << " (" << set.name << "):\n";
      for (const auto& instance : set.instances)
        std::cout << "  instance " << instance.id << ": " << instance.point_indices.size ()
                  << " points, offset " << instance.transform.block<3, 1> (0, 3).transpose ()
                  << (instance.isReflection () ? ", mirrored" : "") << "\n";
    }

    const pcl_symmetry::GeneratedFiles files =
        pcl_symmetry::writeGeneratedScene (argv[1], scene, /*with_normals=*/true);
    std::cout << "wrote " << files.scan << ", " << files.symmetry << ", " << files.labels << "\n";
  }
  catch (const std::exception& e) {
    std::cerr << argv[0] << ": " << e.what () << "\n";
    return 1;
  }
  return 0;
}
