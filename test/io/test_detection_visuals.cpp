#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/io/detection_visuals.h>
#include <pcl_symmetry/io/scan_io.h>

#include "support/temp_dir.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <unistd.h>

namespace fs = std::filesystem;
using pcl_symmetry::Rgb;
using pcl_symmetry::SymmetrySet;
using pcl_symmetry::test::TempDir;

namespace {

/** A binary little-endian PLY read back by hand: the header's vertex properties (type, name)
  * and every vertex's values by property name. */
struct PlyFile
{
  std::vector<std::pair<std::string, std::string>> properties;
  std::vector<std::string> comments;
  std::vector<std::map<std::string, double>> vertices;
};

double
readValue (const std::string& type, const char*& data)
{
  // Decode little-endian bytes, whatever the machine.
  const auto bits = [&data] (int bytes) {
    std::uint64_t value = 0;
    for (int i = 0; i < bytes; ++i)
      value |= static_cast<std::uint64_t> (static_cast<unsigned char> (data[i])) << (8 * i);
    data += bytes;
    return value;
  };
  if (type == "uchar")
    return static_cast<double> (bits (1));
  if (type == "int") {
    const auto u = static_cast<std::uint32_t> (bits (4));
    std::int32_t v;
    std::memcpy (&v, &u, 4);
    return v;
  }
  if (type == "float") {
    const auto u = static_cast<std::uint32_t> (bits (4));
    float v;
    std::memcpy (&v, &u, 4);
    return v;
  }
  if (type == "double") {
    const std::uint64_t u = bits (8);
    double v;
    std::memcpy (&v, &u, 8);
    return v;
  }
  ADD_FAILURE () << "unexpected property type " << type;
  return 0.0;
}

PlyFile
readPly (const std::string& path)
{
  std::ifstream file (path, std::ios::binary);
  std::stringstream buffer;
  buffer << file.rdbuf ();
  const std::string bytes = buffer.str ();
  const std::string end = "end_header\n";
  const auto header_end = bytes.find (end);
  PlyFile ply;
  if (header_end == std::string::npos) {
    ADD_FAILURE () << path << ": no end_header";
    return ply;
  }
  std::istringstream header (bytes.substr (0, header_end));
  std::string line;
  std::size_t count = 0;
  std::getline (header, line);
  EXPECT_EQ (line, "ply");
  std::getline (header, line);
  EXPECT_EQ (line, "format binary_little_endian 1.0");
  while (std::getline (header, line)) {
    std::istringstream words (line);
    std::string word;
    words >> word;
    if (word == "element") {
      std::string name;
      words >> name >> count;
      EXPECT_EQ (name, "vertex");
    }
    else if (word == "property") {
      std::string type, name;
      words >> type >> name;
      ply.properties.emplace_back (type, name);
    }
    else if (word == "comment")
      ply.comments.push_back (line);
    else
      ADD_FAILURE () << "unexpected header line " << line;
  }
  std::size_t record = 0;
  for (const auto& property : ply.properties)
    record += property.first == "uchar" ? 1 : property.first == "double" ? 8 : 4;
  const std::size_t body = header_end + end.size ();
  EXPECT_EQ (bytes.size (), body + count * record) << path;
  if (bytes.size () != body + count * record)
    return ply;
  const char* data = bytes.data () + body;
  for (std::size_t i = 0; i < count; ++i) {
    std::map<std::string, double> vertex;
    for (const auto& property : ply.properties)
      vertex[property.second] = readValue (property.first, data);
    ply.vertices.push_back (std::move (vertex));
  }
  return ply;
}

Rgb
colourOf (const std::map<std::string, double>& vertex)
{
  return Rgb{{static_cast<std::uint8_t> (vertex.at ("red")),
              static_cast<std::uint8_t> (vertex.at ("green")),
              static_cast<std::uint8_t> (vertex.at ("blue"))}};
}

/** 10 points on a line, point 3 NaN. */
pcl::PointCloud<pcl::PointXYZ>
lineCloud ()
{
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (int i = 0; i < 10; ++i)
    cloud.push_back (pcl::PointXYZ (0.25f * static_cast<float> (i), -1.5f, 2.0f));
  cloud[3].x = cloud[3].y = cloud[3].z = std::numeric_limits<float>::quiet_NaN ();
  cloud.is_dense = false;
  return cloud;
}

/** Set 4 (instances 1, 2) and set 9 (instances 5, 6, 7): points 0-1, 2, 4-5, 6, 7. 3, 8 and 9
  * are uncovered. */
SymmetrySet
twoSets (const Eigen::Vector3d& offset)
{
  SymmetrySet symmetry;
  symmetry.offset = offset;
  pcl_symmetry::InstanceSet a;
  a.id = 4;
  a.instances.resize (2);
  a.instances[0].id = 1;
  a.instances[0].point_indices = {0, 1};
  a.instances[1].id = 2;
  a.instances[1].point_indices = {2};
  pcl_symmetry::InstanceSet b;
  b.id = 9;
  b.instances.resize (3);
  b.instances[0].id = 5;
  b.instances[0].point_indices = {4, 5};
  b.instances[1].id = 6;
  b.instances[1].point_indices = {6};
  b.instances[2].id = 7;
  b.instances[2].point_indices = {7};
  symmetry.instance_sets = {a, b};
  return symmetry;
}

std::vector<std::string>
filesIn (const std::string& dir)
{
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator (dir))
    names.push_back (entry.path ().filename ().string ());
  std::sort (names.begin (), names.end ());
  return names;
}

} // namespace

