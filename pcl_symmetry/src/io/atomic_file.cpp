#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/io/atomic_file.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace fs = std::filesystem;

namespace pcl_symmetry {

namespace {

/** The temporary files of the atomic writes in progress, readable from a signal handler:
  * fixed storage; a writer claims a slot, writes the path, then publishes it. */
constexpr int kPendingSlots = 64;
constexpr std::size_t kPathCapacity = 4096;
char g_pending_paths[kPendingSlots][kPathCapacity];
std::atomic<bool> g_pending_claimed[kPendingSlots];
std::atomic<bool> g_pending_published[kPendingSlots];

/** Remembers \a path as pending; \return its slot, -1 when all are taken or it is too long
  * (that file is then only not removed on a signal). */
int
rememberPending (const std::string& path)
{
  if (path.size () >= kPathCapacity)
    return -1;
  for (int slot = 0; slot < kPendingSlots; ++slot) {
    bool expected = false;
    if (!g_pending_claimed[slot].compare_exchange_strong (expected, true))
      continue;
    std::memcpy (g_pending_paths[slot], path.c_str (), path.size () + 1);
    g_pending_published[slot].store (true, std::memory_order_release);
    return slot;
  }
  return -1;
}

void
forgetPending (int slot)
{
  if (slot < 0)
    return;
  g_pending_published[slot].store (false, std::memory_order_release);
  g_pending_claimed[slot].store (false, std::memory_order_release);
}

std::string
errnoText ()
{
  return std::strerror (errno);
}

/** Creates an empty, uniquely named file next to \a path that keeps its extension (some
  * writers choose the format by extension) and returns its name. */
std::string
makeTemporaryFile (const std::string& path)
{
  const fs::path target (path);
  const fs::path dir = target.has_parent_path () ? target.parent_path () : fs::path (".");
  const std::string extension = target.extension ().string ();
  std::string pattern =
      (dir / ("." + target.stem ().string () + ".tmp-XXXXXX" + extension)).string ();
  std::vector<char> buffer (pattern.begin (), pattern.end ());
  buffer.push_back ('\0');
  const int fd = ::mkstemps (buffer.data (), static_cast<int> (extension.size ()));
  if (fd < 0)
    throw OutputError (path + ": cannot create a file in " + dir.string () + " (" +
                       errnoText () + ")");
  // mkstemp creates 0600; give the result the permissions any new file would get.
  const mode_t mask = ::umask (0);
  ::umask (mask);
  ::fchmod (fd, 0666 & ~mask);
  ::close (fd);
  return std::string (buffer.data ());
}

void
syncFile (const std::string& path)
{
  const int fd = ::open (path.c_str (), O_RDONLY);
  if (fd >= 0) {
    ::fsync (fd);
    ::close (fd);
  }
}

} // namespace

void
writeFileAtomically (const std::string& path,
                     const std::function<bool (const std::string& temporary_path)>& write_to)
{
  if (path.empty ())
    throw OutputError ("(empty output path): no file name given");
  if (fs::is_directory (path))
    throw OutputError (path + ": is a directory, expected a file name");
  const std::string temporary = makeTemporaryFile (path);
  const int slot = rememberPending (temporary);
  bool written = false;
  try {
    written = write_to (temporary);
  }
  catch (...) {
    std::remove (temporary.c_str ());
    forgetPending (slot);
    throw;
  }
  if (!written) {
    std::remove (temporary.c_str ());
    forgetPending (slot);
    throw OutputError (path + ": writing failed");
  }
  syncFile (temporary);
  const bool renamed = std::rename (temporary.c_str (), path.c_str ()) == 0;
  forgetPending (slot);
  if (!renamed) {
    const std::string reason = errnoText ();
    std::remove (temporary.c_str ());
    throw OutputError (path + ": cannot replace the file (" + reason + ")");
  }
}

void
removePendingTemporaryFiles () noexcept
{
  for (int slot = 0; slot < kPendingSlots; ++slot)
    if (g_pending_published[slot].load (std::memory_order_acquire))
      ::unlink (g_pending_paths[slot]);
}

void
writeTextFileAtomically (const std::string& path, const std::string& contents)
{
  writeFileAtomically (path, [&] (const std::string& temporary) {
    std::FILE* file = std::fopen (temporary.c_str (), "wb");
    if (!file)
      return false;
    const bool ok = std::fwrite (contents.data (), 1, contents.size (), file) == contents.size ();
    return (std::fclose (file) == 0) && ok;
  });
}

void
prepareOutputDirectory (const std::string& dir)
{
  if (dir.empty ())
    throw OutputError ("(empty output directory): no directory given");
  std::error_code error;
  const fs::file_status status = fs::status (dir, error);
  if (fs::exists (status)) {
    if (!fs::is_directory (status))
      throw OutputError (dir + ": exists and is not a directory");
  }
  else if (!fs::create_directories (dir, error) || error) {
    throw OutputError (dir + ": cannot create the output directory (" +
                       (error ? error.message () : std::string ("unknown error")) + ")");
  }
  if (::access (dir.c_str (), W_OK | X_OK) != 0)
    throw OutputError (dir + ": output directory is not writable (" + errnoText () + ")");
}

void
checkNotSameFile (const std::string& input, const std::string& output)
{
  std::error_code error;
  bool same = false;
  if (fs::exists (input, error) && fs::exists (output, error))
    same = fs::equivalent (input, output, error);
  else
    same = fs::weakly_canonical (input, error) == fs::weakly_canonical (output, error);
  if (same)
    throw OutputError (output + ": would overwrite the input " + input);
}

} // namespace pcl_symmetry
