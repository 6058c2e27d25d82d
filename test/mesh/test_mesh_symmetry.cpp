/** Tests of the mesh variant (issue #9): reading, welding, adjacency, planar retriangulation,
  * triangle features and MeshSymmetryDetector on meshes with a known answer. */

#include "mesh/mesh_scenes.h"
#include "support/temp_dir.h"

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/mesh/mesh_output.h>
#include <pcl_symmetry/mesh/mesh_symmetry_detector.h>
#include <pcl_symmetry/mesh/planar_retriangulation.h>
#include <pcl_symmetry/mesh/triangle_adjacency.h>
#include <pcl_symmetry/mesh/triangle_features.h>
#include <pcl_symmetry/mesh/weld_vertices.h>

#include <gtest/gtest.h>

#include <fstream>
#include <set>

using namespace pcl_symmetry;

namespace {

MeshSymmetryParameters
singleThread ()
{
  MeshSymmetryParameters parameters;
  parameters.threads = 1;
  return parameters;
}

/** The copy (0..4) of a face of prismScene (), 5 for the box. */
int
copyOf (std::size_t face)
{
  return static_cast<int> (face / 20);
}

} // namespace

TEST (MeshReading, StlSoupIsWeldedIntoTheIndexedMesh)
{
  test::TempDir dir;
  const TriangleMesh scene = test::prismScene ();
  test::writeStl (dir.path ("scene.stl"), scene);
  TriangleMesh mesh = readTriangleMesh (dir.path ("scene.stl"));
  EXPECT_EQ (mesh.num_input_faces, scene.triangles.size ());
  EXPECT_EQ (mesh.vertices.size (), 3 * scene.triangles.size ());
  const std::size_t removed = weldVertices (mesh, 1e-9);
  EXPECT_EQ (mesh.vertices.size (), scene.vertices.size ());
  EXPECT_EQ (removed, 3 * scene.triangles.size () - scene.vertices.size ());
  EXPECT_EQ (triangleAdjacency (mesh).size (), triangleAdjacency (scene).size ());
  // Exact duplicates only (tolerance 0) give the same result on this soup.
  TriangleMesh exact = readTriangleMesh (dir.path ("scene.stl"));
  weldVertices (exact, 0.0);
  EXPECT_EQ (exact.vertices.size (), scene.vertices.size ());
  EXPECT_THROW (weldVertices (exact, -1.0), ParameterError);
}

TEST (MeshReading, PolygonsBecomeFansAndEmptyMeshesAreRefused)
{
  test::TempDir dir;
  {
    std::ofstream quad (dir.path ("quad.off"));
    quad << "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n";
  }
  const TriangleMesh mesh = readTriangleMesh (dir.path ("quad.off"));
  EXPECT_EQ (mesh.num_input_faces, 1u);
  ASSERT_EQ (mesh.triangles.size (), 2u);
  EXPECT_EQ (mesh.triangle_face, (std::vector<int>{0, 0}));
  {
    std::ofstream empty (dir.path ("empty.off"));
    empty << "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n";
  }
  try {
    readTriangleMesh (dir.path ("empty.off"));
    FAIL () << "no error for a mesh without faces";
  }
  catch (const InputError& e) {
    EXPECT_NE (std::string (e.what ()).find ("empty.off: no faces"), std::string::npos) << e.what ();
  }
  EXPECT_THROW (readTriangleMesh (dir.path ("missing.stl")), InputError);
}

TEST (MeshTopology, NonManifoldEdgeIsReportedAndRefused)
{
  TriangleMesh mesh;
  mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
  mesh.triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  mesh.triangle_face = {0, 1, 2};
  mesh.num_input_faces = 3;
  std::string why;
  EXPECT_TRUE (triangleAdjacency (mesh, &why).empty ());
  EXPECT_NE (why.find ("edge (0, 1) is shared by 3 triangles"), std::string::npos) << why;
  MeshSymmetryDetector detector;
  const MeshSymmetryResult result = detector.detect (mesh);
  EXPECT_FALSE (result.success);
  EXPECT_NE (result.error.find ("not manifold"), std::string::npos) << result.error;
  EXPECT_FALSE (detector.detect (TriangleMesh ()).success);
}

