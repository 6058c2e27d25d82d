/* Tests of our own parsers (XYZ, OFF, OBJ, STL) through readScanFromMemory and readScan. */
#include "reader_test_utils.h"

#include <cmath>

using pcl_symmetry::InputError;
using pcl_symmetry::ReadOptions;
using pcl_symmetry::Recentring;
using pcl_symmetry::Scan;
using pcl_symmetry::readScan;
using pcl_symmetry::readScanFromMemory;
using pcl_symmetry::test::bytesOf;
using pcl_symmetry::test::TempDir;
using pcl_symmetry::test::writeIn;

namespace {

ReadOptions
noRecentring ()
{
  ReadOptions options;
  options.recentring = Recentring::never;
  return (options);
}

void
expectPoint (const Scan& scan, std::size_t i, double x, double y, double z, double tolerance = 1e-6)
{
  const Eigen::Vector3d p = scan.filePoint (i);
  EXPECT_NEAR (p.x (), x, tolerance) << "point " << i;
  EXPECT_NEAR (p.y (), y, tolerance) << "point " << i;
  EXPECT_NEAR (p.z (), z, tolerance) << "point " << i;
}

} // namespace

// ---------------------------------------------------------------------------------------- XYZ

TEST (ReadXyz, ColumnsCommentsAndBlankLines)
{
  const std::string text = "# x y z intensity label\n"
                           "1.5 2.5 3.5 100 7\r\n"
                           "\n"
                           "  -4e-1\t5 +6 200 8   # trailing comment\n"
                           "// CloudCompare style header\n"
                           "7 8 9 300 9\n";
  const Scan scan = readScanFromMemory (text, ".xyz", "mem.xyz");
  ASSERT_EQ (scan.cloud->size (), 3u);
  EXPECT_EQ (scan.cloud->width, 3u);
  EXPECT_EQ (scan.cloud->height, 1u);
  EXPECT_TRUE (scan.cloud->is_dense);
  EXPECT_EQ (scan.path, "mem.xyz");
  EXPECT_TRUE (scan.offset.isZero ());
  expectPoint (scan, 0, 1.5, 2.5, 3.5);
  expectPoint (scan, 1, -0.4, 5.0, 6.0);
  expectPoint (scan, 2, 7.0, 8.0, 9.0);
  EXPECT_FALSE (scan.has_normals);
  EXPECT_FALSE (scan.has_color);
  EXPECT_TRUE (std::isnan ((*scan.cloud)[0].normal_x));
  EXPECT_EQ ((*scan.cloud)[0].r, 0);
  EXPECT_EQ ((*scan.cloud)[0].g, 0);
  EXPECT_EQ ((*scan.cloud)[0].b, 0);
  EXPECT_TRUE (scan.polygons.empty ());

  ASSERT_EQ (scan.scalar_fields.size (), 2u);
  EXPECT_EQ (scan.scalar_fields[0].first, "column_3");
  EXPECT_EQ (scan.scalar_fields[1].first, "column_4");
  const std::vector<double>* label = scan.findScalarField ("column_4");
  ASSERT_NE (label, nullptr);
  EXPECT_EQ (*label, (std::vector<double>{7, 8, 9}));
  EXPECT_EQ (*scan.findScalarField ("column_3"), (std::vector<double>{100, 200, 300}));
  EXPECT_EQ (scan.findScalarField ("column_5"), nullptr);
}

TEST (ReadXyz, CommaSeparatedAndPtsCountLine)
{
  const Scan csv = readScanFromMemory ("\xEF\xBB\xBF" "1,2,3\n4, 5, 6\n", ".txt", "mem.txt"); // with a BOM
  ASSERT_EQ (csv.cloud->size (), 2u);
  expectPoint (csv, 1, 4, 5, 6);

  // Leica .pts: a point count, then "x y z intensity r g b"
  const Scan pts = readScanFromMemory ("2\n1 2 3 -1500 10 20 30\n4 5 6 -1400 40 50 60\n", ".PTS", "mem.pts");
  ASSERT_EQ (pts.cloud->size (), 2u);
  ASSERT_EQ (pts.scalar_fields.size (), 4u);
  EXPECT_EQ (pts.scalar_fields[0].second[1], -1400);
  EXPECT_EQ (pts.scalar_fields[3].first, "column_6");
  EXPECT_EQ (pts.scalar_fields[3].second[1], 60);
}

