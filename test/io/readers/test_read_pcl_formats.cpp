/* Tests of the PCD and PLY readers (PCL's readers plus our field extraction and checks). */
#include "reader_test_utils.h"

#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <cmath>
#include <filesystem>
#include <limits>

using pcl_symmetry::ReadOptions;
using pcl_symmetry::Recentring;
using pcl_symmetry::Scan;
using pcl_symmetry::readScan;
using pcl_symmetry::test::bytesOf;
using pcl_symmetry::test::TempDir;
using pcl_symmetry::test::writeIn;

namespace {

void
expectPoint (const Scan& scan, std::size_t i, double x, double y, double z, double tolerance = 1e-5)
{
  const Eigen::Vector3d p = scan.filePoint (i);
  EXPECT_NEAR (p.x (), x, tolerance) << "point " << i;
  EXPECT_NEAR (p.y (), y, tolerance) << "point " << i;
  EXPECT_NEAR (p.z (), z, tolerance) << "point " << i;
}

pcl::PointCloud<pcl::PointXYZRGBNormal>
colouredCloud ()
{
  pcl::PointCloud<pcl::PointXYZRGBNormal> cloud;
  for (int i = 0; i < 3; ++i)
  {
    pcl::PointXYZRGBNormal p;
    p.x = 1.5f + i;
    p.y = -2.25f * i;
    p.z = 0.125f;
    p.r = static_cast<std::uint8_t> (10 + i);
    p.g = static_cast<std::uint8_t> (100 + i);
    p.b = static_cast<std::uint8_t> (200 + i);
    p.a = 255;
    p.normal_x = 0.0f;
    p.normal_y = i == 1 ? 1.0f : 0.0f;
    p.normal_z = i == 1 ? 0.0f : 1.0f;
    p.curvature = 0.5f * i;
    cloud.push_back (p);
  }
  return (cloud);
}

/** A PLY header followed by \a body. */
std::string
ply (const std::string& format, const std::string& elements, const std::string& body)
{
  return ("ply\nformat " + format + " 1.0\ncomment test\n" + elements + "end_header\n" + body);
}

} // namespace

// ---------------------------------------------------------------------------------------- PCD

TEST (ReadPcd, AllThreeEncodingsWithNormalsAndColour)
{
  const TempDir dir;
  const auto cloud = colouredCloud ();
  pcl::PCDWriter writer;
  const std::string ascii = dir.path ("ascii.pcd");
  const std::string binary = dir.path ("binary.PCD");
  const std::string compressed = dir.path ("compressed.pcd");
  ASSERT_EQ (writer.writeASCII (ascii, cloud), 0);
  ASSERT_EQ (writer.writeBinary (binary, cloud), 0);
  ASSERT_EQ (writer.writeBinaryCompressed (compressed, cloud), 0);
  for (const std::string& path : {ascii, binary, compressed})
  {
    SCOPED_TRACE (path);
    const Scan scan = readScan (path);
    ASSERT_EQ (scan.cloud->size (), 3u);
    EXPECT_EQ (scan.path, path);
    EXPECT_TRUE (scan.offset.isZero ());
    EXPECT_TRUE (scan.has_normals);
    EXPECT_TRUE (scan.has_color);
    EXPECT_TRUE (scan.cloud->is_dense);
    expectPoint (scan, 2, 3.5, -4.5, 0.125);
    const auto& p = (*scan.cloud)[1];
    EXPECT_EQ (p.r, 11);
    EXPECT_EQ (p.g, 101);
    EXPECT_EQ (p.b, 201);
    EXPECT_EQ (p.a, 255);
    EXPECT_FLOAT_EQ (p.normal_y, 1.0f);
    EXPECT_FLOAT_EQ (p.normal_z, 0.0f);
    // curvature is a scalar field, and is copied to the points.
    ASSERT_EQ (scan.scalar_fields.size (), 1u);
    EXPECT_EQ (scan.scalar_fields[0].first, "curvature");
    EXPECT_DOUBLE_EQ (scan.scalar_fields[0].second[2], 1.0);
    EXPECT_FLOAT_EQ ((*scan.cloud)[2].curvature, 1.0f);
  }
}

