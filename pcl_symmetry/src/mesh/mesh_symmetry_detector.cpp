#include "face_locator.h"

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/graph/feature_graph.h>
#include <pcl_symmetry/matching/feature_graph_matcher.h>
#include <pcl_symmetry/matching/rigid_fit.h>
#include <pcl_symmetry/mesh/mesh_symmetry_detector.h>
#include <pcl_symmetry/mesh/planar_retriangulation.h>
#include <pcl_symmetry/mesh/triangle_adjacency.h>
#include <pcl_symmetry/mesh/triangle_features.h>
#include <pcl_symmetry/mesh/weld_vertices.h>

#include <pcl/console/print.h>

#include <Eigen/LU>

#include <algorithm>
#include <chrono>
#include <map>
#include <cmath>
#include <numeric>

namespace pcl_symmetry {

namespace {

using mesh_detail::FaceLocator;

/** Per triangle, the triangles sharing an edge with it. */
using Neighbours = std::vector<std::vector<int>>;

/** One instance while it is being built: its transform (urshape -> instance), its triangles
  * and the matcher's features (triangles, -1 where missing). */
struct Candidate
{
  Eigen::Matrix4d transform = Eigen::Matrix4d::Identity ();
  std::vector<int> triangles;
  std::vector<int> features;
};

/** Breadth-first growth over the triangle adjacency from \a seeds, taking every triangle that
  * \a transform maps exactly onto a triangle of the mesh. \a images receives the triangle each
  * taken triangle lands on (parallel to the result). */
std::vector<int>
growExact (const FaceLocator& locator, const Neighbours& neighbours,
           const std::vector<int>& seeds, const Eigen::Matrix4d& transform,
           std::vector<int>& stamp, int& epoch, std::vector<int>* images = nullptr)
{
  ++epoch;
  std::vector<int> taken, queue;
  if (images)
    images->clear ();
  for (const int s : seeds)
    if (s >= 0 && stamp[static_cast<std::size_t> (s)] != epoch) {
      stamp[static_cast<std::size_t> (s)] = epoch;
      queue.push_back (s);
    }
  for (std::size_t head = 0; head < queue.size (); ++head) {
    const int t = queue[head];
    const int image = locator.locate (t, transform);
    if (image < 0)
      continue;
    taken.push_back (t);
    if (images)
      images->push_back (image);
    for (const int n : neighbours[static_cast<std::size_t> (t)])
      if (stamp[static_cast<std::size_t> (n)] != epoch) {
        stamp[static_cast<std::size_t> (n)] = epoch;
        queue.push_back (n);
      }
  }
  return taken;
}

int
findRoot (std::vector<int>& parent, int i)
{
  while (parent[static_cast<std::size_t> (i)] != i) {
    parent[static_cast<std::size_t> (i)] = parent[static_cast<std::size_t> (parent[static_cast<std::size_t> (i)])];
    i = parent[static_cast<std::size_t> (i)];
  }
  return i;
}

/** Least-squares refit of \a transform from the corners of \a sources mapped onto
  * \a images; \a max_error receives the largest corner distance after the fit. */
Eigen::Matrix4d
refit (const TriangleMesh& mesh, const FaceLocator& locator, const std::vector<int>& sources,
       const std::vector<int>& images, const Eigen::Matrix4d& transform, double& max_error)
{
  std::vector<std::pair<int, int>> pairs;
  for (std::size_t k = 0; k < sources.size (); ++k)
    locator.cornerPairs (sources[k], images[k], transform, pairs);
  std::sort (pairs.begin (), pairs.end ());
  pairs.erase (std::unique (pairs.begin (), pairs.end ()), pairs.end ());
  Eigen::Matrix3Xd src (3, static_cast<Eigen::Index> (pairs.size ())), dst (3, src.cols ());
  for (std::size_t k = 0; k < pairs.size (); ++k) {
    src.col (static_cast<Eigen::Index> (k)) = mesh.vertices[static_cast<std::size_t> (pairs[k].first)];
    dst.col (static_cast<Eigen::Index> (k)) = mesh.vertices[static_cast<std::size_t> (pairs[k].second)];
  }
  RigidFitOptions options;
  options.force_reflection = transform.topLeftCorner<3, 3> ().determinant () < 0.0;
  const Eigen::Matrix3Xd no_normals (3, 0);
  const RigidFit fit = fitRigidTransform (src, dst, no_normals, no_normals, options);
  const Eigen::Matrix4d result = fit.valid ? fit.transform : transform;
  max_error = 0.0;
  for (Eigen::Index k = 0; k < src.cols (); ++k)
    max_error = std::max (max_error, (result.topLeftCorner<3, 3> () * src.col (k) +
                                      result.topRightCorner<3, 1> () - dst.col (k)).norm ());
  return result;
}

/** Whole-part instances of one matched set (see MeshSymmetryParameters::within_parts). */
std::vector<Candidate>
completeParts (const TriangleMesh& mesh, const FaceLocator& locator, const Neighbours& neighbours,
               const std::vector<int>& component, const std::vector<Candidate>& matched, std::vector<int>& stamp, int& epoch,
               double& max_error)
{
  const std::size_t n = matched.size ();
  max_error = 0.0;
  if (n < 2)
    return {};
  // 1. Each instance grown by the faces that map exactly onto its partner (the first
  //    instance for the others, the second for the first).
  std::vector<std::vector<int>> grown (n);
  for (std::size_t i = 0; i < n; ++i) {
    const Candidate& partner = matched[i == 0 ? 1 : 0];
    const Eigen::Matrix4d to_partner = partner.transform * matched[i].transform.inverse ();
    grown[i] = growExact (locator, neighbours, matched[i].features, to_partner, stamp, epoch);
  }
  // 2. Instances in the same connected component of the mesh, or whose grown faces overlap,
  //    lie in the same part.
  std::vector<int> parent (n);
  std::iota (parent.begin (), parent.end (), 0);
  std::vector<int> owner (mesh.triangles.size (), -1);
  std::map<int, int> instance_of_component;
  for (std::size_t i = 0; i < n; ++i) {
    for (const int t : grown[i]) {
      int& o = owner[static_cast<std::size_t> (t)];
      if (o < 0)
        o = static_cast<int> (i);
      else
        parent[static_cast<std::size_t> (findRoot (parent, static_cast<int> (i)))] = findRoot (parent, o);
    }
    for (const int t : matched[i].triangles) {
      const auto [it, inserted] =
          instance_of_component.emplace (component[static_cast<std::size_t> (t)], static_cast<int> (i));
      if (!inserted)
        parent[static_cast<std::size_t> (findRoot (parent, static_cast<int> (i)))] = findRoot (parent, it->second);
    }
  }
  std::vector<std::vector<int>> parts;
  std::vector<int> part_of_root (n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    const int root = findRoot (parent, static_cast<int> (i));
    if (part_of_root[static_cast<std::size_t> (root)] < 0) {
      part_of_root[static_cast<std::size_t> (root)] = static_cast<int> (parts.size ());
      parts.emplace_back ();
    }
    parts[static_cast<std::size_t> (part_of_root[static_cast<std::size_t> (root)])].push_back (static_cast<int> (i));
  }
  if (parts.size () < 2)
    return {}; // repetition inside one part only
  // 3. The reference part: the one of the first instance; its faces seed every other part's
  //    exact growth, under the best of the transforms onto that part's members.
  std::vector<int> reference_seeds;
  for (const int i : parts[0])
    reference_seeds.insert (reference_seeds.end (), grown[static_cast<std::size_t> (i)].begin (),
                            grown[static_cast<std::size_t> (i)].end ());
  const Eigen::Matrix4d reference_inverse = matched[0].transform.inverse ();
  std::vector<Candidate> result (1);
  std::vector<char> in_reference (mesh.triangles.size (), 0);
  std::vector<std::vector<int>> sources (parts.size ()), images (parts.size ());
  std::vector<Eigen::Matrix4d> transforms (parts.size (), Eigen::Matrix4d::Identity ());
  for (std::size_t p = 1; p < parts.size (); ++p) {
    std::size_t best = 0;
    for (const int m : parts[p]) {
      const Eigen::Matrix4d candidate = matched[static_cast<std::size_t> (m)].transform * reference_inverse;
      std::vector<int> candidate_images;
      std::vector<int> taken = growExact (locator, neighbours, reference_seeds, candidate, stamp,
                                          epoch, &candidate_images);
      if (taken.size () > best) {
        best = taken.size ();
        sources[p] = std::move (taken);
        images[p] = std::move (candidate_images);
        transforms[p] = candidate;
      }
    }
    for (const int t : sources[p])
      in_reference[static_cast<std::size_t> (t)] = 1;
  }
  for (std::size_t t = 0; t < in_reference.size (); ++t)
    if (in_reference[t])
      result[0].triangles.push_back (static_cast<int> (t));
  result[0].features = matched[0].features;
  for (std::size_t p = 1; p < parts.size (); ++p) {
    if (sources[p].empty ())
      continue;
    Candidate part;
    double error = 0.0;
    part.transform = refit (mesh, locator, sources[p], images[p], transforms[p], error);
    max_error = std::max (max_error, error);
    for (const int h : images[p])
      if (!in_reference[static_cast<std::size_t> (h)])
        part.triangles.push_back (h);
    std::sort (part.triangles.begin (), part.triangles.end ());
    part.triangles.erase (std::unique (part.triangles.begin (), part.triangles.end ()), part.triangles.end ());
    part.features = matched[static_cast<std::size_t> (parts[p].front ())].features;
    result.push_back (std::move (part));
  }
  return result;
}

double
msSince (std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double, std::milli> (std::chrono::steady_clock::now () - start).count ();
}

} // namespace

void
MeshSymmetryDetector::setParameters (const MeshSymmetryParameters& parameters)
{
  const auto require = [] (bool ok, const std::string& what) {
    if (!ok)
      throw ParameterError ("MeshSymmetryDetector: " + what);
  };
  require (std::isfinite (parameters.weld_tolerance) && parameters.weld_tolerance >= 0.0,
           "weld tolerance = " + std::to_string (parameters.weld_tolerance) + " (must be >= 0)");
  require (std::isfinite (parameters.exact_tolerance) && parameters.exact_tolerance > 0.0,
           "exact tolerance = " + std::to_string (parameters.exact_tolerance) + " (must be > 0)");
  require (std::isfinite (parameters.planar_angle_deg) && parameters.planar_angle_deg > 0.0 &&
               parameters.planar_angle_deg <= 90.0,
           "planar angle = " + std::to_string (parameters.planar_angle_deg) +
               " (must be in (0, 90] degrees)");
  require (parameters.min_triangles >= 2,
           "min triangles = " + std::to_string (parameters.min_triangles) + " (must be >= 2)");
  require (parameters.iterations >= 1,
           "iterations = " + std::to_string (parameters.iterations) + " (must be >= 1)");
  parameters_ = parameters;
}

MeshSymmetryResult
MeshSymmetryDetector::detect (const TriangleMesh& mesh) const
{
  MeshSymmetryResult result;
  const auto fail = [&result] (const std::string& why) {
    PCL_ERROR ("[pcl_symmetry::MeshSymmetryDetector::detect] %s\n", why.c_str ());
    result.success = false;
    result.error = why;
    return result;
  };
  const MeshSymmetryParameters& p = parameters_;
  const auto cancelled = [this] { return cancelled_ && cancelled_ (); };
  const auto stop = [&result] { // cancelled: no error to log
    result.success = false;
    result.error = "cancelled";
    return result;
  };
  if (mesh.triangles.empty ())
    return fail ("the mesh has no triangles");
  const double diagonal = mesh.boundingBoxDiagonal ();
  if (!(diagonal > 0.0) || !std::isfinite (diagonal))
    return fail ("the mesh has no extent (all vertices coincide or are not finite)");

  // Preprocessing: weld, then retriangulate planar polygons.
  auto start = std::chrono::steady_clock::now ();
  result.processed = mesh;
  result.welded_vertices = weldVertices (result.processed, p.weld_tolerance * diagonal);
  std::vector<PlanarPolygon> polygons;
  if (p.retriangulate_planar)
    result.planar_polygons = retriangulatePlanarPolygons (
        result.processed, p.planar_angle_deg, p.exact_tolerance * diagonal, &polygons);
  const TriangleMesh& processed = result.processed;
  if (processed.triangles.empty ())
    return fail ("no triangle is left after welding (all are degenerate)");
  std::string non_manifold;
  const std::vector<std::pair<int, int>> adjacency = triangleAdjacency (processed, &non_manifold);
  if (p.require_manifold && !non_manifold.empty ())
    return fail ("the mesh is not manifold: " + non_manifold + " (after welding)");
  result.symmetry.timings_ms["preprocessing"] = msSince (start);
  if (cancelled ())
    return stop ();

  // Features and graph: a node per non-degenerate triangle, the adjacency as edges.
  start = std::chrono::steady_clock::now ();
  const double tolerance = p.exact_tolerance * diagonal;
  std::vector<FeatureNode> nodes = triangleFeatures (processed, tolerance * tolerance);
  std::vector<int> node_of (processed.triangles.size (), -1);
  for (std::size_t i = 0; i < nodes.size (); ++i)
    node_of[static_cast<std::size_t> (nodes[i].source_index)] = static_cast<int> (i);
  std::vector<std::pair<int, int>> edges;
  for (const auto& [s, t] : adjacency)
    if (node_of[static_cast<std::size_t> (s)] >= 0 && node_of[static_cast<std::size_t> (t)] >= 0)
      edges.emplace_back (node_of[static_cast<std::size_t> (s)], node_of[static_cast<std::size_t> (t)]);
  auto graph = std::make_shared<FeatureGraph> ();
  try {
    graph->buildFromEdges (std::move (nodes), edges);
  }
  catch (const std::exception& e) {
    return fail (std::string ("cannot build the feature graph: ") + e.what ());
  }
  result.graph_edges = graph->numEdges ();
  result.symmetry.timings_ms["graph"] = msSince (start);
  if (cancelled ())
    return stop ();

  // Matching with the tolerances of exact data.
  start = std::chrono::steady_clock::now ();
  FeatureGraphMatcher matcher;
  matcher.setInputGraph (graph);
  matcher.setSeed (p.seed);
  matcher.setNumberOfThreads (p.threads);
  matcher.setNumberOfIterations (p.iterations);
  matcher.setAllowReflections (p.allow_reflections);
  matcher.setPositionTolerance (0.05);
  matcher.setNormalTolerance (1.0);
  matcher.setDescriptorTolerance (tolerance);
  matcher.setScaleTolerance (0.01);
  matcher.setMinFeatures (p.min_triangles);
  matcher.setProgressCallback ([&cancelled] (double) { return !cancelled (); });
  SymmetrySet matched;
  if (cancelled ())
    return stop ();
  if (!matcher.match (matched))
    return cancelled () ? stop () : fail ("the matcher did not run");
  result.symmetry.timings_ms["matching"] = msSince (start);

  // Instances: completed whole parts, or the matcher's instances as found.
  start = std::chrono::steady_clock::now ();
  std::vector<Neighbours::value_type> neighbours (processed.triangles.size ());
  for (const auto& [s, t] : adjacency) {
    neighbours[static_cast<std::size_t> (s)].push_back (t);
    neighbours[static_cast<std::size_t> (t)].push_back (s);
  }
  const FaceLocator locator (processed, tolerance);
  // Connected components of the triangle adjacency: the parts.
  std::vector<int> component (processed.triangles.size (), -1);
  {
    int components = 0;
    for (std::size_t seed = 0; seed < component.size (); ++seed) {
      if (component[seed] >= 0)
        continue;
      std::vector<int> queue{static_cast<int> (seed)};
      component[seed] = components;
      for (std::size_t head = 0; head < queue.size (); ++head)
        for (const int u : neighbours[static_cast<std::size_t> (queue[head])])
          if (component[static_cast<std::size_t> (u)] < 0) {
            component[static_cast<std::size_t> (u)] = components;
            queue.push_back (u);
          }
      ++components;
    }
  }
  std::vector<int> stamp (processed.triangles.size (), 0);
  int epoch = 0;
  std::vector<std::vector<Candidate>> sets;
  std::vector<double> errors;
  for (const InstanceSet& set : matched.instance_sets) {
    std::vector<Candidate> instances;
    for (const Instance& instance : set.instances) {
      Candidate candidate;
      candidate.transform = instance.transform;
      candidate.features = instance.feature_indices;
      for (const int f : instance.feature_indices)
        if (f >= 0)
          candidate.triangles.push_back (f);
      instances.push_back (std::move (candidate));
    }
    double error = 0.0;
    if (!p.within_parts)
      instances = completeParts (processed, locator, neighbours, component, instances, stamp, epoch, error);
    else
      // The matcher's transforms, refitted on the corners of the corresponding triangles.
      for (std::size_t i = 1; i < instances.size (); ++i) {
        std::vector<int> sources, images;
        for (std::size_t k = 0; k < instances[i].features.size () && k < instances[0].features.size (); ++k)
          if (instances[0].features[k] >= 0 && instances[i].features[k] >= 0) {
            sources.push_back (instances[0].features[k]);
            images.push_back (instances[i].features[k]);
          }
        const Eigen::Matrix4d relative = instances[i].transform * instances[0].transform.inverse ();
        double instance_error = 0.0;
        if (!sources.empty ())
          instances[i].transform =
              refit (processed, locator, sources, images, relative, instance_error) * instances[0].transform;
        error = std::max (error, instance_error);
      }
    sets.push_back (std::move (instances));
    errors.push_back (error);
  }
  // Disjoint instances: larger sets claim their triangles first.
  std::vector<std::size_t> order (sets.size ());
  std::iota (order.begin (), order.end (), 0);
  const auto size_of = [&sets] (std::size_t s) {
    std::size_t total = 0;
    for (const Candidate& c : sets[s])
      total += c.triangles.size ();
    return total;
  };
  std::stable_sort (order.begin (), order.end (),
                    [&] (std::size_t a, std::size_t b) { return size_of (a) > size_of (b); });
  result.triangle_labels.assign (processed.triangles.size (), 0u);
  int instance_id = 0;
  for (const std::size_t s : order) {
    std::vector<Candidate> kept;
    for (Candidate& c : sets[s]) {
      std::vector<int> free;
      for (const int t : c.triangles)
        if (result.triangle_labels[static_cast<std::size_t> (t)] == 0u)
          free.push_back (t);
      if (free.size () >= static_cast<std::size_t> (p.min_triangles)) {
        c.triangles = std::move (free);
        kept.push_back (std::move (c));
      }
    }
    if (kept.size () < 2)
      continue;
    InstanceSet set;
    set.id = static_cast<int> (result.symmetry.instance_sets.size ()) + 1;
    for (Candidate& c : kept) {
      Instance instance;
      instance.id = ++instance_id;
      instance.transform = c.transform;
      instance.score = 1.0;
      instance.feature_indices = c.features;
      for (const int t : c.triangles) {
        result.triangle_labels[static_cast<std::size_t> (t)] = static_cast<std::uint32_t> (instance.id);
        instance.point_indices.push_back (processed.triangle_face[static_cast<std::size_t> (t)]);
      }
      std::sort (instance.point_indices.begin (), instance.point_indices.end ());
      instance.point_indices.erase (
          std::unique (instance.point_indices.begin (), instance.point_indices.end ()),
          instance.point_indices.end ());
      instance.num_points = instance.point_indices.size ();
      set.instances.push_back (std::move (instance));
    }
    // The first kept instance is the reference: transforms relative to it.
    const Eigen::Matrix4d reference_inverse = set.instances.front ().transform.inverse ();
    for (Instance& instance : set.instances)
      instance.transform = instance.transform * reference_inverse;
    set.instances.front ().transform = Eigen::Matrix4d::Identity ();
    result.symmetry.instance_sets.push_back (std::move (set));
    result.max_vertex_error.push_back (errors[s]);
  }
  // Per input face: the instance of its triangles (a face split into several triangles takes
  // the first labelled one; instances are disjoint in faces); the faces of a retriangulated
  // polygon take the instance of its new triangles.
  result.face_labels.assign (mesh.num_input_faces, 0u);
  for (std::size_t t = 0; t < processed.triangles.size (); ++t) {
    std::uint32_t& label = result.face_labels[static_cast<std::size_t> (processed.triangle_face[t])];
    if (label == 0u)
      label = result.triangle_labels[t];
  }
  for (const PlanarPolygon& polygon : polygons) {
    std::uint32_t label = 0u;
    for (const int t : polygon.triangles)
      if (label == 0u)
        label = result.triangle_labels[static_cast<std::size_t> (t)];
    for (const int f : polygon.input_faces)
      if (result.face_labels[static_cast<std::size_t> (f)] == 0u)
        result.face_labels[static_cast<std::size_t> (f)] = label;
  }
  std::vector<Instance*> by_id (static_cast<std::size_t> (instance_id) + 1, nullptr);
  for (InstanceSet& set : result.symmetry.instance_sets)
    for (Instance& instance : set.instances) {
      instance.point_indices.clear ();
      by_id[static_cast<std::size_t> (instance.id)] = &instance;
    }
  for (std::size_t f = 0; f < result.face_labels.size (); ++f)
    if (result.face_labels[f] != 0u)
      by_id[result.face_labels[f]]->point_indices.push_back (static_cast<int> (f));
  for (InstanceSet& set : result.symmetry.instance_sets)
    for (Instance& instance : set.instances)
      instance.num_points = instance.point_indices.size ();
  result.symmetry.timings_ms["completion"] = msSince (start);
  for (const auto& [stage, ms] : matched.timings_ms)
    result.symmetry.timings_ms[stage] = ms;
  result.symmetry.offset = mesh.offset;
  result.symmetry.num_input_points = mesh.num_input_faces;
  result.symmetry.producer = "pcl_symmetry::MeshSymmetryDetector";
  result.symmetry.parameters = matched.parameters;
  result.symmetry.parameters["mesh_weld_tolerance"] = p.weld_tolerance;
  result.symmetry.parameters["mesh_exact_tolerance"] = p.exact_tolerance;
  result.symmetry.parameters["mesh_retriangulate_planar"] = p.retriangulate_planar;
  result.symmetry.parameters["mesh_within_parts"] = p.within_parts;
  result.symmetry.parameters["mesh_min_triangles"] = static_cast<std::int64_t> (p.min_triangles);
  result.success = true;
  return result;
}

} // namespace pcl_symmetry
