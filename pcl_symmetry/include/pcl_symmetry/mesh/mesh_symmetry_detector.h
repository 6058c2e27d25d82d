#pragma once

/** \file mesh_symmetry_detector.h  Symmetry detection on "perfect" triangle meshes (thesis
  * ch. 2.7): one feature per triangle, the mesh connectivity as the feature graph, the same
  * RANSAC subgraph matcher as for scans, no region growing. */

#include <pcl_symmetry/common/symmetry_set.h>
#include <pcl_symmetry/exports.h>
#include <pcl_symmetry/mesh/triangle_mesh.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace pcl_symmetry {

/** \brief Parameters of MeshSymmetryDetector. Lengths are relative to the bounding box
  * diagonal of the mesh, so the defaults work at any unit. */
struct PCL_SYMMETRY_EXPORT MeshSymmetryParameters
{
  /** Vertices closer than this (x diagonal) are welded (default 1e-7). */
  double weld_tolerance = 1e-7;
  /** Two points coincide when closer than this (x diagonal): the precision of a "perfect"
    * mesh (default 1e-4: CAD exports written with 6 digits). Drives the matcher's descriptor tolerance and the exact face
    * check of the completion. */
  double exact_tolerance = 1e-4;
  /** Merge each set of coplanar adjacent triangles into one planar polygon and triangulate
    * it again in a canonical way (default true): congruent polygons then get congruent
    * triangulations (ch. 2.7). */
  bool retriangulate_planar = true;
  /** Angle (degrees) under which adjacent triangles count as coplanar (default 0.1; in
    * (0, 90]). */
  double planar_angle_deg = 0.1;
  /** false (default): instances are whole parts. A part is a connected component of the
    * welded mesh (an assembly's gear, bolt, ...). The matcher's instances are completed by
    * the faces their transforms map exactly onto faces of the mesh; instances in one part
    * (the teeth of one gear) are merged into that part, and sets whose instances all lie in
    * one part are dropped. true: report the matcher's instances as found, the repetition
    * inside a part included (the teeth), each instance = its matched triangles. */
  bool within_parts = false;
  /** Also find mirrored copies (default true). */
  bool allow_reflections = true;
  /** Refuse meshes with an edge shared by more than two triangles (default true). */
  bool require_manifold = true;
  /** Smallest instance, in triangles (default 4). */
  int min_triangles = 4;
  /** RANSAC iterations of the matcher (default 3; the thesis' 10 are for scans: on exact
    * data one iteration already finds the planets of gears.stl for seeds 1, 2 and 3, and the
    * completion makes the parts independent of the seed edges). */
  int iterations = 3;
  std::uint32_t seed = 1;
  /** Threads of the matcher (0 = OpenMP's default). */
  unsigned threads = 0;
};

/** \brief What MeshSymmetryDetector::detect () returns. */
struct PCL_SYMMETRY_EXPORT MeshSymmetryResult
{
  /** false when detection could not run; error says why (one line). */
  bool success = false;
  std::string error;
  /** The instance sets. Instance::point_indices are input face indices (sorted),
    * Instance::feature_indices the triangles of the processed mesh matched by the matcher,
    * transforms in the mesh's local frame (offset = the mesh's), num_input_points = input
    * faces. */
  SymmetrySet symmetry;
  /** Per input face: the global instance id of its instance, 0 = none. */
  std::vector<std::uint32_t> face_labels;
  /** The mesh after welding and retriangulation (what the features were computed on). */
  TriangleMesh processed;
  /** Per triangle of processed: the global instance id, 0 = none. */
  std::vector<std::uint32_t> triangle_labels;
  std::size_t welded_vertices = 0;
  std::size_t planar_polygons = 0;
  std::size_t graph_edges = 0;
  /** Per instance set (same order): the largest distance (local units) between a vertex of
    * the urshape mapped by an instance's transform and the vertex it lands on. */
  std::vector<double> max_vertex_error;
};

/** \brief Finds the instance sets of a triangle mesh.
  *
  * Pipeline: weld duplicate vertices (triangle soups: STL); optionally retriangulate planar
  * polygons consistently; one FeatureNode per triangle (triangleFeatures ()); the triangle
  * adjacency as the graph (FeatureGraph::buildFromEdges); FeatureGraphMatcher with tolerances
  * for exact data; then (unless within_parts) each instance is completed by the faces its
  * transform maps exactly onto faces of the mesh and refined by a least-squares fit of the
  * vertices.
  *
  * \code
  * pcl_symmetry::TriangleMesh mesh = pcl_symmetry::readTriangleMesh ("gears.stl");
  * pcl_symmetry::MeshSymmetryDetector detector;
  * const pcl_symmetry::MeshSymmetryResult result = detector.detect (mesh);
  * if (result.success)
  *   std::cout << result.symmetry.numInstances () << " instances\n";
  * \endcode
  */
class PCL_SYMMETRY_EXPORT MeshSymmetryDetector
{
public:
  using Ptr = std::shared_ptr<MeshSymmetryDetector>;
  using ConstPtr = std::shared_ptr<const MeshSymmetryDetector>;

  MeshSymmetryDetector () = default;

  /** \throws ParameterError when a tolerance is not > 0 (weld: >= 0), or min_triangles < 2,
    * or iterations < 1. */
  void
  setParameters (const MeshSymmetryParameters& parameters);
  const MeshSymmetryParameters&
  getParameters () const
  {
    return parameters_;
  }

  /** Asked between stages and during matching; return true to stop (detect () then returns
    * success = false with error "cancelled"). */
  void
  setCancelCallback (std::function<bool ()> cancelled)
  {
    cancelled_ = std::move (cancelled);
  }

  /** \brief Run the detection. Never throws: a mesh without triangles or (with
    * require_manifold) with a non-manifold edge gives success == false, a PCL_ERROR and
    * result.error. */
  MeshSymmetryResult
  detect (const TriangleMesh& mesh) const;

private:
  MeshSymmetryParameters parameters_;
  std::function<bool ()> cancelled_;
};

} // namespace pcl_symmetry
