#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/io/symmetry_json.h>

#include "support/temp_dir.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <fstream>

using pcl_symmetry::InputError;
using pcl_symmetry::SymmetrySet;
using Json = nlohmann::json;

namespace {

SymmetrySet
example ()
{
  SymmetrySet symmetry;
  symmetry.offset = Eigen::Vector3d (512000.0, 5400000.0, 120.0);
  symmetry.num_input_points = 100;
  symmetry.producer = "test";
  symmetry.parameters["seed"] = std::int64_t (7);
  symmetry.parameters["epsilon"] = 0.25;
  symmetry.parameters["reflections"] = true;
  symmetry.parameters["demo"] = std::string ("facade");
  symmetry.timings_ms["matching"] = 12.5;

  pcl_symmetry::InstanceSet set;
  set.id = 3;
  set.name = "window_a";
  pcl_symmetry::Instance reference;
  reference.id = 10;
  reference.score = 1.0;
  reference.point_indices = {0, 1, 2, 3};
  reference.feature_indices = {4, 5};
  pcl_symmetry::Instance mirrored;
  mirrored.id = 11;
  mirrored.score = 0.75;
  mirrored.transform.topLeftCorner<3, 3> () =
      Eigen::AngleAxisd (0.7, Eigen::Vector3d (0, 0, 1)).toRotationMatrix () *
      Eigen::Vector3d (-1, 1, 1).asDiagonal ();
  mirrored.transform.topRightCorner<3, 1> () = Eigen::Vector3d (3.0, 0.5, -1.0);
  mirrored.point_indices = {10, 11, 12};
  mirrored.feature_indices = {6, 7};
  set.instances = {reference, mirrored};
  symmetry.instance_sets.push_back (set);
  return symmetry;
}

/** The example as a JSON tree, to break one field at a time. */
Json
exampleJson ()
{
  return Json::parse (pcl_symmetry::symmetryToJson (example (), true));
}

/** Parsing \a doc must fail with a message containing \a expected. */
void
expectError (const Json& doc, const std::string& expected)
{
  try {
    pcl_symmetry::symmetryFromJson (doc.dump (), "in.json");
    FAIL () << "accepted a file that should fail with: " << expected;
  }
  catch (const InputError& e) {
    EXPECT_NE (std::string (e.what ()).find (expected), std::string::npos)
        << "message: " << e.what () << "\nexpected to contain: " << expected;
    EXPECT_EQ (std::string (e.what ()).rfind ("in.json: ", 0), 0u) << e.what ();
  }
}

} // namespace

TEST (SymmetryJson, RoundTripKeepsEverything)
{
  const SymmetrySet original = example ();
  const std::string text = pcl_symmetry::symmetryToJson (original, true);
  const SymmetrySet read = pcl_symmetry::symmetryFromJson (text, "mem");
  EXPECT_EQ (read.offset, original.offset);
  EXPECT_EQ (read.num_input_points, 100u);
  EXPECT_EQ (read.producer, "test");
  EXPECT_EQ (read.parameters, original.parameters);
  EXPECT_EQ (read.timings_ms, original.timings_ms);
  ASSERT_EQ (read.instance_sets.size (), 1u);
  EXPECT_EQ (read.instance_sets[0].id, 3);
  EXPECT_EQ (read.instance_sets[0].name, "window_a");
  ASSERT_EQ (read.instance_sets[0].instances.size (), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& a = original.instance_sets[0].instances[i];
    const auto& b = read.instance_sets[0].instances[i];
    EXPECT_EQ (b.id, a.id);
    EXPECT_DOUBLE_EQ (b.score, a.score);
    EXPECT_EQ (b.point_indices, a.point_indices);
    EXPECT_EQ (b.feature_indices, a.feature_indices);
    EXPECT_EQ (b.num_points, a.point_indices.size ());
    // Local -> file -> local through an offset of 5.4e6 loses well under a micrometre.
    EXPECT_LT ((b.transform - a.transform).cwiseAbs ().maxCoeff (), 1e-6);
    EXPECT_EQ (b.isReflection (), a.isReflection ());
  }
  // Writing what was read gives the same text: the format is stable.
  EXPECT_EQ (pcl_symmetry::symmetryToJson (read, true), text);
}

TEST (SymmetryJson, TransformsAreStoredInFileCoordinates)
{
  const Json doc = exampleJson ();
  EXPECT_EQ (doc["format"], "pcl_symmetry/1");
  const Json& transform = doc["instance_sets"][0]["instances"][1]["transform"];
  Eigen::Matrix4d file;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      file (r, c) = transform[r][c].get<double> ();
  const SymmetrySet symmetry = example ();
  const Eigen::Vector3d x_local (0.5, 0.25, 2.0);
  const Eigen::Vector3d expected =
      (symmetry.instance_sets[0].instances[1].transform * x_local.homogeneous ()).head<3> () +
      symmetry.offset;
  const Eigen::Vector3d got = (file * (x_local + symmetry.offset).homogeneous ()).head<3> ();
  EXPECT_LT ((got - expected).norm (), 1e-6);
  EXPECT_EQ (doc["instance_sets"][0]["instances"][1]["reflection"], true);
  EXPECT_EQ (doc["instance_sets"][0]["instances"][0]["reflection"], false);
}

