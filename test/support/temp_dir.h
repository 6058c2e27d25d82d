#pragma once

/** \file temp_dir.h  A fresh, uniquely named directory for one test, removed afterwards. */

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <unistd.h>

namespace pcl_symmetry {
namespace test {

class TempDir
{
public:
  TempDir ()
  {
    const auto* info = ::testing::UnitTest::GetInstance ()->current_test_info ();
    std::string name = "pcl_symmetry_";
    if (info)
      name += std::string (info->test_suite_name ()) + "_" + info->name () + "_";
    name += std::to_string (::getpid ());
    path_ = std::filesystem::temp_directory_path () / name;
    std::filesystem::remove_all (path_);
    std::filesystem::create_directories (path_);
  }
  ~TempDir () { std::filesystem::remove_all (path_); }
  TempDir (const TempDir&) = delete;
  TempDir&
  operator= (const TempDir&) = delete;

  /** \return the directory, or \a name inside it. */
  std::string
  path (const std::string& name = "") const
  {
    return name.empty () ? path_.string () : (path_ / name).string ();
  }

private:
  std::filesystem::path path_;
};

} // namespace test
} // namespace pcl_symmetry
