/** \file example_evaluate_symmetry.cpp  Score a detection result against ground truth.
  *
  *   example_evaluate_symmetry GT_DIR RESULT_DIR
  *
  * Both directories hold symmetry.json and labels.pcd (see readDetectionOutput ()). */

#include <pcl_symmetry/evaluation/evaluate_symmetry.h>

#include <exception>
#include <iostream>

int
main (int argc, char** argv)
{
  if (argc != 3) {
    std::cerr << "usage: " << argv[0] << " GT_DIR RESULT_DIR\n";
    return 2;
  }
  try {
    pcl_symmetry::EvaluationOptions options;
    options.min_coverage = 0.5;          // a prediction must hold half of a true instance
    options.min_predicted_points = 100;  // smaller predictions do not count for precision
    const pcl_symmetry::EvaluationResult result =
        pcl_symmetry::evaluateDirectories (argv[1], argv[2], options);

    std::cout << "found " << result.found << " of " << result.true_instances
              << " true instances (recall " << result.instance_recall << ")\n"
              << "precision " << result.precision << " over "
              << result.predicted_instances_counted << " predicted instances\n"
              << "set purity " << result.set_purity << "\n";
    if (result.has_transform_error)
      std::cout << "median transform error " << result.median_transform_error << " m over "
                << result.transform_pairs << " instance pairs\n";
    for (const pcl_symmetry::InstanceMatch& match : result.matches)
      std::cout << "  true " << match.true_id << " -> predicted " << match.predicted_id << " ("
                << 100.0 * match.coverage << " % covered)\n";
    std::cout << pcl_symmetry::toJson (result) << std::endl;
  }
  catch (const std::exception& e) {
    std::cerr << argv[0] << ": error: " << e.what () << "\n";
    return 1;
  }
  return 0;
}