TEST (ReadPcd, PlainXyzIntensityAndLabel)
{
  const TempDir dir;
  pcl::PointCloud<pcl::PointXYZ> xyz;
  xyz.push_back (pcl::PointXYZ (1, 2, 3));
  xyz.push_back (pcl::PointXYZ (4, 5, 6));
  const std::string plain = dir.path ("plain.pcd");
  ASSERT_EQ (pcl::io::savePCDFileBinary (plain, xyz), 0);
  const Scan scan = readScan (plain);
  ASSERT_EQ (scan.cloud->size (), 2u);
  expectPoint (scan, 1, 4, 5, 6);
  EXPECT_FALSE (scan.has_normals);
  EXPECT_FALSE (scan.has_color);
  EXPECT_TRUE (std::isnan ((*scan.cloud)[0].normal_x));
  EXPECT_EQ ((*scan.cloud)[0].r, 0);
  EXPECT_TRUE (scan.scalar_fields.empty ());

  pcl::PointCloud<pcl::PointXYZRGBL> labelled;
  pcl::PointXYZRGBL p;
  p.x = 1;
  p.y = 2;
  p.z = 3;
  p.r = 1;
  p.g = 2;
  p.b = 3;
  p.label = 42;
  labelled.push_back (p);
  const std::string with_label = dir.path ("label.pcd");
  ASSERT_EQ (pcl::io::savePCDFileASCII (with_label, labelled), 0);
  const Scan l = readScan (with_label);
  ASSERT_NE (l.findScalarField ("label"), nullptr);
  EXPECT_EQ ((*l.findScalarField ("label"))[0], 42.0);
  EXPECT_TRUE (l.has_color);
  EXPECT_EQ ((*l.cloud)[0].b, 3);

  pcl::PointCloud<pcl::PointXYZI> intensity;
  pcl::PointXYZI q;
  q.x = q.y = q.z = 0.0f;
  q.intensity = 0.75f;
  intensity.push_back (q);
  const std::string with_intensity = dir.path ("intensity.pcd");
  ASSERT_EQ (pcl::io::savePCDFileBinaryCompressed (with_intensity, intensity), 0);
  const Scan i = readScan (with_intensity);
  ASSERT_NE (i.findScalarField ("intensity"), nullptr);
  EXPECT_DOUBLE_EQ ((*i.findScalarField ("intensity"))[0], 0.75);
}

TEST (ReadPcd, MultiValueFieldsAndPadding)
{
  const TempDir dir;
  const std::string path = writeIn (dir, "multi.pcd",
                                      "VERSION .7\nFIELDS x y z _ histogram\nSIZE 4 4 4 1 2\n"
                                      "TYPE F F F U I\nCOUNT 1 1 1 4 2\nWIDTH 1\nHEIGHT 1\n"
                                      "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 1\nDATA ascii\n"
                                      "1 2 3 0 0 0 0 -7 9\n");
  const Scan scan = readScan (path);
  ASSERT_EQ (scan.scalar_fields.size (), 2u);
  EXPECT_EQ (scan.scalar_fields[0].first, "histogram_0");
  EXPECT_EQ (scan.scalar_fields[0].second[0], -7.0);
  EXPECT_EQ (scan.scalar_fields[1].first, "histogram_1");
  EXPECT_EQ (scan.scalar_fields[1].second[0], 9.0);
}

TEST (ReadPcd, NanPointsAreKeptInOrder)
{
  const TempDir dir;
  pcl::PointCloud<pcl::PointXYZ> cloud;
  const float nan = std::numeric_limits<float>::quiet_NaN ();
  cloud.push_back (pcl::PointXYZ (2000, 0, 0));
  cloud.push_back (pcl::PointXYZ (nan, nan, nan));
  cloud.push_back (pcl::PointXYZ (2010, 4, 1));
  cloud.is_dense = false;
  const std::string path = dir.path ("nan.pcd");
  ASSERT_EQ (pcl::io::savePCDFileBinary (path, cloud), 0);
  const Scan scan = readScan (path);
  ASSERT_EQ (scan.cloud->size (), 3u);
  EXPECT_FALSE (scan.cloud->is_dense);
  EXPECT_TRUE (std::isnan ((*scan.cloud)[1].x));
  // The offset comes from the finite points only (2000 > 1000: automatic recentring).
  EXPECT_EQ (scan.offset, Eigen::Vector3d (2005, 2, 1)); // round (0.5) = 1
  expectPoint (scan, 2, 2010, 4, 1);

  // ASCII "nan" too
  const std::string ascii = writeIn (dir, "nan_ascii.pcd",
                                       "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
                                       "WIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\n"
                                       "1 2 3\nnan nan nan\n");
  const Scan a = readScan (ascii);
  ASSERT_EQ (a.cloud->size (), 2u);
  EXPECT_TRUE (std::isnan ((*a.cloud)[1].z));
  EXPECT_FALSE (a.cloud->is_dense);
}