TEST (ReadXyz, GeoreferencedPointSurvivesToOneMillimetre)
{
  const std::string text = "500000.123 4500000.456 12.5\n"
                           "500010.000 4500020.000 14.5\n";
  const Scan scan = readScanFromMemory (text, ".xyz", "geo.xyz");
  // Bounding-box centre (500005.0615, 4500010.228, 13.5), rounded
  EXPECT_EQ (scan.offset, Eigen::Vector3d (500005.0, 4500010.0, 14.0));
  expectPoint (scan, 0, 500000.123, 4500000.456, 12.5, 1e-3);
  expectPoint (scan, 1, 500010.0, 4500020.0, 14.5, 1e-3);
  // The local coordinates are small, so float keeps far better than 1 mm.
  EXPECT_NEAR ((*scan.cloud)[0].x, 500000.123 - 500005.0, 1e-5);

  // Without recentring float cannot hold these coordinates to 1 mm: the test above matters.
  const Scan raw = readScanFromMemory (text, ".xyz", "geo.xyz", noRecentring ());
  EXPECT_TRUE (raw.offset.isZero ());
  EXPECT_GT (std::abs (raw.filePoint (0).y () - 4500000.456), 1e-3);
}

TEST (ReadXyz, RecentringOptions)
{
  const std::string text = "10.2 -3 0\n20.9 -1 0\n";
  // Small coordinates: automatic keeps them.
  EXPECT_TRUE (readScanFromMemory (text, ".xyz", "a.xyz").offset.isZero ());
  ReadOptions always;
  always.recentring = Recentring::always;
  const Scan centred = readScanFromMemory (text, ".xyz", "a.xyz", always);
  EXPECT_EQ (centred.offset, Eigen::Vector3d (16.0, -2.0, 0.0)); // round (15.55), round (-2)
  expectPoint (centred, 0, 10.2, -3, 0);
  EXPECT_NEAR ((*centred.cloud)[0].x, 10.2 - 16.0, 1e-6);
  // A lower threshold makes automatic recentre.
  ReadOptions low;
  low.recentre_above = 15.0;
  EXPECT_EQ (readScanFromMemory (text, ".xyz", "a.xyz", low).offset, centred.offset);
}

TEST (ReadXyz, Errors)
{
  EXPECT_INPUT_ERROR (readScanFromMemory ("1 2 3\n4 5 6\n7 8\n", ".xyz", "scan.xyz"), "scan.xyz",
                      "scan.xyz: line 3: expected at least 3 numbers, got 2");
  EXPECT_INPUT_ERROR (readScanFromMemory ("1 2 3 4\n1 2 3\n", ".xyz", "scan.xyz"), "scan.xyz",
                      "line 2: expected 4 numbers (as on line 1), got 3");
  EXPECT_INPUT_ERROR (readScanFromMemory ("1 2 3\n1 abc 3\n", ".xyz", "scan.xyz"), "scan.xyz",
                      "line 2: value 2 'abc' is not a number");
  EXPECT_INPUT_ERROR (readScanFromMemory ("1 2 nan\n", ".xyz", "scan.xyz"), "scan.xyz",
                      "line 1: value 3 'nan' is not a finite number");
  EXPECT_INPUT_ERROR (readScanFromMemory ("1 -inf 2\n", ".xyz", "scan.xyz"), "scan.xyz",
                      "is not a finite number");
  EXPECT_INPUT_ERROR (readScanFromMemory ("1 1e999 2\n", ".xyz", "scan.xyz"), "scan.xyz",
                      "is out of range");
  EXPECT_INPUT_ERROR (readScanFromMemory ("1.5.5 2 3\n", ".xyz", "scan.xyz"), "scan.xyz",
                      "'1.5.5' is not a number");
  EXPECT_INPUT_ERROR (readScanFromMemory (std::string ("1 2 3\n\x01\xff 2 3\n", 12), ".xyz", "scan.xyz"),
                      "scan.xyz", "line 2: value 1 '\?\?' is not a number");
  EXPECT_INPUT_ERROR (readScanFromMemory ("", ".xyz", "scan.xyz"), "scan.xyz", "empty file");
  EXPECT_INPUT_ERROR (readScanFromMemory ("# x y z\n\n", ".xyz", "scan.xyz"), "scan.xyz", "scan.xyz: no points");
  // Finite in double, too large for float unless recentred.
  EXPECT_INPUT_ERROR (readScanFromMemory ("1e300 0 0\n", ".xyz", "scan.xyz", noRecentring ()), "scan.xyz",
                      "scan.xyz: point 0: coordinates too large for float even after recentring");
}

