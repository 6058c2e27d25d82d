#pragma once

#include <pcl_symmetry/exports.h>

#include <stdexcept>
#include <string>

namespace pcl_symmetry {

/** \brief Thrown by readers and writers when a file cannot be used: missing, unreadable,
  * malformed, or of an unknown kind. The message names the file and what is wrong, in one
  * line, e.g. "scan.xyz: line 12: expected 3 numbers, got 2".
  */
class PCL_SYMMETRY_EXPORT InputError : public std::runtime_error
{
public:
  explicit InputError (const std::string& what) : std::runtime_error (what) {}
};

/** \brief Thrown when an output cannot be written (directory missing and not creatable, not
  * writable, the output would overwrite an input). Nothing partial is left behind.
  */
class PCL_SYMMETRY_EXPORT OutputError : public std::runtime_error
{
public:
  explicit OutputError (const std::string& what) : std::runtime_error (what) {}
};

/** \brief Thrown by setters given an impossible value (a negative radius, k = 0, ...). The
  * message names the class, the parameter and the value.
  */
class PCL_SYMMETRY_EXPORT ParameterError : public std::invalid_argument
{
public:
  explicit ParameterError (const std::string& what) : std::invalid_argument (what) {}
};

} // namespace pcl_symmetry
