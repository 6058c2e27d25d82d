/** pcl_symmetry_mesh as a user runs it (issue #9): outputs on a generated mesh with a known
  * answer, clear errors on bad inputs, and the goals on the shared CAD meshes (skipped when
  * ../shared/data is absent). The app's path is the first command line argument. */

#include "mesh/mesh_scenes.h"
#include "support/app_run.h"
#include "support/temp_dir.h"

#include <pcl_symmetry/io/symmetry_json.h>
#include <pcl_symmetry/mesh/mesh_output.h>
#include <pcl_symmetry/mesh/triangle_mesh.h>
#include <pcl_symmetry/mesh/weld_vertices.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

namespace fs = std::filesystem;
using namespace pcl_symmetry;

namespace {

std::string app_path;

test::AppRun
runMesh (const test::TempDir& dir, const std::string& arguments)
{
  return test::runCommand (test::shellQuoted (app_path) + " " + arguments, dir.path ());
}

std::string
sharedFile (const std::string& name)
{
  return (fs::path (PCL_SYMMETRY_SHARED_DATA_DIR) / "cad" / name).string ();
}

/** The non-comment lines of \a path as integers. */
std::vector<int>
readIntegers (const std::string& path)
{
  std::ifstream in (path);
  std::vector<int> values;
  std::string line;
  while (std::getline (in, line))
    if (!line.empty () && line[0] != '#')
      values.push_back (std::stoi (line));
  return values;
}

} // namespace

TEST (MeshApp, GeneratedPrismCopies)
{
  test::TempDir dir;
  const TriangleMesh scene = test::prismScene (true);
  test::writeStl (dir.path ("scene.stl"), scene);
  const test::AppRun run = runMesh (dir, test::shellQuoted (dir.path ("scene.stl")) + " --output " +
                                             test::shellQuoted (dir.path ("out")) + " --threads 1");
  ASSERT_EQ (run.exit_code, 0) << run.out << run.err;
  EXPECT_NE (run.out.find ("Found 1 instance sets, 5 instances"), std::string::npos) << run.out;
  const std::vector<std::uint32_t> labels = readFaceLabels (dir.path ("out/face_labels.txt"));
  ASSERT_EQ (labels.size (), scene.triangles.size ());
  const SymmetrySet symmetry = readSymmetryFile (dir.path ("out/symmetry.json"));
  ASSERT_EQ (symmetry.instance_sets.size (), 1u);
  ASSERT_EQ (symmetry.instance_sets[0].instances.size (), 5u);
  // Copy c = faces 20 c .. 20 c + 19, each exactly one instance; the box none.
  std::set<std::uint32_t> ids;
  for (int c = 0; c < 5; ++c) {
    const std::uint32_t id = labels[static_cast<std::size_t> (20 * c)];
    EXPECT_NE (id, 0u);
    for (int f = 20 * c; f < 20 * c + 20; ++f)
      EXPECT_EQ (labels[static_cast<std::size_t> (f)], id);
    ids.insert (id);
  }
  EXPECT_EQ (ids.size (), 5u);
  for (std::size_t f = 100; f < labels.size (); ++f)
    EXPECT_EQ (labels[f], 0u);
  EXPECT_TRUE (fs::exists (dir.path ("out/instances.ply")));
}

TEST (MeshApp, BadInputsGiveClearErrors)
{
  test::TempDir dir;
  {
    std::ofstream empty (dir.path ("empty.off"));
    empty << "OFF\n0 0 0\n";
    std::ofstream fin (dir.path ("fin.off"));
    fin << "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n";
    std::ofstream points (dir.path ("points.xyz"));
    points << "0 0 0\n1 0 0\n0 1 0\n";
  }
  const auto expectError = [&] (const std::string& arguments, int code, const std::string& text) {
    const test::AppRun run = runMesh (dir, arguments);
    EXPECT_EQ (run.exit_code, code) << arguments << "\n" << run.out << run.err;
    EXPECT_NE (run.err.find (text), std::string::npos) << arguments << ": " << run.err;
    EXPECT_EQ (std::count (run.err.begin (), run.err.end (), '\n'), 1) << run.err;
  };
  const std::string out = " --output " + test::shellQuoted (dir.path ("out"));
  expectError (test::shellQuoted (dir.path ("empty.off")) + out, 1, "empty.off: no faces");
  expectError (test::shellQuoted (dir.path ("fin.off")) + out, 1,
               "fin.off: the mesh is not manifold: edge (0, 1) is shared by 3 triangles");
  expectError (test::shellQuoted (dir.path ("points.xyz")) + out, 1, "points.xyz: no faces");
  expectError (test::shellQuoted (dir.path ("missing.stl")) + out, 1, "missing.stl");
  expectError (test::shellQuoted (dir.path ("fin.off")) + " --exact-tolerance -1", 2, "exact-tolerance");
  EXPECT_FALSE (fs::exists (dir.path ("out/face_labels.txt")));
}