// ---------------------------------------------------------------------------------------- OFF

TEST (ReadOff, MeshWithCommentsQuadAndFaceColours)
{
  const std::string text = "OFF\n"
                           "# a unit square and a triangle\n"
                           "5 2 0\n"
                           "0 0 0\n"
                           "1 0 0\n"
                           "1 1 0  # comment after a vertex\n"
                           "0 1 0\n"
                           "0.5 0.5 1\n"
                           "4 0 1 2 3 255 0 0\n"
                           "3 0 1 4\n";
  const Scan scan = readScanFromMemory (text, ".off", "mem.off");
  ASSERT_EQ (scan.cloud->size (), 5u);
  expectPoint (scan, 4, 0.5, 0.5, 1.0);
  ASSERT_EQ (scan.polygons.size (), 2u);
  EXPECT_EQ (scan.polygons[0].vertices, (pcl::Indices{0, 1, 2, 3}));
  EXPECT_EQ (scan.polygons[1].vertices, (pcl::Indices{0, 1, 4}));
  EXPECT_FALSE (scan.has_color);
  EXPECT_FALSE (scan.has_normals);
}

TEST (ReadOff, CountsOnHeaderLineColoursAndNormals)
{
  const Scan coff = readScanFromMemory ("COFF 3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n"
                                        "0 1 0 0 0 255 128\n3 0 1 2\n",
                                        ".OFF", "c.off");
  ASSERT_EQ (coff.cloud->size (), 3u);
  ASSERT_TRUE (coff.has_color);
  EXPECT_EQ ((*coff.cloud)[0].r, 255);
  EXPECT_EQ ((*coff.cloud)[1].g, 255);
  EXPECT_EQ ((*coff.cloud)[2].b, 255);
  EXPECT_EQ ((*coff.cloud)[2].a, 128);

  const Scan float_colours = readScanFromMemory ("COFF\n1 0 0\n0 0 0 1.0 0.5 0\n", ".off", "f.off");
  EXPECT_EQ ((*float_colours.cloud)[0].r, 255);
  EXPECT_EQ ((*float_colours.cloud)[0].g, 128);
  EXPECT_EQ ((*float_colours.cloud)[0].a, 255);

  const Scan noff = readScanFromMemory ("NOFF\n2 0 0\n0 0 0 0 0 1\n1 0 0 0 1 0\n", ".off", "n.off");
  ASSERT_TRUE (noff.has_normals);
  EXPECT_FLOAT_EQ ((*noff.cloud)[0].normal_z, 1.0f);
  EXPECT_FLOAT_EQ ((*noff.cloud)[1].normal_y, 1.0f);
  EXPECT_TRUE (noff.polygons.empty ());

  // The OFF keyword is optional.
  const Scan bare = readScanFromMemory ("3 1\n0 0 0\n1 0 0\n0 1 0\n3 2 1 0\n", ".off", "b.off");
  ASSERT_EQ (bare.polygons.size (), 1u);
  EXPECT_EQ (bare.polygons[0].vertices, (pcl::Indices{2, 1, 0}));
}

