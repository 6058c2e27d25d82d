#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/io/atomic_file.h>

#include "support/temp_dir.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace fs = std::filesystem;
using pcl_symmetry::OutputError;
using pcl_symmetry::test::TempDir;

namespace {

std::string
slurp (const std::string& path)
{
  std::ifstream file (path, std::ios::binary);
  std::ostringstream contents;
  contents << file.rdbuf ();
  return contents.str ();
}

std::size_t
entries (const std::string& dir)
{
  return static_cast<std::size_t> (
      std::distance (fs::directory_iterator (dir), fs::directory_iterator ()));
}

} // namespace

TEST (AtomicFile, WritesAndReplaces)
{
  TempDir dir;
  const std::string path = dir.path ("out.txt");
  pcl_symmetry::writeTextFileAtomically (path, "first");
  EXPECT_EQ (slurp (path), "first");
  pcl_symmetry::writeTextFileAtomically (path, "second");
  EXPECT_EQ (slurp (path), "second");
  EXPECT_EQ (entries (dir.path ()), 1u);
}

TEST (AtomicFile, TemporaryKeepsExtensionAndDirectory)
{
  TempDir dir;
  std::string seen;
  pcl_symmetry::writeFileAtomically (dir.path ("cloud.pcd"), [&] (const std::string& tmp) {
    seen = tmp;
    std::ofstream (tmp) << "x";
    return true;
  });
  EXPECT_EQ (fs::path (seen).extension (), ".pcd");
  EXPECT_EQ (fs::path (seen).parent_path (), fs::path (dir.path ()));
  EXPECT_FALSE (fs::exists (seen));
}

TEST (AtomicFile, FailingWriterLeavesNothing)
{
  TempDir dir;
  const std::string path = dir.path ("result.json");
  EXPECT_THROW (pcl_symmetry::writeFileAtomically (path,
                                                   [] (const std::string& tmp) {
                                                     std::ofstream (tmp) << "partial";
                                                     return false;
                                                   }),
                OutputError);
  EXPECT_FALSE (fs::exists (path));
  EXPECT_EQ (entries (dir.path ()), 0u);
}

TEST (AtomicFile, ThrowingWriterLeavesOldFileAndRethrows)
{
  TempDir dir;
  const std::string path = dir.path ("result.json");
  pcl_symmetry::writeTextFileAtomically (path, "old");
  EXPECT_THROW (pcl_symmetry::writeFileAtomically (path,
                                                   [] (const std::string& tmp) -> bool {
                                                     std::ofstream (tmp) << "partial";
                                                     throw std::runtime_error ("disk full");
                                                   }),
                std::runtime_error);
  EXPECT_EQ (slurp (path), "old");
  EXPECT_EQ (entries (dir.path ()), 1u);
}

TEST (AtomicFile, MissingDirectoryIsAnError)
{
  TempDir dir;
  try {
    pcl_symmetry::writeTextFileAtomically (dir.path ("no/such/dir/out.txt"), "x");
    FAIL ();
  }
  catch (const OutputError& e) {
    EXPECT_NE (std::string (e.what ()).find ("out.txt: cannot create a file in"),
               std::string::npos)
        << e.what ();
  }
}

TEST (AtomicFile, DirectoryAsTargetIsAnError)
{
  TempDir dir;
  EXPECT_THROW (pcl_symmetry::writeTextFileAtomically (dir.path (), "x"), OutputError);
}

TEST (OutputDirectory, CreatesNestedDirectories)
{
  TempDir dir;
  const std::string out = dir.path ("a/b/c");
  pcl_symmetry::prepareOutputDirectory (out);
  EXPECT_TRUE (fs::is_directory (out));
  pcl_symmetry::prepareOutputDirectory (out); // existing is fine
}

TEST (OutputDirectory, ExistingFileIsAnError)
{
  TempDir dir;
  const std::string file = dir.path ("taken");
  std::ofstream (file) << "x";
  try {
    pcl_symmetry::prepareOutputDirectory (file);
    FAIL ();
  }
  catch (const OutputError& e) {
    EXPECT_EQ (std::string (e.what ()), file + ": exists and is not a directory");
  }
  EXPECT_EQ (slurp (file), "x");
}

TEST (OutputDirectory, SameFileIsDetected)
{
  TempDir dir;
  const std::string input = dir.path ("scan.pcd");
  std::ofstream (input) << "x";
  EXPECT_THROW (pcl_symmetry::checkNotSameFile (input, input), OutputError);
  EXPECT_THROW (pcl_symmetry::checkNotSameFile (input, dir.path ("./scan.pcd")), OutputError);
  fs::create_symlink (input, dir.path ("link.pcd"));
  EXPECT_THROW (pcl_symmetry::checkNotSameFile (input, dir.path ("link.pcd")), OutputError);
  EXPECT_NO_THROW (pcl_symmetry::checkNotSameFile (input, dir.path ("other.pcd")));
}
