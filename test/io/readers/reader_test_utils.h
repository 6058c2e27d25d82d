#pragma once

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/io/scan_io.h>

#include "support/temp_dir.h"

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <functional>
#include <string>

namespace pcl_symmetry {
namespace test {

/** Write \a bytes to the file \a name in \a dir. \return its path. */
inline std::string
writeIn (const TempDir& dir, const std::string& name, const std::string& bytes)
{
  const std::string path = dir.path (name);
  std::ofstream out (path, std::ios::binary);
  out.write (bytes.data (), static_cast<std::streamsize> (bytes.size ()));
  return (path);
}

/** \return the message of the InputError \a call throws, or "" (and a test failure) when it
  * throws nothing or something else. */
inline std::string
inputErrorMessage (const std::function<void ()>& call)
{
  try
  {
    call ();
  }
  catch (const InputError& e)
  {
    return (e.what ());
  }
  catch (const std::exception& e)
  {
    ADD_FAILURE () << "expected InputError, got another exception: " << e.what ();
    return ("");
  }
  ADD_FAILURE () << "expected InputError, nothing was thrown";
  return ("");
}

/** Expect an InputError whose message starts with \a source, contains \a part and is one line. */
#define EXPECT_INPUT_ERROR(call, source, part)                                                  \
  do                                                                                            \
  {                                                                                             \
    const std::string message_ = ::pcl_symmetry::test::inputErrorMessage ([&] { (void) (call); }); \
    EXPECT_EQ (message_.rfind (source, 0), 0u) << "message: " << message_;                      \
    EXPECT_NE (message_.find (part), std::string::npos) << "message: " << message_;             \
    EXPECT_EQ (message_.find ('\n'), std::string::npos) << "message: " << message_;             \
  } while (false)

/** Little-endian bytes of a value, for binary test files. */
template <typename T>
std::string
bytesOf (T value)
{
  std::string bytes (sizeof (T), '\0');
  std::memcpy (&bytes[0], &value, sizeof (T));
  return (bytes);
}

} // namespace test
} // namespace pcl_symmetry