TEST (MeshFeatures, BarycentreNormalScaleAndSortedSides)
{
  TriangleMesh mesh;
  mesh.vertices = {{0, 0, 0}, {4, 0, 0}, {0, 3, 0}, {1, 1, 0}};
  mesh.triangles = {{0, 1, 2}, {0, 3, 3}};
  mesh.triangle_face = {0, 1};
  const std::vector<FeatureNode> nodes = triangleFeatures (mesh, 1e-12);
  ASSERT_EQ (nodes.size (), 1u); // the degenerate triangle has none
  EXPECT_NEAR ((nodes[0].position - Eigen::Vector3f (4.0f / 3, 1.0f, 0)).norm (), 0.0, 1e-6);
  EXPECT_NEAR ((nodes[0].normal - Eigen::Vector3f::UnitZ ()).norm (), 0.0, 1e-6);
  EXPECT_NEAR (nodes[0].scale, std::sqrt (6.0), 1e-6);
  EXPECT_EQ (nodes[0].descriptor, (std::vector<float>{3.0f, 4.0f, 5.0f}));
  EXPECT_EQ (nodes[0].source_index, 0);
}

TEST (PlanarRetriangulation, CongruentPolygonsGetCongruentTriangulations)
{
  // The same hexagonal prism cap fanned from two different vertices: after retriangulation
  // both caps are the centroid fan, with equal sorted side lengths triangle by triangle.
  TriangleMesh a, b;
  test::appendPrism (a, test::irregularOutline (), 1.0, Eigen::Matrix4d::Identity (), 0);
  test::appendPrism (b, test::irregularOutline (), 1.0, Eigen::Matrix4d::Identity (), 2);
  std::vector<PlanarPolygon> polygons;
  // 2 caps + 6 side quads.
  EXPECT_EQ (retriangulatePlanarPolygons (a, 1e-3, 1e-9, &polygons), 8u);
  EXPECT_EQ (retriangulatePlanarPolygons (b, 1e-3, 1e-9), 8u);
  ASSERT_EQ (polygons.size (), 8u);
  EXPECT_EQ (a.triangles.size (), 2 * 6 + 6 * 4u);
  std::multiset<std::vector<long>> sides_a, sides_b;
  for (const auto& [mesh, sides] : {std::make_pair (&a, &sides_a), std::make_pair (&b, &sides_b)})
    for (const FeatureNode& node : triangleFeatures (*mesh, 1e-12)) {
      std::vector<long> key;
      for (const float s : node.descriptor)
        key.push_back (std::lround (s * 1e5));
      sides->insert (key);
    }
  EXPECT_EQ (sides_a, sides_b);
  EXPECT_TRUE (triangleAdjacency (a).size () == 3 * a.triangles.size () / 2); // closed, manifold
}

TEST (MeshSymmetryDetector, FindsTheFivePrismCopiesWithTheirTransforms)
{
  const TriangleMesh mesh = test::prismScene ();
  MeshSymmetryDetector detector;
  detector.setParameters (singleThread ());
  const MeshSymmetryResult result = detector.detect (mesh);
  ASSERT_TRUE (result.success) << result.error;
  ASSERT_EQ (result.symmetry.instance_sets.size (), 1u);
  const InstanceSet& set = result.symmetry.instance_sets[0];
  ASSERT_EQ (set.instances.size (), 5u);
  EXPECT_TRUE (result.symmetry.validate (mesh.num_input_faces).empty ());
  const auto placements = test::prismPlacements ();
  std::set<int> copies;
  int mirrored = 0;
  const int reference = copyOf (static_cast<std::size_t> (set.instances[0].point_indices.at (0)));
  for (const Instance& instance : set.instances) {
    ASSERT_EQ (instance.point_indices.size (), 20u) << "instance " << instance.id;
    const int copy = copyOf (static_cast<std::size_t> (instance.point_indices.front ()));
    for (const int f : instance.point_indices)
      EXPECT_EQ (copyOf (static_cast<std::size_t> (f)), copy);
    copies.insert (copy);
    mirrored += instance.isReflection ();
    // Reference copy -> this copy.
    const Eigen::Matrix4d expected = placements[static_cast<std::size_t> (copy)] *
                                     placements[static_cast<std::size_t> (reference)].inverse ();
    EXPECT_LT ((instance.transform - expected).cwiseAbs ().maxCoeff (), 1e-6)
        << "copy " << copy << ":\n" << instance.transform << "\nexpected\n" << expected;
  }
  EXPECT_EQ (copies, (std::set<int>{0, 1, 2, 3, 4}));
  EXPECT_EQ (mirrored, reference == 4 ? 4 : 1); // the frustum has no mirror symmetry
  // The box is in no instance.
  for (std::size_t f = 100; f < 112; ++f)
    EXPECT_EQ (result.face_labels[f], 0u);
  ASSERT_EQ (result.max_vertex_error.size (), 1u);
  EXPECT_LT (result.max_vertex_error[0], 1e-9);
}

