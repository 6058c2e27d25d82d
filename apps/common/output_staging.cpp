#include "output_staging.h"

#include <pcl_symmetry/io/atomic_file.h>
#include <pcl_symmetry/io/output_commit.h>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>

namespace fs = std::filesystem;

namespace pcl_symmetry {
namespace apps {

void
checkOutputTargets (const std::string& dir, const std::vector<std::string>& names)
{
  for (const std::string& name : names) {
    const fs::path target = fs::path (dir) / name;
    std::error_code error;
    if (fs::is_directory (target, error))
      throw OutputError (target.string () + ": is a directory, expected a file name");
    const fs::path folder = target.parent_path ();
    if (fs::exists (folder, error) && !fs::is_directory (folder, error))
      throw OutputError (folder.string () + ": exists and is not a directory");
  }
}

OutputStaging::OutputStaging (std::string dir, fs::path created_root, const std::string& app)
  : dir_ (std::move (dir)), created_root_ (std::move (created_root)), prefix_ ("." + app + "-")
{
  // Remove on failure only what this run creates.
  std::error_code error;
  if (!created_root_.empty () && fs::exists (created_root_, error))
    created_root_.clear ();
  try {
    prepareOutputDirectory (dir_);
    std::string pattern = (fs::path (dir_) / (prefix_ + "XXXXXX")).string ();
    std::vector<char> buffer (pattern.begin (), pattern.end ());
    buffer.push_back ('\0');
    if (!::mkdtemp (buffer.data ()))
      throw OutputError (dir_ + ": cannot create a folder in it (" + std::strerror (errno) + ")");
    staging_ = buffer.data ();
    // Held while this run is alive: a later run removes the staging folders of killed runs
    // (their lock is free) and leaves those of running ones alone.
    lock_ = ::open (staging_.c_str (), O_RDONLY | O_DIRECTORY);
    if (lock_ >= 0)
      ::flock (lock_, LOCK_EX | LOCK_NB);
    removeStaleStagingFolders ();
  }
  catch (...) {
    discard ();
    throw;
  }
}

OutputStaging::~OutputStaging ()
{
  discard ();
  if (lock_ >= 0)
    ::close (lock_);
}

void
OutputStaging::commit (const std::vector<std::string>& names)
{
  // A folder in the way is the one failure a rename in the same directory can meet: check
  // for it (again) before moving anything.
  checkOutputTargets (dir_, names);
  commitStagedOutputs (dir_, staging_.string ());
  committed_ = true;
}

std::string
OutputStaging::unstaged (std::string message) const
{
  const std::string staging = staging_.string ();
  for (auto at = message.find (staging); at != std::string::npos && !staging.empty ();
       at = message.find (staging))
    message.replace (at, staging.size (), dir_);
  return message;
}

/** Removes the staging folders that killed runs left in DIR: those whose lock nobody holds
  * and that are older than a minute (a run that has just created its folder may not hold the
  * lock yet). */
void
OutputStaging::removeStaleStagingFolders () const
{
  std::error_code error;
  for (fs::directory_iterator it (dir_, error), end; !error && it != end; it.increment (error)) {
    const std::string name = it->path ().filename ().string ();
    if (name.rfind (prefix_, 0) != 0 || it->path () == staging_ || !it->is_directory (error))
      continue;
    const auto age = fs::file_time_type::clock::now () - fs::last_write_time (it->path (), error);
    if (error || age < std::chrono::minutes (1))
      continue;
    const int fd = ::open (it->path ().c_str (), O_RDONLY | O_DIRECTORY);
    if (fd < 0)
      continue;
    if (::flock (fd, LOCK_EX | LOCK_NB) == 0)
      fs::remove_all (it->path (), error);
    ::close (fd);
  }
}

void
OutputStaging::discard ()
{
  if (committed_)
    return;
  std::error_code error;
  if (!staging_.empty ())
    fs::remove_all (staging_, error);
  if (!created_root_.empty ())
    fs::remove_all (created_root_, error);
}

} // namespace apps
} // namespace pcl_symmetry