TEST (ReadPcd, OrganisedKeepsWidthAndHeight)
{
  const TempDir dir;
  pcl::PointCloud<pcl::PointXYZ> cloud (4, 3);
  for (std::size_t i = 0; i < cloud.size (); ++i)
    cloud[i] = pcl::PointXYZ (static_cast<float> (i), 0, 1);
  const std::string path = dir.path ("organised.pcd");
  ASSERT_EQ (pcl::io::savePCDFileBinary (path, cloud), 0);
  const Scan scan = readScan (path);
  EXPECT_EQ (scan.cloud->width, 4u);
  EXPECT_EQ (scan.cloud->height, 3u);
  EXPECT_TRUE (scan.cloud->isOrganized ());
  expectPoint (scan, 7, 7, 0, 1);
}

TEST (ReadPcd, DoubleCoordinatesSurviveToOneMillimetre)
{
  const TempDir dir;
  const std::string ascii = writeIn (dir, "geo_ascii.pcd",
                                       "# georeferenced\nVERSION .7\nFIELDS x y z intensity\nSIZE 8 8 8 2\n"
                                       "TYPE F F F U\nCOUNT 1 1 1 1\nWIDTH 2\nHEIGHT 1\n"
                                       "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\n"
                                       "500000.123 4500000.456 12.5 7\n500010 4500020 14.5 9\n");
  // The same as binary, written by PCL from a PCLPointCloud2 with FLOAT64 fields.
  pcl::PCLPointCloud2 blob;
  blob.width = 2;
  blob.height = 1;
  for (const char* name : {"x", "y", "z"})
  {
    pcl::PCLPointField field;
    field.name = name;
    field.offset = static_cast<std::uint32_t> (8 * blob.fields.size ());
    field.datatype = pcl::PCLPointField::FLOAT64;
    field.count = 1;
    blob.fields.push_back (field);
  }
  blob.point_step = 24;
  blob.row_step = 48;
  for (const double v : {500000.123, 4500000.456, 12.5, 500010.0, 4500020.0, 14.5})
  {
    const std::string b = bytesOf (v);
    blob.data.insert (blob.data.end (), b.begin (), b.end ());
  }
  const std::string binary = dir.path ("geo_binary.pcd");
  ASSERT_EQ (pcl::PCDWriter ().writeBinary (binary, blob), 0);

  for (const std::string& path : {ascii, binary})
  {
    SCOPED_TRACE (path);
    const Scan scan = readScan (path);
    ASSERT_EQ (scan.cloud->size (), 2u);
    EXPECT_EQ (scan.offset, Eigen::Vector3d (500005, 4500010, 14));
    expectPoint (scan, 0, 500000.123, 4500000.456, 12.5, 1e-3);
    expectPoint (scan, 1, 500010.0, 4500020.0, 14.5, 1e-3);
  }
  EXPECT_EQ ((*readScan (ascii).findScalarField ("intensity"))[1], 9.0);
}