/** Goal of #9 on gears.stl: the 5 planet gears as one set of 5 instances, each >= 95 % of its
  * ground-truth component, transforms exact to 1e-4 of the model size. */
TEST (MeshApp, GearsPlanets)
{
  const std::string stl = sharedFile ("gears.stl");
  const std::string welded = sharedFile ("gears_welded.off");
  const std::string truth = sharedFile ("gears_welded_face_component.txt");
  if (!fs::exists (stl) || !fs::exists (welded) || !fs::exists (truth))
    GTEST_SKIP () << "shared CAD data absent: " << stl;
  test::TempDir dir;
  const test::AppRun run =
      runMesh (dir, test::shellQuoted (stl) + " --output " + test::shellQuoted (dir.path ("out")) + " --threads 2");
  ASSERT_EQ (run.exit_code, 0) << run.out << run.err;
  std::cout << run.out;
  const std::vector<std::uint32_t> labels = readFaceLabels (dir.path ("out/face_labels.txt"));
  const std::vector<int> component = readIntegers (truth);
  ASSERT_EQ (labels.size (), component.size ());
  const SymmetrySet symmetry = readSymmetryFile (dir.path ("out/symmetry.json"));
  // The set of the planets (components 2..6).
  const InstanceSet* planets = nullptr;
  for (const InstanceSet& set : symmetry.instance_sets)
    for (const Instance& instance : set.instances)
      for (std::size_t f = 0; f < labels.size (); ++f)
        if (labels[f] == static_cast<std::uint32_t> (instance.id) && component[f] >= 2)
          planets = &set;
  ASSERT_NE (planets, nullptr) << run.out;
  ASSERT_EQ (planets->instances.size (), 5u);
  std::set<int> found;
  std::map<int, int> component_of_instance;
  for (const Instance& instance : planets->instances) {
    std::map<int, int> overlap;
    for (std::size_t f = 0; f < labels.size (); ++f)
      if (labels[f] == static_cast<std::uint32_t> (instance.id))
        ++overlap[component[f]];
    const auto best = std::max_element (overlap.begin (), overlap.end (),
                                        [] (auto a, auto b) { return a.second < b.second; });
    const int size = static_cast<int> (std::count (component.begin (), component.end (), best->first));
    EXPECT_EQ (size, 2614);
    EXPECT_GE (best->second, 0.95 * size) << "instance " << instance.id;
    found.insert (best->first);
    component_of_instance[instance.id] = best->first;
  }
  EXPECT_EQ (found, (std::set<int>{2, 3, 4, 5, 6}));

  // Transforms: every vertex of the reference planet lands on a vertex of the instance's
  // planet (gears_welded.off holds the welded vertices, faces in the order of gears.stl).
  TriangleMesh mesh = readTriangleMesh (welded);
  const double size = mesh.boundingBoxDiagonal ();
  const auto verticesOf = [&] (int c) {
    std::vector<Eigen::Vector3d> points;
    std::set<int> used;
    for (std::size_t t = 0; t < mesh.triangles.size (); ++t)
      if (component[static_cast<std::size_t> (mesh.triangle_face[t])] == c)
        used.insert (mesh.triangles[t].begin (), mesh.triangles[t].end ());
    for (const int v : used)
      points.push_back (mesh.vertices[static_cast<std::size_t> (v)] + mesh.offset);
    return points;
  };
  const std::vector<Eigen::Vector3d> reference =
      verticesOf (component_of_instance.at (planets->instances[0].id));
  double worst = 0.0;
  for (const Instance& instance : planets->instances) {
    const std::vector<Eigen::Vector3d> target = verticesOf (component_of_instance.at (instance.id));
    const Eigen::Matrix4d m = symmetry.toFileFrame (instance.transform);
    for (const Eigen::Vector3d& p : reference) {
      const Eigen::Vector3d q = m.topLeftCorner<3, 3> () * p + m.topRightCorner<3, 1> ();
      double nearest = 1e30;
      for (const Eigen::Vector3d& t : target)
        nearest = std::min (nearest, (t - q).squaredNorm ());
      worst = std::max (worst, std::sqrt (nearest));
    }
  }
  std::cout << "largest vertex error of the planet transforms: " << worst << " (model size "
            << size << ", " << worst / size << " of it)\n";
  EXPECT_LT (worst, 1e-4 * size);
}