TEST (MeshSymmetryDetector, RetriangulationRepairsInconsistentCaps)
{
  const TriangleMesh mesh = test::prismScene (true);
  MeshSymmetryParameters parameters = singleThread ();
  MeshSymmetryDetector detector;
  detector.setParameters (parameters);
  const MeshSymmetryResult repaired = detector.detect (mesh);
  ASSERT_TRUE (repaired.success);
  ASSERT_EQ (repaired.symmetry.instance_sets.size (), 1u);
  ASSERT_EQ (repaired.symmetry.instance_sets[0].instances.size (), 5u);
  for (const Instance& instance : repaired.symmetry.instance_sets[0].instances)
    EXPECT_EQ (instance.point_indices.size (), 20u);

  // Without it, the caps of copies 1 and 3 do not match those of the others.
  parameters.retriangulate_planar = false;
  detector.setParameters (parameters);
  const MeshSymmetryResult raw = detector.detect (mesh);
  ASSERT_TRUE (raw.success);
  std::size_t labelled = 0;
  for (std::size_t f = 0; f < 100; ++f)
    labelled += raw.face_labels[f] != 0u;
  EXPECT_LT (labelled, 100u);
}

TEST (MeshSymmetryDetector, CancelCallbackStopsTheDetection)
{
  TriangleMesh mesh;
  test::appendPrism (mesh, test::irregularOutline (), 1.3, Eigen::Matrix4d::Identity (), 0);
  test::appendPrism (mesh, test::irregularOutline (), 1.3,
                     test::placement (Eigen::Vector3d::UnitZ (), 0.5, Eigen::Vector3d (9, 0, 0)), 0);
  MeshSymmetryDetector detector;
  detector.setParameters (singleThread ());
  // Asked at every stage: stopping at the first, the third or any later ask.
  for (const int asks : {1, 3, 1000}) {
    int asked = 0;
    detector.setCancelCallback ([&asked, asks] { return ++asked >= asks; });
    const MeshSymmetryResult result = detector.detect (mesh);
    if (asked < asks) { // finished before the callback said stop
      EXPECT_TRUE (result.success) << result.error;
      continue;
    }
    EXPECT_FALSE (result.success) << "stopped at ask " << asks;
    EXPECT_EQ (result.error, "cancelled");
  }
  detector.setCancelCallback (nullptr);
  EXPECT_TRUE (detector.detect (mesh).success);
}

TEST (MeshSymmetryDetector, NothingOnAMeshWithoutRepetition)
{
  // Two different irregular frusta (no symmetry of their own, none between them).
  TriangleMesh mesh;
  test::appendPrism (mesh, test::irregularOutline (), 1.3, Eigen::Matrix4d::Identity (), 0,
                     test::kTopScale);
  test::appendPrism (mesh, {{0, 0}, {2.0, 0.2}, {2.5, 1.9}, {-0.3, 1.2}}, 2.1,
                     test::placement (Eigen::Vector3d::UnitX (), 0.3, Eigen::Vector3d (-8, -8, 0)),
                     0, 0.7);
  MeshSymmetryDetector detector;
  detector.setParameters (singleThread ());
  for (const bool within : {false, true}) {
    MeshSymmetryParameters parameters = singleThread ();
    parameters.within_parts = within;
    detector.setParameters (parameters);
    const MeshSymmetryResult result = detector.detect (mesh);
    ASSERT_TRUE (result.success);
    EXPECT_TRUE (result.symmetry.instance_sets.empty ()) << "within_parts " << within;
    for (const std::uint32_t label : result.face_labels)
      EXPECT_EQ (label, 0u);
  }
}