TEST (DetectionVisuals, InstanceColoursAreDistinctAndNeverGrey)
{
  std::set<Rgb> colours;
  for (std::size_t s = 0; s < 12; ++s)
    for (std::size_t k = 0; k < 8; ++k) {
      const Rgb colour = pcl_symmetry::instanceColour (s, k);
      EXPECT_NE (colour, pcl_symmetry::kUncoveredColour);
      // Saturated enough to tell from grey at a glance.
      const int spread = std::max ({colour[0], colour[1], colour[2]}) -
                         std::min ({colour[0], colour[1], colour[2]});
      EXPECT_GE (spread, 60) << s << " " << k;
      colours.insert (colour);
    }
  EXPECT_EQ (colours.size (), 12u * 8u);
  // The reference instance of each set is its full-strength hue; the first sets differ by
  // the golden angle: set 0 red, set 1 about 137.5 degrees (green), set 2 about 275 (violet).
  EXPECT_EQ (pcl_symmetry::instanceColour (0, 0), (Rgb{{255, 0, 0}}));
  const Rgb second = pcl_symmetry::instanceColour (1, 0);
  EXPECT_GT (second[1], second[0]);
  EXPECT_GT (second[1], second[2]);
  // Deterministic.
  EXPECT_EQ (pcl_symmetry::instanceColour (5, 3), pcl_symmetry::instanceColour (5, 3));
}

TEST (DetectionVisuals, ResidualMapGoesFromBlueToRed)
{
  const Rgb low = pcl_symmetry::residualColour (0.0);
  const Rgb high = pcl_symmetry::residualColour (1.0);
  EXPECT_GT (low[2], low[0]);
  EXPECT_GT (low[2], low[1]);
  EXPECT_GT (high[0], high[1]);
  EXPECT_GT (high[0], high[2]);
  EXPECT_EQ (pcl_symmetry::residualColour (-3.0), low);
  EXPECT_EQ (pcl_symmetry::residualColour (7.0), high);
  EXPECT_EQ (pcl_symmetry::residualColour (std::numeric_limits<double>::infinity ()), high);
  EXPECT_EQ (pcl_symmetry::residualColour (std::numeric_limits<double>::quiet_NaN ()),
             pcl_symmetry::kUncoveredColour);
  // Continuous: no jumps between neighbouring values; the middle is green-yellow.
  Rgb previous = low;
  for (int i = 1; i <= 1000; ++i) {
    const Rgb colour = pcl_symmetry::residualColour (i / 1000.0);
    for (int c = 0; c < 3; ++c)
      EXPECT_LE (std::abs (colour[c] - previous[c]), 2) << i;
    previous = colour;
  }
  const Rgb middle = pcl_symmetry::residualColour (0.5);
  EXPECT_GT (middle[1], middle[2]);
}