TEST (SymmetryJson, WithoutPointIndicesKeepsCounts)
{
  const SymmetrySet read =
      pcl_symmetry::symmetryFromJson (pcl_symmetry::symmetryToJson (example (), false));
  EXPECT_TRUE (read.instance_sets[0].instances[0].point_indices.empty ());
  EXPECT_EQ (read.instance_sets[0].instances[0].num_points, 4u);
  EXPECT_EQ (read.instance_sets[0].instances[1].num_points, 3u);
}

TEST (SymmetryJson, AcceptsFlatTransformAndIgnoresUnknownKeys)
{
  Json doc = exampleJson ();
  Json flat = Json::array ();
  for (const auto& row : doc["instance_sets"][0]["instances"][1]["transform"])
    for (const auto& value : row)
      flat.push_back (value);
  doc["instance_sets"][0]["instances"][1]["transform"] = flat;
  doc["instance_sets"][0]["instances"][1]["deformation"] = {{"kind", "tps"}};
  doc["future_field"] = 1;
  const SymmetrySet read = pcl_symmetry::symmetryFromJson (doc.dump ());
  EXPECT_LT ((read.instance_sets[0].instances[1].transform -
              example ().instance_sets[0].instances[1].transform)
                 .cwiseAbs ()
                 .maxCoeff (),
             1e-6);
}

TEST (SymmetryJson, MinimalDocument)
{
  const SymmetrySet read =
      pcl_symmetry::symmetryFromJson (R"({"format": "pcl_symmetry/1", "instance_sets": []})");
  EXPECT_EQ (read.numInstances (), 0u);
  EXPECT_TRUE (read.offset.isZero ());
}