TEST (ReadPcd, Errors)
{
  const TempDir dir;
  const std::string header = "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
                             "WIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\n";
  std::string path = writeIn (dir, "a.pcd", header + "1 2 3\n4 abc 6\n");
  EXPECT_INPUT_ERROR (readScan (path), path, "line 12: point 1: value 2 'abc' is not a number");
  path = writeIn (dir, "b.pcd", header + "1 2 3\n4 5\n");
  EXPECT_INPUT_ERROR (readScan (path), path, "line 12: point 1: expected 3 values, got 2");
  path = writeIn (dir, "c.pcd", header + "1 2 3\n");
  EXPECT_INPUT_ERROR (readScan (path), path, "the file ends after 1 of 2 points");
  path = writeIn (dir, "d.pcd", header + "1 2 3\n4 5 6\n7 8 9\n");
  EXPECT_INPUT_ERROR (readScan (path), path, "line 13: more points than the 2 the header declares");

  // A lying POINTS count: PCL alone would try to allocate 12 GB for it.
  std::string lying = header;
  lying.replace (lying.find ("WIDTH 2"), 7, "WIDTH 1000000000");
  lying.replace (lying.find ("POINTS 2"), 8, "POINTS 1000000000");
  path = writeIn (dir, "e.pcd", lying + "1 2 3\n");
  EXPECT_INPUT_ERROR (readScan (path), path, "the file ends after 1 of 1000000000 points");
  // PCL allocates at every POINTS line, so a second one cannot hide a lying first one.
  std::string twice = header;
  twice.replace (twice.find ("POINTS 2"), 8, "POINTS 2000000000\nPOINTS 2");
  path = writeIn (dir, "twice.pcd", twice + "1 2 3\n4 5 6\n");
  EXPECT_INPUT_ERROR (readScan (path), path, "PCD header line 10: 'POINTS' is given twice");
  // PCL skips empty lines, but crashes on a line of white space before FIELDS and reads no
  // points with one after it.
  path = writeIn (dir, "blank.pcd", "VERSION .7\r\n\r\n" + header.substr (11) + "1 2 3\n4 5 6\n");
  EXPECT_INPUT_ERROR (readScan (path), path, "PCD header line 2: a line of only white space");
  path = writeIn (dir, "blank_after_fields.pcd",
                  "FIELDS x y z\n \t\n" + header.substr (24) + "1 2 3\n4 5 6\n");
  EXPECT_INPUT_ERROR (readScan (path), path, "PCD header line 2: a line of only white space");
  path = writeIn (dir, "empty_line.pcd", "FIELDS x y z\n\n" + header.substr (24) + "1 2 3\n4 5 6\n");
  EXPECT_EQ (readScan (path).cloud->size (), 2u);
  std::string lying_binary = lying;
  lying_binary.replace (lying_binary.find ("DATA ascii"), 10, "DATA binary");
  path = writeIn (dir, "f.pcd", lying_binary + std::string (24, '\0'));
  EXPECT_INPUT_ERROR (readScan (path), path, "PCD header says 1000000000 points of 12 bytes");
  // PCL reads header entries on after DATA: binary data that begins like one (here after an
  // empty line and a comment, which PCL skips) would be taken for it (found by fuzz/fuzz_pcd,
  // a use after free inside PCL's reader). Data that only contains the word is fine.
  std::string binary_header = header;
  binary_header.replace (binary_header.find ("DATA ascii"), 10, "DATA binary");
  std::string data = "COLUMNSP" + std::string (16, '\0');
  path = writeIn (dir, "data_like_fields.pcd", binary_header + data);
  EXPECT_INPUT_ERROR (readScan (path), path, "PCD data begins with \"FIELDS\"");
  path = writeIn (dir, "data_like_width.pcd", binary_header + "\n# x\nWIDTH 5" + std::string (14, '\0'));
  EXPECT_INPUT_ERROR (readScan (path), path, "PCD data begins with \"WIDTH\"");
  // PCL trims every isspace character off a line first: vertical tabs before a '#' make a
  // comment of it too, and of spaces and form feeds before an entry the entry.
  path = writeIn (dir, "data_vt_comment.pcd", binary_header + "\v\v# x\nPOINTS 1\n" + std::string (10, '\0'));
  EXPECT_INPUT_ERROR (readScan (path), path, "PCD data begins with \"POINTS\"");
  path = writeIn (dir, "data_ff_entry.pcd", binary_header + " \fCOLUMNS x" + std::string (14, '\0'));
  EXPECT_INPUT_ERROR (readScan (path), path, "PCD data begins with \"FIELDS\"");
  path = writeIn (dir, "data_with_word.pcd", binary_header + std::string (4, '\0') + "WIDTH 55" + std::string (12, '\0'));
  EXPECT_EQ (readScan (path).cloud->size (), 2u);

  // A truncated binary file written by PCL
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (int i = 0; i < 10; ++i)
    cloud.push_back (pcl::PointXYZ (1, 2, static_cast<float> (i)));
  path = dir.path ("truncated.pcd");
  ASSERT_EQ (pcl::io::savePCDFileBinary (path, cloud), 0);
  std::filesystem::resize_file (path, std::filesystem::file_size (path) - 20);
  EXPECT_INPUT_ERROR (readScan (path), path, "PCD header says 10 points of 12 bytes");
  path = dir.path ("truncated_compressed.pcd");
  ASSERT_EQ (pcl::io::savePCDFileBinaryCompressed (path, cloud), 0);
  std::filesystem::resize_file (path, std::filesystem::file_size (path) - 5);
  EXPECT_INPUT_ERROR (readScan (path), path, "binary_compressed PCD");

  path = writeIn (dir, "g.pcd", "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n");
  EXPECT_INPUT_ERROR (readScan (path), path, "the file ends before the DATA line");
  path = writeIn (dir, "h.pcd", "VERSION .7\nFIELDS x y z\nSIZE 4 4\n");
  EXPECT_INPUT_ERROR (readScan (path), path, "PCD header line 3: SIZE has 2 entries for 3 fields");
  path = writeIn (dir, "i.pcd", "hello world\n");
  EXPECT_INPUT_ERROR (readScan (path), path, "PCD header line 1: unknown header entry 'hello'");
  path = writeIn (dir, "j.pcd", "FIELDS a b c\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nPOINTS 1\nDATA ascii\n1 2 3\n");
  EXPECT_INPUT_ERROR (readScan (path), path, "the points have no x, y and z fields");
  path = writeIn (dir, "k.pcd", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 3\nHEIGHT 2\nPOINTS 5\nDATA ascii\n");
  EXPECT_INPUT_ERROR (readScan (path), path, "WIDTH 3 x HEIGHT 2 is not POINTS 5");
}

// ---------------------------------------------------------------------------------------- PLY

TEST (ReadPly, AsciiPointsWithNormalsAndSegmentIndex)
{
  const TempDir dir;
  const std::string path = writeIn (dir, 
    "points.ply", ply ("ascii",
                       "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                       "property float nx\nproperty float ny\nproperty float nz\n"
                       "property int segment_index\n",
                       "8.19821 -21.7553 7.88123 0 0 1 16\n"
                       "-3.08065 21.6219 -1.45825 0.0214952 0.999419 0.0264638 1\n"
                       "1 2 3 1 0 0 -1\n"));
  const Scan scan = readScan (path);
  ASSERT_EQ (scan.cloud->size (), 3u);
  expectPoint (scan, 1, -3.08065, 21.6219, -1.45825);
  ASSERT_TRUE (scan.has_normals);
  EXPECT_FLOAT_EQ ((*scan.cloud)[1].normal_y, 0.999419f);
  EXPECT_FALSE (scan.has_color);
  ASSERT_EQ (scan.scalar_fields.size (), 1u);
  EXPECT_EQ (scan.scalar_fields[0].first, "segment_index");
  EXPECT_EQ (scan.scalar_fields[0].second, (std::vector<double>{16, 1, -1}));
  EXPECT_TRUE (scan.polygons.empty ());
}

TEST (ReadPly, BinaryPointsWithColourAndIntensity)
{
  const TempDir dir;
  std::string body;
  for (int i = 0; i < 2; ++i)
  {
    body += bytesOf (1.0f + i) + bytesOf (2.0f) + bytesOf (3.0f);
    body += std::string (1, static_cast<char> (10 * i + 5)) + std::string (1, char (100)) +
            std::string (1, static_cast<char> (250));
    body += bytesOf (0.25f * i);
  }
  const std::string path = writeIn (dir, 
    "colour.ply", ply ("binary_little_endian",
                       "element vertex 2\nproperty float x\nproperty float y\nproperty float z\n"
                       "property uchar red\nproperty uchar green\nproperty uchar blue\n"
                       "property float intensity\n",
                       body));
  const Scan scan = readScan (path);
  ASSERT_EQ (scan.cloud->size (), 2u);
  expectPoint (scan, 1, 2, 2, 3);
  ASSERT_TRUE (scan.has_color);
  EXPECT_EQ ((*scan.cloud)[1].r, 15);
  EXPECT_EQ ((*scan.cloud)[1].g, 100);
  EXPECT_EQ ((*scan.cloud)[1].b, 250);
  EXPECT_EQ ((*scan.cloud)[1].a, 255);
  ASSERT_NE (scan.findScalarField ("intensity"), nullptr);
  EXPECT_DOUBLE_EQ ((*scan.findScalarField ("intensity"))[1], 0.25);
  EXPECT_EQ (scan.scalar_fields.size (), 1u);

  // Float colours in 0..1
  const std::string floats = writeIn (dir, 
    "float_colour.ply", ply ("ascii",
                             "element vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
                             "property float red\nproperty float green\nproperty float blue\n",
                             "0 0 0 1 0.5 0\n"));
  const Scan f = readScan (floats);
  ASSERT_TRUE (f.has_color);
  EXPECT_EQ ((*f.cloud)[0].r, 255);
  EXPECT_EQ ((*f.cloud)[0].g, 128);
  EXPECT_TRUE (f.scalar_fields.empty ());
}

TEST (ReadPly, AsciiAndBinaryMeshes)
{
  const TempDir dir;
  const std::string elements = "element vertex 5\nproperty float x\nproperty float y\nproperty float z\n"
                               "element face 2\nproperty list uchar int vertex_indices\n";
  const std::string ascii = writeIn (dir, 
    "mesh.ply", ply ("ascii", elements, "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0.5 0.5 1\n4 0 1 2 3\n3 0 1 4\n"));

  // Binary, with normals, in both byte orders
  const auto binaryMesh = [] (bool big_endian) {
    const auto put = [big_endian] (auto value) {
      std::string b = bytesOf (value);
      if (big_endian)
        std::reverse (b.begin (), b.end ());
      return (b);
    };
    std::string body;
    const float v[5][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5f, 0.5f, 1}};
    for (const auto& p : v)
      body += put (p[0]) + put (p[1]) + put (p[2]) + put (0.0f) + put (0.0f) + put (1.0f);
    body += std::string (1, char (4)) + put (std::int32_t (0)) + put (std::int32_t (1)) +
            put (std::int32_t (2)) + put (std::int32_t (3));
    body += std::string (1, char (3)) + put (std::int32_t (0)) + put (std::int32_t (1)) +
            put (std::int32_t (4));
    return (ply (big_endian ? "binary_big_endian" : "binary_little_endian",
                 "element vertex 5\nproperty float x\nproperty float y\nproperty float z\n"
                 "property float nx\nproperty float ny\nproperty float nz\n"
                 "element face 2\nproperty list uchar int vertex_indices\n",
                 body));
  };
  const std::string little = writeIn (dir, "little.ply", binaryMesh (false));
  const std::string big = writeIn (dir, "big.ply", binaryMesh (true));

  for (const std::string& path : {ascii, little, big})
  {
    SCOPED_TRACE (path);
    const Scan scan = readScan (path);
    ASSERT_EQ (scan.cloud->size (), 5u);
    expectPoint (scan, 4, 0.5, 0.5, 1);
    ASSERT_EQ (scan.polygons.size (), 2u);
    EXPECT_EQ (scan.polygons[0].vertices, (pcl::Indices{0, 1, 2, 3}));
    EXPECT_EQ (scan.polygons[1].vertices, (pcl::Indices{0, 1, 4}));
    EXPECT_EQ (scan.has_normals, path != ascii);
    if (scan.has_normals)
    {
      EXPECT_FLOAT_EQ ((*scan.cloud)[3].normal_z, 1.0f);
    }
  }
}

