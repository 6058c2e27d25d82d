/** \file test_bad_input.cpp  Issue #8's "bad input" table (docs/bad_input.md), one test a
  * row: every app run on a bad input (missing, unreadable, empty, degenerate, huge or
  * malformed files, bad symmetry files, corrupt .psym files, broken images and meshes,
  * impossible parameters, unusable outputs). Each row checks the documented behaviour: the exit
  * code (0 = works, 1 = input or output error, 2 = bad command line), a one-line
  * "pcl_symmetry_<app>: error: ..." naming the file, field or parameter, no crash and no hang
  * (`timeout 60`), no output left behind by a failure and every input byte-identical afterwards.
  *
  * The apps' paths come on the command line as NAME=PATH (detect=build/bin/pcl_symmetry_detect
  * ...; names: detect compress decompress reconstruct evaluate generate viewer image mesh); the
  * rows of an app not given are skipped. */

#include <pcl_symmetry/common/symmetry_set.h>
#include <pcl_symmetry/generation/circuit_image.h>
#include <pcl_symmetry/generation/generate_scene.h>
#include <pcl_symmetry/image/image_io.h>
#include <pcl_symmetry/io/detection_output.h>
#include <pcl_symmetry/io/symmetry_json.h>

#include "support/app_run.h"

#include <gtest/gtest.h>

#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <jpeglib.h>  // after <cstdio>: it uses FILE and size_t without including them

namespace fs = std::filesystem;
using pcl_symmetry::test::AppRun;
using pcl_symmetry::test::readBytes;
using pcl_symmetry::test::runCommand;
using pcl_symmetry::test::shellQuoted;

namespace {

/** App name ("detect", ...) -> path of its binary, from the command line. */
std::map<std::string, std::string> app_paths;

/** The shared inputs every row may copy: a small "parts" scene with its truth, a .psym of it,
  * and a small circuit diagram as PNG and JPEG. Made once (SetUpTestSuite). */
struct SharedInputs
{
  fs::path dir;
  pcl_symmetry::GeneratedScene scene;
};
SharedInputs* shared = nullptr;

using Point = std::array<double, 3>;
const double kNaN = std::numeric_limits<double>::quiet_NaN ();
const double kInf = std::numeric_limits<double>::infinity ();

void
writeBytes (const std::string& path, const std::string& contents)
{
  fs::create_directories (fs::path (path).parent_path ());
  std::ofstream file (path, std::ios::binary);
  file << contents;
}

std::string
number (double value)
{
  if (std::isnan (value))
    return "nan";
  if (std::isinf (value))
    return value > 0 ? "inf" : "-inf";
  char text[64];
  std::snprintf (text, sizeof (text), "%.17g", value);
  return text;
}

std::string
xyzText (const std::vector<Point>& points)
{
  std::string text;
  for (const Point& p : points)
    text += number (p[0]) + " " + number (p[1]) + " " + number (p[2]) + "\n";
  return text;
}

std::string
pcdHeader (std::size_t points, const std::string& data = "ascii")
{
  const std::string n = std::to_string (points);
  return "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH " +
         n + "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + n + "\nDATA " + data + "\n";
}

std::string
pcdText (const std::vector<Point>& points)
{
  return pcdHeader (points.size ()) + xyzText (points);
}

/** A gently curved 30 x 30 grid, 0.1 apart: a cloud with spacing, extent and normals. */
std::vector<Point>
grid ()
{
  std::vector<Point> points;
  for (int i = 0; i < 30; ++i)
    for (int j = 0; j < 30; ++j)
      points.push_back ({i * 0.1, j * 0.1, 0.02 * std::sin (i) + 0.03 * std::cos (1.3 * j)});
  return points;
}

std::vector<Point>
scenePoints (const Point& shift = {0.0, 0.0, 0.0})
{
  std::vector<Point> points;
  for (const auto& p : *shared->scene.cloud)
    points.push_back ({p.x + shift[0], p.y + shift[1], p.z + shift[2]});
  return points;
}

/** Two instances, the first half and the second half of \a n points (one instance of one
  * point when n = 1, nothing when n = 0), the second a shifted copy. */
pcl_symmetry::SymmetrySet
halves (std::size_t n)
{
  pcl_symmetry::SymmetrySet symmetry;
  symmetry.num_input_points = n;
  if (n == 0)
    return symmetry;
  pcl_symmetry::InstanceSet set;
  set.id = 1;
  pcl_symmetry::Instance first;
  first.id = 1;
  first.score = 1.0;
  const std::size_t half = std::max<std::size_t> (n / 2, 1);
  for (std::size_t i = 0; i < half; ++i)
    first.point_indices.push_back (static_cast<int> (i));
  first.num_points = first.point_indices.size ();
  set.instances.push_back (first);
  if (n > 1) {
    pcl_symmetry::Instance second;
    second.id = 2;
    second.score = 1.0;
    second.transform (0, 3) = 0.5;
    for (std::size_t i = half; i < n; ++i)
      second.point_indices.push_back (static_cast<int> (i));
    second.num_points = second.point_indices.size ();
    set.instances.push_back (second);
  }
  symmetry.instance_sets.push_back (set);
  return symmetry;
}

/** The scene's truth with its point lists, for a copy of the scene moved by \a shift. */
pcl_symmetry::SymmetrySet
sceneTruth (const Point& shift = {0.0, 0.0, 0.0})
{
  pcl_symmetry::SymmetrySet truth = shared->scene.truth;
  truth.offset = Eigen::Vector3d (shift[0], shift[1], shift[2]);
  truth.num_input_points = shared->scene.cloud->size ();
  return truth;
}

const Point kGeoShift = {612345.25, 5412345.5, 312.0};

/** A fresh folder for one row, named after it, removed afterwards. */
class ScratchFolder
{
public:
  explicit ScratchFolder (const std::string& name)
    : path_ (fs::temp_directory_path () /
             ("pcl_symmetry_bad_input_" + name + "_" + std::to_string (::getpid ())))
  {
    fs::remove_all (path_);
    fs::create_directories (path_);
  }
  ~ScratchFolder ()
  {
    std::error_code error;
    fs::remove_all (path_, error);
  }
  ScratchFolder (const ScratchFolder&) = delete;
  ScratchFolder&
  operator= (const ScratchFolder&) = delete;

  std::string
  path (const std::string& name = "") const
  {
    return name.empty () ? path_.string () : (path_ / name).string ();
  }

private:
  fs::path path_;
};

/** One row's scratch folder: inputs, outputs and the captured streams (capture/, not part of
  * the before/after comparison). Paths passed to apps are absolute. */
class Scratch
{
public:
  explicit Scratch (const ScratchFolder& dir) : dir_ (dir) {}