TEST (MeshSymmetryDetector, TeethOfOneGearOnlyWithinParts)
{
  const int teeth = 9;
  const TriangleMesh gear = test::gearPrism (teeth);
  MeshSymmetryParameters parameters = singleThread ();
  MeshSymmetryDetector detector;
  detector.setParameters (parameters);
  const MeshSymmetryResult parts = detector.detect (gear);
  ASSERT_TRUE (parts.success);
  EXPECT_TRUE (parts.symmetry.instance_sets.empty ()) << "one gear is one part";

  parameters.within_parts = true;
  detector.setParameters (parameters);
  const MeshSymmetryResult within = detector.detect (gear);
  ASSERT_TRUE (within.success);
  ASSERT_FALSE (within.symmetry.instance_sets.empty ());
  const InstanceSet& set = within.symmetry.instance_sets[0];
  EXPECT_GE (set.instances.size (), static_cast<std::size_t> (teeth));
  // Every instance's transform maps the reference's matched triangles exactly onto its own
  // (feature_indices are in correspondence), and the instances lie in the gear's teeth.
  const TriangleMesh& processed = within.processed;
  const auto centre = [&processed] (int t) {
    const auto& c = processed.triangles[static_cast<std::size_t> (t)];
    return Eigen::Vector3d ((processed.vertices[static_cast<std::size_t> (c[0])] +
                             processed.vertices[static_cast<std::size_t> (c[1])] +
                             processed.vertices[static_cast<std::size_t> (c[2])]) / 3.0);
  };
  const Instance& reference = set.instances.front ();
  for (const Instance& instance : set.instances) {
    const Eigen::Matrix4d& m = instance.transform;
    ASSERT_EQ (instance.feature_indices.size (), reference.feature_indices.size ());
    for (std::size_t k = 0; k < reference.feature_indices.size (); ++k) {
      if (reference.feature_indices[k] < 0 || instance.feature_indices[k] < 0)
        continue;
      const Eigen::Vector3d mapped = m.topLeftCorner<3, 3> () * centre (reference.feature_indices[k]) +
                                     m.topRightCorner<3, 1> ();
      EXPECT_LT ((mapped - centre (instance.feature_indices[k])).norm (), 1e-5);
    }
  }
}

TEST (MeshSymmetryDetector, BadParametersThrow)
{
  MeshSymmetryDetector detector;
  MeshSymmetryParameters parameters;
  parameters.exact_tolerance = 0.0;
  EXPECT_THROW (detector.setParameters (parameters), ParameterError);
  parameters = MeshSymmetryParameters ();
  parameters.min_triangles = 1;
  EXPECT_THROW (detector.setParameters (parameters), ParameterError);
}

TEST (MeshOutput, FaceLabelsRoundTripAndPly)
{
  test::TempDir dir;
  writeFaceLabels (dir.path ("face_labels.txt"), {0, 3, 1, 0});
  EXPECT_EQ (readFaceLabels (dir.path ("face_labels.txt")), (std::vector<std::uint32_t>{0, 3, 1, 0}));
  {
    std::ofstream bad (dir.path ("bad.txt"));
    bad << "1\n-2\n";
  }
  try {
    readFaceLabels (dir.path ("bad.txt"));
    FAIL ();
  }
  catch (const InputError& e) {
    EXPECT_NE (std::string (e.what ()).find ("bad.txt: line 2"), std::string::npos) << e.what ();
  }
  const TriangleMesh mesh = test::prismScene ();
  MeshSymmetryDetector detector;
  detector.setParameters (singleThread ());
  const MeshSymmetryResult result = detector.detect (mesh);
  ASSERT_TRUE (result.success);
  writeInstancesMeshPly (dir.path ("instances.ply"), result.processed, result.triangle_labels,
                         result.symmetry);
  std::ifstream ply (dir.path ("instances.ply"));
  std::string first;
  std::getline (ply, first);
  EXPECT_EQ (first, "ply");
  EXPECT_THROW (writeInstancesMeshPly (dir.path ("x.ply"), result.processed, {1u}, result.symmetry),
                std::invalid_argument);
}
