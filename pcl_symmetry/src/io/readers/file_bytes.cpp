#include "file_bytes.h"

#include <pcl_symmetry/common/errors.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

namespace pcl_symmetry {
namespace detail {

namespace {

struct FileCloser
{
  void
  operator() (std::FILE* file) const
  {
    std::fclose (file);
  }
};

using FilePtr = std::unique_ptr<std::FILE, FileCloser>;

FilePtr
openForReading (const std::string& path)
{
  errno = 0;
  FilePtr file (std::fopen (path.c_str (), "rb"));
  if (!file)
  {
    const int error = errno;
    throw InputError (path + ": cannot open: " +
                      (error != 0 ? std::strerror (error) : "unknown error"));
  }
  return (file);
}

} // namespace

std::uintmax_t
checkInputFile (const std::string& path)
{
  namespace fs = std::filesystem;
  if (path.empty ())
    throw InputError ("(empty path): no input file given");
  std::error_code error;
  const fs::file_status status = fs::status (path, error);
  if (status.type () == fs::file_type::not_found)
    throw InputError (path + ": no such file");
  if (error)
    throw InputError (path + ": cannot access: " + error.message ());
  if (status.type () == fs::file_type::directory)
    throw InputError (path + ": is a directory, not a file");
  if (status.type () != fs::file_type::regular)
    throw InputError (path + ": not a regular file");
  const std::uintmax_t size = fs::file_size (path, error);
  if (error)
    throw InputError (path + ": cannot read its size: " + error.message ());
  // Opening is the only reliable permission check (ACLs, root, read-only mounts).
  openForReading (path);
  if (size == 0)
    throw InputError (path + ": empty file");
  return (size);
}

std::string
readFileBytes (const std::string& path, std::uintmax_t max_bytes)
{
  const FilePtr file = openForReading (path);
  std::string bytes;
  std::error_code error;
  const std::uintmax_t size = std::filesystem::file_size (path, error);
  if (!error)
    bytes.reserve (static_cast<std::size_t> (std::min (size, max_bytes)));
  constexpr std::size_t chunk = std::size_t (1) << 20;
  std::size_t used = 0;
  while (used < max_bytes)
  {
    const std::size_t want = static_cast<std::size_t> (std::min<std::uintmax_t> (chunk, max_bytes - used));
    bytes.resize (used + want);
    const std::size_t got = std::fread (&bytes[used], 1, want, file.get ());
    used += got;
    if (got < want)
    {
      if (std::ferror (file.get ()))
        throw InputError (path + ": cannot read: " + std::strerror (errno));
      break;
    }
  }
  bytes.resize (used);
  return (bytes);
}

} // namespace detail
} // namespace pcl_symmetry