TEST (ReadOff, Errors)
{
  const std::string source = "bad.off";
  const auto read = [&] (const std::string& text) { return (readScanFromMemory (text, ".off", source)); };
  EXPECT_INPUT_ERROR (read ("PLY\n"), source, "line 1: expected an OFF header");
  EXPECT_INPUT_ERROR (read ("OFF\n3 1\n0 0 0\n1 0 0\n"), source, "line 4: file ends after 2 of 3 vertices");
  EXPECT_INPUT_ERROR (read ("OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"), source,
                      "file ends after 1 of 2 faces");
  EXPECT_INPUT_ERROR (read ("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"), source,
                      "line 6: vertex index '3' is out of range [0, 2]");
  EXPECT_INPUT_ERROR (read ("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n"), source, "out of range");
  EXPECT_INPUT_ERROR (read ("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n"), source,
                      "line 6: face 0 has 2 vertices, at least 3 are needed");
  EXPECT_INPUT_ERROR (read ("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n"), source,
                      "face 0: expected 4 vertex indices, got 3");
  EXPECT_INPUT_ERROR (read ("OFF\n1 0 0\n0 x 0\n"), source, "line 3: y 'x' is not a number");
  EXPECT_INPUT_ERROR (read ("OFF\n1 0 0\n0 NaN 0\n"), source, "is not a finite number");
  EXPECT_INPUT_ERROR (read ("OFF\n1 0 0\n0 0\n"), source, "expected at least 3 numbers, got 2");
  EXPECT_INPUT_ERROR (read ("OFF\n-1 0 0\n"), source, "vertex count '-1' is out of range");
  EXPECT_INPUT_ERROR (read ("OFF\n1 0 0\n0 0 0\n0 0 0\n"), source, "line 4: unexpected data after the last face");
  EXPECT_INPUT_ERROR (read ("OFF BINARY\n"), source, "binary OFF is not supported");
  EXPECT_INPUT_ERROR (read ("4OFF\n"), source, "only 3D OFF");
  EXPECT_INPUT_ERROR (read ("# only a comment\n"), source, "no OFF header");
  EXPECT_INPUT_ERROR (read ("OFF\n"), source, "file ends before the counts line");
  // A lying header: two billion vertices in a 30-byte file. Must fail fast, not allocate.
  EXPECT_INPUT_ERROR (read ("OFF\n2000000000 1 0\n0 0 0\n"), source,
                      "file ends after 1 of 2000000000 vertices");
}

// ---------------------------------------------------------------------------------------- OBJ

TEST (ReadObj, FacesNormalsAndNegativeIndices)
{
  const std::string text = "# a quad and a triangle\n"
                           "mtllib none.mtl\n"
                           "o thing\n"
                           "v 0 0 0\n"
                           "v 1 0 0\n"
                           "v 1 1 0\n"
                           "v 0 1 0\n"
                           "vt 0 0\n"
                           "vn 0 0 1\n"
                           "g group\n"
                           "s 1\n"
                           "usemtl stuff\n"
                           "f 1/1/1 2/1/1 3//1 4//1\n"
                           "f -4 -3 -1\n";
  const Scan scan = readScanFromMemory (text, ".obj", "mem.obj");
  ASSERT_EQ (scan.cloud->size (), 4u);
  expectPoint (scan, 2, 1, 1, 0);
  ASSERT_EQ (scan.polygons.size (), 2u);
  EXPECT_EQ (scan.polygons[0].vertices, (pcl::Indices{0, 1, 2, 3}));
  EXPECT_EQ (scan.polygons[1].vertices, (pcl::Indices{0, 1, 3}));
  // The second face has no normals: vertex 0 is named with and without a normal.
  EXPECT_FALSE (scan.has_normals);
}

TEST (ReadObj, UnambiguousNormalsAreKept)
{
  const std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
                           "vn 0 0 1\nvn 0 0 1\nvn 1 0 0\n"
                           "f 1//1 2//1 3//2\n"  // normals 1 and 2 have the same value
                           "f 2//2 4//3 3//1\n";
  const Scan scan = readScanFromMemory (text, ".obj", "n.obj");
  ASSERT_TRUE (scan.has_normals);
  EXPECT_FLOAT_EQ ((*scan.cloud)[0].normal_z, 1.0f);
  EXPECT_FLOAT_EQ ((*scan.cloud)[3].normal_x, 1.0f);

  // Vertex 1 gets two different normals: no normals at all.
  const Scan ambiguous = readScanFromMemory ("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nvn 1 0 0\n"
                                             "f 1//1 2//1 3//1\nf 1//2 2//1 3//1\n",
                                             ".obj", "a.obj");
  EXPECT_FALSE (ambiguous.has_normals);
  EXPECT_TRUE (std::isnan ((*ambiguous.cloud)[0].normal_x));

  // A point cloud written as OBJ: as many vn as v, no faces.
  const Scan points = readScanFromMemory ("v 0 0 0\nvn 0 1 0\nv 1 0 0\nvn 1 0 0\n", ".obj", "p.obj");
  ASSERT_TRUE (points.has_normals);
  EXPECT_FLOAT_EQ ((*points.cloud)[0].normal_y, 1.0f);
  EXPECT_FLOAT_EQ ((*points.cloud)[1].normal_x, 1.0f);
}

