#include "common/app_main.h"

#include <omp.h>

#include <cstdio>
#include <exception>
#include <iostream>

namespace pcl_symmetry {
namespace apps {

int
runApp (const std::string& app_name, CLI::App& cli, int argc, char** argv,
        const std::function<int ()>& body)
{
  try {
    cli.parse (argc, argv);
  }
  catch (const CLI::CallForHelp& e) {
    return cli.exit (e);
  }
  catch (const CLI::CallForAllHelp& e) {
    return cli.exit (e);
  }
  catch (const CLI::ParseError& e) {
    std::cerr << app_name << ": error: " << e.what () << " (see --help)\n";
    return 2;
  }
  try {
    return body ();
  }
  catch (const std::exception& e) {
    std::cerr << app_name << ": error: " << e.what () << "\n";
    return 1;
  }
}

void
addThreadsOption (CLI::App& cli, int& threads)
{
  threads = omp_get_max_threads ();
  cli.add_option ("--threads", threads, "Worker threads (1..256; default: all cores)")
      ->check (CLI::Range (1, 256));
}

void
applyThreads (int threads)
{
  omp_set_num_threads (threads);
}

double
StageTimer::elapsedMs () const
{
  return std::chrono::duration<double, std::milli> (std::chrono::steady_clock::now () - start_)
      .count ();
}

void
StageTimer::done (std::size_t num_points)
{
  std::printf ("[done, %.1f ms : %zu points]\n", elapsedMs (), num_points);
  std::fflush (stdout);
  start_ = std::chrono::steady_clock::now ();
}

} // namespace apps
} // namespace pcl_symmetry