TEST (DetectionVisuals, InstancesPlyHoldsEveryPointWithItsIds)
{
  TempDir dir;
  const auto cloud = lineCloud ();
  const SymmetrySet symmetry = twoSets (Eigen::Vector3d::Zero ());
  const std::string path = dir.path ("instances.ply");
  pcl_symmetry::writeInstancesPly (path, cloud, symmetry);
  EXPECT_EQ (filesIn (dir.path ()), std::vector<std::string>{"instances.ply"});

  const PlyFile ply = readPly (path);
  const std::vector<std::pair<std::string, std::string>> expected_properties = {
      {"float", "x"},      {"float", "y"},   {"float", "z"},      {"uchar", "red"},
      {"uchar", "green"},  {"uchar", "blue"}, {"int", "set_id"}, {"int", "instance_id"}};
  EXPECT_EQ (ply.properties, expected_properties);
  ASSERT_EQ (ply.vertices.size (), cloud.size ());

  const int set_ids[] = {4, 4, 4, 0, 9, 9, 9, 9, 0, 0};
  const int instance_ids[] = {1, 1, 2, 0, 5, 5, 6, 7, 0, 0};
  const Rgb colours[] = {pcl_symmetry::instanceColour (0, 0), pcl_symmetry::instanceColour (0, 0),
                         pcl_symmetry::instanceColour (0, 1), pcl_symmetry::kUncoveredColour,
                         pcl_symmetry::instanceColour (1, 0), pcl_symmetry::instanceColour (1, 0),
                         pcl_symmetry::instanceColour (1, 1), pcl_symmetry::instanceColour (1, 2),
                         pcl_symmetry::kUncoveredColour,      pcl_symmetry::kUncoveredColour};
  for (std::size_t i = 0; i < cloud.size (); ++i) {
    const auto& vertex = ply.vertices[i];
    EXPECT_EQ (vertex.at ("set_id"), set_ids[i]) << i;
    EXPECT_EQ (vertex.at ("instance_id"), instance_ids[i]) << i;
    EXPECT_EQ (colourOf (vertex), colours[i]) << i;
    if (i == 3) {
      EXPECT_TRUE (std::isnan (vertex.at ("x")));
      continue;
    }
    EXPECT_EQ (vertex.at ("x"), cloud[i].x) << i;
    EXPECT_EQ (vertex.at ("y"), cloud[i].y) << i;
    EXPECT_EQ (vertex.at ("z"), cloud[i].z) << i;
  }

  // The library's own reader opens it: colour and the two ids as scalar fields.
  const pcl_symmetry::Scan scan = pcl_symmetry::readScan (path);
  ASSERT_EQ (scan.cloud->size (), cloud.size ());
  EXPECT_TRUE (scan.has_color);
  EXPECT_EQ ((*scan.cloud)[2].r, colours[2][0]);
  const std::vector<double>* instance_field = scan.findScalarField ("instance_id");
  ASSERT_NE (instance_field, nullptr);
  EXPECT_EQ ((*instance_field)[7], 7.0);
}

TEST (DetectionVisuals, LargeOffsetsAreWrittenAsDoubles)
{
  TempDir dir;
  const auto cloud = lineCloud ();
  const Eigen::Vector3d offset (512345.0, 5412345.0, 250.0);
  const std::string path = dir.path ("instances.ply");
  pcl_symmetry::writeInstancesPly (path, cloud, twoSets (offset));
  const PlyFile ply = readPly (path);
  ASSERT_GE (ply.properties.size (), 3u);
  EXPECT_EQ (ply.properties[0], (std::pair<std::string, std::string> ("double", "x")));
  EXPECT_EQ (ply.properties[2], (std::pair<std::string, std::string> ("double", "z")));
  ASSERT_EQ (ply.vertices.size (), cloud.size ());
  for (std::size_t i : {0u, 5u, 9u}) {
    EXPECT_EQ (ply.vertices[i].at ("x"), static_cast<double> (cloud[i].x) + offset.x ());
    EXPECT_EQ (ply.vertices[i].at ("y"), static_cast<double> (cloud[i].y) + offset.y ());
    EXPECT_EQ (ply.vertices[i].at ("z"), static_cast<double> (cloud[i].z) + offset.z ());
  }
  EXPECT_TRUE (std::isnan (ply.vertices[3].at ("y")));
  // The reader recentres on reading; its file coordinates are the georeferenced ones.
  const pcl_symmetry::Scan scan = pcl_symmetry::readScan (path);
  EXPECT_NEAR (scan.filePoint (9).x (), offset.x () + cloud[9].x, 1e-6);
  EXPECT_NEAR (scan.filePoint (9).y (), offset.y () + cloud[9].y, 1e-6);
}

TEST (DetectionVisuals, ResidualsPlyMapsResidualsToColours)
{
  TempDir dir;
  const auto cloud = lineCloud ();
  const SymmetrySet symmetry = twoSets (Eigen::Vector3d::Zero ());
  const float nan = std::numeric_limits<float>::quiet_NaN ();
  const std::vector<float> residuals = {0.0f,  0.005f, 0.01f, nan, 0.02f,
                                        0.0025f, 0.0075f, 1.0f, nan, nan};
  const std::string path = dir.path ("residuals.ply");
  pcl_symmetry::writeResidualsPly (path, cloud, symmetry, residuals, 0.01);

  const PlyFile ply = readPly (path);
  ASSERT_EQ (ply.properties.size (), 7u);
  EXPECT_EQ (ply.properties.back (), (std::pair<std::string, std::string> ("float", "residual")));
  ASSERT_EQ (ply.vertices.size (), cloud.size ());
  for (std::size_t i = 0; i < residuals.size (); ++i) {
    const auto& vertex = ply.vertices[i];
    if (std::isnan (residuals[i])) {
      EXPECT_TRUE (std::isnan (vertex.at ("residual"))) << i;
      EXPECT_EQ (colourOf (vertex), pcl_symmetry::kUncoveredColour) << i;
    }
    else {
      EXPECT_EQ (vertex.at ("residual"), residuals[i]) << i;
      EXPECT_EQ (colourOf (vertex), pcl_symmetry::residualColour (residuals[i] / 0.01)) << i;
    }
  }
  // At and above the maximum: the top of the map.
  EXPECT_EQ (colourOf (ply.vertices[2]), pcl_symmetry::residualColour (1.0));
  EXPECT_EQ (colourOf (ply.vertices[4]), pcl_symmetry::residualColour (1.0));
  EXPECT_EQ (colourOf (ply.vertices[0]), pcl_symmetry::residualColour (0.0));
}

