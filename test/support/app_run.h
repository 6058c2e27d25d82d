#pragma once

/** \file app_run.h  Running a command line app from a test, as a user runs it: the exit code
  * and what it printed, plus small file helpers the app tests share. */

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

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