TEST (ReadPly, DoubleCoordinatesSurviveToOneMillimetre)
{
  const TempDir dir;
  const std::string elements = "element vertex 2\nproperty double x\nproperty double y\n"
                               "property double z\nproperty uchar label\n";
  const std::string ascii = writeIn (dir, 
    "geo_ascii.ply", ply ("ascii", elements, "500000.123 4500000.456 12.5 3\n500010 4500020 14.5 4\n"));
  std::string body;
  body += bytesOf (500000.123) + bytesOf (4500000.456) + bytesOf (12.5) + std::string (1, char (3));
  body += bytesOf (500010.0) + bytesOf (4500020.0) + bytesOf (14.5) + std::string (1, char (4));
  const std::string binary = writeIn (dir, "geo_binary.ply", ply ("binary_little_endian", elements, body));
  for (const std::string& path : {ascii, binary})
  {
    SCOPED_TRACE (path);
    const Scan scan = readScan (path);
    ASSERT_EQ (scan.cloud->size (), 2u);
    EXPECT_EQ (scan.offset, Eigen::Vector3d (500005, 4500010, 14));
    expectPoint (scan, 0, 500000.123, 4500000.456, 12.5, 1e-3);
    expectPoint (scan, 1, 500010.0, 4500020.0, 14.5, 1e-3);
    ASSERT_NE (scan.findScalarField ("label"), nullptr);
    EXPECT_EQ ((*scan.findScalarField ("label"))[1], 4.0);
  }
}

