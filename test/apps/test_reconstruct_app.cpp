/** \file test_reconstruct_app.cpp  Runs pcl_symmetry_reconstruct (its path is the first command
  * line argument) on a small generated facade: each mode writes a labelled PCD whose
  * uninstanced points are the input's, bit for bit; bad input gives a one-line error, a
  * non-zero exit and no output; an input is never overwritten. */

#include <pcl_symmetry/generation/generate_scene.h>
#include <pcl_symmetry/io/symmetry_json.h>

#include "support/app_run.h"
#include "support/temp_dir.h"

#include <gtest/gtest.h>

#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using pcl_symmetry::test::AppRun;
using pcl_symmetry::test::readBytes;
using pcl_symmetry::test::runCommand;
using pcl_symmetry::test::shellQuoted;
using pcl_symmetry::test::TempDir;

namespace {

std::string app_path;

/** What the app writes, read back. */
struct Output
{
  float x, y, z;
  std::uint32_t label;
  std::uint8_t is_new;
};

class ReconstructApp : public ::testing::Test
{
protected:
  void
  SetUp () override
  {
    if (app_path.empty () || !fs::exists (app_path))
      GTEST_SKIP () << "pass the path of pcl_symmetry_reconstruct";
    fs::create_directories (dir_.path ("capture"));
    pcl_symmetry::GenerateOptions options;
    options.num_points = 20000;
    scene_ = pcl_symmetry::generateScene ("facade", options);
    pcl_symmetry::writeGeneratedScene (dir_.path ("scene"), scene_);
  }

  std::string
  path (const std::string& name) const
  {
    return dir_.path (name);
  }

  std::string
  arg (const std::string& name) const
  {
    return shellQuoted (dir_.path (name));
  }

  AppRun
  reconstruct (const std::string& arguments) const
  {
    return runCommand (shellQuoted (app_path) + " " + arguments, dir_.path ("capture"));
  }

  static void
  expectError (const AppRun& run, int code, const std::string& mention)
  {
    EXPECT_EQ (run.exit_code, code) << run.err;
    EXPECT_EQ (run.err.rfind ("pcl_symmetry_reconstruct: error: ", 0), 0u) << run.err;
    EXPECT_EQ (std::count (run.err.begin (), run.err.end (), '\n'), 1) << run.err;
    EXPECT_NE (run.err.find (mention), std::string::npos)
        << "expected \"" << mention << "\" in: " << run.err;
  }

  std::vector<Output>
  readOutput (const std::string& name) const
  {
    pcl::PCLPointCloud2 blob;
    EXPECT_EQ (pcl::io::loadPCDFile (path (name), blob), 0);
    std::vector<Output> points (static_cast<std::size_t> (blob.width) * blob.height);
    std::map<std::string, std::uint32_t> at;
    for (const auto& field : blob.fields)
      at[field.name] = field.offset;
    EXPECT_EQ (at.count ("label"), 1u);
    EXPECT_EQ (at.count ("new"), 1u);
    for (std::size_t i = 0; i < points.size (); ++i) {
      const std::uint8_t* p = blob.data.data () + i * blob.point_step;
      std::memcpy (&points[i].x, p + at["x"], 4);
      std::memcpy (&points[i].y, p + at["y"], 4);
      std::memcpy (&points[i].z, p + at["z"], 4);
      std::memcpy (&points[i].label, p + at["label"], 4);
      std::memcpy (&points[i].is_new, p + at["new"], 1);
    }
    return points;
  }

  TempDir dir_;
  pcl_symmetry::GeneratedScene scene_;
};

} // namespace

TEST_F (ReconstructApp, EveryModeWritesALabelledCloud)
{
  const std::string input_bytes = readBytes (path ("scene/scan.pcd"));
  const std::vector<std::uint32_t> labels = scene_.truth.labels (scene_.cloud->size ());
  for (const std::string mode : {"denoise", "superres", "fill"}) {
    const std::string out = mode + ".pcd";
    const AppRun run = reconstruct (arg ("scene/scan.pcd") + " --symmetry " +
                                    arg ("scene/symmetry.json") + " --output " + arg (out) +
                                    " --mode " + mode + " --output-symmetry " +
                                    arg (mode + ".json"));
    ASSERT_EQ (run.exit_code, 0) << run.err << run.out;
    EXPECT_TRUE (run.err.empty ()) << run.err;
    for (const char* expected : {"[done, ", "Reconstructed (", "untouched points", "Wrote "})
      EXPECT_NE (run.out.find (expected), std::string::npos) << expected << " in\n" << run.out;
    EXPECT_EQ (readBytes (path ("scene/scan.pcd")), input_bytes);
    const std::vector<Output> points = readOutput (out);
    // The uninstanced points come first, in input order, unchanged.
    std::size_t k = 0;
    for (std::size_t i = 0; i < scene_.cloud->size (); ++i) {
      if (labels[i] != 0)
        continue;
      while (k < points.size () && points[k].label != 0)
        ++k;
      ASSERT_LT (k, points.size ());
      const auto& p = (*scene_.cloud)[i];
      EXPECT_EQ (std::memcmp (&points[k].x, &p.x, 4), 0);
      EXPECT_EQ (std::memcmp (&points[k].y, &p.y, 4), 0);
      EXPECT_EQ (std::memcmp (&points[k].z, &p.z, 4), 0);
      ++k;
    }
    std::size_t fresh = 0, instanced = 0;
    for (const Output& p : points) {
      fresh += p.is_new;
      instanced += p.label != 0;
      if (p.is_new) {
        EXPECT_NE (p.label, 0u);
      }
    }
    EXPECT_GT (instanced, 0u) << mode;
    if (mode == "denoise")
      EXPECT_EQ (fresh, 0u);
    else
      EXPECT_GT (fresh, 0u) << mode;
    const pcl_symmetry::SymmetrySet symmetry = pcl_symmetry::readSymmetryFile (path (mode + ".json"));
    EXPECT_EQ (symmetry.numInstances (), scene_.truth.numInstances ());
    EXPECT_EQ (symmetry.num_input_points, points.size ());
  }
  // --spacing makes superres denser.
  const AppRun fine = reconstruct (arg ("scene/scan.pcd") + " --symmetry " +
                                   arg ("scene/symmetry.json") + " --output " + arg ("fine.pcd") +
                                   " --mode superres --spacing 0.02");
  ASSERT_EQ (fine.exit_code, 0) << fine.err;
  EXPECT_GT (readOutput ("fine.pcd").size (), readOutput ("superres.pcd").size ());
}