TEST (ReadObj, VertexColours)
{
  const Scan scan = readScanFromMemory ("v 0 0 0 1 0.5 0\nv 1 0 0 0 0 1\nv 0 1 0 0 1 0\nf 1 2 3\n",
                                        ".obj", "c.obj");
  ASSERT_TRUE (scan.has_color);
  EXPECT_EQ ((*scan.cloud)[0].r, 255);
  EXPECT_EQ ((*scan.cloud)[0].g, 128);
  EXPECT_EQ ((*scan.cloud)[1].b, 255);
  // Colours on some vertices only are dropped.
  EXPECT_FALSE (readScanFromMemory ("v 0 0 0 1 0 0\nv 1 0 0\n", ".obj", "c.obj").has_color);
}

TEST (ReadObj, Errors)
{
  const std::string source = "bad.obj";
  const auto read = [&] (const std::string& text) { return (readScanFromMemory (text, ".obj", source)); };
  const std::string triangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  EXPECT_INPUT_ERROR (read (triangle + "f 1 2 4\n"), source,
                      "line 4: vertex index '4' is out of range (3 vertices so far)");
  EXPECT_INPUT_ERROR (read (triangle + "f 0 1 2\n"), source, "line 4: vertex index '0' is out of range");
  EXPECT_INPUT_ERROR (read (triangle + "f -1 -2 -4\n"), source, "vertex index '-4' is out of range");
  EXPECT_INPUT_ERROR (read (triangle + "f 1 2\n"), source, "line 4: face has 2 vertices");
  EXPECT_INPUT_ERROR (read (triangle + "f 1 2 x\n"), source, "vertex index 'x' is not an integer");
  EXPECT_INPUT_ERROR (read (triangle + "f 1/1/1/1 2 3\n"), source, "is not v, v/vt, v//vn or v/vt/vn");
  EXPECT_INPUT_ERROR (read (triangle + "f 1//1 2//1 3//1\n"), source, "normal index '1' is out of range");
  EXPECT_INPUT_ERROR (read ("v 0 0\n"), source, "line 1: vertex: expected 3, 4, 6 or 7 numbers");
  EXPECT_INPUT_ERROR (read ("v 0 0 inf\n"), source, "line 1: z 'inf' is not a finite number");
  EXPECT_INPUT_ERROR (read ("v 0 0 0\nvn 0 1\n"), source, "line 2: normal: expected 3 numbers, got 2");
}

// ---------------------------------------------------------------------------------------- STL

namespace {

const char* const ascii_stl = "solid two\n"
                              "  facet normal 0 0 1\n"
                              "    outer loop\n"
                              "      vertex 0 0 0\n"
                              "      vertex 1 0 0\n"
                              "      vertex 0 1 0\n"
                              "    endloop\n"
                              "  endfacet\n"
                              "  facet normal 0 0 2\n"
                              "    outer loop\n"
                              "      vertex 1 0 0\n"
                              "      vertex 1 1 0\n"
                              "      vertex 0 1 0\n"
                              "    endloop\n"
                              "  endfacet\n"
                              "endsolid two\n";

/** A binary STL with the given header text and triangles (normal 0 0 0). */
std::string
binaryStl (const std::string& header, const std::vector<std::array<float, 9>>& triangles)
{
  std::string bytes = header;
  bytes.resize (80, ' ');
  bytes += bytesOf (static_cast<std::uint32_t> (triangles.size ()));
  for (const auto& t : triangles)
  {
    for (int k = 0; k < 3; ++k)
      bytes += bytesOf (0.0f);
    for (const float v : t)
      bytes += bytesOf (v);
    bytes += bytesOf (static_cast<std::uint16_t> (0));
  }
  return (bytes);
}

} // namespace

TEST (ReadStl, AsciiTriangleSoup)
{
  const Scan scan = readScanFromMemory (ascii_stl, ".stl", "mem.stl");
  ASSERT_EQ (scan.cloud->size (), 6u); // not welded
  expectPoint (scan, 3, 1, 0, 0);
  expectPoint (scan, 4, 1, 1, 0);
  ASSERT_EQ (scan.polygons.size (), 2u);
  EXPECT_EQ (scan.polygons[1].vertices, (pcl::Indices{3, 4, 5}));
  ASSERT_TRUE (scan.has_normals);
  EXPECT_FLOAT_EQ ((*scan.cloud)[5].normal_z, 1.0f); // normalised
}