TEST (ReadPly, NanPointsAreKept)
{
  const TempDir dir;
  const float nan = std::numeric_limits<float>::quiet_NaN ();
  std::string body = bytesOf (1.0f) + bytesOf (2.0f) + bytesOf (3.0f);
  body += bytesOf (nan) + bytesOf (nan) + bytesOf (nan);
  body += bytesOf (4.0f) + bytesOf (5.0f) + bytesOf (6.0f);
  const std::string path = writeIn (dir, 
    "nan.ply", ply ("binary_little_endian",
                    "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n", body));
  const Scan scan = readScan (path);
  ASSERT_EQ (scan.cloud->size (), 3u);
  EXPECT_FALSE (scan.cloud->is_dense);
  EXPECT_TRUE (std::isnan ((*scan.cloud)[1].y));
  expectPoint (scan, 2, 4, 5, 6);

  const std::string ascii = writeIn (dir, 
    "nan_ascii.ply", ply ("ascii", "element vertex 2\nproperty float x\nproperty float y\nproperty float z\n",
                          "nan nan nan\n1 2 3\n"));
  const Scan a = readScan (ascii);
  ASSERT_EQ (a.cloud->size (), 2u);
  EXPECT_TRUE (std::isnan ((*a.cloud)[0].x));
  EXPECT_FALSE (a.cloud->is_dense);
  expectPoint (a, 1, 1, 2, 3);
}

