#include "to_lower.h"

#include <algorithm>
#include <cctype>

namespace pcl_symmetry {
namespace detail {

std::string
toLower (std::string text)
{
  std::transform (text.begin (), text.end (), text.begin (),
                  [] (unsigned char c) { return (static_cast<char> (std::tolower (c))); });
  return (text);
}

} // namespace detail
} // namespace pcl_symmetry
