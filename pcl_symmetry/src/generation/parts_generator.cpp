#include <pcl_symmetry/common/errors.h>
#include "parameter_checks.h"
#include <pcl_symmetry/generation/parts_generator.h>
#include <pcl_symmetry/generation/random_stream.h>

#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

namespace pcl_symmetry {

namespace {

constexpr std::uint32_t kStreamPlacement = 1;
constexpr std::uint32_t kStreamShapes = 2;
constexpr std::uint32_t kStreamSampling = 3;

using generation_detail::text;
const generation_detail::ParameterFailure fail ("PartsParameters");

using Vec = Eigen::Vector3d;

/** Recentre \a solid on its bounding box. */
CompositeSolid
centred (CompositeSolid solid)
{
  solid.translate (-solid.bounds ().center ());
  return solid;
}

/** A distractor: 2 or 3 overlapping boxes of random sizes. */
CompositeSolid
randomObject (std::mt19937& rng, int index)
{
  std::uniform_real_distribution<double> unit (0.0, 1.0);
  auto between = [&] (double lo, double hi) { return lo + (hi - lo) * unit (rng); };
  auto randomVector = [&] (double lo, double hi) {
    Vec v;
    for (int k = 0; k < 3; ++k)
      v[k] = between (lo, hi);
    return v;
  };
  CompositeSolid solid ("distractor_" + std::to_string (index));
  const Vec size0 = randomVector (0.1, 0.45);
  solid.addBox (Vec::Zero (), size0);
  const int extra = unit (rng) < 0.5 ? 1 : 2;
  for (int k = 0; k < extra; ++k) {
    Vec start;
    for (int a = 0; a < 3; ++a)
      start[a] = between (0.1, 0.9) * size0[a];
    solid.addBox (start, start + randomVector (0.05, 0.3));
  }
  return centred (solid);
}

/** A uniformly random rotation (normalised 4D Gaussian quaternion). */
Eigen::Matrix3d
randomRotation (std::mt19937& rng)
{
  std::normal_distribution<double> normal (0.0, 1.0);
  double q[4];
  double norm = 0.0;
  do {
    norm = 0.0;
    for (double& c : q) {
      c = normal (rng);
      norm += c * c;
    }
  } while (norm < 1e-12);
  return Eigen::Quaterniond (q[0], q[1], q[2], q[3]).normalized ().toRotationMatrix ();
}

} // namespace

int
numPartTypes ()
{
  return 4;
}

CompositeSolid
partsObject (int type)
{
  switch (type) {
  case 0: {
    CompositeSolid chair ("chair");
    chair.addBox (Vec (-0.22, -0.22, 0.42), Vec (0.22, 0.22, 0.47)); // seat
    for (double x : {-0.21, 0.17})
      for (double y : {-0.21, 0.17})
        chair.addBox (Vec (x, y, 0.0), Vec (x + 0.04, y + 0.04, 0.43)); // legs
    chair.addBox (Vec (-0.22, 0.17, 0.46), Vec (0.22, 0.22, 0.92));     // backrest
    chair.addBox (Vec (-0.22, -0.16, 0.46), Vec (-0.18, -0.12, 0.66));  // armrest post
    chair.addBox (Vec (-0.23, -0.19, 0.65), Vec (-0.17, 0.18, 0.69));   // armrest
    return centred (chair);
  }
  case 1: {
    CompositeSolid bracket ("l_bracket");
    bracket.addBox (Vec (0.0, 0.0, 0.0), Vec (0.40, 0.20, 0.02));     // base plate
    bracket.addBox (Vec (0.0, 0.0, 0.01), Vec (0.02, 0.20, 0.28));    // upright plate
    bracket.addBox (Vec (0.01, 0.09, 0.01), Vec (0.10, 0.11, 0.10));  // gusset
    bracket.addCylinder (Vec (0.30, 0.06, 0.015), 0.03, 0.03);        // boss, off centre
    return centred (bracket);
  }
  case 2: {
    CompositeSolid mug ("mug");
    mug.addCylinder (Vec (0.0, 0.0, 0.0), 0.15, 0.32);
    // The handle sits above mid-height: a centred one would make the closed mug symmetric
    // under a half turn about the handle's axis.
    mug.addBox (Vec (0.14, -0.025, 0.26), Vec (0.24, 0.025, 0.30));
    mug.addBox (Vec (0.20, -0.025, 0.17), Vec (0.24, 0.025, 0.30));
    mug.addBox (Vec (0.14, -0.025, 0.17), Vec (0.24, 0.025, 0.21));
    return centred (mug);
  }
  case 3: {
    CompositeSolid hammer ("hammer");
    hammer.addCylinder (Vec (0.0, 0.0, 0.0), 0.025, 0.5);
    hammer.addBox (Vec (-0.05, -0.03, 0.48), Vec (0.13, 0.03, 0.56));
    hammer.addBox (Vec (-0.12, -0.02, 0.50), Vec (-0.04, 0.02, 0.545));
    return centred (hammer);
  }
  default:
    throw ParameterError ("partsObject: type must be in 0 .. " + std::to_string (numPartTypes () - 1) +
                          ", got " + std::to_string (type));
  }
}

void
PartsParameters::validate () const
{
  if (num_points < 100 || num_points > 50000000)
    fail ("num_points", "must be in 100 .. 50000000, got " + text (num_points));
  if (!(noise >= 0.0 && noise <= 0.1))
    fail ("noise", "must be in [0, 0.1] m, got " + text (noise));
  if (copies.empty () || static_cast<int> (copies.size ()) > numPartTypes ())
    fail ("copies", "must have 1 .. " + text (numPartTypes ()) + " entries, got " +
                        text (copies.size ()));
  for (std::size_t i = 0; i < copies.size (); ++i)
    if (copies[i] < 1 || copies[i] > 100)
      fail ("copies", "entry " + text (i) + " must be in 1 .. 100, got " + text (copies[i]));
  if (mirrored_copies < 0 || mirrored_copies > copies.front () - 1)
    fail ("mirrored_copies", "must be in 0 .. copies[0] - 1 = " + text (copies.front () - 1) +
                                 ", got " + text (mirrored_copies));
  if (num_distractors < 0 || num_distractors > 100)
    fail ("num_distractors", "must be in 0 .. 100, got " + text (num_distractors));
  if (!(volume_size > 0.0 && volume_size <= 1000.0))
    fail ("volume_size", "must be in (0, 1000] m, got " + text (volume_size));
  if (!(gap >= 0.0))
    fail ("gap", "must be >= 0 m, got " + text (gap));
}

GeneratedScene
generateParts (const PartsParameters& p)
{
  p.validate ();
  GeneratedScene scene;
  scene.kind = "parts";

  // The objects, one entry per copy: types in order, then the distractors.
  struct Object
  {
    int solid;     // index into solids
    int type;      // part type, -1 for a distractor
    bool mirrored;
    Eigen::Matrix4d placement; // object frame -> world
  };
  std::vector<CompositeSolid> solids;
  for (std::size_t type = 0; type < p.copies.size (); ++type)
    solids.push_back (partsObject (static_cast<int> (type)));
  std::mt19937 shape_rng = makeRandomStream (p.seed, kStreamShapes);
  for (int k = 0; k < p.num_distractors; ++k)
    solids.push_back (randomObject (shape_rng, k));

  std::vector<Object> objects;
  for (std::size_t type = 0; type < p.copies.size (); ++type)
    for (int copy = 0; copy < p.copies[type]; ++copy)
      objects.push_back ({static_cast<int> (type), static_cast<int> (type),
                          type == 0 && copy >= p.copies[0] - p.mirrored_copies,
                          Eigen::Matrix4d::Identity ()});
  for (int k = 0; k < p.num_distractors; ++k)
    objects.push_back ({static_cast<int> (p.copies.size ()) + k, -1, false,
                        Eigen::Matrix4d::Identity ()});

  // Placement: random rotation, random centre, bounding spheres apart by gap.
  std::mt19937 rng = makeRandomStream (p.seed, kStreamPlacement);
  std::uniform_real_distribution<double> unit (0.0, 1.0);
  std::vector<Vec> centres;
  std::vector<double> radii;
  for (Object& object : objects) {
    const double radius = 0.5 * solids[static_cast<std::size_t> (object.solid)].bounds ().diagonal ().norm ();
    const double lo = radius + p.gap;
    const double span = p.volume_size - 2.0 * lo;
    bool placed = false;
    Vec centre = Vec::Zero ();
    for (int attempt = 0; attempt < 20000 && span > 0.0 && !placed; ++attempt) {
      for (int a = 0; a < 3; ++a)
        centre[a] = lo + span * unit (rng);
      placed = true;
      for (std::size_t j = 0; j < centres.size () && placed; ++j)
        placed = (centre - centres[j]).norm () >= radius + radii[j] + p.gap;
    }
    if (!placed)
      fail ("volume_size", "cannot place " + text (objects.size ()) + " objects without overlap in a " +
                               text (p.volume_size) + " m cube (placed " + text (centres.size ()) +
                               "); make it larger or use fewer copies");
    centres.push_back (centre);
    radii.push_back (radius);
    Eigen::Matrix3d linear = randomRotation (rng);
    if (object.mirrored)
      linear = linear * Eigen::Vector3d (-1.0, 1.0, 1.0).asDiagonal ();
    object.placement.block<3, 3> (0, 0) = linear;
    object.placement.block<3, 1> (0, 3) = centre;
  }

  // Points per object in proportion to area; offsets so that objects can be sampled apart.
  double total_area = 0.0;
  for (const Object& object : objects)
    total_area += solids[static_cast<std::size_t> (object.solid)].primitiveArea ();
  std::vector<std::size_t> counts, offsets;
  std::size_t total = 0;
  for (const Object& object : objects) {
    const double share = solids[static_cast<std::size_t> (object.solid)].primitiveArea () / total_area;
    counts.push_back (static_cast<std::size_t> (std::llround (share * static_cast<double> (p.num_points))));
    offsets.push_back (total);
    total += counts.back ();
  }

  // Ground truth ids: a set per type, global ids in object order (types come first).
  SymmetrySet& truth = scene.truth;
  truth.producer = "pcl_symmetry_generate parts";
  std::vector<std::uint32_t> id_of_object (objects.size (), 0);
  {
    int next_id = 1;
    std::size_t first = 0;
    for (std::size_t type = 0; type < p.copies.size (); ++type) {
      InstanceSet set;
      set.id = static_cast<int> (type) + 1;
      set.name = solids[type].name ();
      const Eigen::Matrix4d reference_inverse = objects[first].placement.inverse ();
      for (int copy = 0; copy < p.copies[type]; ++copy) {
        Instance instance;
        instance.id = next_id++;
        instance.transform = objects[first + static_cast<std::size_t> (copy)].placement * reference_inverse;
        instance.score = 1.0;
        id_of_object[first + static_cast<std::size_t> (copy)] = static_cast<std::uint32_t> (instance.id);
        set.instances.push_back (instance);
      }
      first += static_cast<std::size_t> (p.copies[type]);
      truth.instance_sets.push_back (std::move (set));
    }
  }

  GeneratedScene::Cloud& cloud = *scene.cloud;
  cloud.resize (total);
  std::vector<std::uint32_t> labels (total, 0);
  const long num_objects = static_cast<long> (objects.size ());
  std::vector<std::string> errors (objects.size ());
#pragma omp parallel for schedule(dynamic, 1)
  for (long o = 0; o < num_objects; ++o) {
    const std::size_t index = static_cast<std::size_t> (o);
    const Object& object = objects[index];
    std::mt19937 sample_rng = makeRandomStream (p.seed, kStreamSampling, index);
    std::vector<Vec> points, normals;
    try {
      solids[static_cast<std::size_t> (object.solid)].sampleSurface (counts[index], sample_rng,
                                                                     points, normals);
    }
    catch (const std::exception& e) {
      // Exceptions must not leave an OpenMP region; reported after it.
      errors[index] = e.what ();
      continue;
    }
    std::normal_distribution<double> noise (0.0, 1.0);
    const Eigen::Matrix3d linear = object.placement.block<3, 3> (0, 0);
    const Vec translation = object.placement.block<3, 1> (0, 3);
    for (std::size_t i = 0; i < points.size (); ++i) {
      Vec point = linear * points[i] + translation;
      if (p.noise > 0.0)
        for (int a = 0; a < 3; ++a)
          point[a] += p.noise * noise (sample_rng);
      const Vec normal = (linear * normals[i]).normalized ();
      pcl::PointNormal& out = cloud[offsets[index] + i];
      out.x = static_cast<float> (point.x ());
      out.y = static_cast<float> (point.y ());
      out.z = static_cast<float> (point.z ());
      out.normal_x = static_cast<float> (normal.x ());
      out.normal_y = static_cast<float> (normal.y ());
      out.normal_z = static_cast<float> (normal.z ());
      out.curvature = 0.0f;
      labels[offsets[index] + i] = id_of_object[index];
    }
  }

  for (const std::string& error : errors)
    if (!error.empty ())
      throw std::logic_error ("generateParts: " + error);

  auto& parameters = truth.parameters;
  parameters["kind"] = std::string ("parts");
  parameters["seed"] = static_cast<std::int64_t> (p.seed);
  parameters["num_points"] = static_cast<std::int64_t> (p.num_points);
  parameters["noise"] = p.noise;
  std::string copies;
  for (std::size_t i = 0; i < p.copies.size (); ++i)
    copies += (i ? "," : "") + text (p.copies[i]);
  parameters["copies"] = copies;
  parameters["mirrored_copies"] = static_cast<std::int64_t> (p.mirrored_copies);
  parameters["num_distractors"] = static_cast<std::int64_t> (p.num_distractors);
  parameters["volume_size"] = p.volume_size;
  parameters["gap"] = p.gap;

  finalizeGeneratedScene (scene, labels);
  return scene;
}

} // namespace pcl_symmetry
