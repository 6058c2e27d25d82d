#pragma once

/** \file parameter_checks.h  What the generators' validate() functions share (private). */

#include <pcl_symmetry/common/errors.h>

#include <sstream>
#include <string>
#include <utility>

namespace pcl_symmetry {
namespace generation_detail {

constexpr double kPi = 3.14159265358979323846;

/** Throws ParameterError "<Owner>::<name>: <why>". */
class ParameterFailure
{
public:
  explicit ParameterFailure (std::string owner) : owner_ (std::move (owner)) {}

  [[noreturn]] void
  operator() (const std::string& name, const std::string& why) const
  {
    throw ParameterError (owner_ + "::" + name + ": " + why);
  }

private:
  std::string owner_;
};

/** \a value as text, as operator<< prints it. */
template <typename T>
std::string
text (T value)
{
  std::ostringstream out;
  out << value;
  return out.str ();
}

} // namespace generation_detail
} // namespace pcl_symmetry
