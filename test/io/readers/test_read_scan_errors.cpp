/* File-level errors of readScan (), the extension dispatch and the Scan helpers. */
#include "reader_test_utils.h"

#include <filesystem>
#include <stdexcept>

#include <sys/stat.h>
#include <unistd.h>

using pcl_symmetry::Scan;
using pcl_symmetry::readScan;
using pcl_symmetry::readScanFromMemory;
using pcl_symmetry::test::TempDir;
using pcl_symmetry::test::writeIn;

TEST (ReadScanErrors, MissingFile)
{
  const TempDir dir;
  const std::string path = dir.path ("missing.ply");
  EXPECT_INPUT_ERROR (readScan (path), path, path + ": no such file");
}

TEST (ReadScanErrors, Directory)
{
  const TempDir dir;
  const std::string path = dir.path ("folder.xyz");
  std::filesystem::create_directory (path);
  EXPECT_INPUT_ERROR (readScan (path), path, path + ": is a directory, not a file");
}

TEST (ReadScanErrors, NamedPipeIsRefusedWithoutBlocking)
{
  const TempDir dir;
  const std::string path = dir.path ("pipe.xyz");
  ASSERT_EQ (::mkfifo (path.c_str (), 0600), 0);
  EXPECT_INPUT_ERROR (readScan (path), path, path + ": not a regular file");
}

TEST (ReadScanErrors, NoReadPermission)
{
  const TempDir dir;
  const std::string path = writeIn (dir, "secret.xyz", "1 2 3\n");
  std::filesystem::permissions (path, std::filesystem::perms::none);
  if (::access (path.c_str (), R_OK) == 0)
    GTEST_SKIP () << "running with privileges that read any file (root?): cannot test permissions";
  EXPECT_INPUT_ERROR (readScan (path), path, path + ": cannot open: Permission denied");
}

TEST (ReadScanErrors, EmptyFile)
{
  const TempDir dir;
  for (const char* name : {"empty.xyz", "empty.ply", "empty.pcd", "empty.stl"})
  {
    const std::string path = writeIn (dir, name, "");
    EXPECT_INPUT_ERROR (readScan (path), path, path + ": empty file");
  }
}

TEST (ReadScanErrors, UnknownOrMissingExtension)
{
  const TempDir dir;
  const std::string las = writeIn (dir, "scan.las", "1 2 3\n");
  EXPECT_INPUT_ERROR (readScan (las), las, las + ": unknown extension '.las' (supported: .pcd .ply");
  const std::string bare = writeIn (dir, "scan", "1 2 3\n");
  EXPECT_INPUT_ERROR (readScan (bare), bare, bare + ": no file extension");
  EXPECT_INPUT_ERROR (readScanFromMemory ("1 2 3\n", ".las", "mem"), "mem", "mem: unknown extension '.las'");
  EXPECT_INPUT_ERROR (readScanFromMemory ("ply\n", ".PLY", "mem"), "mem", "mem: .ply cannot be parsed from memory");
  EXPECT_INPUT_ERROR (readScan (""), "(empty path)", "no input file given");
}

TEST (ReadScanErrors, ExtensionsAreCaseInsensitive)
{
  const TempDir dir;
  for (const char* name : {"a.XYZ", "b.Txt", "c.ASC", "d.pTs"})
    EXPECT_EQ (readScan (writeIn (dir, name, "1 2 3\n")).cloud->size (), 1u) << name;
  EXPECT_TRUE (pcl_symmetry::isSupportedScanExtension ("x/y/SCAN.PLY"));
  EXPECT_FALSE (pcl_symmetry::isSupportedScanExtension ("scan.las"));
  const std::vector<std::string> extensions = pcl_symmetry::supportedScanExtensions ();
  EXPECT_EQ (extensions.size (), 9u);
  EXPECT_EQ (extensions.front (), ".pcd");
}

TEST (Scan, FindScalarFieldAndFilePoint)
{
  Scan scan;
  scan.cloud->push_back (pcl::PointXYZRGBNormal ());
  (*scan.cloud)[0].x = 0.25f;
  (*scan.cloud)[0].y = -0.5f;
  (*scan.cloud)[0].z = 2.0f;
  scan.offset = Eigen::Vector3d (500000.0, 4500000.0, -10.0);
  scan.scalar_fields.emplace_back ("intensity", std::vector<double>{3.0});
  scan.scalar_fields.emplace_back ("label", std::vector<double>{4.0});

  ASSERT_NE (scan.findScalarField ("label"), nullptr);
  EXPECT_EQ (scan.findScalarField ("label")->front (), 4.0);
  EXPECT_EQ (scan.findScalarField ("intensity")->front (), 3.0);
  EXPECT_EQ (scan.findScalarField ("Label"), nullptr);
  EXPECT_EQ (scan.filePoint (0), Eigen::Vector3d (500000.25, 4499999.5, -8.0));
  EXPECT_THROW (scan.filePoint (1), std::out_of_range);
}