/** Goal of #9 on pinion.off: with --within-parts the teeth are found: the largest set's proper
  * rotations are the multiples of the tooth angle (36 degrees: 10 teeth), all of them. */
TEST (MeshApp, PinionTeeth)
{
  const std::string off = sharedFile ("pinion.off");
  if (!fs::exists (off))
    GTEST_SKIP () << "shared CAD data absent: " << off;
  test::TempDir dir;
  const std::string out = " --output " + test::shellQuoted (dir.path ("out")) + " --threads 2";
  const test::AppRun parts = runMesh (dir, test::shellQuoted (off) + out);
  ASSERT_EQ (parts.exit_code, 0) << parts.err;
  EXPECT_TRUE (readSymmetryFile (dir.path ("out/symmetry.json")).instance_sets.empty ())
      << "one gear is one part";
  const test::AppRun run = runMesh (dir, test::shellQuoted (off) + out + " --within-parts");
  ASSERT_EQ (run.exit_code, 0) << run.err;
  std::cout << run.out;
  const SymmetrySet symmetry = readSymmetryFile (dir.path ("out/symmetry.json"));
  ASSERT_FALSE (symmetry.instance_sets.empty ());
  const InstanceSet& set = symmetry.instance_sets[0];
  EXPECT_GE (set.instances.size (), 10u);
  std::set<long> steps;
  for (const Instance& instance : set.instances) {
    if (instance.isReflection ())
      continue;
    const Eigen::Matrix3d r = instance.transform.topLeftCorner<3, 3> ();
    const double angle = std::acos (std::clamp ((r.trace () - 1.0) / 2.0, -1.0, 1.0)) * 180.0 / M_PI;
    EXPECT_NEAR (angle / 36.0, std::round (angle / 36.0), 0.1 / 36.0) << "angle " << angle;
    steps.insert (std::lround (angle / 36.0));
  }
  EXPECT_EQ (steps, (std::set<long>{0, 1, 2, 3, 4, 5}));
}

/** Goal of #9: nothing is found on a mesh without repetition (fandisk.off: one part). */
TEST (MeshApp, FandiskNothing)
{
  const std::string off = sharedFile ("fandisk.off");
  if (!fs::exists (off))
    GTEST_SKIP () << "shared CAD data absent: " << off;
  test::TempDir dir;
  const test::AppRun run = runMesh (dir, test::shellQuoted (off) + " --output " +
                                             test::shellQuoted (dir.path ("out")) + " --threads 2");
  ASSERT_EQ (run.exit_code, 0) << run.err;
  EXPECT_TRUE (readSymmetryFile (dir.path ("out/symmetry.json")).instance_sets.empty ()) << run.out;
  for (const std::uint32_t label : readFaceLabels (dir.path ("out/face_labels.txt")))
    ASSERT_EQ (label, 0u);
}

TEST (MeshApp, CtrlCStopsTheRunAndWritesNothing)
{
  // gears.stl's matching takes seconds: the interrupt comes during it.
  const std::string stl = sharedFile ("gears.stl");
  if (!fs::exists (stl))
    GTEST_SKIP () << "shared CAD data absent: " << stl;
  test::TempDir dir;
  fs::create_directories (dir.path ("out"));
  std::ofstream (dir.path ("out/notes.txt")) << "mine\n";
  const test::AppRun run = test::interruptOnceItPrints (
      {app_path, stl, "--output", dir.path ("out"), "--threads", "2"}, dir.path (), "Mesh:", 1000);
  ASSERT_EQ (run.exit_code, 130) << "not stopped by Ctrl-C: " << run.out << run.err;
  EXPECT_EQ (run.err.rfind ("pcl_symmetry_mesh: interrupted: nothing written", 0), 0u) << run.err;
  EXPECT_EQ (std::count (run.err.begin (), run.err.end (), '\n'), 1) << run.err;
  // Nothing but the user's file: no output, no staging folder.
  EXPECT_EQ (test::entriesOf (dir.path ("out")), std::vector<std::string>{"notes.txt"});
}

int
main (int argc, char** argv)
{
  ::testing::InitGoogleTest (&argc, argv);
  if (argc < 2) {
    std::cerr << "usage: test_mesh_app PATH_TO_pcl_symmetry_mesh\n";
    return 2;
  }
  app_path = argv[1];
  return RUN_ALL_TESTS ();
}
