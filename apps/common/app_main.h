#pragma once

/** \file app_main.h  What every pcl_symmetry_* app shares: turning failures into one-line
  * errors with a non-zero exit, the --threads knob, and PCL-style "[done, X ms : N points]"
  * timing lines. */

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>

namespace pcl_symmetry {
namespace apps {

/** A command line value the parser accepted but the work refuses (a --points the generator
  * cannot make): runApp () reports it like a parse error, with exit code 2. The message names
  * the option and its value. */
class UsageError : public std::runtime_error
{
public:
  explicit UsageError (const std::string& what) : std::runtime_error (what) {}
};

/** Run \a body, mapping CLI parse results and exceptions to exit codes: 0 on success, 2 for a
  * bad command line (a CLI11 parse error or a UsageError), 1 for any other failure, printing
  * "<app>: error: <message>" to stderr. While \a body runs, Ctrl-C (SIGINT) or SIGTERM
  * removes the temporary files of the atomic writes in progress, prints "<app>: interrupted:
  * ..." and exits with 130: no partial file is left (stopGentlyOnInterrupt () lets a run
  * stop at its next check instead). */
int
runApp (const std::string& app_name, CLI::App& cli, int argc, char** argv,
        const std::function<int ()>& body);

/** From now on, the first Ctrl-C (SIGINT) or SIGTERM only sets the flag interrupted ()
  * reports: the run checks it between its stages and in the library's cancel callbacks, and
  * unwinds, removing its staging folder, having written nothing. A second one stops at once,
  * as under runApp (). For the apps whose long stages can be cancelled. */
void
stopGentlyOnInterrupt ();

/** \return whether Ctrl-C or SIGTERM came since stopGentlyOnInterrupt (). */
bool
interrupted ();

/** Print the line an interrupted run ends with, "<app>: interrupted: nothing written (<output>
  * keeps what it held)"; \return its exit code, 130 (128 + SIGINT). */
int
reportInterrupted (const std::string& app_name, const std::string& output);

/** Add the --threads option (default: all cores), validated to 1..256, and apply it to
  * OpenMP when the command line has been parsed. */
void
addThreadsOption (CLI::App& cli, int& threads);

/** Apply a thread count chosen with addThreadsOption(). */
void
applyThreads (int threads);

/** A CLI11 check for lengths and tolerances: a finite number > 0 (CLI::PositiveNumber lets
  * nan and inf through). */
CLI::Validator
finitePositive ();

/** A CLI11 check for counts: digits only (an unsigned option would take "-5" as 2^64 - 5). */
CLI::Validator
wholeNumber ();

/** Checks, before any work, that \a dir can become an output directory, without creating
  * anything. \return the topmost directory the run will have to create (empty when \a dir
  * exists): what to remove when writing fails.
  * \throws pcl_symmetry::OutputError naming \a dir. */
std::filesystem::path
checkOutputDirectory (const std::string& dir);

/** Captures what the library logs on stderr (PCL_ERROR, PCL_WARN) while it lives, so that an
  * app can fold the reason of a failed call into its one-line error:
  * \code
  * LibraryLog log;
  * const CompressionResult result = compressor.compress ();
  * const std::string messages = log.release ();
  * if (!result.success)
  *   throw InputError (input + ": cannot compress: " + LibraryLog::reason (messages));
  * std::cerr << messages;  // a successful call's warnings stay visible
  * \endcode
  * Destroyed without release () (an exception), it prints what it captured. */
class LibraryLog
{
public:
  LibraryLog ();
  ~LibraryLog ();
  LibraryLog (const LibraryLog&) = delete;
  LibraryLog&
  operator= (const LibraryLog&) = delete;

  /** Stop capturing. \return the captured text. */
  std::string
  release ();

  /** The lines of \a log as one line: PCL's "[class::method] " prefixes dropped, joined by
    * "; "; "(no reason logged)" when \a log is empty. */
  static std::string
  reason (const std::string& log);

private:
  int saved_stderr_ = -1;
  std::FILE* capture_ = nullptr;
};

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
