#include "truth_checks.h"

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/generation/generate_scene.h>
#include <pcl_symmetry/io/detection_output.h>

#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>
#include <unistd.h>

#include <filesystem>

using namespace pcl_symmetry;

namespace {

/** A fresh directory under the system's temporary directory, removed at the end. */
class TemporaryDirectory
{
public:
  TemporaryDirectory ()
    : path_ (std::filesystem::temp_directory_path () /
             ("pcl_symmetry_test_generate_" + std::to_string (::getpid ())))
  {
    std::filesystem::remove_all (path_);
  }
  ~TemporaryDirectory () { std::filesystem::remove_all (path_); }
  std::string
  path (const std::string& leaf) const
  {
    return (path_ / leaf).string ();
  }

private:
  std::filesystem::path path_;
};

} // namespace

TEST (GenerateScene, DispatchesEveryKind)
{
  const std::vector<std::string> kinds = sceneKinds ();
  ASSERT_EQ ((std::vector<std::string>{"facade", "relief", "parts", "none"}), kinds);
  GenerateOptions options;
  options.num_points = 20000;
  options.seed = 9;
  for (const std::string& kind : kinds) {
    const GeneratedScene scene = generateScene (kind, options);
    test::expectValidTruth (scene, kind);
    EXPECT_EQ (std::int64_t (9), std::get<std::int64_t> (scene.truth.parameters.at ("seed")));
    EXPECT_EQ (kind, std::get<std::string> (scene.truth.parameters.at ("kind")));
    EXPECT_NEAR (20000.0, static_cast<double> (scene.cloud->size ()), 1000.0) << kind;
    EXPECT_EQ (kind == "none", scene.truth.instance_sets.empty ()) << kind;
  }
}

TEST (GenerateScene, NoiseOptionOverridesTheKindsDefault)
{
  GenerateOptions options;
  options.num_points = 10000;
  EXPECT_EQ (0.003, std::get<double> (generateScene ("facade", options).truth.parameters.at ("range_noise")));
  options.noise = 0.01;
  EXPECT_EQ (0.01, std::get<double> (generateScene ("facade", options).truth.parameters.at ("range_noise")));
  options.noise = 0.1;
  EXPECT_EQ (0.1, std::get<double> (generateScene ("relief", options).truth.parameters.at ("noise")));
  options.noise = -1.0;
  EXPECT_THROW (generateScene ("parts", options), ParameterError);
}

TEST (GenerateScene, UnknownKindListsTheValidOnes)
{
  try {
    generateScene ("castle");
    FAIL () << "castle accepted";
  }
  catch (const ParameterError& e) {
    const std::string what = e.what ();
    EXPECT_NE (what.find ("castle"), std::string::npos);
    for (const std::string& kind : sceneKinds ())
      EXPECT_NE (what.find (kind), std::string::npos) << what;
  }
}

TEST (GenerateScene, WritesScanAndGroundTruth)
{
  const TemporaryDirectory temporary;
  GenerateOptions options;
  options.num_points = 20000;
  const GeneratedScene scene = generateScene ("relief", options);
  const std::string dir = temporary.path ("out/relief"); // parents are created
  const GeneratedFiles files = writeGeneratedScene (dir, scene);
  for (const std::string& file : {files.scan, files.symmetry, files.labels})
    EXPECT_TRUE (std::filesystem::is_regular_file (file)) << file;
  EXPECT_EQ (dir + "/scan.pcd", files.scan);

  pcl::PCLPointCloud2 blob;
  ASSERT_EQ (0, pcl::io::loadPCDFile (files.scan, blob));
  EXPECT_EQ (scene.cloud->size (), static_cast<std::size_t> (blob.width) * blob.height);
  EXPECT_EQ (3u, blob.fields.size ()); // x y z only
  pcl::PointCloud<pcl::PointXYZ> scan;
  ASSERT_EQ (0, pcl::io::loadPCDFile (files.scan, scan));
  EXPECT_EQ ((*scene.cloud)[123].x, scan[123].x);

  const DetectionOutput truth = readDetectionOutput (dir);
  EXPECT_EQ (scene.truth.numInstances (), truth.symmetry.numInstances ());
  EXPECT_EQ (scene.cloud->size (), truth.labels.size ());
  EXPECT_EQ ("pcl_symmetry_generate relief", truth.symmetry.producer);
  const auto labels = scene.truth.labels (scene.cloud->size ());
  for (std::size_t i = 0; i < labels.size (); i += 97)
    ASSERT_EQ (labels[i], truth.labels[i].label) << i;
  for (std::size_t s = 0; s < scene.truth.instance_sets.size (); ++s)
    for (std::size_t i = 0; i < scene.truth.instance_sets[s].instances.size (); ++i) {
      const Instance& written = truth.symmetry.instance_sets[s].instances[i];
      const Instance& original = scene.truth.instance_sets[s].instances[i];
      EXPECT_TRUE (written.transform.isApprox (original.transform, 1e-9));
      EXPECT_EQ (original.point_indices, written.point_indices);
    }

  // With normals.
  const std::string with_normals = temporary.path ("normals");
  writeGeneratedScene (with_normals, scene, true);
  pcl::PointCloud<pcl::PointNormal> normals;
  ASSERT_EQ (0, pcl::io::loadPCDFile (with_normals + "/scan.pcd", normals));
  EXPECT_EQ ((*scene.cloud)[5].normal_z, normals[5].normal_z);

  // An output path that is a file: one-line OutputError.
  EXPECT_THROW (writeGeneratedScene (files.scan, scene), OutputError);
}
