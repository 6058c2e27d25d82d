#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/io/output_commit.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <unistd.h>
#include <vector>

namespace fs = std::filesystem;

namespace pcl_symmetry {

namespace {

/** fsync a directory, so that the renames in it survive a power loss (a SIGKILL needs no
  * sync: the kernel completes every rename it has begun). Best effort. */
void
syncDirectory (const fs::path& dir)
{
  const int fd = ::open (dir.c_str (), O_RDONLY | O_DIRECTORY);
  if (fd >= 0) {
    ::fsync (fd);
    ::close (fd);
  }
}

/** The regular files under \a folder, in a fixed (sorted) order. */
std::vector<fs::path>
filesUnder (const fs::path& folder)
{
  std::vector<fs::path> files;
  std::error_code error;
  for (fs::recursive_directory_iterator it (folder, error), end; !error && it != end;
       it.increment (error))
    if (it->is_regular_file (error))
      files.push_back (it->path ());
  std::sort (files.begin (), files.end ());
  return files;
}

} // namespace

bool
finishInterruptedCommit (const std::string& dir)
{
  const fs::path journal = fs::path (dir) / kCommitFolder;
  std::error_code error;
  if (!fs::is_directory (journal, error))
    return false;
  for (const fs::path& file : filesUnder (journal)) {
    const fs::path target = fs::path (dir) / fs::relative (file, journal, error);
    fs::create_directories (target.parent_path (), error);
    if (std::rename (file.c_str (), target.c_str ()) != 0)
      throw OutputError (target.string () + ": cannot move the result of an interrupted write "
                                            "into place (" + std::strerror (errno) + ")");
  }
  syncDirectory (dir);
  fs::remove_all (journal, error);
  if (error)
    throw OutputError (journal.string () + ": cannot remove it (" + error.message () + ")");
  return true;
}

void
finishInterruptedCommitBeforeReading (const std::string& dir)
{
  try {
    finishInterruptedCommit (dir);
  }
  catch (const OutputError& e) {
    throw InputError (dir + ": holds an interrupted write that cannot be finished: " + e.what ());
  }
}

void
commitStagedOutputs (const std::string& dir, const std::string& staging)
{
  finishInterruptedCommit (dir);
  syncDirectory (staging);
  const fs::path journal = fs::path (dir) / kCommitFolder;
  if (std::rename (staging.c_str (), journal.c_str ()) != 0)
    throw OutputError (dir + ": cannot commit the new result (" + std::strerror (errno) + ")");
  syncDirectory (dir);
  // The commit point is behind us: from here on the new result is the result.
  finishInterruptedCommit (dir);
}

} // namespace pcl_symmetry