TEST_F (ReconstructApp, BadInput)
{
  expectError (reconstruct (arg ("nothing.pcd") + " --symmetry " + arg ("scene/symmetry.json") +
                            " --output " + arg ("o.pcd")),
               1, path ("nothing.pcd") + ": ");
  EXPECT_FALSE (fs::exists (path ("o.pcd")));
  expectError (reconstruct (arg ("scene/scan.pcd") + " --output " + arg ("o.pcd")), 2,
               "--symmetry");
  expectError (reconstruct (arg ("scene/scan.pcd") + " --symmetry " + arg ("scene/symmetry.json") +
                            " --output " + arg ("o.pcd") + " --spacing -1"),
               2, "--spacing");
  expectError (reconstruct (arg ("scene/scan.pcd") + " --symmetry " + arg ("scene/symmetry.json") +
                            " --output " + arg ("o.pcd") + " --spacing 0"),
               2, "--spacing");
  expectError (reconstruct (arg ("scene/scan.pcd") + " --symmetry " + arg ("scene/symmetry.json") +
                            " --output " + arg ("o.pcd") + " --mode sharpen"),
               2, "--mode");
  EXPECT_FALSE (fs::exists (path ("o.pcd")));

  std::ofstream (path ("broken.json")) << "{\"format\": \"pcl_symmetry/1\", \"instance_sets\": 3}";
  expectError (reconstruct (arg ("scene/scan.pcd") + " --symmetry " + arg ("broken.json") +
                            " --output " + arg ("o.pcd")),
               1, path ("broken.json") + ": instance_sets");
  // No symmetry: a valid file without instances.
  pcl_symmetry::SymmetrySet empty;
  empty.num_input_points = scene_.cloud->size ();
  pcl_symmetry::writeSymmetryFile (path ("empty.json"), empty, true);
  expectError (reconstruct (arg ("scene/scan.pcd") + " --symmetry " + arg ("empty.json") +
                            " --output " + arg ("o.pcd")),
               1, path ("empty.json") + ": no instances");
  // The symmetry of another cloud: indices beyond this one.
  fs::create_directories (path ("other"));
  pcl::PointCloud<pcl::PointXYZ> small;
  for (int i = 0; i < 10; ++i)
    small.push_back (pcl::PointXYZ (0.1f * static_cast<float> (i), 0.0f, 0.0f));
  ASSERT_EQ (pcl::io::savePCDFileBinary (path ("other/small.pcd"), small), 0);
  expectError (reconstruct (arg ("other/small.pcd") + " --symmetry " + arg ("scene/symmetry.json") +
                            " --output " + arg ("o.pcd")),
               1, path ("scene/symmetry.json") + ": ");
  EXPECT_FALSE (fs::exists (path ("o.pcd")));
}

TEST_F (ReconstructApp, OutputEqualsInputIsRefused)
{
  const std::string before = readBytes (path ("scene/scan.pcd"));
  expectError (reconstruct (arg ("scene/scan.pcd") + " --symmetry " + arg ("scene/symmetry.json") +
                            " --output " + arg ("scene/scan.pcd")),
               1, "would overwrite the input");
  EXPECT_EQ (readBytes (path ("scene/scan.pcd")), before);
  const std::string json = readBytes (path ("scene/symmetry.json"));
  expectError (reconstruct (arg ("scene/scan.pcd") + " --symmetry " + arg ("scene/symmetry.json") +
                            " --output " + arg ("o.pcd") + " --output-symmetry " +
                            arg ("scene/symmetry.json")),
               1, "would overwrite the input");
  EXPECT_EQ (readBytes (path ("scene/symmetry.json")), json);
}

int
main (int argc, char** argv)
{
  ::testing::InitGoogleTest (&argc, argv);
  if (argc > 1)
    app_path = argv[1];
  else
    std::cerr << "usage: test_reconstruct_app PATH_OF_pcl_symmetry_reconstruct (tests are "
                 "skipped)\n";
  return RUN_ALL_TESTS ();
}