TEST (SymmetryJson, SchemaErrorsNameTheField)
{
  expectError (Json::array (), "(top level): expected an object");
  {
    Json doc = exampleJson ();
    doc.erase ("format");
    expectError (doc, "format: missing");
  }
  {
    Json doc = exampleJson ();
    doc["format"] = "pcl_symmetry/2";
    expectError (doc, "format: \"pcl_symmetry/2\" is not supported");
  }
  {
    Json doc = exampleJson ();
    doc["format"] = 1;
    expectError (doc, "format: expected a string, got number");
  }
  {
    Json doc = exampleJson ();
    doc.erase ("instance_sets");
    expectError (doc, "instance_sets: missing");
  }
  {
    Json doc = exampleJson ();
    doc["instance_sets"] = Json::object ();
    expectError (doc, "instance_sets: expected a list, got object");
  }
  {
    Json doc = exampleJson ();
    doc["offset"] = {1.0, 2.0};
    expectError (doc, "offset: expected 3 numbers, got 2");
  }
  {
    Json doc = exampleJson ();
    doc["offset"][1] = "x";
    expectError (doc, "offset[1]: expected a number, got string");
  }
  {
    Json doc = exampleJson ();
    doc["num_input_points"] = -1;
    expectError (doc, "num_input_points: -1 is not >= 0");
  }
  {
    Json doc = exampleJson ();
    doc["parameters"]["radius"] = Json::array ();
    expectError (doc, "parameters.radius: expected a boolean, number or string, got array");
  }
  {
    Json doc = exampleJson ();
    doc["timings_ms"]["matching"] = "fast";
    expectError (doc, "timings_ms.matching: expected a number, got string");
  }
  {
    Json doc = exampleJson ();
    doc["instance_sets"][0].erase ("id");
    expectError (doc, "instance_sets[0].id: missing");
  }
  {
    Json doc = exampleJson ();
    doc["instance_sets"][0]["id"] = 0;
    expectError (doc, "instance_sets[0].id: 0 is not >= 1");
  }
  {
    Json doc = exampleJson ();
    doc["instance_sets"].push_back (doc["instance_sets"][0]);
    expectError (doc, "instance_sets[1].id: 3 is used twice");
  }
  {
    Json doc = exampleJson ();
    doc["instance_sets"][0]["instances"][1]["id"] = 10;
    expectError (doc, "instance_sets[0].instances[1].id: 10 is used twice");
  }
  {
    Json doc = exampleJson ();
    doc["instance_sets"][0]["instances"][0]["id"] = 1.5;
    expectError (doc, "instance_sets[0].instances[0].id: expected an integer, got number");
  }
  for (const char* field : {"id", "transform", "reflection", "score", "num_points"}) {
    Json doc = exampleJson ();
    doc["instance_sets"][0]["instances"][1].erase (field);
    expectError (doc, std::string ("instance_sets[0].instances[1].") + field + ": missing");
  }
  {
    Json doc = exampleJson ();
    doc["instance_sets"][0]["instances"][1]["transform"] = {1, 2, 3};
    expectError (doc, "instance_sets[0].instances[1].transform: expected 4 rows of 4 numbers "
                      "or 16 numbers, got a list of 3");
  }
  {
    Json doc = exampleJson ();
    doc["instance_sets"][0]["instances"][1]["transform"][2] = {0, 0, 1};
    expectError (doc, "instance_sets[0].instances[1].transform[2]: expected 4 numbers, got 3");
  }
  {
    Json doc = exampleJson ();
    doc["instance_sets"][0]["instances"][1]["transform"][2][3] = nullptr;
    expectError (doc, "instance_sets[0].instances[1].transform[2][3]: expected a number, got null");
  }
  {
    Json doc = exampleJson ();
    doc["instance_sets"][0]["instances"][1]["transform"][0][1] = 0.9;
    expectError (doc, "instance_sets[0].instances[1].transform: linear part is not a rotation");
  }
  {
    Json doc = exampleJson ();
    doc["instance_sets"][0]["instances"][1]["transform"][3] = {0, 0, 0, 2};
    expectError (doc, "instance_sets[0].instances[1].transform: last row is not 0 0 0 1");
  }
  {
    Json doc = exampleJson ();
    doc["instance_sets"][0]["instances"][1]["reflection"] = false;
    expectError (doc, "instance_sets[0].instances[1].reflection: false but the transform's "
                      "determinant is negative");
  }
  {
    Json doc = exampleJson ();
    doc["instance_sets"][0]["instances"][1]["reflection"] = "no";
    expectError (doc, "instance_sets[0].instances[1].reflection: expected true or false");
  }
  {
    Json doc = exampleJson ();
    doc["instance_sets"][0]["instances"][1]["score"] = "high";
    expectError (doc, "instance_sets[0].instances[1].score: expected a number, got string");
  }
  {
    Json doc = exampleJson ();
    doc["instance_sets"][0]["instances"][1]["num_points"] = 4;
    expectError (doc, "instance_sets[0].instances[1].num_points: 4 but \"points\" lists 3");
  }
  {
    Json doc = exampleJson ();
    doc["instance_sets"][0]["instances"][1]["points"][0] = -3;
    expectError (doc, "instance_sets[0].instances[1].points[0]: -3 is not >= 0");
  }
  {
    Json doc = exampleJson ();
    doc["instance_sets"][0]["instances"][1]["points"][0] = 100;
    expectError (doc, "instance_sets[0].instances[1].point_indices: 100 is outside the cloud "
                      "of 100 points");
  }
  {
    Json doc = exampleJson ();
    doc["instance_sets"][0]["instances"][1]["points"][0] = 0;
    expectError (doc, "point 0 belongs to two instances");
  }
  {
    Json doc = exampleJson ();
    doc["instance_sets"][0]["instances"][1]["features"][0] = 4;
    expectError (doc, "feature 4 belongs to two instances");
  }
}

TEST (SymmetryJson, NotJsonAtAll)
{
  try {
    pcl_symmetry::symmetryFromJson ("{\"format\": ", "broken.json");
    FAIL ();
  }
  catch (const InputError& e) {
    EXPECT_EQ (std::string (e.what ()).rfind ("broken.json: not valid JSON", 0), 0u) << e.what ();
  }
}

TEST (SymmetryJson, FileErrors)
{
  pcl_symmetry::test::TempDir dir;
  EXPECT_THROW (pcl_symmetry::readSymmetryFile (dir.path ("missing.json")), InputError);
  EXPECT_THROW (pcl_symmetry::readSymmetryFile (dir.path ()), InputError);
  std::ofstream (dir.path ("empty.json")).close ();
  try {
    pcl_symmetry::readSymmetryFile (dir.path ("empty.json"));
    FAIL ();
  }
  catch (const InputError& e) {
    EXPECT_NE (std::string (e.what ()).find ("empty.json: file is empty"), std::string::npos);
  }
}

TEST (SymmetryJson, FileRoundTrip)
{
  pcl_symmetry::test::TempDir dir;
  const std::string path = dir.path ("symmetry.json");
  pcl_symmetry::writeSymmetryFile (path, example ());
  const SymmetrySet read = pcl_symmetry::readSymmetryFile (path);
  EXPECT_EQ (read.numInstances (), 2u);
  EXPECT_EQ (read.instance_sets[0].instances[1].num_points, 3u);
}