TEST (ReadPly, Errors)
{
  const TempDir dir;
  const std::string xyz = "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n";
  const std::string faces = "element face 1\nproperty list uchar int vertex_indices\n";
  std::string path = writeIn (dir, "a.ply", ply ("ascii", xyz + faces, "0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"));
  EXPECT_INPUT_ERROR (readScan (path), path, "face 0 refers to vertex 7, but there are 3 vertices");
  path = writeIn (dir, "b.ply", ply ("ascii", xyz, "0 0 0\n1 abc 0\n0 1 0\n"));
  EXPECT_INPUT_ERROR (readScan (path), path, "line 10: vertex 1: 'y' value 'abc' is not a number");
  path = writeIn (dir, "c.ply", ply ("ascii", xyz, "0 0 0\n1 0\n0 1 0\n"));
  EXPECT_INPUT_ERROR (readScan (path), path, "line 10: vertex 1: expected 1 more value(s) for 'z', the line has 0");
  path = writeIn (dir, "d.ply", ply ("ascii", xyz, "0 0 0\n1 0 0\n"));
  EXPECT_INPUT_ERROR (readScan (path), path, "the file ends after 2 of 3 vertex elements");
  path = writeIn (dir, "e.ply", ply ("ascii", xyz, "0 0 0\n1 0 0\n0 1 0\n5 5 5\n"));
  EXPECT_INPUT_ERROR (readScan (path), path, "line 12: unexpected data after the last element");
  path = writeIn (dir, "f.ply", ply ("ascii", xyz + faces, "0 0 0\n1 0 0\n0 1 0\n3 0 1 -2\n"));
  EXPECT_INPUT_ERROR (readScan (path), path, "refers to vertex -2");
  path = writeIn (dir, "g.ply", ply ("ascii", xyz + faces, "0 0 0\n1 0 0\n0 1 0\n2 0 1\n"));
  EXPECT_INPUT_ERROR (readScan (path), path, "face 0 has 2 vertices, at least 3 are needed");

  // Binary: a truncated vertex block, and a truncated face list, found by walking the lists.
  std::string body = bytesOf (0.0f) + bytesOf (0.0f) + bytesOf (0.0f) + bytesOf (1.0f);
  path = writeIn (dir, "h.ply", ply ("binary_little_endian", xyz, body));
  EXPECT_INPUT_ERROR (readScan (path), path,
                      "PLY header declares 3 vertex elements of at least 12 bytes each, but the file has only 16 bytes");
  body = std::string (36, '\0') + std::string (1, char (3)) + bytesOf (std::int32_t (0));
  path = writeIn (dir, "i.ply", ply ("binary_little_endian", xyz + faces, body));
  EXPECT_INPUT_ERROR (readScan (path), path, "PLY data ends inside face 0 of 1 (truncated file?)");
  // A lying count: two billion vertices.
  path = writeIn (dir, "j.ply", ply ("binary_little_endian",
                                  "element vertex 2000000000\nproperty float x\nproperty float y\n"
                                  "property float z\n",
                                  std::string (24, '\0')));
  EXPECT_INPUT_ERROR (readScan (path), path, "declares 2000000000 vertex elements");

  path = writeIn (dir, "k.ply", "ply\nformat ascii 2.0\nend_header\n");
  EXPECT_INPUT_ERROR (readScan (path), path, "PLY header line 2: unsupported version '2.0'");
  path = writeIn (dir, "l.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n");
  EXPECT_INPUT_ERROR (readScan (path), path, "the file ends before end_header");
  path = writeIn (dir, "m.ply", "PLY\nformat ascii 1.0\nend_header\n");
  EXPECT_INPUT_ERROR (readScan (path), path, "PLY header line 1: not a PLY file");
  path = writeIn (dir, "n.ply", ply ("ascii", xyz + "element face 1\nproperty list int int vertex_indices\n",
                                  "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"));
  EXPECT_INPUT_ERROR (readScan (path), path, "PLY header line 9: list count type 'int' is not supported");
  path = writeIn (dir, "o.ply", ply ("ascii", "element vertex 1\nproperty float x\nproperty float y\n", "1 2\n"));
  EXPECT_INPUT_ERROR (readScan (path), path, "the points have no x, y and z fields");
  path = writeIn (dir, "p.ply", ply ("ascii", "element vertex 1\nproperty real x\n", "1\n"));
  EXPECT_INPUT_ERROR (readScan (path), path, "unknown property type 'real'");
}

