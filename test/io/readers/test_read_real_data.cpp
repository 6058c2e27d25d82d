/* readScan () on the real scans and meshes of ../shared/data (PCL_SYMMETRY_SHARED_DATA_DIR).
 * Each test skips when its file is absent. The expected values were read from the files with
 * head, tail and awk. */
#include "reader_test_utils.h"

#include <filesystem>

using pcl_symmetry::ReadOptions;
using pcl_symmetry::Recentring;
using pcl_symmetry::Scan;
using pcl_symmetry::readScan;

namespace {

/** The path of \a name in the shared data folder, or "" when it is absent. */
std::string
sharedFile (const std::string& name)
{
  const std::filesystem::path path = std::filesystem::path (PCL_SYMMETRY_SHARED_DATA_DIR) / name;
  return (std::filesystem::is_regular_file (path) ? path.string () : std::string ());
}

#define REQUIRE_SHARED_FILE(variable, name)                                                     \
  const std::string variable = sharedFile (name);                                               \
  if (variable.empty ())                                                                        \
  GTEST_SKIP () << name << " is not in " << PCL_SYMMETRY_SHARED_DATA_DIR << ": skipped"

void
expectPoint (const Scan& scan, std::size_t i, double x, double y, double z, double tolerance = 1e-5)
{
  const Eigen::Vector3d p = scan.filePoint (i);
  EXPECT_NEAR (p.x (), x, tolerance) << "point " << i;
  EXPECT_NEAR (p.y (), y, tolerance) << "point " << i;
  EXPECT_NEAR (p.z (), z, tolerance) << "point " << i;
}

} // namespace

TEST (ReadRealData, CgalBuildingPlyWithNormalsAndSegmentIndex)
{
  REQUIRE_SHARED_FILE (path, "facades/cgal_building.ply");
  const Scan scan = readScan (path);
  ASSERT_EQ (scan.cloud->size (), 100000u);
  EXPECT_TRUE (scan.offset.isZero ()); // coordinates within +-33 m
  EXPECT_TRUE (scan.has_normals);
  EXPECT_FALSE (scan.has_color);
  EXPECT_TRUE (scan.polygons.empty ());
  EXPECT_TRUE (scan.cloud->is_dense);
  // first line: 8.19821 -21.7553 7.88123 0 0 1 16; last: -5.53341 20.6638 10.8803 ... 1
  expectPoint (scan, 0, 8.19821, -21.7553, 7.88123);
  expectPoint (scan, 99999, -5.53341, 20.6638, 10.8803);
  EXPECT_FLOAT_EQ ((*scan.cloud)[0].normal_z, 1.0f);
  EXPECT_FLOAT_EQ ((*scan.cloud)[99999].normal_y, 0.999553f);
  ASSERT_EQ (scan.scalar_fields.size (), 1u);
  const std::vector<double>* segment = scan.findScalarField ("segment_index");
  ASSERT_NE (segment, nullptr);
  EXPECT_EQ (segment->front (), 16.0);
  EXPECT_EQ (segment->back (), 1.0);
  EXPECT_EQ (*std::min_element (segment->begin (), segment->end ()), -1.0);
  EXPECT_EQ (*std::max_element (segment->begin (), segment->end ()), 18.0);
}

