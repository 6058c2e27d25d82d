#pragma once

/** \file app_run.h  Running a command line app from a test, as a user runs it: the exit code
  * and what it printed, plus small file helpers the app tests share. */

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace pcl_symmetry {
namespace test {

struct AppRun
{
  int exit_code = -1;
  std::string out;
  std::string err;
};

/** \a text quoted for a POSIX shell. */
inline std::string
shellQuoted (const std::string& text)
{
  std::string result = "'";
  for (const char c : text)
    result += (c == '\'') ? std::string ("'\\''") : std::string (1, c);
  return result + "'";
}

/** The bytes of \a path (empty when it cannot be read). */
inline std::string
readBytes (const std::string& path)
{
  std::ifstream file (path, std::ios::binary);
  std::ostringstream contents;
  contents << file.rdbuf ();
  return contents.str ();
}

/** Run \a command (a shell command line, arguments quoted) with stdin from /dev/null,
  * capturing stdout and stderr in files of \a capture_dir. */
inline AppRun
runCommand (const std::string& command, const std::string& capture_dir)
{
  namespace fs = std::filesystem;
  const std::string out = (fs::path (capture_dir) / "stdout.txt").string ();
  const std::string err = (fs::path (capture_dir) / "stderr.txt").string ();
  const std::string line =
      command + " < /dev/null > " + shellQuoted (out) + " 2> " + shellQuoted (err);
  const int status = std::system (line.c_str ());
  AppRun run;
  run.exit_code = (status != -1 && WIFEXITED (status)) ? WEXITSTATUS (status) : -1;
  run.out = readBytes (out);
  run.err = readBytes (err);
  return run;
}

/** Start \a argv (the app's path, then its arguments) with stdout and stderr in files of
  * \a capture_dir; once its stdout holds \a cue (waiting at most 60 s), and \a delay_ms later,
  * send it SIGINT, as Ctrl-C does; wait for it. \return the run, exit_code -1 when a signal
  * ended it instead of an exit. */
inline AppRun
interruptOnceItPrints (const std::vector<std::string>& argv, const std::string& capture_dir,
                       const std::string& cue, int delay_ms)
{
  namespace fs = std::filesystem;
  const std::string out = (fs::path (capture_dir) / "stdout.txt").string ();
  const std::string err = (fs::path (capture_dir) / "stderr.txt").string ();
  AppRun run;
  const pid_t child = ::fork ();
  if (child < 0)
    return run;
  if (child == 0) {
    const int out_fd = ::open (out.c_str (), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err_fd = ::open (err.c_str (), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int in_fd = ::open ("/dev/null", O_RDONLY);
    if (out_fd < 0 || err_fd < 0 || in_fd < 0)
      ::_exit (126);
    ::dup2 (in_fd, 0);
    ::dup2 (out_fd, 1);
    ::dup2 (err_fd, 2);
    std::vector<char*> args;
    for (const std::string& a : argv)
      args.push_back (const_cast<char*> (a.c_str ()));
    args.push_back (nullptr);
    ::execv (args.front (), args.data ());
    ::_exit (127);
  }
  for (int i = 0; i < 1200 && readBytes (out).find (cue) == std::string::npos; ++i)
    ::usleep (50000);
  ::usleep (static_cast<useconds_t> (delay_ms) * 1000);
  ::kill (child, SIGINT);
  int status = 0;
  ::waitpid (child, &status, 0);
  run.exit_code = WIFEXITED (status) ? WEXITSTATUS (status) : -1;
  run.out = readBytes (out);
  run.err = readBytes (err);
  return run;
}

/** The names of the entries of \a dir, hidden ones included, sorted. */
inline std::vector<std::string>
entriesOf (const std::string& dir)
{
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator (dir))
    names.push_back (entry.path ().filename ().string ());
  std::sort (names.begin (), names.end ());
  return names;
}

/** Points (width x height) in the header of the PCD file \a path; -1 when unreadable. */
inline std::size_t
pcdPoints (const std::string& path)
{
  pcl::PCLPointCloud2 header;
  pcl::PCDReader reader;
  if (reader.readHeader (path, header) != 0)
    return static_cast<std::size_t> (-1);
  return static_cast<std::size_t> (header.width) * header.height;
}

} // namespace test
} // namespace pcl_symmetry