  std::string
  path (const std::string& name) const
  {
    return dir_.path (name);
  }
  /** \a name in the folder, quoted for the shell. */
  std::string
  arg (const std::string& name) const
  {
    return shellQuoted (dir_.path (name));
  }
  void
  write (const std::string& name, const std::string& contents) const
  {
    writeBytes (path (name), contents);
  }
  void
  writeSymmetry (const std::string& name, const pcl_symmetry::SymmetrySet& symmetry) const
  {
    fs::create_directories (fs::path (path (name)).parent_path ());
    pcl_symmetry::writeSymmetryFile (path (name), symmetry, true);
  }
  /** Copy a shared input (a file or a folder) to \a name. */
  void
  copyShared (const std::string& shared_name, const std::string& name) const
  {
    fs::create_directories (fs::path (path (name)).parent_path ());
    fs::copy (shared->dir / shared_name, path (name), fs::copy_options::recursive);
  }

private:
  const ScratchFolder& dir_;
};

/** What a row's set-up leaves for the run. */
struct Case
{
  /** The app's arguments (quoted). */
  std::string arguments;
  /** Failing rows: a file the error line must name (relative to the scratch folder; the
    * absolute path given to the app is looked for). */
  std::string mention_file;
  /** Failing rows: text the error line must contain (a field, a parameter, a problem). */
  std::string mention;
  /** Working rows: the files the run writes (relative). */
  std::vector<std::string> outputs;
  /** Working rows: a folder the run writes into; files there besides \a outputs are allowed
    * (pcl_symmetry_detect writes more than the detection output contract), hidden ones (a
    * staging folder left behind) are not. */
  std::string output_folder;
  /** Non-empty: the row cannot run here (why). */
  std::string skip;
  /** Needs an X display: run under xvfb-run (skipped without it). */
  bool display = false;
  /** Absolute paths outside the scratch folder that must not exist after the run. */
  std::vector<std::string> absent;
};

struct Row
{
  /** Test name: App_Case. */
  std::string name;
  /** "detect", "compress", ... */
  std::string app;
  /** 0 works, 1 input/output error, 2 bad command line. */
  int exit_code;
  std::function<Case (const Scratch&)> prepare;
};

std::ostream&
operator<< (std::ostream& out, const Row& row)
{
  return out << row.name;
}

/** Regular files under \a dir (recursively, relative paths) with their bytes, capture/ left
  * out. */
std::map<std::string, std::string>
snapshot (const std::string& dir)
{
  std::map<std::string, std::string> files;
  std::error_code error;
  for (auto it = fs::recursive_directory_iterator (dir, error);
       it != fs::recursive_directory_iterator (); it.increment (error)) {
    if (error)
      break;
    const std::string name = fs::relative (it->path (), dir).string ();
    if (name == "capture" || name.rfind ("capture/", 0) == 0)
      continue;
    if (it->is_regular_file (error))
      files[name] = readBytes (it->path ().string ());
    else if (it->is_directory (error) && fs::is_empty (it->path (), error))
      files[name + "/"] = "";
    else if (!it->is_directory (error))
      files[name] = "(special)";
  }
  return files;
}

bool
runningAsRoot ()
{
  return ::geteuid () == 0;
}

/** A directory the app cannot create files in: a read-only folder of the scratch folder, or,
  * for root (whom permissions do not stop), a place under /proc. */
std::string
unwritableDirectory (const Scratch& s)
{
  if (runningAsRoot ())
    return "/proc/pcl_symmetry_bad_input_" + std::to_string (::getpid ());
  fs::create_directories (s.path ("readonly"));
  fs::permissions (s.path ("readonly"), fs::perms::owner_read | fs::perms::owner_exec);
  return s.path ("readonly");
}

// ---------------------------------------------------------------------------------------
// The scan inputs: each writes "in.<ext>" and says how the apps that read scans behave.

struct ScanInput
{
  std::string name;
  std::string file;
  /** Writes the file (and returns "" or a reason to skip the row). */
  std::function<std::string (const Scratch&)> write;
  /** Points of the symmetry file given with it to compress / reconstruct; -1: the shared
    * scene's symmetry (the scan is rejected before it is used); -2: the scene's truth moved
    * like the scan (kGeoShift); -3: the scene's truth. */
  long symmetry_points;
  /** Exit codes per app; -1 = no such row. */
  int detect, compress, reconstruct, viewer;
  /** Text the error line must contain besides the file ("" = the file only). */
  std::string mention = "";
  /** The error names the symmetry file instead of the scan (reconstruct of 0 points). */
  bool reconstruct_names_symmetry = false;
  /** Malformed files: every one goes through pcl_symmetry_detect; the other apps read scans
    * with the same readScan (), and get one case of each format (sample = true). */
  bool sample = true;
};

std::function<std::string (const Scratch&)>
writes (const std::string& file, std::function<std::string ()> contents)
{
  return [file, contents] (const Scratch& s) {
    s.write (file, contents ());
    return std::string ();
  };
}

std::vector<ScanInput>
scanInputs ()
{
  std::vector<ScanInput> inputs;
  const auto text = [] (std::string t) { return [t] () { return t; }; };

  // Files that cannot be read at all.
  inputs.push_back ({"MissingFile", "in.pcd", [] (const Scratch&) { return std::string (); },
                     -1, 1, 1, 1, 1});
  inputs.push_back ({"DirectoryInsteadOfFile", "in.pcd",
                     [] (const Scratch& s) {
                       fs::create_directories (s.path ("in.pcd"));
                       return std::string ();
                     },
                     -1, 1, 1, 1, 1, "directory"});
  inputs.push_back ({"NoReadPermission", "in.xyz",
                     [] (const Scratch& s) {
                       if (runningAsRoot ())
                         return std::string ("running as root: permissions do not stop reading");
                       s.write ("in.xyz", xyzText (grid ()));
                       fs::permissions (s.path ("in.xyz"), fs::perms::none);
                       return std::string ();
                     },
                     -1, 1, 1, 1, 1});
  inputs.push_back ({"EmptyFile", "in.pcd", writes ("in.pcd", text ("")), -1, 1, 1, 1, 1,
                     "empty"});
  inputs.push_back ({"EmptyXyzFile", "in.xyz", writes ("in.xyz", text ("")), -1, 1, 1, 1, 1,
                     "empty"});

  // Clouds too small, or degenerate.
  inputs.push_back ({"ZeroPoints", "in.pcd", writes ("in.pcd", [] () { return pcdText ({}); }),
                     0, 1, 1, 1, 1, "", true});
  inputs.push_back ({"OnePoint", "in.pcd",
                     writes ("in.pcd", [] () { return pcdText ({{1.0, 2.0, 3.0}}); }), 1, 1, 1,
                     1, -1});
  inputs.push_back ({"TwoPoints", "in.pcd",
                     writes ("in.pcd",
                             [] () { return pcdText ({{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}}); }),
                     2, 1, 0, 0, -1});
  inputs.push_back ({"AllNaN", "in.pcd",
                     writes ("in.pcd",
                             [] () { return pcdText (std::vector<Point> (50, {kNaN, kNaN, kNaN})); }),
                     50, 1, 1, 1, 1});
  inputs.push_back ({"PartlyNaN", "in.pcd",
                     writes ("in.pcd",
                             [] () {
                               std::vector<Point> points = scenePoints ();
                               for (std::size_t i = 0; i < points.size (); i += 7)
                                 points[i] = {kNaN, kNaN, kNaN};
                               return pcdText (points);
                             }),
                     -3, 0, 0, 0, -1});
  inputs.push_back ({"ExactDuplicates", "in.xyz",
                     writes ("in.xyz",
                             [] () { return xyzText (std::vector<Point> (500, {1.0, 2.0, 3.0})); }),
                     500, 0, 1, 1, -1});
  inputs.push_back ({"AllOnOneLine", "in.xyz",
                     writes ("in.xyz",
                             [] () {
                               std::vector<Point> points;
                               for (int i = 0; i < 500; ++i)
                                 points.push_back ({0.01 * i, 0.02 * i, 0.03 * i});
                               return xyzText (points);
                             }),
                     500, 0, 0, 0, -1});
  inputs.push_back ({"AllOnOnePlane", "in.xyz",
                     writes ("in.xyz",
                             [] () {
                               std::vector<Point> points;
                               for (int i = 0; i < 25; ++i)
                                 for (int j = 0; j < 25; ++j)
                                   points.push_back ({0.05 * i, 0.05 * j, 0.0});
                               return xyzText (points);
                             }),
                     625, 0, 0, 0, -1});
  inputs.push_back ({"Georeferenced1e6", "in.xyz",
                     writes ("in.xyz", [] () { return xyzText (scenePoints (kGeoShift)); }), -2, 0,
                     0, 0, 0});
  inputs.push_back ({"Coordinates1e30", "in.xyz",
                     writes ("in.xyz",
                             [] () {
                               std::vector<Point> points = grid ();
                               for (Point& p : points)
                                 p = {1e30 * (1.0 + p[0]), 1e30 * (1.0 + p[1]), 1e30 * p[2]};
                               return xyzText (points);
                             }),
                     900, 1, 1, 1, 0, "too large"});
  inputs.push_back ({"InfinityInXyz", "in.xyz",
                     writes ("in.xyz",
                             [] () {
                               std::vector<Point> points = grid ();
                               points[10] = {kInf, 0.0, 0.0};
                               return xyzText (points);
                             }),
                     -1, 1, 1, 1, 1, "line 11"});
  inputs.push_back ({"InfinityInPcd", "in.pcd",
                     writes ("in.pcd",
                             [] () {
                               std::vector<Point> points = grid ();
                               points[10] = {kInf, 0.0, 0.0};
                               return pcdText (points);
                             }),
                     900, 0, 0, 0, -1});

  // Malformed and truncated files of every format.
  const std::vector<std::string> sampled = {"PcdTruncatedBinary",  "PlyTruncatedBinary",
                                            "XyzTwoColumns",       "ObjFaceIndexOutOfRange",
                                            "OffTruncated",        "StlTruncatedBinary",
                                            "UnknownExtension"};
  const auto bad = [&inputs, sampled] (const std::string& name, const std::string& file,
                                       std::function<std::string ()> contents,
                                       const std::string& mention) {
    const bool sample = std::find (sampled.begin (), sampled.end (), name) != sampled.end ();
    const int others = sample ? 1 : -1;
    inputs.push_back (
        {name, file, writes (file, contents), -1, 1, others, others, others, mention, false, sample});
  };
  bad ("PcdBadHeader", "in.pcd", [] () {
    return "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH "
           "3\nHEIGHT 1\nPOINTS 3\nDATA ascii\n0 0 0\n1 0 0\n0 1 0\n";
  }, "SIZE");
  bad ("PcdNotANumber", "in.pcd",
       [] () { return pcdHeader (3) + "0 0 0\n1 zz 0\n0 1 0\n"; }, "line 13");
  bad ("PcdTruncatedBinary", "in.pcd",
       [] () { return pcdHeader (100, "binary") + std::string (400, '\x01'); }, "truncated");
  bad ("PcdTruncatedAscii", "in.pcd",
       [] () { return pcdHeader (100) + "0 0 0\n1 0 0\n"; }, "truncated");
  bad ("PlyNotPly", "in.ply", [] () { return std::string ("plx\nformat ascii 1.0\nend_header\n"); },
       "not a PLY file");
  bad ("PlyNoZ", "in.ply", [] () {
    return std::string ("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty "
                        "float y\nend_header\n0 0\n1 0\n0 1\n");
  }, "z");
  bad ("PlyNotANumber", "in.ply", [] () {
    return std::string ("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty "
                        "float y\nproperty float z\nend_header\n0 0 0\n1 q 0\n0 1 0\n");
  }, "line 9");
  bad ("PlyTruncatedBinary", "in.ply", [] () {
    return std::string ("ply\nformat binary_little_endian 1.0\nelement vertex 100\nproperty "
                        "float x\nproperty float y\nproperty float z\nend_header\n") +
           std::string (100, '\0');
  }, "truncated");
  bad ("PlyTruncatedAscii", "in.ply", [] () {
    return std::string ("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty "
                        "float y\nproperty float z\nend_header\n0 0 0\n1 0 0\n");
  }, "truncated");
  bad ("XyzTwoColumns", "in.xyz", [] () { return std::string ("0 0 0\n1 0\n0 1 0\n"); },
       "line 2");
  bad ("XyzTruncated", "in.xyz", [] () { return std::string ("0 0 0\n1 0 0\n0 1 0\n1 1 "); },
       "line 4");
  bad ("XyzCommentsOnly", "in.xyz", [] () { return std::string ("# only comments\n\n"); },
       "no points");
  bad ("XyzBinaryGarbage", "in.xyz", [] () {
    std::string bytes;
    for (int i = 0; i < 3000; ++i)
      bytes += static_cast<char> ((i * 7919 + 13) % 256);
    return bytes;
  }, "");
  bad ("ObjNotANumber", "in.obj", [] () { return std::string ("v 0 0 0\nv 1 x 0\n"); },
       "line 2");
  bad ("ObjFaceIndexOutOfRange", "in.obj",
       [] () { return std::string ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n"); }, "line 4");
  bad ("ObjTruncatedFace", "in.obj",
       [] () { return std::string ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2"); }, "line 4");
  bad ("OffBadHeader", "in.off",
       [] () { return std::string ("OFX\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"); }, "line 1");
  bad ("OffTruncated", "in.off",
       [] () { return std::string ("OFF\n30 1 0\n0 0 0\n1 0 0\n0 1 0\n"); }, "3 of 30");
  bad ("OffFaceIndexOutOfRange", "in.off",
       [] () { return std::string ("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 9\n"); }, "line 6");
  bad ("StlTooShort", "in.stl", [] () { return std::string (40, '\0'); }, "STL");
  bad ("StlTruncatedBinary", "in.stl", [] () {
    std::string bytes (80, '\0');
    bytes += std::string ("\x0a\x00\x00\x00", 4);  // 10 triangles
    return bytes + std::string (100, '\0');
  }, "10 triangles");
  bad ("StlAsciiMissingVertex", "in.stl", [] () {
    return std::string ("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 "
                        "0\nendloop\nendfacet\nendsolid x\n");
  }, "line 6");
  bad ("StlAsciiTruncated", "in.stl", [] () {
    return std::string ("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 "
                        "0\nvertex 0 1 0\nendloop\n");
  }, "endfacet");
  bad ("UnknownExtension", "in.abc", [] () { return std::string ("0 0 0\n"); },
       "unknown extension");
  return inputs;
}

/** Writes the symmetry file for \a input at sym/symmetry.json (with labels.pcd beside it for
  * the shared scene's). */
void
writeSymmetryFor (const Scratch& s, const ScanInput& input)
{
  if (input.symmetry_points == -1) {
    s.copyShared ("scene/symmetry.json", "sym/symmetry.json");
    s.copyShared ("scene/labels.pcd", "sym/labels.pcd");
  }
  else if (input.symmetry_points == -2)
    s.writeSymmetry ("sym/symmetry.json", sceneTruth (kGeoShift));
  else if (input.symmetry_points == -3)
    s.writeSymmetry ("sym/symmetry.json", sceneTruth ());
  else
    s.writeSymmetry ("sym/symmetry.json",
                     halves (static_cast<std::size_t> (input.symmetry_points)));
}

const std::vector<std::string> kDetectOutputs = {"out/symmetry.json", "out/labels.pcd",
                                                 "out/instances.ply", "out/residuals.ply"};

void
addScanRows (std::vector<Row>& rows)
{
  for (const ScanInput& input : scanInputs ()) {
    const auto mention_for = [input] (Case& c, bool names_symmetry) {
      c.mention_file = names_symmetry ? "sym/symmetry.json" : input.file;
      c.mention = input.mention;
    };
    if (input.detect >= 0)
      rows.push_back ({"Detect_" + input.name, "detect", input.detect,
                       [input, mention_for] (const Scratch& s) {
                         Case c;
                         c.skip = input.write (s);
                         c.arguments = s.arg (input.file) + " --output " + s.arg ("out") +
                                       " --threads 1";
                         mention_for (c, false);
                         c.outputs = kDetectOutputs;
                         c.output_folder = "out";
                         return c;
                       }});
    if (input.compress >= 0)
      rows.push_back ({"Compress_" + input.name, "compress", input.compress,
                       [input, mention_for] (const Scratch& s) {
                         Case c;
                         c.skip = input.write (s);
                         writeSymmetryFor (s, input);
                         c.arguments = s.arg (input.file) + " --symmetry " +
                                       s.arg ("sym/symmetry.json") + " --output " +
                                       s.arg ("out.psym");
                         mention_for (c, false);
                         c.outputs = {"out.psym"};
                         return c;
                       }});
    if (input.reconstruct >= 0)
      rows.push_back ({"Reconstruct_" + input.name, "reconstruct", input.reconstruct,
                       [input, mention_for] (const Scratch& s) {
                         Case c;
                         c.skip = input.write (s);
                         writeSymmetryFor (s, input);
                         c.arguments = s.arg (input.file) + " --symmetry " +
                                       s.arg ("sym/symmetry.json") + " --output " +
                                       s.arg ("out.pcd") + " --threads 1";
                         mention_for (c, input.reconstruct_names_symmetry);
                         if (input.reconstruct_names_symmetry)
                           c.mention = "no instances";
                         c.outputs = {"out.pcd"};
                         return c;
                       }});
    if (input.viewer >= 0)
      rows.push_back ({"Viewer_" + input.name, "viewer", input.viewer,
                       [input, mention_for] (const Scratch& s) {
                         Case c;
                         c.skip = input.write (s);
                         c.arguments = s.arg (input.file) + " --screenshot " + s.arg ("shot.png") +
                                       " --size 320x240";
                         mention_for (c, false);
                         if (input.name == "ZeroPoints" || input.name == "AllNaN")
                           c.mention = "no point with finite coordinates";
                         c.outputs = {"shot.png"};
                         c.display = input.viewer == 0;  // the failures come before rendering
                         return c;
                       }});
  }
}

// ---------------------------------------------------------------------------------------
// Symmetry files (symmetry.json, labels.pcd) given to compress, reconstruct, evaluate and the
// viewer. Each writes a result folder "sym/" beside the shared scan "scan.pcd".

struct SymmetryInput
{
  std::string name;
  /** Writes sym/ (from a copy of the shared scene's symmetry.json and labels.pcd). */
  std::function<void (const Scratch&)> write;
  /** The file the error names (relative), and text it contains. */
  std::string file;
  std::string mention;
};

/** Symmetry cases run through all four apps; the rest through compress and evaluate only
  * (reconstruct reads the file as compress does, the viewer as evaluate does). */
bool
sampledSymmetryCase (const std::string& name)
{
  for (const char* sampled : {"MissingSymmetryFile", "SymmetryWrongFormatVersion",
                              "SymmetryMissingTransform", "SymmetryIndicesBeyondCloud",
                              "LabelsTruncated"})
    if (name == sampled)
      return true;
  return false;
}

/** Rewrites the text of sym/symmetry.json: replaces \a from by \a to (once). */
std::function<void (const Scratch&)>
editJson (const std::string& from, const std::string& to)
{
  return [from, to] (const Scratch& s) {
    s.copyShared ("scene", "sym");
    std::string json = readBytes (s.path ("sym/symmetry.json"));
    const std::size_t at = json.find (from);
    if (at != std::string::npos)
      json.replace (at, from.size (), to);
    else
      json = "(test set-up: \"" + from + "\" not found)";
    s.write ("sym/symmetry.json", json);
  };
}

std::vector<SymmetryInput>
symmetryInputs ()
{
  std::vector<SymmetryInput> inputs;
  inputs.push_back ({"MissingSymmetryFile",
                     [] (const Scratch& s) {
                       s.copyShared ("scene", "sym");
                       fs::remove (s.path ("sym/symmetry.json"));
                     },
                     "sym/symmetry.json", ""});
  inputs.push_back ({"SymmetryFileIsADirectory",
                     [] (const Scratch& s) {
                       s.copyShared ("scene", "sym");
                       fs::remove (s.path ("sym/symmetry.json"));
                       fs::create_directories (s.path ("sym/symmetry.json"));
                     },
                     "sym/symmetry.json", "directory"});
  inputs.push_back ({"EmptySymmetryFile", editJson ("{", ""), "sym/symmetry.json", ""});
  inputs.push_back ({"SymmetryWrongFormatVersion",
                     editJson ("\"pcl_symmetry/1\"", "\"pcl_symmetry/2\""), "sym/symmetry.json",
                     "format"});
  inputs.push_back ({"SymmetryMissingTransform",
                     editJson ("\"transform\"", "\"transformation\""), "sym/symmetry.json",
                     "instance_sets[0].instances[0].transform: missing"});
  inputs.push_back ({"SymmetryMissingFormat", editJson ("\"format\"", "\"formats\""),
                     "sym/symmetry.json", "format: missing"});
  inputs.push_back ({"SymmetryMistypedId", editJson ("\"id\": 1,", "\"id\": \"one\","),
                     "sym/symmetry.json", "instance_sets[0].id"});
  inputs.push_back ({"SymmetryMistypedReflection",
                     editJson ("\"reflection\": false", "\"reflection\": \"no\""),
                     "sym/symmetry.json", "reflection"});
  inputs.push_back ({"SymmetryIndicesBeyondCloud",
                     editJson ("\"num_points\": 346", "\"num_points\": 2, \"points\": [0, 99999]"),
                     "sym/symmetry.json", "99999"});
  inputs.push_back ({"SymmetryTruncatedJson",
                     [] (const Scratch& s) {
                       s.copyShared ("scene", "sym");
                       const std::string json = readBytes (s.path ("sym/symmetry.json"));
                       s.write ("sym/symmetry.json", json.substr (0, json.size () / 2));
                     },
                     "sym/symmetry.json", "not valid JSON"});
  inputs.push_back ({"SymmetryNotAnObject", editJson ("{", "[1, 2, 3] ["),
                     "sym/symmetry.json", ""});
  inputs.push_back ({"SymmetryWrongPointCount",
                     editJson ("\"num_input_points\": 2998", "\"num_input_points\": 2000"),
                     "sym/labels.pcd", "num_input_points"});
  inputs.push_back ({"LabelsMissing",
                     [] (const Scratch& s) {
                       s.copyShared ("scene", "sym");
                       fs::remove (s.path ("sym/labels.pcd"));
                     },
                     "", "labels.pcd"});
  inputs.push_back ({"LabelsTruncated",
                     [] (const Scratch& s) {
                       s.copyShared ("scene", "sym");
                       const std::string labels = readBytes (s.path ("sym/labels.pcd"));
                       s.write ("sym/labels.pcd", labels.substr (0, 500));
                     },
                     "sym/labels.pcd", ""});
  inputs.push_back ({"LabelsNotPcd",
                     [] (const Scratch& s) {
                       s.copyShared ("scene", "sym");
                       s.write ("sym/labels.pcd", "hello\n");
                     },
                     "sym/labels.pcd", ""});
  inputs.push_back ({"LabelsUnknownInstance",
                     [] (const Scratch& s) {
                       s.copyShared ("scene", "sym");
                       pcl::PointCloud<pcl::PointXYZL> labels;
                       pcl::io::loadPCDFile (s.path ("sym/labels.pcd"), labels);
                       labels[5].label = 777;
                       pcl::io::savePCDFileBinary (s.path ("sym/labels.pcd"), labels);
                     },
                     "sym/labels.pcd", "777"});
  return inputs;
}

void
addSymmetryRows (std::vector<Row>& rows)
{
  for (const SymmetryInput& input : symmetryInputs ()) {
    // The scene's own symmetry.json has the scene's num_input_points; its instance 1 has 346
    // points (checked by the set-up: a missing pattern writes an invalid file).
    for (const char* app : {"compress", "reconstruct"}) {
      const std::string name = app;
      if (name == "reconstruct" && !sampledSymmetryCase (input.name))
        continue;
      const std::string output = name == "compress" ? "out.psym" : "out.pcd";
      rows.push_back ({std::string (name == "compress" ? "Compress_" : "Reconstruct_") +
                           input.name,
                       name, 1, [input, output] (const Scratch& s) {
                         s.copyShared ("scene/scan.pcd", "scan.pcd");
                         input.write (s);
                         Case c;
                         c.arguments = s.arg ("scan.pcd") + " --symmetry " +
                                       s.arg ("sym/symmetry.json") + " --output " +
                                       s.arg (output);
                         c.mention_file = input.file;
                         c.mention = input.mention;
                         return c;
                       }});
    }
    rows.push_back ({"Evaluate_" + input.name, "evaluate", 1, [input] (const Scratch& s) {
                       s.copyShared ("scene", "truth");
                       input.write (s);
                       Case c;
                       c.arguments = s.arg ("truth") + " " + s.arg ("sym");
                       c.mention_file = input.file;
                       c.mention = input.mention;
                       return c;
                     }});
    if (!sampledSymmetryCase (input.name))
      continue;
    rows.push_back ({"Viewer_" + input.name, "viewer", 1, [input] (const Scratch& s) {
                       s.copyShared ("scene/scan.pcd", "scan.pcd");
                       input.write (s);
                       Case c;
                       c.arguments = s.arg ("scan.pcd") + " --result " + s.arg ("sym") +
                                     " --screenshot " + s.arg ("shot.png");
                       c.mention_file = input.file;
                       c.mention = input.mention;
                       return c;
                     }});
  }
  // A result of another cloud.
  rows.push_back ({"Evaluate_ResultOfAnotherCloud", "evaluate", 1, [] (const Scratch& s) {
                     s.copyShared ("scene", "truth");
                     pcl::PointCloud<pcl::PointXYZ> points;
                     for (const Point& p : grid ())
                       points.push_back (pcl::PointXYZ (static_cast<float> (p[0]),
                                                        static_cast<float> (p[1]),
                                                        static_cast<float> (p[2])));
                     pcl_symmetry::writeDetectionOutput (s.path ("sym"), points, halves (900));
                     Case c;
                     c.arguments = s.arg ("truth") + " " + s.arg ("sym");
                     c.mention_file = "sym/labels.pcd";
                     return c;
                   }});
  rows.push_back ({"Evaluate_MissingTruthFolder", "evaluate", 1, [] (const Scratch& s) {
                     s.copyShared ("scene", "sym");
                     Case c;
                     c.arguments = s.arg ("truth") + " " + s.arg ("sym");
                     c.mention_file = "truth";
                     c.mention = "not a directory";
                     return c;
                   }});
  rows.push_back ({"Evaluate_TruthIsAFile", "evaluate", 1, [] (const Scratch& s) {
                     s.copyShared ("scene", "sym");
                     s.copyShared ("scene/scan.pcd", "truth");
                     Case c;
                     c.arguments = s.arg ("truth") + " " + s.arg ("sym");
                     c.mention_file = "truth";
                     c.mention = "not a directory";
                     return c;
                   }});
  rows.push_back ({"Evaluate_Georeferenced1e6", "evaluate", 0, [] (const Scratch& s) {
                     // Truth and result of a georeferenced cloud: the same files twice.
                     pcl::PointCloud<pcl::PointXYZ> local;
                     for (const Point& p : scenePoints ())
                       local.push_back (pcl::PointXYZ (static_cast<float> (p[0]),
                                                       static_cast<float> (p[1]),
                                                       static_cast<float> (p[2])));
                     pcl_symmetry::writeDetectionOutput (s.path ("truth"), local,
                                                         sceneTruth (kGeoShift));
                     pcl_symmetry::writeDetectionOutput (s.path ("sym"), local,
                                                         sceneTruth (kGeoShift));
                     Case c;
                     c.arguments = s.arg ("truth") + " " + s.arg ("sym");
                     return c;
                   }});
}

// ---------------------------------------------------------------------------------------
// .psym files given to pcl_symmetry_decompress.

void
addPsymRows (std::vector<Row>& rows)
{
  struct PsymInput
  {
    std::string name;
    std::function<void (const Scratch&)> write;
    std::string mention;
  };
  const auto from_good = [] (std::function<std::string (std::string)> edit) {
    return [edit] (const Scratch& s) {
      s.write ("in.psym", edit (readBytes ((shared->dir / "scene.psym").string ())));
    };
  };
  const std::vector<PsymInput> inputs = {
      {"MissingFile", [] (const Scratch&) {}, "cannot open"},
      {"DirectoryInsteadOfFile",
       [] (const Scratch& s) { fs::create_directories (s.path ("in.psym")); }, "directory"},
      {"EmptyFile", [] (const Scratch& s) { s.write ("in.psym", ""); }, "empty"},
      {"NotAPsymFile", [] (const Scratch& s) { s.write ("in.psym", "hello, world\n"); },
       "not a .psym file"},
      {"Truncated", from_good ([] (std::string b) { return b.substr (0, b.size () / 2); }), ""},
      {"TruncatedHeader", from_good ([] (std::string b) { return b.substr (0, 20); }), ""},
      {"FlippedHeaderByte", from_good ([] (std::string b) {
         b[12] = static_cast<char> (b[12] ^ 0x5a);
         return b;
       }), ""},
      {"FlippedBodyByte", from_good ([] (std::string b) {
         b[b.size () - 10] = static_cast<char> (b[b.size () - 10] ^ 0x5a);
         return b;
       }), ""},
      {"TrailingGarbage", from_good ([] (std::string b) { return b + "garbage"; }), ""},
  };
  for (const PsymInput& input : inputs)
    rows.push_back ({"Decompress_" + input.name, "decompress", 1, [input] (const Scratch& s) {
                       input.write (s);
                       Case c;
                       c.arguments = s.arg ("in.psym") + " --output " + s.arg ("out.pcd");
                       c.mention_file = "in.psym";
                       c.mention = input.mention;
                       return c;
                     }});
  rows.push_back ({"Decompress_Georeferenced1e6", "decompress", 0, [] (const Scratch& s) {
                     s.copyShared ("geo.psym", "in.psym");
                     Case c;
                     c.arguments = s.arg ("in.psym") + " --output " + s.arg ("out.pcd") +
                                   " --symmetry " + s.arg ("out.json");
                     c.outputs = {"out.pcd", "out.json"};
                     return c;
                   }});
}

// ---------------------------------------------------------------------------------------
// Files given to pcl_symmetry_image and pcl_symmetry_mesh, each written as "in.<ext>".

/** A file given to pcl_symmetry_image or pcl_symmetry_mesh that the app refuses. */
struct FileInput
{
  std::string name;
  std::string file;
  /** Writes the file (and returns "" or a reason to skip the row). */
  std::function<std::string (const Scratch&)> write;
  /** Text the error line must contain besides the file ("" = the file only). */
  std::string mention;
};

/** The bytes of a shared input. */
std::string
sharedBytes (const std::string& name)
{
  return readBytes ((shared->dir / name).string ());
}

/** The FileInput cases every reader has: nothing there, a folder there, no permission (skipped
  * as root), an empty file. \a unreadable gives the bytes of the file made unreadable. */
void
addUnreadableInputs (std::vector<FileInput>& inputs, const std::string& file,
                     std::function<std::string ()> unreadable, const std::string& missing)
{
  inputs.push_back ({"MissingFile", file, [] (const Scratch&) { return std::string (); },
                     missing});
  inputs.push_back ({"DirectoryInsteadOfFile", file,
                     [file] (const Scratch& s) {
                       fs::create_directories (s.path (file));
                       return std::string ();
                     },
                     "directory"});
  inputs.push_back ({"NoReadPermission", file,
                     [file, unreadable] (const Scratch& s) {
                       if (runningAsRoot ())
                         return std::string ("running as root: permissions do not stop reading");
                       s.write (file, unreadable ());
                       fs::permissions (s.path (file), fs::perms::none);
                       return std::string ();
                     },
                     ""});
  inputs.push_back ({"EmptyFile", file, writes (file, [] () { return std::string (); }),
                     "empty"});
}

/** The rows of \a inputs for \a app ("image", "mesh"): each refused with exit 1, one line
  * naming the file. */
void
addFileInputRows (std::vector<Row>& rows, const std::string& app, const std::string& prefix,
                  const std::vector<FileInput>& inputs)
{
  for (const FileInput& input : inputs)
    rows.push_back ({prefix + input.name, app, 1, [input] (const Scratch& s) {
                       Case c;
                       c.skip = input.write (s);
                       c.arguments = s.arg (input.file) + " --output " + s.arg ("out") +
                                     " --threads 1";
                       c.mention_file = input.file;
                       c.mention = input.mention;
                       return c;
                     }});
}

/** A row where \a app works on \a file (written by \a write) and writes \a outputs into out/. */
Row
workingFileRow (const std::string& name, const std::string& app, const std::string& file,
                std::function<void (const Scratch&)> write, const std::string& options,
                const std::vector<std::string>& outputs)
{
  return {name, app, 0, [file, write, options, outputs] (const Scratch& s) {
            write (s);
            Case c;
            c.arguments = s.arg (file) + " --output " + s.arg ("out") + " --threads 1" +
                          (options.empty () ? std::string () : " " + options);
            c.outputs = outputs;
            c.output_folder = "out";
            return c;
          }};
}

// Images (pcl_symmetry_image): PNG and JPEG.

const std::vector<std::string> kImageOutputs = {"out/labels.png", "out/instances.png",
                                                "out/overlay.png", "out/symmetry.json"};

/** A small circuit diagram (256 x 192 pixels, two symbol types stamped twice each): repeated
  * symbols the app finds in well under a second. */
pcl_symmetry::RgbImage
smallCircuit ()
{
  pcl_symmetry::CircuitImageParameters parameters;
  parameters.width = 256;
  parameters.height = 192;
  parameters.symbol_types = 2;
  parameters.stamps_per_type = 2;
  return pcl_symmetry::generateCircuitImage (parameters).image;
}

/** \a image as a baseline JPEG file (quality 90), encoded with libjpeg. */
std::string
jpegBytes (const pcl_symmetry::RgbImage& image)
{
  jpeg_compress_struct info;
  jpeg_error_mgr errors;
  info.err = jpeg_std_error (&errors);
  jpeg_create_compress (&info);
  unsigned char* buffer = nullptr;
  unsigned long size = 0;
  jpeg_mem_dest (&info, &buffer, &size);
  info.image_width = image.width;
  info.image_height = image.height;
  info.input_components = 3;
  info.in_color_space = JCS_RGB;
  jpeg_set_defaults (&info);
  jpeg_set_quality (&info, 90, TRUE);
  jpeg_start_compress (&info, TRUE);
  std::vector<JSAMPLE> row (3 * static_cast<std::size_t> (image.width));
  while (info.next_scanline < info.image_height) {
    const std::size_t first = static_cast<std::size_t> (info.next_scanline) * image.width;
    for (std::size_t u = 0; u < image.width; ++u) {
      const pcl::RGB& pixel = image[first + u];
      row[3 * u] = pixel.r;
      row[3 * u + 1] = pixel.g;
      row[3 * u + 2] = pixel.b;
    }
    JSAMPROW rows[1] = {row.data ()};
    jpeg_write_scanlines (&info, rows, 1);
  }
  jpeg_finish_compress (&info);
  jpeg_destroy_compress (&info);
  const std::string bytes (reinterpret_cast<const char*> (buffer), size);
  std::free (buffer);
  return bytes;
}

/** The CRC-32 the PNG specification puts after each chunk (over its type and data). */
std::uint32_t
pngCrc (const std::string& bytes)
{
  std::uint32_t crc = 0xFFFFFFFFu;
  for (const char byte : bytes) {
    crc ^= static_cast<unsigned char> (byte);
    for (int bit = 0; bit < 8; ++bit)
      crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

/** \a png with the width and height in its IHDR chunk (the first one: bytes 8-32) replaced
  * and the chunk's CRC recomputed, so that only the size is wrong. */
std::string
withPngSize (std::string png, std::uint32_t width, std::uint32_t height)
{
  const auto put = [&png] (std::size_t at, std::uint32_t value) {
    for (std::size_t i = 0; i < 4; ++i)
      png[at + i] = static_cast<char> ((value >> (24 - 8 * i)) & 0xFFu);
  };
  if (png.size () < 33 || png.compare (12, 4, "IHDR") != 0)
    return "(test set-up: not a PNG with IHDR first)";
  put (16, width);
  put (20, height);
  put (29, pngCrc (png.substr (12, 17)));
  return png;
}

/** \a png with a byte in the middle of its first IDAT chunk's data flipped (the chunk's CRC
  * left as it was): the compressed pixels are corrupt. */
std::string
withCorruptPixels (std::string png)
{
  const std::size_t type = png.find ("IDAT");
  if (type == std::string::npos || type < 4)
    return "(test set-up: no IDAT chunk)";
  std::size_t length = 0;
  for (std::size_t i = type - 4; i < type; ++i)
    length = (length << 8) | static_cast<unsigned char> (png[i]);
  const std::size_t at = type + 4 + length / 2;
  png[at] = static_cast<char> (png[at] ^ 0x5a);
  return png;
}

/** \a jpeg with the size in its first start-of-frame segment (SOF0, SOF1 or SOF2: FF C0..C2,
  * length, precision, height, width) replaced. */
std::string
withJpegSize (std::string jpeg, std::uint16_t width, std::uint16_t height)
{
  for (std::size_t i = 2; i + 9 < jpeg.size (); ++i) {
    const auto byte = [&jpeg] (std::size_t at) { return static_cast<unsigned char> (jpeg[at]); };
    if (byte (i) != 0xFF || byte (i + 1) < 0xC0 || byte (i + 1) > 0xC2)
      continue;
    jpeg[i + 5] = static_cast<char> (height >> 8);
    jpeg[i + 6] = static_cast<char> (height & 0xFF);
    jpeg[i + 7] = static_cast<char> (width >> 8);
    jpeg[i + 8] = static_cast<char> (width & 0xFF);
    return jpeg;
  }
  return "(test set-up: no start-of-frame segment)";
}

void
addImageRows (std::vector<Row>& rows)
{
  const auto png = [] () { return sharedBytes ("circuit.png"); };
  const auto jpeg = [] () { return sharedBytes ("circuit.jpg"); };
  const auto text = [] (std::string t) { return [t] () { return t; }; };
  std::vector<FileInput> inputs;
  addUnreadableInputs (inputs, "in.png", png, "no such file");
  inputs.push_back ({"EmptyJpegFile", "in.jpg", writes ("in.jpg", text ("")), "empty"});
  inputs.push_back ({"TextNamedPng", "in.png", writes ("in.png", text ("hello, world\n")),
                     "not a PNG file"});
  inputs.push_back ({"PngCutInHalf", "in.png",
                     writes ("in.png",
                             [png] () {
                               const std::string bytes = png ();
                               return bytes.substr (0, bytes.size () / 2);
                             }),
                     "truncated PNG file"});
  inputs.push_back ({"PngWithoutEnd", "in.png",
                     writes ("in.png",
                             [png] () {
                               const std::string bytes = png ();  // the IEND chunk cut off
                               return bytes.substr (0, bytes.size () - 12);
                             }),
                     "truncated PNG file"});
  inputs.push_back ({"PngAbsurdSize", "in.png",
                     writes ("in.png", [png] () { return withPngSize (png (), 100000, 100000); }),
                     "image too large"});
  inputs.push_back ({"PngSizeBeyondItsData", "in.png",
                     writes ("in.png", [png] () { return withPngSize (png (), 16384, 16384); }),
                     "cannot hold"});
  inputs.push_back ({"PngZeroWidth", "in.png",
                     writes ("in.png", [png] () { return withPngSize (png (), 0, 192); }),
                     "zero width"});
  inputs.push_back ({"PngCorruptPixels", "in.png",
                     writes ("in.png", [png] () { return withCorruptPixels (png ()); }),
                     "corrupt PNG file"});
  inputs.push_back ({"JpegCutShort", "in.jpg",
                     writes ("in.jpg",
                             [jpeg] () {
                               const std::string bytes = jpeg ();
                               return bytes.substr (0, bytes.size () / 2);
                             }),
                     "truncated JPEG file"});
  inputs.push_back ({"JpegAbsurdSize", "in.jpg",
                     writes ("in.jpg", [jpeg] () { return withJpegSize (jpeg (), 65000, 65000); }),
                     "image too large"});
  inputs.push_back ({"JpegWithoutEnd", "in.jpg",
                     writes ("in.jpg",
                             [jpeg] () {
                               const std::string bytes = jpeg ();  // the EOI marker cut off
                               return bytes.substr (0, bytes.size () - 2);
                             }),
                     "truncated JPEG file"});
  inputs.push_back ({"TextNamedJpeg", "in.jpg", writes ("in.jpg", text ("hello, world\n")),
                     "not a JPEG file"});
  inputs.push_back ({"PngNamedJpeg", "in.jpg", writes ("in.jpg", png), "holds PNG data"});
  inputs.push_back ({"JpegNamedPng", "in.png", writes ("in.png", jpeg), "holds JPEG data"});
  inputs.push_back ({"UnknownExtension", "in.bmp", writes ("in.bmp", png),
                     "unknown image extension"});
  addFileInputRows (rows, "image", "Image_", inputs);

  // Working inputs: the circuit diagram as PNG and as JPEG, one pixel, the built-in demo.
  rows.push_back (workingFileRow ("Image_SmallPng", "image", "in.png",
                                  [] (const Scratch& s) { s.copyShared ("circuit.png", "in.png"); },
                                  "", kImageOutputs));
  rows.push_back (workingFileRow ("Image_SmallJpeg", "image", "in.jpg",
                                  [] (const Scratch& s) { s.copyShared ("circuit.jpg", "in.jpg"); },
                                  "", kImageOutputs));
  rows.push_back (workingFileRow ("Image_OnePixel", "image", "in.png",
                                  [] (const Scratch& s) { s.copyShared ("pixel.png", "in.png"); },
                                  "", kImageOutputs));
  rows.push_back ({"Image_DemoCircuit", "image", 0, [] (const Scratch& s) {
                     Case c;
                     c.arguments = "--demo circuit --output " + s.arg ("out") + " --threads 1";
                     c.outputs = kImageOutputs;
                     c.outputs.push_back ("out/input.png");
                     c.output_folder = "out";
                     return c;
                   }});
}

// Meshes (pcl_symmetry_mesh): OFF, OBJ, PLY (ASCII and binary), STL (ASCII and binary).

const std::vector<std::string> kMeshOutputs = {"out/face_labels.txt", "out/instances.ply",
                                               "out/symmetry.json"};

/** A triangle mesh to write: vertices, and faces of indices from 0. */
struct MeshData
{
  std::vector<Point> vertices;
  std::vector<std::array<int, 3>> faces;
};

/** Two copies of a 1 x 2 x 3 box, 5 apart along x: 8 vertices and 12 triangles each, wound
  * outwards; corner (x, y, z) in {0, 1}^3 of a copy is its vertex 4x + 2y + z. */
MeshData
twoBoxes ()
{
  const int triangles[12][3] = {{0, 1, 3}, {0, 3, 2}, {4, 6, 7}, {4, 7, 5}, {0, 4, 5}, {0, 5, 1},
                                {2, 3, 7}, {2, 7, 6}, {0, 2, 6}, {0, 6, 4}, {1, 5, 7}, {1, 7, 3}};
  MeshData mesh;
  for (int copy = 0; copy < 2; ++copy) {
    const int first = static_cast<int> (mesh.vertices.size ());
    for (int x = 0; x < 2; ++x)
      for (int y = 0; y < 2; ++y)
        for (int z = 0; z < 2; ++z)
          mesh.vertices.push_back ({x + 5.0 * copy, 2.0 * y, 3.0 * z});
    for (const auto& t : triangles)
      mesh.faces.push_back ({first + t[0], first + t[1], first + t[2]});
  }
  return mesh;
}

/** twoBoxes () with a fin on each box: a triangle on the edge from corner (0, 0, 0) to
  * (1, 0, 0), which two box triangles share already: three triangles on one edge. */
MeshData
finnedBoxes ()
{
  MeshData mesh = twoBoxes ();
  for (const int first : {0, 8}) {
    mesh.vertices.push_back ({mesh.vertices[first][0] + 0.5, -1.0, -1.0});
    mesh.faces.push_back ({first, first + 4, static_cast<int> (mesh.vertices.size ()) - 1});
  }
  return mesh;
}

/** twoBoxes () with vertex \a index replaced by \a point. */
MeshData
boxesWithVertex (int index, const Point& point)
{
  MeshData mesh = twoBoxes ();
  mesh.vertices[static_cast<std::size_t> (index)] = point;
  return mesh;
}

/** twoBoxes () with the last corner of face \a face replaced by \a index. */
MeshData
boxesWithCorner (int face, int index)
{
  MeshData mesh = twoBoxes ();
  mesh.faces[static_cast<std::size_t> (face)][2] = index;
  return mesh;
}

/** twoBoxes () without faces: the vertices alone. */
MeshData
boxCorners ()
{
  MeshData mesh = twoBoxes ();
  mesh.faces.clear ();
  return mesh;
}

std::string
pointText (const Point& p)
{
  return number (p[0]) + " " + number (p[1]) + " " + number (p[2]);
}

std::string
offText (const MeshData& mesh)
{
  std::string text = "OFF\n" + std::to_string (mesh.vertices.size ()) + " " +
                     std::to_string (mesh.faces.size ()) + " 0\n";
  for (const Point& p : mesh.vertices)
    text += pointText (p) + "\n";
  for (const auto& f : mesh.faces)
    text += "3 " + std::to_string (f[0]) + " " + std::to_string (f[1]) + " " +
            std::to_string (f[2]) + "\n";
  return text;
}

std::string
objText (const MeshData& mesh)
{
  std::string text = "# two boxes\n";
  for (const Point& p : mesh.vertices)
    text += "v " + pointText (p) + "\n";
  for (const auto& f : mesh.faces)
    text += "f " + std::to_string (f[0] + 1) + " " + std::to_string (f[1] + 1) + " " +
            std::to_string (f[2] + 1) + "\n";
  return text;
}

std::string
plyHeader (const MeshData& mesh, const std::string& format)
{
  return "ply\nformat " + format + " 1.0\nelement vertex " +
         std::to_string (mesh.vertices.size ()) +
         "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
         std::to_string (mesh.faces.size ()) +
         "\nproperty list uchar int vertex_indices\nend_header\n";
}

std::string
plyText (const MeshData& mesh)
{
  std::string text = plyHeader (mesh, "ascii");
  for (const Point& p : mesh.vertices)
    text += pointText (p) + "\n";
  for (const auto& f : mesh.faces)
    text += "3 " + std::to_string (f[0]) + " " + std::to_string (f[1]) + " " +
            std::to_string (f[2]) + "\n";
  return text;
}

/** \a value's \a size low bytes, least significant first. */
void
appendLittleEndian (std::string& bytes, std::uint32_t value, std::size_t size = 4)
{
  for (std::size_t i = 0; i < size; ++i)
    bytes += static_cast<char> ((value >> (8 * i)) & 0xFFu);
}

void
appendFloat (std::string& bytes, double value)
{
  const float f = static_cast<float> (value);
  std::uint32_t bits = 0;
  std::memcpy (&bits, &f, sizeof (bits));
  appendLittleEndian (bytes, bits);
}

std::string
plyBinaryBytes (const MeshData& mesh)
{
  std::string bytes = plyHeader (mesh, "binary_little_endian");
  for (const Point& p : mesh.vertices)
    for (const double coordinate : p)
      appendFloat (bytes, coordinate);
  for (const auto& f : mesh.faces) {
    bytes += '\x03';
    for (const int index : f)
      appendLittleEndian (bytes, static_cast<std::uint32_t> (index));
  }
  return bytes;
}

std::string
stlAsciiText (const MeshData& mesh)
{
  std::string text = "solid boxes\n";
  for (const auto& f : mesh.faces) {
    text += "facet normal 0 0 0\nouter loop\n";
    for (const int index : f)
      text += "vertex " + pointText (mesh.vertices[static_cast<std::size_t> (index)]) + "\n";
    text += "endloop\nendfacet\n";
  }
  return text + "endsolid boxes\n";
}

std::string
stlBinaryBytes (const MeshData& mesh)
{
  std::string bytes (80, ' ');
  bytes.replace (0, 10, "two boxes ");
  appendLittleEndian (bytes, static_cast<std::uint32_t> (mesh.faces.size ()));
  for (const auto& f : mesh.faces) {
    for (int i = 0; i < 3; ++i)
      appendFloat (bytes, 0.0);  // the normal: unused
    for (const int index : f)
      for (const double coordinate : mesh.vertices[static_cast<std::size_t> (index)])
        appendFloat (bytes, coordinate);
    appendLittleEndian (bytes, 0, 2);
  }
  return bytes;
}

void
addMeshRows (std::vector<Row>& rows)
{
  const auto text = [] (std::string t) { return [t] () { return t; }; };
  // \a mesh written by \a format (offText, plyBinaryBytes, ...).
  const auto as = [] (std::string (*format) (const MeshData&), const MeshData& mesh) {
    return std::function<std::string ()> ([format, mesh] () { return format (mesh); });
  };
  const auto cut = [] (std::function<std::string ()> contents, std::size_t bytes) {
    return [contents, bytes] () {
      const std::string all = contents ();
      return all.substr (0, all.size () - bytes);
    };
  };
  const std::string triangle_ply_header =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty "
      "float z\nelement face 1\nproperty list uchar int vertex_indices\n";
  std::vector<FileInput> inputs;
  addUnreadableInputs (inputs, "in.off", as (offText, twoBoxes ()), "no such file");
  inputs.push_back ({"EmptyStlFile", "in.stl", writes ("in.stl", text ("")), "empty"});

  // OFF.
  inputs.push_back ({"OffBadHeader", "in.off",
                     writes ("in.off", text ("OFX\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")),
                     "line 1"});
  inputs.push_back ({"OffNotANumber", "in.off",
                     writes ("in.off", text ("OFF\n3 1 0\n0 0 0\n1 q 0\n0 1 0\n3 0 1 2\n")),
                     "line 4"});
  inputs.push_back ({"OffTruncatedVertices", "in.off",
                     writes ("in.off", text ("OFF\n30 1 0\n0 0 0\n1 0 0\n0 1 0\n")), "3 of 30"});
  inputs.push_back ({"OffTruncatedFaces", "in.off",
                     writes ("in.off", [] () {
                       const std::string all = offText (twoBoxes ());  // the last face cut off
                       return all.substr (0, all.rfind ('\n', all.size () - 2) + 1);
                     }),
                     "23 of 24 faces"});
  inputs.push_back ({"OffFaceIndexOutOfRange", "in.off",
                     writes ("in.off", as (offText, boxesWithCorner (5, 99))),
                     "'99' is out of range"});
  inputs.push_back ({"OffNaNVertex", "in.off",
                     writes ("in.off", as (offText, boxesWithVertex (3, {kNaN, 0, 0}))),
                     "not a finite number"});
  inputs.push_back ({"OffInfinityVertex", "in.off",
                     writes ("in.off", as (offText, boxesWithVertex (3, {0, kInf, 0}))),
                     "not a finite number"});
  inputs.push_back ({"OffZeroFaces", "in.off",
                     writes ("in.off", as (offText, boxCorners ())), "no faces"});

  // OBJ.
  inputs.push_back ({"ObjNotANumber", "in.obj", writes ("in.obj", text ("v 0 0 0\nv 1 x 0\n")),
                     "line 2"});
  inputs.push_back ({"ObjFaceIndexOutOfRange", "in.obj",  // objText counts from 1: 99
                     writes ("in.obj", as (objText, boxesWithCorner (5, 98))),
                     "'99' is out of range"});
  inputs.push_back ({"ObjTruncatedFace", "in.obj",
                     writes ("in.obj", text ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2")), "line 4"});
  inputs.push_back ({"ObjNaNVertex", "in.obj",
                     writes ("in.obj", as (objText, boxesWithVertex (3, {kNaN, 0, 0}))),
                     "not a finite number"});
  inputs.push_back ({"ObjZeroFaces", "in.obj",
                     writes ("in.obj", as (objText, boxCorners ())), "no faces"});

  // PLY, ASCII and binary.
  inputs.push_back ({"PlyNotPly", "in.ply",
                     writes ("in.ply", text ("plx\nformat ascii 1.0\nend_header\n")),
                     "not a PLY file"});
  inputs.push_back ({"PlyHeaderWithoutEnd", "in.ply",
                     writes ("in.ply", text (triangle_ply_header + "0 0 0\n")), "end_header"});
  inputs.push_back ({"PlyHeaderBadCount", "in.ply",
                     writes ("in.ply", text ("ply\nformat ascii 1.0\nelement vertex three\n"
                                             "property float x\nend_header\n")),
                     "'three'"});
  inputs.push_back ({"PlyNotANumber", "in.ply",
                     writes ("in.ply", text (triangle_ply_header +
                                             "end_header\n0 0 0\n1 q 0\n0 1 0\n3 0 1 2\n")),
                     "line 11"});
  inputs.push_back ({"PlyTruncatedFaces", "in.ply",
                     writes ("in.ply", [] () {
                       // The header of the two boxes, their vertices, no face.
                       const std::string vertices = plyText (boxCorners ()).substr (
                           plyHeader (boxCorners (), "ascii").size ());
                       return plyHeader (twoBoxes (), "ascii") + vertices;
                     }),
                     "0 of 24 face elements"});
  inputs.push_back ({"PlyTruncatedFace", "in.ply",
                     writes ("in.ply", text (triangle_ply_header +
                                             "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n")),
                     "line 13"});
  inputs.push_back ({"PlyFaceIndexOutOfRange", "in.ply",
                     writes ("in.ply", as (plyText, boxesWithCorner (5, 99))),
                     "vertex 99"});
  inputs.push_back ({"PlyNaNVertex", "in.ply",
                     writes ("in.ply", as (plyText, boxesWithVertex (3, {kNaN, 0, 0}))),
                     "not finite"});
  inputs.push_back ({"PlyZeroFaces", "in.ply",
                     writes ("in.ply", as (plyText, boxCorners ())), "no faces"});
  inputs.push_back ({"PlyBinaryTruncatedVertices", "in.ply",
                     writes ("in.ply", [] () {
                       const MeshData mesh = twoBoxes ();
                       return plyHeader (mesh, "binary_little_endian") + std::string (100, '\0');
                     }),
                     "truncated"});
  inputs.push_back ({"PlyBinaryTruncatedFaces", "in.ply",
                     writes ("in.ply", cut (as (plyBinaryBytes, twoBoxes ()), 4)),
                     ""});
  inputs.push_back ({"PlyBinaryFaceIndexOutOfRange", "in.ply",
                     writes ("in.ply", as (plyBinaryBytes, boxesWithCorner (5, 99))),
                     "vertex 99"});

  // STL, ASCII and binary.
  inputs.push_back ({"StlAsciiMissingVertex", "in.stl",
                     writes ("in.stl", text ("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 "
                                             "0\nvertex 1 0 0\nendloop\nendfacet\nendsolid x\n")),
                     "line 6"});
  inputs.push_back ({"StlAsciiTruncated", "in.stl",
                     writes ("in.stl", text ("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 "
                                             "0\nvertex 1 0 0\nvertex 0 1 0\nendloop\n")),
                     "endfacet"});
  inputs.push_back ({"StlAsciiNotANumber", "in.stl",
                     writes ("in.stl", text ("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 "
                                             "0\nvertex 1 q 0\nvertex 0 1 0\nendloop\nendfacet\n"
                                             "endsolid x\n")),
                     "line 5"});
  inputs.push_back ({"StlAsciiNaNVertex", "in.stl",
                     writes ("in.stl", as (stlAsciiText, boxesWithVertex (3, {kNaN, 0, 0}))),
                     "not a finite number"});
  inputs.push_back ({"StlTooShort", "in.stl", writes ("in.stl", text (std::string (40, '\0'))),
                     "STL"});
  inputs.push_back ({"StlBinaryTruncated", "in.stl",
                     writes ("in.stl", cut (as (stlBinaryBytes, twoBoxes ()), 100)),
                     "24 triangles"});
  inputs.push_back ({"StlBinaryNaNVertex", "in.stl",
                     writes ("in.stl", as (stlBinaryBytes, boxesWithVertex (3, {kNaN, 0, 0}))),
                     "not finite"});
  inputs.push_back ({"StlBinaryZeroTriangles", "in.stl",
                     writes ("in.stl", as (stlBinaryBytes, boxCorners ())),
                     "no faces"});

  // Not a mesh, or not a mesh the app can use.
  inputs.push_back ({"UnknownExtension", "in.abc", writes ("in.abc", as (offText, twoBoxes ())),
                     "unknown extension"});
  inputs.push_back ({"PointCloud", "in.xyz",
                     writes ("in.xyz", [] () { return xyzText (twoBoxes ().vertices); }),
                     "no faces"});
  inputs.push_back ({"NonManifold", "in.off", writes ("in.off", as (offText, finnedBoxes ())),
                     "not manifold"});
  addFileInputRows (rows, "mesh", "Mesh_", inputs);

  // Working inputs: the two boxes in every format, and the finned boxes when allowed.
  const auto boxes = [] (const std::string& file, std::string (*format) (const MeshData&)) {
    return [file, format] (const Scratch& s) { s.write (file, format (twoBoxes ())); };
  };
  rows.push_back (workingFileRow ("Mesh_TwoBoxesOff", "mesh", "in.off", boxes ("in.off", offText),
                                  "", kMeshOutputs));
  rows.push_back (workingFileRow ("Mesh_TwoBoxesObj", "mesh", "in.obj", boxes ("in.obj", objText),
                                  "", kMeshOutputs));
  rows.push_back (workingFileRow ("Mesh_TwoBoxesAsciiPly", "mesh", "in.ply",
                                  boxes ("in.ply", plyText), "", kMeshOutputs));
  rows.push_back (workingFileRow ("Mesh_TwoBoxesBinaryPly", "mesh", "in.ply",
                                  boxes ("in.ply", plyBinaryBytes), "", kMeshOutputs));
  rows.push_back (workingFileRow ("Mesh_TwoBoxesAsciiStl", "mesh", "in.stl",
                                  boxes ("in.stl", stlAsciiText), "", kMeshOutputs));
  rows.push_back (workingFileRow ("Mesh_TwoBoxesBinaryStl", "mesh", "in.stl",
                                  boxes ("in.stl", stlBinaryBytes), "", kMeshOutputs));
  rows.push_back (workingFileRow (
      "Mesh_OneTriangle", "mesh", "in.off",
      [] (const Scratch& s) { s.write ("in.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"); },
      "", kMeshOutputs));
  rows.push_back (workingFileRow (
      "Mesh_NonManifoldAllowed", "mesh", "in.off",
      [] (const Scratch& s) { s.write ("in.off", offText (finnedBoxes ())); },
      "--allow-non-manifold", kMeshOutputs));
}

// ---------------------------------------------------------------------------------------
// Parameters: impossible values on the command line (exit 2) or in a --config file (exit 1).

void
addParameterRows (std::vector<Row>& rows)
{
  const auto scan_and_symmetry = [] (const Scratch& s) {
    s.copyShared ("scene", "scene");
    return s.arg ("scene/scan.pcd") + " --symmetry " + s.arg ("scene/symmetry.json");
  };
  struct Option
  {
    std::string name;
    std::string app;
    std::string arguments;  // after the inputs
    std::string mention;
  };
  const std::vector<Option> options = {
      {"ZeroTolerance", "compress", "--tolerance 0", "--tolerance"},
      {"NegativeTolerance", "compress", "--tolerance -0.01", "--tolerance"},
      {"NaNTolerance", "compress", "--tolerance nan", "--tolerance"},
      {"UnknownEncoding", "compress", "--encoding int8", "--encoding"},
      {"ZeroSpacing", "reconstruct", "--spacing 0", "--spacing"},
      {"NegativeSpacing", "reconstruct", "--spacing -1", "--spacing"},
      {"InfiniteSpacing", "reconstruct", "--spacing inf", "--spacing"},
      {"UnknownMode", "reconstruct", "--mode sharpen", "--mode"},
      {"ZeroThreads", "reconstruct", "--threads 0", "--threads"},
      {"ThousandThreads", "reconstruct", "--threads 1000", "--threads"},
  };
  for (const Option& option : options)
    rows.push_back ({std::string (option.app == "compress" ? "Compress_" : "Reconstruct_") +
                         option.name,
                     option.app, 2, [option, scan_and_symmetry] (const Scratch& s) {
                       Case c;
                       c.arguments = scan_and_symmetry (s) + " --output " +
                                     s.arg (option.app == "compress" ? "out.psym" : "out.pcd") +
                                     " " + option.arguments;
                       c.mention = option.mention;
                       return c;
                     }});

  // pcl_symmetry_detect: command line (2) and --config (1).
  const std::vector<Option> detect_options = {
      {"ZeroThreads", "", "--threads 0", "--threads"},
      {"ThousandThreads", "", "--threads 1000", "--threads"},
      {"DemoWithTooFewPoints", "", "--demo parts --points 5", "--points"},
      {"DemoWithNegativePoints", "", "--demo parts --points -5", "--points"},
  };
  for (const Option& option : detect_options)
    rows.push_back ({"Detect_" + option.name, "detect", 2, [option] (const Scratch& s) {
                       s.write ("in.xyz", xyzText (grid ()));
                       Case c;
                       c.arguments = (option.arguments.rfind ("--demo", 0) == 0
                                          ? std::string ()
                                          : s.arg ("in.xyz") + " ") +
                                     option.arguments + " --output " + s.arg ("out");
                       c.mention = option.mention;
                       return c;
                     }});
  const std::vector<Option> configs = {
      {"ConfigNegativeRadius", "", R"({"keypoints": {"smallest_scale": -0.5}})",
       "keypoints.smallest_scale"},
      {"ConfigNegativeDistanceTolerance", "", R"({"growing.distance_tolerance": -0.1})",
       "growing.distance_tolerance"},
      {"ConfigZeroCellSizeIsDerived", "", R"({"growing.cell_size": 0})", ""},
      {"ConfigZeroGraphNeighbours", "", R"({"graph": {"neighbours": 0}})", "graph.neighbours"},
      {"ConfigZeroNormalNeighbours", "", R"({"normals.neighbours": 0})", "normals.neighbours"},
      {"ConfigZeroEpsilon", "", R"({"matching.epsilon": 0})", "matching.epsilon"},
      {"ConfigThousandThreads", "", R"({"threads": 1000})", "threads"},
      {"ConfigNegativeThreads", "", R"({"threads": -1})", "threads"},
      {"ConfigMistypedValue", "", R"({"matching.epsilon": "large"})", "matching.epsilon"},
      {"ConfigUnknownKey", "", R"({"matching.epsilonn": 1})", "matching.epsilonn"},
      {"ConfigTruncated", "", R"({"matching": {"epsilon": )", "not valid JSON"},
      {"ConfigNotAnObject", "", R"([1, 2])", ""},
  };
  for (const Option& option : configs) {
    const bool works = option.mention.empty () && option.name.find ("Derived") != std::string::npos;
    rows.push_back ({"Detect_" + option.name, "detect", works ? 0 : 1, [option, works] (const Scratch& s) {
                       s.write ("in.xyz", xyzText (grid ()));
                       s.write ("config.json", option.arguments);
                       Case c;
                       c.arguments = s.arg ("in.xyz") + " --config " + s.arg ("config.json") +
                                     " --output " + s.arg ("out") + " --threads 1";
                       if (works) {
                         c.outputs = kDetectOutputs;
                         c.output_folder = "out";
                       }
                       else {
                         c.mention_file = "config.json";
                         c.mention = option.mention;
                       }
                       return c;
                     }});
  }
  rows.push_back ({"Detect_ConfigMissing", "detect", 1, [] (const Scratch& s) {
                     s.write ("in.xyz", xyzText (grid ()));
                     Case c;
                     c.arguments = s.arg ("in.xyz") + " --config " + s.arg ("config.json") +
                                   " --output " + s.arg ("out");
                     c.mention_file = "config.json";
                     return c;
                   }});

  // pcl_symmetry_generate.
  const std::vector<Option> generate_options = {
      {"ZeroPoints", "", "parts --points 0", "--points"},
      {"OnePoint", "", "relief --points 1", "--points"},
      {"NegativePoints", "", "parts --points -5", "--points"},
      {"TooManyPoints", "", "facade --points 100000000000", "--points"},
      {"NegativeNoise", "", "parts --points 500 --noise -1", "--noise"},
      {"NaNNoise", "", "parts --points 500 --noise nan", "--noise"},
      {"UnknownKind", "", "castle", "castle"},
      {"ZeroThreads", "", "parts --points 500 --threads 0", "--threads"},
      {"ThousandThreads", "", "parts --points 500 --threads 1000", "--threads"},
  };
  for (const Option& option : generate_options)
    rows.push_back ({"Generate_" + option.name, "generate", 2, [option] (const Scratch& s) {
                       Case c;
                       c.arguments = option.arguments + " --output " + s.arg ("out");
                       c.mention = option.mention;
                       return c;
                     }});

  // pcl_symmetry_evaluate.
  const std::vector<Option> evaluate_options = {
      {"ZeroMinCoverage", "", "--min-coverage 0", "--min-coverage"},
      {"MinCoverageAboveOne", "", "--min-coverage 1.5", "--min-coverage"},
      {"NegativeMinPoints", "", "--min-points -1", "--min-points"},
  };
  for (const Option& option : evaluate_options)
    rows.push_back ({"Evaluate_" + option.name, "evaluate", 2, [option] (const Scratch& s) {
                       s.copyShared ("scene", "truth");
                       Case c;
                       c.arguments = s.arg ("truth") + " " + s.arg ("truth") + " " +
                                     option.arguments;
                       c.mention = option.mention;
                       return c;
                     }});

  // pcl_symmetry_image, on the small circuit diagram (PNG): the options before any work.
  const std::vector<Option> image_options = {
      {"ZeroRings", "", "--rings 0", "--rings"},
      {"TooManyRings", "", "--rings 17", "--rings"},
      {"ZeroDescriptorRadius", "", "--descriptor-radius 0", "--descriptor-radius"},
      {"NegativeDescriptorRadius", "", "--descriptor-radius -3", "--descriptor-radius"},
      {"NaNDescriptorRadius", "", "--descriptor-radius nan", "--descriptor-radius"},
      {"InfiniteDescriptorRadius", "", "--descriptor-radius inf", "--descriptor-radius"},
      {"ZeroPositionTolerance", "", "--position-tolerance 0", "--position-tolerance"},
      {"NegativePositionTolerance", "", "--position-tolerance -1", "--position-tolerance"},
      {"NaNPositionTolerance", "", "--position-tolerance nan", "--position-tolerance"},
      {"InfinitePositionTolerance", "", "--position-tolerance inf", "--position-tolerance"},
      {"ZeroDescriptorTolerance", "", "--descriptor-tolerance 0", "--descriptor-tolerance"},
      {"NegativeDescriptorTolerance", "", "--descriptor-tolerance -0.1", "--descriptor-tolerance"},
      {"NaNDescriptorTolerance", "", "--descriptor-tolerance nan", "--descriptor-tolerance"},
      {"InfiniteDescriptorTolerance", "", "--descriptor-tolerance inf", "--descriptor-tolerance"},
      {"NegativeColourTolerance", "", "--colour-tolerance -1", "--colour-tolerance"},
      {"NaNColourTolerance", "", "--colour-tolerance nan", "--colour-tolerance"},
      {"BackgroundMarginBelowMinusOne", "", "--background-margin -2", "--background-margin"},
      {"ZeroIterations", "", "--iterations 0", "--iterations"},
      {"NegativeIterations", "", "--iterations -5", "--iterations"},
      {"ZeroPasses", "", "--passes 0", "--passes"},
      {"NegativeSeed", "", "--seed -1", "--seed"},
      {"ZeroThreads", "", "--threads 0", "--threads"},
      {"ThousandThreads", "", "--threads 1000", "--threads"},
      {"UnknownDemo", "", "--demo castle", "castle"},
      {"InputAndDemo", "", "--demo circuit", "--demo"},
  };
  for (const Option& option : image_options)
    rows.push_back ({"Image_" + option.name, "image", 2, [option] (const Scratch& s) {
                       s.copyShared ("circuit.png", "in.png");
                       Case c;
                       c.arguments = s.arg ("in.png") + " " + option.arguments + " --output " +
                                     s.arg ("out");
                       c.mention = option.mention;
                       return c;
                     }});
  rows.push_back ({"Image_NoInput", "image", 2, [] (const Scratch& s) {
                     Case c;
                     c.arguments = "--output " + s.arg ("out");
                     c.mention = "INPUT";
                     return c;
                   }});

  // pcl_symmetry_mesh, on the two boxes (OFF).
  const std::vector<Option> mesh_options = {
      {"ZeroExactTolerance", "", "--exact-tolerance 0", "--exact-tolerance"},
      {"NegativeExactTolerance", "", "--exact-tolerance -0.001", "--exact-tolerance"},
      {"NaNExactTolerance", "", "--exact-tolerance nan", "--exact-tolerance"},
      {"InfiniteExactTolerance", "", "--exact-tolerance inf", "--exact-tolerance"},
      {"ZeroPlanarAngle", "", "--planar-angle 0", "--planar-angle"},
      {"NegativePlanarAngle", "", "--planar-angle -5", "--planar-angle"},
      {"NaNPlanarAngle", "", "--planar-angle nan", "--planar-angle"},
      {"InfinitePlanarAngle", "", "--planar-angle inf", "--planar-angle"},
      {"PlanarAngleOver90", "", "--planar-angle 1000", "--planar-angle"},
      {"ZeroMinTriangles", "", "--min-triangles 0", "--min-triangles"},
      {"NegativeMinTriangles", "", "--min-triangles -4", "--min-triangles"},
      {"ZeroIterations", "", "--iterations 0", "--iterations"},
      {"NegativeIterations", "", "--iterations -5", "--iterations"},
      {"NaNIterations", "", "--iterations nan", "--iterations"},
      {"NegativeSeed", "", "--seed -1", "--seed"},
      {"ZeroThreads", "", "--threads 0", "--threads"},
      {"ThousandThreads", "", "--threads 1000", "--threads"},
  };
  for (const Option& option : mesh_options)
    rows.push_back ({"Mesh_" + option.name, "mesh", 2, [option] (const Scratch& s) {
                       s.write ("in.off", offText (twoBoxes ()));
                       Case c;
                       c.arguments = s.arg ("in.off") + " " + option.arguments + " --output " +
                                     s.arg ("out");
                       c.mention = option.mention;
                       return c;
                     }});
  rows.push_back ({"Mesh_NoInput", "mesh", 2, [] (const Scratch& s) {
                     Case c;
                     c.arguments = "--output " + s.arg ("out");
                     c.mention = "INPUT";
                     return c;
                   }});
}

// ---------------------------------------------------------------------------------------
// Outputs: an unwritable place, a file where a folder goes (and the reverse), the input.

void
addOutputRows (std::vector<Row>& rows)
{
  // Each app's arguments before its output, and the option naming it.
  struct Writer
  {
    std::string app;
    std::string prefix;
    std::function<std::string (const Scratch&)> inputs;
    std::string option;
    std::string output;  // a file name, or a folder for detect / generate
    bool folder;
  };
  const std::vector<Writer> writers = {
      {"detect", "Detect_",
       [] (const Scratch& s) {
         s.write ("in.xyz", xyzText (grid ()));
         return s.arg ("in.xyz") + " --threads 1";
       },
       "--output", "out", true},
      {"compress", "Compress_",
       [] (const Scratch& s) {
         s.copyShared ("scene", "scene");
         return s.arg ("scene/scan.pcd") + " --symmetry " + s.arg ("scene/symmetry.json");
       },
       "--output", "out.psym", false},
      {"reconstruct", "Reconstruct_",
       [] (const Scratch& s) {
         s.copyShared ("scene", "scene");
         return s.arg ("scene/scan.pcd") + " --symmetry " + s.arg ("scene/symmetry.json") +
                " --threads 1";
       },
       "--output", "out.pcd", false},
      {"decompress", "Decompress_",
       [] (const Scratch& s) {
         s.copyShared ("scene.psym", "in.psym");
         return s.arg ("in.psym");
       },
       "--output", "out.pcd", false},
      {"generate", "Generate_", [] (const Scratch&) { return std::string ("parts --points 500"); },
       "--output", "out", true},
      {"image", "Image_",
       [] (const Scratch& s) {
         s.copyShared ("circuit.png", "in.png");
         return s.arg ("in.png") + " --threads 1";
       },
       "--output", "out", true},
      {"mesh", "Mesh_",
       [] (const Scratch& s) {
         s.write ("in.off", offText (twoBoxes ()));
         return s.arg ("in.off") + " --threads 1";
       },
       "--output", "out", true},
  };
  for (const Writer& w : writers) {
    rows.push_back ({w.prefix + "OutputUnwritable", w.app, 1, [w] (const Scratch& s) {
                       const std::string dir = unwritableDirectory (s);
                       const std::string target = dir + "/" + w.output;
                       Case c;
                       c.arguments = w.inputs (s) + " " + w.option + " " + shellQuoted (target);
                       c.mention = target;
                       c.absent = {target};
                       return c;
                     }});
    rows.push_back ({w.prefix + "OutputUnderAFile", w.app, 1, [w] (const Scratch& s) {
                       s.write ("taken", "not a folder\n");
                       Case c;
                       c.arguments = w.inputs (s) + " " + w.option + " " +
                                     s.arg ("taken/" + w.output);
                       c.mention_file = "taken";
                       return c;
                     }});
    if (w.folder)
      rows.push_back ({w.prefix + "OutputDirectoryIsAFile", w.app, 1, [w] (const Scratch& s) {
                         s.write (w.output, "a file\n");
                         Case c;
                         c.arguments = w.inputs (s) + " " + w.option + " " + s.arg (w.output);
                         c.mention_file = w.output;
                         c.mention = "not a directory";
                         return c;
                       }});
    else
      rows.push_back ({w.prefix + "OutputIsADirectory", w.app, 1, [w] (const Scratch& s) {
                         fs::create_directories (s.path (w.output));
                         Case c;
                         c.arguments = w.inputs (s) + " " + w.option + " " + s.arg (w.output);
                         c.mention_file = w.output;
                         c.mention = "directory";
                         return c;
                       }});
  }

  // The output is the input.
  rows.push_back ({"Detect_OutputEqualsInput", "detect", 1, [] (const Scratch& s) {
                     s.write ("in.xyz", xyzText (grid ()));
                     Case c;
                     c.arguments = s.arg ("in.xyz") + " --output " + s.arg ("in.xyz");
                     c.mention_file = "in.xyz";
                     return c;
                   }});
  rows.push_back ({"Detect_OutputFolderHoldsTheInput", "detect", 1, [] (const Scratch& s) {
                     // The input is in out/, where labels.pcd goes: a run would replace it.
                     s.write ("out/labels.pcd", pcdText (grid ()));
                     Case c;
                     c.arguments = s.arg ("out/labels.pcd") + " --output " + s.arg ("out") +
                                   " --threads 1";
                     c.mention_file = "out/labels.pcd";
                     c.mention = "overwrite";
                     return c;
                   }});
  rows.push_back ({"Compress_OutputEqualsInput", "compress", 1, [] (const Scratch& s) {
                     s.copyShared ("scene", "scene");
                     Case c;
                     c.arguments = s.arg ("scene/scan.pcd") + " --symmetry " +
                                   s.arg ("scene/symmetry.json") + " --output " +
                                   s.arg ("scene/scan.pcd");
                     c.mention_file = "scene/scan.pcd";
                     c.mention = "overwrite";
                     return c;
                   }});
  rows.push_back ({"Compress_OutputEqualsSymmetryFile", "compress", 1, [] (const Scratch& s) {
                     s.copyShared ("scene", "scene");
                     Case c;
                     c.arguments = s.arg ("scene/scan.pcd") + " --symmetry " +
                                   s.arg ("scene/symmetry.json") + " --output " +
                                   s.arg ("scene/symmetry.json");
                     c.mention_file = "scene/symmetry.json";
                     c.mention = "overwrite";
                     return c;
                   }});
  rows.push_back ({"Reconstruct_OutputEqualsInput", "reconstruct", 1, [] (const Scratch& s) {
                     s.copyShared ("scene", "scene");
                     Case c;
                     c.arguments = s.arg ("scene/scan.pcd") + " --symmetry " +
                                   s.arg ("scene/symmetry.json") + " --output " +
                                   s.arg ("scene/scan.pcd");
                     c.mention_file = "scene/scan.pcd";
                     c.mention = "overwrite";
                     return c;
                   }});
  rows.push_back ({"Reconstruct_OutputSymmetryEqualsInput", "reconstruct", 1,
                   [] (const Scratch& s) {
                     s.copyShared ("scene", "scene");
                     Case c;
                     c.arguments = s.arg ("scene/scan.pcd") + " --symmetry " +
                                   s.arg ("scene/symmetry.json") + " --output " +
                                   s.arg ("out.pcd") + " --output-symmetry " +
                                   s.arg ("scene/symmetry.json");
                     c.mention_file = "scene/symmetry.json";
                     c.mention = "overwrite";
                     return c;
                   }});
  rows.push_back ({"Decompress_OutputEqualsInput", "decompress", 1, [] (const Scratch& s) {
                     s.copyShared ("scene.psym", "in.psym");
                     Case c;
                     c.arguments = s.arg ("in.psym") + " --output " + s.arg ("in.psym");
                     c.mention_file = "in.psym";
                     c.mention = "overwrite";
                     return c;
                   }});
  rows.push_back ({"Decompress_SymmetryOutputEqualsInput", "decompress", 1,
                   [] (const Scratch& s) {
                     s.copyShared ("scene.psym", "in.psym");
                     Case c;
                     c.arguments = s.arg ("in.psym") + " --output " + s.arg ("out.pcd") +
                                   " --symmetry " + s.arg ("in.psym");
                     c.mention_file = "in.psym";
                     c.mention = "overwrite";
                     return c;
                   }});
  rows.push_back ({"Image_OutputEqualsInput", "image", 1, [] (const Scratch& s) {
                     s.copyShared ("circuit.png", "in.png");
                     Case c;
                     c.arguments = s.arg ("in.png") + " --output " + s.arg ("in.png");
                     c.mention_file = "in.png";
                     c.mention = "not a directory";
                     return c;
                   }});
  rows.push_back ({"Image_OutputFolderHoldsTheInput", "image", 1, [] (const Scratch& s) {
                     // The input is in out/, where labels.png goes: a run would replace it.
                     s.copyShared ("circuit.png", "out/labels.png");
                     Case c;
                     c.arguments = s.arg ("out/labels.png") + " --output " + s.arg ("out") +
                                   " --threads 1";
                     c.mention_file = "out/labels.png";
                     c.mention = "overwrite";
                     return c;
                   }});
  rows.push_back ({"Mesh_OutputEqualsInput", "mesh", 1, [] (const Scratch& s) {
                     s.write ("in.off", offText (twoBoxes ()));
                     Case c;
                     c.arguments = s.arg ("in.off") + " --output " + s.arg ("in.off");
                     c.mention_file = "in.off";
                     c.mention = "not a directory";
                     return c;
                   }});
  rows.push_back ({"Mesh_OutputFolderHoldsTheInput", "mesh", 1, [] (const Scratch& s) {
                     // The input is in out/, where instances.ply goes: a run would replace it.
                     s.write ("out/instances.ply", plyText (twoBoxes ()));
                     Case c;
                     c.arguments = s.arg ("out/instances.ply") + " --output " + s.arg ("out") +
                                   " --threads 1";
                     c.mention_file = "out/instances.ply";
                     c.mention = "overwrite";
                     return c;
                   }});
  // A failed run leaves an existing output as it was.
  rows.push_back ({"Compress_FailureKeepsTheOldOutput", "compress", 1, [] (const Scratch& s) {
                     s.copyShared ("scene", "scene");
                     s.write ("out.psym", "the previous result\n");
                     s.write ("sym/symmetry.json", "{}");
                     Case c;
                     c.arguments = s.arg ("scene/scan.pcd") + " --symmetry " +
                                   s.arg ("sym/symmetry.json") + " --output " + s.arg ("out.psym");
                     c.mention_file = "sym/symmetry.json";
                     return c;
                   }});
  rows.push_back ({"Detect_FailureKeepsTheOldOutput", "detect", 1, [] (const Scratch& s) {
                     s.copyShared ("scene", "out");
                     s.write ("in.pcd", pcdText ({{0.0, 0.0, 0.0}}));
                     Case c;
                     c.arguments = s.arg ("in.pcd") + " --output " + s.arg ("out");
                     c.mention_file = "in.pcd";
                     return c;
                   }});
  rows.push_back ({"Image_FailureKeepsTheOldOutput", "image", 1, [] (const Scratch& s) {
                     for (const std::string& name : kImageOutputs)
                       s.write (name, "the previous result\n");
                     const std::string png = sharedBytes ("circuit.png");
                     s.write ("in.png", png.substr (0, png.size () / 2));
                     Case c;
                     c.arguments = s.arg ("in.png") + " --output " + s.arg ("out") + " --threads 1";
                     c.mention_file = "in.png";
                     return c;
                   }});
  rows.push_back ({"Mesh_FailureKeepsTheOldOutput", "mesh", 1, [] (const Scratch& s) {
                     // Refused by the detector (after reading): not manifold.
                     for (const std::string& name : kMeshOutputs)
                       s.write (name, "the previous result\n");
                     s.write ("in.off", offText (finnedBoxes ()));
                     Case c;
                     c.arguments = s.arg ("in.off") + " --output " + s.arg ("out") + " --threads 1";
                     c.mention_file = "in.off";
                     c.mention = "not manifold";
                     return c;
                   }});
}

std::vector<Row>
allRows ()
{
  std::vector<Row> rows;
  addScanRows (rows);
  addSymmetryRows (rows);
  addPsymRows (rows);
  addImageRows (rows);
  addMeshRows (rows);
  addParameterRows (rows);
  addOutputRows (rows);
  return rows;
}

/** A row, run: what its set-up left, the command, what the app did, and the scratch folder's
  * files before and after the run (the folder itself is gone by the time it is checked). */
struct Outcome
{
  std::string folder;
  Case c;
  std::string command;
  AppRun run;
  std::map<std::string, std::string> before;
  std::map<std::string, std::string> after;
  /** Case::absent paths that exist after the run. */
  std::vector<std::string> left_behind;
  /** Non-empty: the row is skipped, for this reason. */
  std::string skip;
  /** Non-empty: the set-up failed (a bug of the test). */
  std::string error;
};

Outcome
execute (const Row& row)
{
  Outcome o;
  const auto app = app_paths.find (row.app);
  if (app == app_paths.end () || !fs::exists (app->second)) {
    o.skip = "pass " + row.app + "=PATH of pcl_symmetry_" + row.app + " on the command line";
    return o;
  }
  const ScratchFolder dir (row.name);
  o.folder = dir.path ();
  try {
    const Scratch scratch (dir);
    fs::create_directories (dir.path ("capture"));
    o.c = row.prepare (scratch);
  }
  catch (const std::exception& e) {
    o.error = std::string ("set-up failed: ") + e.what ();
    return o;
  }
  if (!o.c.skip.empty ()) {
    o.skip = o.c.skip;
    return o;
  }
  std::string command = "timeout 60 ";
  if (o.c.display) {
    if (std::system ("command -v xvfb-run > /dev/null 2>&1") != 0) {
      o.skip = "needs an X display: xvfb-run is not installed";
      return o;
    }
    command += "xvfb-run -a ";
  }
  else
    command = "env -u DISPLAY " + command;
  o.command = command + shellQuoted (app->second) + " " + o.c.arguments;

  o.before = snapshot (dir.path ());
  o.run = runCommand (o.command, dir.path ("capture"));
  // Give a read-only folder its permissions back so that it can be compared and removed.
  std::error_code error;
  if (fs::exists (dir.path ("readonly"), error))
    fs::permissions (dir.path ("readonly"), fs::perms::owner_all, error);
  o.after = snapshot (dir.path ());
  for (const std::string& path : o.c.absent)
    if (fs::exists (path, error))
      o.left_behind.push_back (path);
  return o;
}

/** Every row of the table. */
const std::vector<Row>&
tableRows ()
{
  static const std::vector<Row> rows = allRows ();
  return rows;
}

/** The rows run ahead by SetUpTestSuite (two at a time: each app run is mostly process
  * start-up), by name. */
std::map<std::string, Outcome> outcomes;

class BadInput : public ::testing::TestWithParam<Row>
{
public:
  static void
  SetUpTestSuite ()
  {
    shared = new SharedInputs;
    shared->dir = fs::temp_directory_path () /
                  ("pcl_symmetry_bad_input_shared_" + std::to_string (::getpid ()));
    fs::remove_all (shared->dir);
    fs::create_directories (shared->dir);
    pcl_symmetry::GenerateOptions options;
    options.num_points = 3000;
    shared->scene = pcl_symmetry::generateScene ("parts", options);
    pcl_symmetry::writeGeneratedScene ((shared->dir / "scene").string (), shared->scene);
    // The .psym files, by the app under test (a failure shows in the decompress rows).
    const auto compress = [] (const std::string& scan, const std::string& symmetry,
                              const std::string& output) {
      const auto it = app_paths.find ("compress");
      if (it == app_paths.end ())
        return;
      runCommand (shellQuoted (it->second) + " " + shellQuoted ((shared->dir / scan).string ()) +
                      " --symmetry " + shellQuoted ((shared->dir / symmetry).string ()) +
                      " --output " + shellQuoted ((shared->dir / output).string ()),
                  shared->dir.string ());
    };
    compress ("scene/scan.pcd", "scene/symmetry.json", "scene.psym");
    writeBytes ((shared->dir / "geo/scan.xyz").string (), xyzText (scenePoints (kGeoShift)));
    pcl_symmetry::writeSymmetryFile ((shared->dir / "geo/symmetry.json").string (),
                                     sceneTruth (kGeoShift), true);
    compress ("geo/scan.xyz", "geo/symmetry.json", "geo.psym");
    // The images: a small circuit diagram as PNG and as JPEG, and a PNG of one pixel.
    const pcl_symmetry::RgbImage circuit = smallCircuit ();
    pcl_symmetry::writePng ((shared->dir / "circuit.png").string (), circuit);
    writeBytes ((shared->dir / "circuit.jpg").string (), jpegBytes (circuit));
    pcl_symmetry::RgbImage pixel (1, 1);
    pixel[0].rgba = 0xFF336699u;
    pcl_symmetry::writePng ((shared->dir / "pixel.png").string (), pixel);

    // Run the selected rows (--gtest_filter) ahead, two at a time.
    std::vector<const Row*> selected;
    const ::testing::TestSuite* suite = ::testing::UnitTest::GetInstance ()->current_test_suite ();
    for (int i = 0; suite && i < suite->total_test_count (); ++i) {
      const ::testing::TestInfo* info = suite->GetTestInfo (i);
      if (!info->should_run ())
        continue;
      const std::string name = info->name ();
      for (const Row& row : tableRows ())
        if (name == "Row/" + row.name)
          selected.push_back (&row);
    }
    std::atomic<std::size_t> next (0);
    std::mutex mutex;
    const auto worker = [&] () {
      for (std::size_t i; (i = next++) < selected.size ();) {
        Outcome outcome = execute (*selected[i]);
        const std::lock_guard<std::mutex> lock (mutex);
        outcomes[selected[i]->name] = std::move (outcome);
      }
    };
    std::thread second (worker);
    worker ();
    second.join ();
  }

  static void
  TearDownTestSuite ()
  {
    // PCL_SYMMETRY_BAD_INPUT_TABLE=FILE: the rows run, as tab-separated lines (name, app,
    // exit code, file named, text named, skip reason), for docs/bad_input.md.
    if (const char* table = std::getenv ("PCL_SYMMETRY_BAD_INPUT_TABLE")) {
      std::ofstream out (table);
      for (const Row& row : tableRows ()) {
        const auto found = outcomes.find (row.name);
        if (found == outcomes.end ())
          continue;
        const Outcome& o = found->second;
        out << row.name << '\t' << row.app << '\t' << row.exit_code << '\t' << o.c.mention_file
            << '\t' << o.c.mention << '\t' << o.skip << '\n';
      }
    }
    outcomes.clear ();
    std::error_code error;
    fs::remove_all (shared->dir, error);
    delete shared;
    shared = nullptr;
  }
};

TEST_P (BadInput, Row)
{
  const Row& row = GetParam ();
  const auto found = outcomes.find (row.name);
  const Outcome o = found != outcomes.end () ? found->second : execute (row);
  if (!o.skip.empty ())
    GTEST_SKIP () << o.skip;
  ASSERT_TRUE (o.error.empty ()) << o.error;
  const Case& c = o.c;
  const AppRun& run = o.run;
  const std::string& command = o.command;
  const auto& before = o.before;
  const auto& after = o.after;
  const auto in_folder = [&o] (const std::string& name) { return (fs::path (o.folder) / name).string (); };

  // No crash, no hang.
  ASSERT_NE (run.exit_code, 124) << "hang: killed by timeout 60 (" << command << ")";
  ASSERT_TRUE (run.exit_code >= 0 && run.exit_code < 124)
      << "crash: exit " << run.exit_code << "\n" << run.err << "(" << command << ")";
  EXPECT_EQ (run.exit_code, row.exit_code) << command << "\nstderr: " << run.err;

  // Every input byte-identical, nothing new except a working run's outputs.
  for (const auto& [name, bytes] : before) {
    const auto now = after.find (name);
    if (now == after.end ())
      ADD_FAILURE () << name << ": removed by the run";
    else if (now->second != bytes)
      ADD_FAILURE () << name << ": changed by the run";
  }
  std::vector<std::string> created;
  for (const auto& entry : after)
    if (before.count (entry.first) == 0)
      created.push_back (entry.first);
  for (const std::string& path : o.left_behind)
    ADD_FAILURE () << path << ": left behind";

  if (row.exit_code == 0) {
    EXPECT_EQ (run.err, "") << "a working run prints nothing on stderr";
    for (const std::string& name : c.outputs)
      EXPECT_TRUE (std::find (created.begin (), created.end (), name) != created.end ())
          << name << ": not written by a working run";
    for (const std::string& name : created) {
      const bool listed = std::find (c.outputs.begin (), c.outputs.end (), name) != c.outputs.end ();
      const bool in_folder = !c.output_folder.empty () &&
                             name.rfind (c.output_folder + "/", 0) == 0 &&
                             name.find ("/.") == std::string::npos;
      EXPECT_TRUE (listed || in_folder) << name << ": written but not an output of the run";
    }
    return;
  }
  std::string left;
  for (const std::string& name : created)
    left += " " + name;
  EXPECT_TRUE (created.empty ()) << "a failure leaves no output; left:" << left;

  // One line: "pcl_symmetry_<app>: error: ...", naming the file / field / parameter.
  const std::string prefix = "pcl_symmetry_" + row.app + ": error: ";
  EXPECT_EQ (run.err.rfind (prefix, 0), 0u) << "stderr: " << run.err;
  ASSERT_FALSE (run.err.empty ());
  EXPECT_EQ (run.err.back (), '\n');
  EXPECT_EQ (std::count (run.err.begin (), run.err.end (), '\n'), 1)
      << "expected one line, got: " << run.err;
  if (!c.mention_file.empty ()) {
    const std::string file = in_folder (c.mention_file);
    EXPECT_NE (run.err.find (file), std::string::npos)
        << "expected the message to name " << file << ": " << run.err;
  }
  if (!c.mention.empty ()) {
    EXPECT_NE (run.err.find (c.mention), std::string::npos)
        << "expected \"" << c.mention << "\" in: " << run.err;
  }
}

INSTANTIATE_TEST_SUITE_P (Table, BadInput, ::testing::ValuesIn (tableRows ()),
                          [] (const ::testing::TestParamInfo<Row>& info) {
                            return info.param.name;
                          });

} // namespace

int
main (int argc, char** argv)
{
  ::testing::InitGoogleTest (&argc, argv);
  const std::vector<std::string> names = {"detect",   "compress", "decompress", "reconstruct",
                                          "evaluate", "generate", "viewer",     "image",
                                          "mesh"};
  const char* const usage =
      "usage: test_bad_input NAME=PATH... (the apps' paths; NAME: detect compress decompress "
      "reconstruct evaluate generate viewer image mesh; the rows of an app not given are "
      "skipped)\n";
  for (int i = 1; i < argc; ++i) {
    const std::string argument = argv[i];
    const std::size_t equals = argument.find ('=');
    const std::string name = argument.substr (0, equals);
    if (equals == std::string::npos ||
        std::find (names.begin (), names.end (), name) == names.end ()) {
      std::cerr << "test_bad_input: not NAME=PATH of a known app: " << argument << "\n"
                << usage;
      return 2;
    }
    app_paths[name] = argument.substr (equals + 1);
  }
  if (argc < 2)
    std::cerr << usage;
  return RUN_ALL_TESTS ();
}
