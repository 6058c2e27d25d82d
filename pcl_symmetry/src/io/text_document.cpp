#include "text_document.h"

#include <pcl_symmetry/common/errors.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <sys/stat.h>

namespace pcl_symmetry {
namespace detail {

std::string
readTextDocument (const std::string& path, const std::string& expected,
                  const std::string& expected_contents)
{
  struct stat info;
  if (::stat (path.c_str (), &info) != 0)
    throw InputError (path + ": cannot open (" + std::strerror (errno) + ")");
  if (S_ISDIR (info.st_mode))
    throw InputError (path + ": is a directory, expected " + expected);
  std::ifstream file (path, std::ios::binary);
  if (!file)
    throw InputError (path + ": cannot open for reading (" + std::strerror (errno) + ")");
  std::ostringstream contents;
  contents << file.rdbuf ();
  if (file.bad ())
    throw InputError (path + ": read error");
  if (contents.str ().empty ())
    throw InputError (path + ": file is empty, expected " + expected_contents);
  return contents.str ();
}

} // namespace detail
} // namespace pcl_symmetry
