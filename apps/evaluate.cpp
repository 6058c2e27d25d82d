/** \file evaluate.cpp  pcl_symmetry_evaluate GT_DIR RESULT_DIR: score a detection result
  * against ground truth and print the scores as one line of JSON (docs/evaluation.md). */

#include "common/app_main.h"

#include <pcl_symmetry/evaluation/evaluate_symmetry.h>

#include <iostream>
#include <string>

int
main (int argc, char** argv)
{
  CLI::App cli{"Compare a symmetry detection result with ground truth. Both directories hold "
               "symmetry.json and labels.pcd over the same input cloud. Prints one JSON line: "
               "instance_recall, precision, set_purity, median_transform_error (metres) and "
               "counts; see docs/evaluation.md for the definitions.",
               "pcl_symmetry_evaluate"};
  std::string gt_dir, result_dir;
  pcl_symmetry::EvaluationOptions options;
  cli.add_option ("GT_DIR", gt_dir, "Ground truth directory")->required ();
  cli.add_option ("RESULT_DIR", result_dir, "Result directory to score")->required ();
  cli.add_option ("--min-coverage", options.min_coverage,
                  "Fraction of a true instance's points a predicted instance must hold to find "
                  "it, in (0, 1]")
      ->check (CLI::Validator (
          [] (std::string& value) -> std::string {
            double x = 0.0;
            if (!CLI::detail::lexical_cast (value, x) || !(x > 0.0 && x <= 1.0))
              return "must be a number in (0, 1], got " + value;
            return "";
          },
          "in (0, 1]"))
      ->capture_default_str ();
  cli.add_option ("--min-points", options.min_predicted_points,
                  "Predicted instances with fewer points are left out of the precision")
      ->check (CLI::Validator (
          [] (std::string& value) -> std::string {
            if (value.empty () || value.find_first_not_of ("0123456789") != std::string::npos)
              return "must be a whole number >= 0, got " + value;
            return "";
          },
          "integer >= 0"))
      ->capture_default_str ();

  return pcl_symmetry::apps::runApp ("pcl_symmetry_evaluate", cli, argc, argv, [&] () {
    const pcl_symmetry::EvaluationResult result =
        pcl_symmetry::evaluateDirectories (gt_dir, result_dir, options);
    std::cout << pcl_symmetry::toJson (result) << std::endl;
    return 0;
  });
}
