#include "common/app_main.h"

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/io/atomic_file.h>

#include <omp.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>
#include <system_error>

namespace fs = std::filesystem;

namespace pcl_symmetry {
namespace apps {

namespace {

/** The line a Ctrl-C ends an app with, prepared before any signal can come. */
char g_interrupt_message[256];
std::size_t g_interrupt_length = 0;
/** The app's own stderr (LibraryLog redirects STDERR_FILENO while it captures). */
int g_interrupt_stderr = STDERR_FILENO;

/** SIGINT / SIGTERM: no partial file left (the atomic writes' temporaries removed), one line,
  * exit 130. Async-signal-safe. */
void
onInterrupt (int)
{
  removePendingTemporaryFiles ();
  const ssize_t written = ::write (g_interrupt_stderr, g_interrupt_message, g_interrupt_length);
  (void) written;
  ::_exit (130);
}

/** Set by the first SIGINT / SIGTERM after stopGentlyOnInterrupt (). */
volatile std::sig_atomic_t g_interrupted = 0;

/** The gentle handler: the first signal sets the flag, the next stops at once. */
void
onInterruptGently (int signal)
{
  if (g_interrupted)
    onInterrupt (signal);
  g_interrupted = 1;
}

void
installInterruptHandler (void (*handler) (int))
{
  struct sigaction action = {};
  action.sa_handler = handler;
  sigemptyset (&action.sa_mask);
  ::sigaction (SIGINT, &action, nullptr);
  ::sigaction (SIGTERM, &action, nullptr);
}

void
stopCleanlyOnInterrupt (const std::string& app_name)
{
  const std::string message = app_name + ": interrupted: stopped, no partial file left\n";
  g_interrupt_length = std::min (message.size (), sizeof (g_interrupt_message));
  std::memcpy (g_interrupt_message, message.data (), g_interrupt_length);
  const int own_stderr = ::dup (STDERR_FILENO);
  if (own_stderr >= 0)
    g_interrupt_stderr = own_stderr;
  installInterruptHandler (onInterrupt);
}

} // namespace

void
stopGentlyOnInterrupt ()
{
  installInterruptHandler (onInterruptGently);
}

bool
interrupted ()
{
  return g_interrupted != 0;
}

int
reportInterrupted (const std::string& app_name, const std::string& output)
{
  std::cerr << app_name << ": interrupted: nothing written (" << output
            << " keeps what it held)" << std::endl;
  return 130;
}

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
  stopCleanlyOnInterrupt (app_name);
  try {
    return body ();
  }
  catch (const UsageError& e) {
    std::cerr << app_name << ": error: " << e.what () << " (see --help)\n";
    return 2;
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

CLI::Validator
finitePositive ()
{
  return CLI::Validator (
      [] (std::string& value) -> std::string {
        double x = 0.0;
        if (!CLI::detail::lexical_cast (value, x) || !std::isfinite (x) || !(x > 0.0))
          return "must be a finite number > 0, got " + value;
        return "";
      },
      "FLOAT > 0");
}

CLI::Validator
wholeNumber ()
{
  return CLI::Validator (
      [] (std::string& value) -> std::string {
        if (value.empty () || value.find_first_not_of ("0123456789") != std::string::npos)
          return "must be a whole number >= 0, got " + value;
        return "";
      },
      "UINT");
}

fs::path
checkOutputDirectory (const std::string& dir)
{
  if (dir.empty ())
    throw OutputError ("(empty output directory): no directory given");
  std::error_code error;
  const fs::file_status status = fs::status (dir, error);
  if (fs::exists (status)) {
    if (!fs::is_directory (status))
      throw OutputError (dir + ": exists and is not a directory");
    if (::access (dir.c_str (), W_OK | X_OK) != 0)
      throw OutputError (dir + ": output directory is not writable (" + std::strerror (errno) +
                         ")");
    return {};
  }
  // The nearest existing ancestor must be a writable directory.
  fs::path missing = fs::absolute (dir).lexically_normal ();
  if (!missing.has_filename ())
    missing = missing.parent_path ();
  fs::path parent = missing.parent_path ();
  while (!fs::exists (parent, error) && parent.has_relative_path ()) {
    missing = parent;
    parent = parent.parent_path ();
  }
  if (!fs::is_directory (parent, error))
    throw OutputError (dir + ": cannot create the output directory (" + parent.string () +
                       " is not a directory)");
  if (::access (parent.c_str (), W_OK | X_OK) != 0)
    throw OutputError (dir + ": cannot create the output directory (" + parent.string () + ": " +
                       std::strerror (errno) + ")");
  return missing;
}

LibraryLog::LibraryLog ()
{
  std::fflush (stderr);
  capture_ = std::tmpfile ();
  if (!capture_)
    return;  // nothing captured: the messages go to stderr as before
  saved_stderr_ = ::dup (STDERR_FILENO);
  if (saved_stderr_ < 0 || ::dup2 (::fileno (capture_), STDERR_FILENO) < 0) {
    if (saved_stderr_ >= 0)
      ::close (saved_stderr_);
    saved_stderr_ = -1;
    std::fclose (capture_);
    capture_ = nullptr;
  }
}

LibraryLog::~LibraryLog ()
{
  if (capture_)
    std::cerr << release ();
}

std::string
LibraryLog::release ()
{
  if (!capture_)
    return "";
  std::cerr.flush ();
  std::fflush (stderr);
  ::dup2 (saved_stderr_, STDERR_FILENO);
  ::close (saved_stderr_);
  saved_stderr_ = -1;
  std::string text;
  std::rewind (capture_);
  char buffer[4096];
  for (std::size_t n; (n = std::fread (buffer, 1, sizeof (buffer), capture_)) > 0;)
    text.append (buffer, n);
  std::fclose (capture_);
  capture_ = nullptr;
  return text;
}

std::string
LibraryLog::reason (const std::string& log)
{
  std::string joined;
  std::size_t start = 0;
  while (start < log.size ()) {
    std::size_t end = log.find ('\n', start);
    if (end == std::string::npos)
      end = log.size ();
    std::string line = log.substr (start, end - start);
    start = end + 1;
    if (!line.empty () && line[0] == '[') {
      const std::size_t close = line.find ("] ");
      if (close != std::string::npos)
        line.erase (0, close + 2);
    }
    while (!line.empty () && (line.back () == '\r' || line.back () == ' '))
      line.pop_back ();
    if (!line.empty ())
      joined += (joined.empty () ? "" : "; ") + line;
  }
  return joined.empty () ? "(no reason logged)" : joined;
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