TEST (ReadRealData, LabelledFacadeXyzWithSixColumns)
{
  REQUIRE_SHARED_FILE (path, "facades/building_1_facade_1_labelled.xyz");
  const Scan scan = readScan (path);
  ASSERT_EQ (scan.cloud->size (), 54864u);
  // |coordinates| < 1000 m: automatic recentring keeps the file frame.
  EXPECT_TRUE (scan.offset.isZero ());
  // Kept as float at ~430 m: half a float step is 3e-5 m.
  expectPoint (scan, 0, -77.135376, -421.348007, -14.491499, 4e-5);
  expectPoint (scan, 54863, -77.058001, -427.423935, -6.484749, 4e-5);
  ASSERT_EQ (scan.scalar_fields.size (), 3u);
  EXPECT_EQ (scan.scalar_fields[0].first, "column_3");
  EXPECT_EQ (scan.scalar_fields[0].second.front (), 33739.0);
  const std::vector<double>* classes = scan.findScalarField ("column_4");
  ASSERT_NE (classes, nullptr);
  EXPECT_EQ (std::count (classes->begin (), classes->end (), 0.0), 25499);
  EXPECT_EQ (std::count (classes->begin (), classes->end (), 1.0), 14355);
  EXPECT_EQ (std::count (classes->begin (), classes->end (), 2.0), 15010);
  EXPECT_EQ (scan.findScalarField ("column_5")->back (), 4.0);

  // Forced recentring: bounding-box centre (-76.791550, -427.550995, -9.241978), rounded.
  ReadOptions always;
  always.recentring = Recentring::always;
  const Scan centred = readScan (path, always);
  EXPECT_EQ (centred.offset, Eigen::Vector3d (-77, -428, -9));
  // Small local coordinates: far better than float at 430 m.
  expectPoint (centred, 0, -77.135376, -421.348007, -14.491499, 1e-6);
  expectPoint (centred, 54863, -77.058001, -427.423935, -6.484749, 1e-6);
  EXPECT_NEAR ((*centred.cloud)[0].y, -421.348007 + 428, 1e-6);
}

TEST (ReadRealData, GearsAsciiStlTriangleSoup)
{
  REQUIRE_SHARED_FILE (path, "cad/gears.stl");
  const Scan scan = readScan (path);
  ASSERT_EQ (scan.polygons.size (), 19426u);
  ASSERT_EQ (scan.cloud->size (), 3u * 19426u);
  expectPoint (scan, 0, -25.85, 0, 0);
  expectPoint (scan, 1, -25.799, 1.62313, 0);
  expectPoint (scan, 3, -25.799, -1.62313, 0); // second facet starts again: not welded
  EXPECT_EQ (scan.polygons.back ().vertices, (pcl::Indices{58275, 58276, 58277}));
  EXPECT_TRUE (scan.has_normals);
  EXPECT_FLOAT_EQ ((*scan.cloud)[0].normal_z, -1.0f);
}

TEST (ReadRealData, GearsWeldedOff)
{
  REQUIRE_SHARED_FILE (path, "cad/gears_welded.off");
  const Scan scan = readScan (path);
  ASSERT_EQ (scan.cloud->size (), 9719u);
  ASSERT_EQ (scan.polygons.size (), 19426u);
  expectPoint (scan, 0, -25.85, 0, 0);
  EXPECT_EQ (scan.polygons.front ().vertices, (pcl::Indices{0, 4, 2}));
  EXPECT_EQ (scan.polygons.back ().vertices, (pcl::Indices{8437, 8251, 8371}));
  EXPECT_FALSE (scan.has_normals);
}

TEST (ReadRealData, DragonBinaryPlyMeshWithNormals)
{
  REQUIRE_SHARED_FILE (path, "objects/stanford_asian_dragon_50k.ply");
  const Scan scan = readScan (path);
  ASSERT_EQ (scan.cloud->size (), 50002u);
  ASSERT_EQ (scan.polygons.size (), 100000u);
  ASSERT_TRUE (scan.has_normals);
  EXPECT_TRUE (scan.scalar_fields.empty ());
  // First vertex and faces, decoded from the binary file with Python's struct.
  expectPoint (scan, 0, -20.491657257080078, -12.344688415527344, 1.9961012601852417);
  EXPECT_FLOAT_EQ ((*scan.cloud)[0].normal_x, -0.4253386855125427f);
  EXPECT_FLOAT_EQ ((*scan.cloud)[0].normal_z, 0.7652003169059753f);
  EXPECT_EQ (scan.polygons.front ().vertices, (pcl::Indices{0, 758, 1}));
  EXPECT_EQ (scan.polygons.back ().vertices, (pcl::Indices{35139, 35136, 35134}));
}
