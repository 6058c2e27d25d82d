#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/graph/feature_graph.h>
#include <pcl_symmetry/io/feature_graph_file.h>

#include "../support/temp_dir.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

namespace {

pcl_symmetry::FeatureGraphFile
threeKeypoints ()
{
  pcl_symmetry::FeatureGraphFile features;
  for (int i = 0; i < 3; ++i) {
    pcl_symmetry::StoredKeypoint k;
    k.position = Eigen::Vector3d (4.5e6 + 0.125 * i, 5.3e6, 12.0 + i);
    k.normal = Eigen::Vector3f (0.0f, -1.0f, 0.0f);
    k.scale = 0.05f * static_cast<float> (i + 1);
    k.measure = 0.3f;
    features.keypoints.push_back (k);
  }
  features.edges = {{0, 1}, {1, 2}};
  return features;
}

std::string
withKeypointsAndEdges (const std::string& keypoints, const std::string& edges)
{
  return "{\"format\": \"pcl_symmetry.features/1\", \"keypoints\": " + keypoints +
         ", \"edges\": " + edges + "}";
}

void
expectInputError (const std::string& text, const std::string& expected_message)
{
  try {
    pcl_symmetry::featuresFromJson (text, "out/features.json");
    ADD_FAILURE () << "no error for " << text;
  }
  catch (const pcl_symmetry::InputError& e) {
    EXPECT_EQ (std::string (e.what ()), expected_message) << text;
  }
}

} // namespace

TEST (FeatureGraphFile, RoundTripIsExactInFileCoordinates)
{
  const auto features = threeKeypoints ();
  const auto read = pcl_symmetry::featuresFromJson (pcl_symmetry::featuresToJson (features));
  ASSERT_EQ (read.keypoints.size (), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ (read.keypoints[i].position, features.keypoints[i].position);
    EXPECT_EQ (read.keypoints[i].normal, features.keypoints[i].normal);
    EXPECT_EQ (read.keypoints[i].scale, features.keypoints[i].scale);
    EXPECT_EQ (read.keypoints[i].measure, features.keypoints[i].measure);
  }
  EXPECT_EQ (read.edges, features.edges);
  // Deterministic bytes.
  EXPECT_EQ (pcl_symmetry::featuresToJson (read), pcl_symmetry::featuresToJson (features));
}

TEST (FeatureGraphFile, EmptyListsRoundTrip)
{
  const auto read = pcl_symmetry::featuresFromJson (
      pcl_symmetry::featuresToJson (pcl_symmetry::FeatureGraphFile{}));
  EXPECT_TRUE (read.keypoints.empty ());
  EXPECT_TRUE (read.edges.empty ());
}

TEST (FeatureGraphFile, WrittenAtomicallyAndReadBack)
{
  pcl_symmetry::test::TempDir dir;
  const std::string path = dir.path ("features.json");
  pcl_symmetry::writeFeaturesFile (path, threeKeypoints ());
  EXPECT_EQ (pcl_symmetry::readFeaturesFile (path).edges.size (), 2u);
}

TEST (FeatureGraphFile, MadeFromKeypointsAndTheirGraph)
{
  pcl::PointCloud<pcl_symmetry::PointKeypoint> keypoints;
  for (int i = 0; i < 4; ++i) {
    pcl_symmetry::PointKeypoint k;
    k.x = static_cast<float> (i);
    k.y = 0.0f;
    k.z = 0.0f;
    k.normal_x = 0.0f;
    k.normal_y = 0.0f;
    k.normal_z = (i == 2) ? std::numeric_limits<float>::quiet_NaN () : 1.0f;
    k.scale = 0.5f;
    k.measure = 0.1f;
    keypoints.push_back (k);
  }
  pcl::PointCloud<pcl_symmetry::RingCurvatureSignature56> descriptors;
  descriptors.resize (keypoints.size ());
  for (auto& d : descriptors)
    std::fill (std::begin (d.histogram), std::end (d.histogram), 0.1f);
  pcl_symmetry::FeatureGraph graph;
  graph.buildFromKeypoints (keypoints, descriptors, 1);
  ASSERT_EQ (graph.numNodes (), 3u); // keypoint 2 has no finite normal

  const auto file = pcl_symmetry::makeFeatureGraphFile (keypoints, graph,
                                                        Eigen::Vector3d (100.0, 0.0, 0.0));
  ASSERT_EQ (file.keypoints.size (), 4u); // symmetry.json indexes the whole keypoint cloud
  EXPECT_DOUBLE_EQ (file.keypoints[3].position.x (), 103.0);
  // Nearest neighbours: 0-1, 1-0, 3-1 (keypoint 2 is absent): edges as keypoint indices.
  const std::vector<std::pair<int, int>> expected = {{0, 1}, {1, 3}};
  EXPECT_EQ (file.edges, expected);
}

TEST (FeatureGraphFile, BadFilesNameTheField)
{
  expectInputError ("[1, 2]", "out/features.json: (top level): expected an object");
  expectInputError ("{\"format\": \"pcl_symmetry/1\", \"keypoints\": [], \"edges\": []}",
                    "out/features.json: format: \"pcl_symmetry/1\" is not supported "
                    "(expected \"pcl_symmetry.features/1\")");
  expectInputError ("{\"format\": \"pcl_symmetry.features/1\", \"edges\": []}",
                    "out/features.json: keypoints: missing");
  expectInputError (withKeypointsAndEdges ("[[1, 2, 3]]", "[]"),
                    "out/features.json: keypoints[0]: expected a list of 8 numbers (x y z "
                    "normal_x normal_y normal_z scale measure)");
  expectInputError (withKeypointsAndEdges ("[[1, 2, 3, 0, 0, 1, \"a\", 0]]", "[]"),
                    "out/features.json: keypoints[0].scale: expected a number");
  expectInputError (withKeypointsAndEdges ("[[1, 2, 3, 0, 0, 1, 0, 0]]", "[]"),
                    "out/features.json: keypoints[0].scale: expected a number > 0");
  expectInputError (withKeypointsAndEdges ("[[1, 2, 3, 0, 0, 1, 1, 0]]", "[[0, 1]]"),
                    "out/features.json: edges[0]: keypoint 1 is beyond the 1 keypoints");
  expectInputError (withKeypointsAndEdges ("[[1, 2, 3, 0, 0, 1, 1, 0]]", "[[0, 0]]"),
                    "out/features.json: edges[0]: joins keypoint 0 to itself");
  expectInputError (withKeypointsAndEdges ("[[1, 2, 3, 0, 0, 1, 1, 0]]", "[[0]]"),
                    "out/features.json: edges[0]: expected two keypoint indices [i, j]");
  expectInputError ("{\"format\": \"pcl_symmetry.features/1\", \"num_keypoints\": 2, "
                    "\"keypoints\": [], \"edges\": []}",
                    "out/features.json: num_keypoints: 2 does not match the 0 keypoints listed");
  expectInputError ("{\"format\": ", "out/features.json: not valid JSON (syntax error while "
                                     "parsing value - unexpected end of input; expected '[', "
                                     "'{', or a literal)");
}

TEST (FeatureGraphFile, WritingRejectsAnEdgeBeyondTheKeypoints)
{
  auto features = threeKeypoints ();
  features.edges.emplace_back (1, 7);
  EXPECT_THROW (pcl_symmetry::featuresToJson (features), std::invalid_argument);
}