TEST (ReadPly, LayoutsPclGetsWrongAreRefused)
{
  // PCL 1.13's PLYReader aborts on an assert (), misplaces fields or drops faces silently on
  // these; each must be a clear InputError instead.
  const TempDir dir;
  const std::string xyz = "element vertex 1\nproperty float x\nproperty float y\nproperty float z\n";
  std::string path = writeIn (dir, "bgr.ply", ply ("ascii", xyz + "property uchar blue\nproperty uchar green\n"
                                                               "property uchar red\n",
                                                  "0 0 0 1 2 3\n"));
  EXPECT_INPUT_ERROR (readScan (path), path, "uchar red, green and blue must be consecutive, in this order");
  path = writeIn (dir, "alpha.ply", ply ("ascii", xyz + "property uchar alpha\n", "0 0 0 1\n"));
  EXPECT_INPUT_ERROR (readScan (path), path, "uchar alpha without uchar red");
  path = writeIn (dir, "list.ply", ply ("ascii", xyz + "property list uchar float extra\n", "0 0 0 2 1 2\n"));
  EXPECT_INPUT_ERROR (readScan (path), path, "list property 'extra' on vertices");
  path = writeIn (dir, "ushort.ply", ply ("ascii", xyz + "element face 0\nproperty list uchar ushort vertex_indices\n",
                                       "0 0 0\n"));
  EXPECT_INPUT_ERROR (readScan (path), path, "face list 'vertex_indices' must be");
  path = writeIn (dir, "grid.ply", "ply\nformat ascii 1.0\nobj_info num_cols 100000\nobj_info num_rows 100000\n" +
                                  xyz + "end_header\n0 0 0\n");
  EXPECT_INPUT_ERROR (readScan (path), path, "obj_info num_cols x num_rows (100000 x 100000)");
  // PCL's obj_info callback splits the whole line at spaces and tabs and asserts that the
  // first piece is "obj_info": white space before it aborted the process.
  path = writeIn (dir, "indented.ply", "ply\nformat ascii 1.0\n\t obj_info num_cols 1\n" + xyz + "end_header\n0 0 0\n");
  EXPECT_INPUT_ERROR (readScan (path), path, "PLY header line 3: white space before obj_info");
  // PCL reads the size from pieces cut at spaces and tabs only: "num_cols\v5" is no size to it.
  path = writeIn (dir, "vtab.ply", "ply\nformat ascii 1.0\nobj_info num_cols\v100000\nobj_info num_rows 100000\n" +
                                  xyz + "end_header\n0 0 0\n");
  EXPECT_EQ (readScan (path).cloud->size (), 1u);

  // The supported colour layout, with alpha, still reads.
  path = writeIn (dir, "rgba.ply", ply ("ascii", xyz + "property uchar red\nproperty uchar green\n"
                                                    "property uchar blue\nproperty uchar alpha\n",
                                     "0 0 0 1 2 3 4\n"));
  const Scan scan = readScan (path);
  ASSERT_TRUE (scan.has_color);
  EXPECT_EQ ((*scan.cloud)[0].r, 1);
  EXPECT_EQ ((*scan.cloud)[0].b, 3);
  EXPECT_EQ ((*scan.cloud)[0].a, 4);
  EXPECT_TRUE (scan.scalar_fields.empty ());
}