TEST (ReadStl, BinaryEvenWhenItBeginsWithSolid)
{
  const std::vector<std::array<float, 9>> triangles = {{0, 0, 0, 1, 0, 0, 0, 1, 0},
                                                       {1, 0, 0, 1, 1, 0, 0, 1, 500.25f}};
  for (const std::string header : {"solid exported by a CAD tool", "binary"})
  {
    const Scan scan = readScanFromMemory (binaryStl (header, triangles), ".stl", "bin.stl");
    ASSERT_EQ (scan.cloud->size (), 6u) << header;
    expectPoint (scan, 5, 0, 1, 500.25);
    EXPECT_EQ (scan.polygons.size (), 2u);
    EXPECT_FALSE (scan.has_normals); // 0 0 0 facet normals are not kept
  }
  // Empty binary STL: 84 bytes, no triangle.
  EXPECT_EQ (readScanFromMemory (binaryStl ("x", {}), ".stl", "e.stl").cloud->size (), 0u);
}

TEST (ReadStl, Errors)
{
  const std::string source = "bad.stl";
  const auto read = [&] (const std::string& bytes) { return (readScanFromMemory (bytes, ".stl", source)); };
  const std::string ascii = ascii_stl;

  std::string wrong_size = binaryStl ("binary", {{0, 0, 0, 1, 0, 0, 0, 1, 0}});
  wrong_size.resize (wrong_size.size () - 7);
  EXPECT_INPUT_ERROR (read (wrong_size), source,
                      "binary STL: the header says 1 triangles, which take 134 bytes, but the file has 127 bytes");
  // A lying triangle count: 4 billion triangles in 134 bytes.
  std::string lying = binaryStl ("binary", {{0, 0, 0, 1, 0, 0, 0, 1, 0}});
  lying.replace (80, 4, bytesOf (std::uint32_t (4000000000u)));
  EXPECT_INPUT_ERROR (read (lying), source, "the header says 4000000000 triangles");
  // A binary STL beginning with "solid", cut short.
  std::string solid_binary = binaryStl ("solid x", {{0, 0, 0, 1, 0, 0, 0, 1, 0}});
  solid_binary.resize (120);
  EXPECT_INPUT_ERROR (read (solid_binary), source, "binary STL: the header says 1 triangles");
  EXPECT_INPUT_ERROR (read ("abc"), source, "not an STL file");

  EXPECT_INPUT_ERROR (read (ascii.substr (0, ascii.find ("vertex 0 1 0"))), source,
                      "line 6: file ends inside a facet, expected 'vertex'");
  EXPECT_INPUT_ERROR (read (ascii.substr (0, ascii.find ("endsolid"))), source,
                      "file ends before 'endsolid'");
  std::string four = ascii;
  four.replace (four.find ("    endloop"), 0, "      vertex 2 2 2\n");
  EXPECT_INPUT_ERROR (read (four), source, "line 7: expected 'endloop' in a facet (a facet has 3 vertices), got 'vertex'");
  std::string not_number = ascii;
  not_number.replace (not_number.find ("vertex 1 0 0"), 12, "vertex 1 O 0");
  EXPECT_INPUT_ERROR (read (not_number), source, "line 5: vertex y 'O' is not a number");
  std::string nan = ascii;
  nan.replace (nan.find ("vertex 1 0 0"), 12, "vertex 1 nan 0");
  EXPECT_INPUT_ERROR (read (nan), source, "line 5: vertex y 'nan' is not a finite number");
  EXPECT_INPUT_ERROR (read (binaryStl ("binary", {{0, 0, 0, 1, std::nanf (""), 0, 0, 1, 0}})), source,
                      "binary STL: triangle 0: vertex 1 is not finite");
}

// ------------------------------------------------------------------------- through the files

TEST (ReadTextFormats, FromFilesWithAnyExtensionCase)
{
  const TempDir dir;
  const std::string stl = writeIn (dir, "PART.STL", ascii_stl);
  const Scan from_file = readScan (stl);
  EXPECT_EQ (from_file.path, stl);
  EXPECT_EQ (from_file.cloud->size (), 6u);

  const std::string xyz = writeIn (dir, "scan.Asc", "1 2 3\n4 5 6\n");
  EXPECT_EQ (readScan (xyz).cloud->size (), 2u);
  const std::string obj = writeIn (dir, "m.Obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_EQ (readScan (obj).polygons.size (), 1u);
  const std::string off = writeIn (dir, "m.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_EQ (readScan (off).polygons.size (), 1u);

  // Errors from the file name the file.
  const std::string bad = writeIn (dir, "bad.xyz", "1 2 3\n4 5\n");
  EXPECT_INPUT_ERROR (readScan (bad), bad, bad + ": line 2: expected at least 3 numbers, got 2");
}
