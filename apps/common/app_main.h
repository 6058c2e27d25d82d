#pragma once

/** \file app_main.h  What every pcl_symmetry_* app shares: turning failures into one-line
  * errors with a non-zero exit, the --threads knob, and PCL-style "[done, X ms : N points]"
  * timing lines. */

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstddef>
#include <functional>
#include <string>

namespace pcl_symmetry {
namespace apps {

/** Run \a body, mapping CLI parse results and exceptions to exit codes: 0 on success, 2 for a
  * bad command line, 1 for any other failure, printing "<app>: error: <message>" to stderr. */
int
runApp (const std::string& app_name, CLI::App& cli, int argc, char** argv,
        const std::function<int ()>& body);

/** Add the --threads option (default: all cores), validated to 1..256, and apply it to
  * OpenMP when the command line has been parsed. */
void
addThreadsOption (CLI::App& cli, int& threads);

/** Apply a thread count chosen with addThreadsOption(). */
void
applyThreads (int threads);

/** Wall-clock timer printing PCL tool style lines: "[done, 12.3 ms : 4000 points]". */
class StageTimer
{
public:
  StageTimer () : start_ (std::chrono::steady_clock::now ()) {}
  double
  elapsedMs () const;
  /** Print "[done, X ms : N points]" to stdout and restart. */
  void
  done (std::size_t num_points);

private:
  std::chrono::steady_clock::time_point start_;
};

} // namespace apps
} // namespace pcl_symmetry