TEST (DetectionVisuals, EmptyCloudGivesAnEmptyFile)
{
  TempDir dir;
  const pcl::PointCloud<pcl::PointXYZ> empty;
  pcl_symmetry::writeInstancesPly (dir.path ("instances.ply"), empty, SymmetrySet ());
  pcl_symmetry::writeResidualsPly (dir.path ("residuals.ply"), empty, SymmetrySet (), {}, 1.0);
  EXPECT_TRUE (readPly (dir.path ("instances.ply")).vertices.empty ());
  EXPECT_EQ (readPly (dir.path ("residuals.ply")).properties.size (), 7u);
}

TEST (DetectionVisuals, BadArgumentsWriteNothing)
{
  TempDir dir;
  const auto cloud = lineCloud ();
  SymmetrySet beyond = twoSets (Eigen::Vector3d::Zero ());
  beyond.instance_sets[0].instances[0].point_indices.push_back (10);
  EXPECT_THROW (pcl_symmetry::writeInstancesPly (dir.path ("a.ply"), cloud, beyond),
                std::invalid_argument);
  const SymmetrySet symmetry = twoSets (Eigen::Vector3d::Zero ());
  EXPECT_THROW (pcl_symmetry::writeResidualsPly (dir.path ("b.ply"), cloud, symmetry,
                                                 std::vector<float> (9, 0.0f), 1.0),
                std::invalid_argument);
  for (const double bad : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN ()})
    EXPECT_THROW (pcl_symmetry::writeResidualsPly (dir.path ("c.ply"), cloud, symmetry,
                                                   std::vector<float> (10, 0.0f), bad),
                  std::invalid_argument);
  EXPECT_TRUE (filesIn (dir.path ()).empty ());
}

TEST (DetectionVisuals, UnwritablePathsThrowOutputErrorNamingThePath)
{
  TempDir dir;
  const auto cloud = lineCloud ();
  const SymmetrySet symmetry = twoSets (Eigen::Vector3d::Zero ());
  const std::string missing_dir = dir.path ("no/such/dir/instances.ply");
  try {
    pcl_symmetry::writeInstancesPly (missing_dir, cloud, symmetry);
    ADD_FAILURE () << "no error";
  }
  catch (const pcl_symmetry::OutputError& e) {
    EXPECT_EQ (std::string (e.what ()).rfind (missing_dir + ": ", 0), 0u) << e.what ();
  }
  // A directory where the file should go.
  fs::create_directory (dir.path ("residuals.ply"));
  EXPECT_THROW (pcl_symmetry::writeResidualsPly (dir.path ("residuals.ply"), cloud, symmetry,
                                                 std::vector<float> (10, 0.0f), 1.0),
                pcl_symmetry::OutputError);
  EXPECT_EQ (filesIn (dir.path ()), std::vector<std::string>{"residuals.ply"});

  // A read-only directory (meaningless for root, who may write anyway).
  if (::geteuid () != 0) {
    fs::create_directory (dir.path ("locked"));
    fs::permissions (dir.path ("locked"), fs::perms::owner_read | fs::perms::owner_exec);
    EXPECT_THROW (pcl_symmetry::writeInstancesPly (dir.path ("locked/instances.ply"), cloud,
                                                   symmetry),
                  pcl_symmetry::OutputError);
    fs::permissions (dir.path ("locked"), fs::perms::owner_all);
    EXPECT_TRUE (filesIn (dir.path ("locked")).empty ());
  }
}

TEST (DetectionVisuals, RewritingReplacesTheFileAtomically)
{
  TempDir dir;
  const auto cloud = lineCloud ();
  const std::string path = dir.path ("instances.ply");
  pcl_symmetry::writeInstancesPly (path, cloud, twoSets (Eigen::Vector3d::Zero ()));
  pcl_symmetry::writeInstancesPly (path, cloud, SymmetrySet ());
  const PlyFile ply = readPly (path);
  ASSERT_EQ (ply.vertices.size (), cloud.size ());
  for (const auto& vertex : ply.vertices) {
    EXPECT_EQ (vertex.at ("instance_id"), 0.0);
    EXPECT_EQ (colourOf (vertex), pcl_symmetry::kUncoveredColour);
  }
  EXPECT_EQ (filesIn (dir.path ()), std::vector<std::string>{"instances.ply"});
}
