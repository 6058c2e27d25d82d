/** \file test_symmetric_reconstruction.cpp  SymmetricReconstruction and its helpers
  * (countCoOccurrence, projectOntoSurface) on generated scenes with known answers.
  *
  * The synthetic scene: 16 instances (4 x 4, the right half mirrored, det = -1) of an
  * asymmetric piece made of four rectangles (a wall patch, a sill front and top, and a fin near
  * one side), each instance sampled on its own jittered grid (spacing 2 cm, one sample anywhere in each
  * cell) with Gaussian noise
  * of 3 mm along the surface normal, plus clutter that belongs to no instance (and a NaN
  * point). The true surface is known analytically. */

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/features/point_kdtree.h>
#include <pcl_symmetry/features/point_spacing.h>
#include <pcl_symmetry/filters/co_occurrence.h>
#include <pcl_symmetry/filters/surface_projection.h>
#include <pcl_symmetry/filters/symmetric_reconstruction.h>
#include <pcl_symmetry/generation/generate_scene.h>

#include <pcl/common/io.h>
#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <set>
#include <vector>

namespace {

using pcl_symmetry::ReconstructionMode;
using pcl_symmetry::ReconstructionResult;
using pcl_symmetry::SymmetricReconstruction;

constexpr double kNoise = 0.003;
constexpr double kStep = 0.02;
constexpr int kInstances = 16;

/** An axis-aligned rectangle: coordinate \a axis equals \a c, the others within lo .. hi. */
struct Rect
{
  int axis;
  double c;
  Eigen::Vector3d lo, hi;
};

const std::vector<Rect>&
shape ()
{
  static const std::vector<Rect> rects{
      {1, 0.0, {0.0, 0.0, 0.0}, {1.0, 0.0, 1.0}},      // wall patch y = 0
      {1, -0.1, {0.0, 0.0, 0.0}, {1.0, 0.0, 0.1}},     // sill front y = -0.1
      {2, 0.1, {0.0, -0.1, 0.0}, {1.0, 0.0, 0.0}},     // sill top z = 0.1
      {0, 0.75, {0.0, -0.15, 0.3}, {0.0, 0.0, 0.9}}};  // fin x = 0.75 (breaks the mirror)
  return rects;
}

double
distanceToShape (const Eigen::Vector3d& u)
{
  double best = std::numeric_limits<double>::infinity ();
  for (const Rect& r : shape ()) {
    Eigen::Vector3d q = u.cwiseMax (r.lo).cwiseMin (r.hi);
    q[r.axis] = r.c;
    best = std::min (best, (u - q).norm ());
  }
  return best;
}

Eigen::Matrix4d
instanceTransform (int j)
{
  const int column = j % 4, row = j / 4;
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity ();
  if (column >= 2) {
    t (0, 0) = -1.0; // mirrored copy: x -> -x, then shifted so it spans the same x range
    t (0, 3) = 1.5 * column + 1.0;
  }
  else
    t (0, 3) = 1.5 * column;
  t (2, 3) = 1.5 * row;
  return t;
}

struct Synthetic
{
  pcl::PointCloud<pcl::PointNormal>::Ptr cloud{new pcl::PointCloud<pcl::PointNormal>};
  pcl_symmetry::SymmetrySet symmetry;
  std::vector<int> clutter; // indices of the points of no instance
};

/** Build the scene; \a drop (instance, urshape point) says which samples to leave out. */
template <typename Drop>
Synthetic
makeScene (Drop drop, double noise = kNoise)
{
  Synthetic scene;
  std::mt19937 random (7);
  std::normal_distribution<double> gauss (0.0, noise);
  std::uniform_real_distribution<double> jitter (-0.5 * kStep, 0.5 * kStep);
  pcl_symmetry::InstanceSet set;
  set.id = 1;
  set.name = "piece";
  for (int j = 0; j < kInstances; ++j) {
    pcl_symmetry::Instance instance;
    instance.id = j + 1;
    instance.transform = instanceTransform (j) * instanceTransform (0).inverse ();
    const Eigen::Matrix4d& t = instance.transform;
    for (const Rect& r : shape ()) {
      const int a = (r.axis + 1) % 3, b = (r.axis + 2) % 3;
      for (double s = r.lo[a]; s <= r.hi[a] + 1e-9; s += kStep)
        for (double v = r.lo[b]; v <= r.hi[b] + 1e-9; v += kStep) {
          Eigen::Vector3d u;
          u[r.axis] = r.c;
          u[a] = std::clamp (s + jitter (random), r.lo[a], r.hi[a]);
          u[b] = std::clamp (v + jitter (random), r.lo[b], r.hi[b]);
          const double e = gauss (random);
          if (drop (j, u))
            continue;
          Eigen::Vector3d n = Eigen::Vector3d::Zero ();
          n[r.axis] = 1.0;
          u += e * n;
          const Eigen::Vector3d p = t.topLeftCorner<3, 3> () * u + t.topRightCorner<3, 1> ();
          const Eigen::Vector3d m = (t.topLeftCorner<3, 3> () * n).normalized ();
          pcl::PointNormal point;
          point.x = static_cast<float> (p.x ());
          point.y = static_cast<float> (p.y ());
          point.z = static_cast<float> (p.z ());
          point.normal_x = static_cast<float> (m.x ());
          point.normal_y = static_cast<float> (m.y ());
          point.normal_z = static_cast<float> (m.z ());
          instance.point_indices.push_back (static_cast<int> (scene.cloud->size ()));
          scene.cloud->push_back (point);
        }
    }
    instance.num_points = instance.point_indices.size ();
    set.instances.push_back (instance);
    // Clutter between the instances: no instance owns it.
    std::uniform_real_distribution<double> box (0.0, 1.0);
    for (int k = 0; k < 30; ++k) {
      pcl::PointNormal point;
      point.x = static_cast<float> (1.5 * (j % 4) + 1.1 + 0.3 * box (random));
      point.y = static_cast<float> (-0.5 * box (random));
      point.z = static_cast<float> (1.5 * (j / 4) + box (random));
      point.normal_x = point.normal_y = point.normal_z = 0.0f;
      scene.clutter.push_back (static_cast<int> (scene.cloud->size ()));
      scene.cloud->push_back (point);
    }
  }
  pcl::PointNormal nan_point;
  nan_point.x = nan_point.y = nan_point.z = std::numeric_limits<float>::quiet_NaN ();
  scene.clutter.push_back (static_cast<int> (scene.cloud->size ()));
  scene.cloud->push_back (nan_point);
  scene.cloud->width = static_cast<std::uint32_t> (scene.cloud->size ());
  scene.cloud->height = 1;
  scene.cloud->is_dense = false;
  scene.symmetry.instance_sets.push_back (set);
  scene.symmetry.num_input_points = scene.cloud->size ();
  return scene;
}

Synthetic
makeScene ()
{
  return makeScene ([] (int, const Eigen::Vector3d&) { return false; });
}

/** Distances to the true surface of the instance points of \a cloud (urshape frame). */
template <typename PointT>
std::vector<double>
surfaceDistances (const pcl::PointCloud<PointT>& cloud, const pcl_symmetry::SymmetrySet& symmetry,
                  const std::vector<std::uint8_t>* is_new = nullptr, int only_instance = 0)
{
  std::vector<double> distances;
  for (const auto& instance : symmetry.instance_sets[0].instances) {
    if (only_instance != 0 && instance.id != only_instance)
      continue;
    const Eigen::Matrix4d inverse = instance.transform.inverse ();
    for (int i : instance.point_indices) {
      if (is_new && !(*is_new)[static_cast<std::size_t> (i)])
        continue;
      const PointT& p = cloud[static_cast<std::size_t> (i)];
      const Eigen::Vector3d u = inverse.topLeftCorner<3, 3> () *
                                    Eigen::Vector3d (p.x, p.y, p.z) +
                                inverse.topRightCorner<3, 1> ();
      distances.push_back (distanceToShape (u));
    }
  }
  return distances;
}

double
rms (const std::vector<double>& values)
{
  double sum = 0.0;
  for (double v : values)
    sum += v * v;
  return values.empty () ? 0.0 : std::sqrt (sum / static_cast<double> (values.size ()));
}

template <typename PointT = pcl::PointNormal>
ReconstructionResult<PointT>
reconstruct (const Synthetic& scene, ReconstructionMode mode, double min_support = 0.3)
{
  // (min_support < 0: the library's default)
  typename pcl::PointCloud<PointT>::Ptr cloud (new pcl::PointCloud<PointT>);
  pcl::copyPointCloud (*scene.cloud, *cloud);
  SymmetricReconstruction<PointT> reconstruction;
  reconstruction.setInputCloud (cloud);
  reconstruction.setSymmetrySet (scene.symmetry);
  reconstruction.setMode (mode);
  if (min_support >= 0.0)
    reconstruction.setMinSupport (min_support);
  return reconstruction.reconstruct ();
}

/** Share of the true samples of \a region (urshape points) of instance \a j that have an
  * output point of that instance within \a reach. */
template <typename PointT>
double
coverage (const ReconstructionResult<PointT>& result, int j,
          const std::vector<Eigen::Vector3d>& region, double reach)
{
  const auto& instance = result.symmetry.instance_sets[0].instances[static_cast<std::size_t> (j)];
  std::vector<Eigen::Vector3f> points;
  for (int i : instance.point_indices)
    points.push_back ((*result.cloud)[static_cast<std::size_t> (i)].getVector3fMap ());
  const pcl_symmetry::PointKdTree tree (points);
  std::size_t covered = 0;
  std::vector<pcl_symmetry::PointKdTree::Match> found;
  for (const Eigen::Vector3d& u : region) {
    const Eigen::Matrix4d& t = instance.transform;
    const Eigen::Vector3d p = t.block (0, 0, 3, 3) * u + t.block (0, 3, 3, 1);
    if (tree.nearestKSearch (p.cast<float> (), 1, found) == 1 &&
        found[0].second <= reach * reach)
      ++covered;
  }
  return region.empty () ? 0.0 : static_cast<double> (covered) / static_cast<double> (region.size ());
}

/** Noise-free samples (1 cm) of rectangle \a r of the shape inside \a keep. */
template <typename Keep>
std::vector<Eigen::Vector3d>
trueSamples (const Rect& r, Keep keep)
{
  std::vector<Eigen::Vector3d> samples;
  const int a = (r.axis + 1) % 3, b = (r.axis + 2) % 3;
  for (double s = r.lo[a]; s <= r.hi[a] + 1e-9; s += 0.01)
    for (double v = r.lo[b]; v <= r.hi[b] + 1e-9; v += 0.01) {
      Eigen::Vector3d u;
      u[r.axis] = r.c;
      u[a] = s;
      u[b] = v;
      if (keep (u))
        samples.push_back (u);
    }
  return samples;
}

bool
inHole (const Eigen::Vector3d& u)
{
  return std::abs (u.y ()) < 1e-9 && std::hypot (u.x () - 0.4, u.z () - 0.55) < 0.15;
}

/** Distance from \a u to the union of \a rects. */
double
distanceToRects (const std::vector<Rect>& rects, const Eigen::Vector3d& u)
{
  double best = std::numeric_limits<double>::infinity ();
  for (const Rect& r : rects) {
    Eigen::Vector3d q = u.cwiseMax (r.lo).cwiseMin (r.hi);
    q[r.axis] = r.c;
    best = std::min (best, (u - q).norm ());
  }
  return best;
}

/** A window frame corner, as the facade's (metres): the frame front y = 0 (x from 0 to 0.3),
  * stepped 1.3 cm forward for x > 0.15 (riser x = 0.15), and the reveal x = 0 going 8 cm back
  * (y from 0 to 0.08): a convex right-angle edge and a step, 50 cm tall. */
const std::vector<Rect>&
frameCorner ()
{
  static const std::vector<Rect> rects{
      {1, 0.0, {0.0, 0.0, 0.0}, {0.15, 0.0, 0.5}},        // front
      {1, -0.013, {0.15, -0.013, 0.0}, {0.3, -0.013, 0.5}}, // front, stepped forward
      {0, 0.15, {0.15, -0.013, 0.0}, {0.15, 0.0, 0.5}},   // riser of the step
      {0, 0.0, {0.0, 0.0, 0.0}, {0.0, 0.08, 0.5}}};       // reveal
  return rects;
}

/** Samples of \a rects on a jittered grid of \a step (one sample anywhere in each cell), with
  * Gaussian noise \a noise along the normal; \a keep (u) says which to keep. */
template <typename Keep>
std::vector<Eigen::Vector3d>
noisySamples (const std::vector<Rect>& rects, double step, double noise, std::mt19937& random,
              Keep keep)
{
  std::normal_distribution<double> gauss (0.0, noise);
  std::uniform_real_distribution<double> unit (0.0, 1.0);
  std::vector<Eigen::Vector3d> samples;
  for (const Rect& r : rects) {
    const int a = (r.axis + 1) % 3, b = (r.axis + 2) % 3;
    const int na = std::max (1, static_cast<int> (std::round ((r.hi[a] - r.lo[a]) / step)));
    const int nb = std::max (1, static_cast<int> (std::round ((r.hi[b] - r.lo[b]) / step)));
    for (int i = 0; i < na; ++i)
      for (int k = 0; k < nb; ++k) {
        Eigen::Vector3d u;
        u[r.axis] = r.c + gauss (random);
        u[a] = r.lo[a] + (i + unit (random)) * (r.hi[a] - r.lo[a]) / na;
        u[b] = r.lo[b] + (k + unit (random)) * (r.hi[b] - r.lo[b]) / nb;
        if (keep (u))
          samples.push_back (u);
      }
  }
  return samples;
}

} // namespace

TEST (CoOccurrence, CountsInstancesWithinRadius)
{
  const std::vector<Eigen::Vector3f> points{
      {0, 0, 0}, {0.01f, 0, 0}, {0, 0.01f, 0}, {1, 1, 1}, {0.02f, 0, 0}};
  const std::vector<int> instance_of{0, 1, 2, 0, 0};
  const std::vector<int> counts = pcl_symmetry::countCoOccurrence (points, instance_of, 3, 0.015);
  // (0.01, 0, 0) and (0, 0.01, 0) are 0.0141 apart: within the radius.
  EXPECT_EQ (counts, (std::vector<int>{3, 3, 3, 1, 2}));
  EXPECT_THROW (pcl_symmetry::countCoOccurrence (points, instance_of, 3, 0.0),
                std::invalid_argument);
  EXPECT_THROW (pcl_symmetry::countCoOccurrence (points, {0, 1, 2, 3, 0}, 3, 0.1),
                std::invalid_argument);
}

TEST (SurfaceProjection, ProjectsNoisyPlanePointsOntoThePlaneAndKeepsAnEdge)
{
  // Two faces of a 90 degree edge along the y axis (z = 0 for x < 0, x = 0 for z > 0).
  std::mt19937 random (3);
  std::normal_distribution<double> gauss (0.0, 0.002);
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i < 60; ++i)
    for (int k = 0; k < 60; ++k) {
      const float a = -0.3f + 0.005f * static_cast<float> (i);
      const float y = -0.15f + 0.005f * static_cast<float> (k);
      if (a < 0.0f)
        points.emplace_back (a, y, static_cast<float> (gauss (random)));
      else
        points.emplace_back (static_cast<float> (gauss (random)), y, a);
    }
  const pcl_symmetry::PointKdTree tree (points);
  pcl_symmetry::SurfaceProjectionOptions options;
  options.radius = 0.04;
  options.residual_scale = 0.005;
  const std::vector<Eigen::Vector3f> queries{{-0.1f, 0.0f, 0.004f}, {-0.01f, 0.0f, 0.003f}};
  const auto samples = pcl_symmetry::projectOntoSurface (tree, queries, options);
  ASSERT_TRUE (samples[0].valid && samples[1].valid);
  EXPECT_NEAR (samples[0].point.z (), 0.0, 0.0015);
  EXPECT_NEAR (std::abs (samples[0].normal.z ()), 1.0, 0.01);
  // 1 cm from the edge, with the 4 cm radius reaching over it: still on the face.
  EXPECT_NEAR (samples[1].point.z (), 0.0, 0.002);
  EXPECT_NEAR (pcl_symmetry::estimateSurfaceNoise (tree), 0.002, 0.0008);
  options.radius = 0.0;
  EXPECT_THROW (pcl_symmetry::projectOntoSurface (tree, queries, options), std::invalid_argument);
}

TEST (SymmetricReconstruction, DenoisingDividesTheNoiseBySqrtNOverTwo)
{
  const Synthetic scene = makeScene ();
  const auto result = reconstruct (scene, ReconstructionMode::denoise);
  ASSERT_TRUE (result.success);
  const double before = rms (surfaceDistances (*scene.cloud, scene.symmetry));
  const double after = rms (surfaceDistances (*result.cloud, result.symmetry));
  EXPECT_NEAR (before, kNoise, 0.0005);
  EXPECT_LE (after, before / (std::sqrt (static_cast<double> (kInstances)) / 2.0))
      << "before " << before << " after " << after;
  // Same points: nothing dropped on this clean input, nothing new.
  EXPECT_EQ (result.num_outliers, 0u);
  EXPECT_EQ (result.cloud->size (), scene.cloud->size ());
  EXPECT_EQ (result.num_new, 0u);
  ASSERT_EQ (result.noise.size (), 1u);
  EXPECT_NEAR (result.noise[0], kNoise, 0.001);
}

TEST (SymmetricReconstruction, FillsACutHole)
{
  const int holed = 5; // not mirrored
  const Synthetic scene =
      makeScene ([&] (int j, const Eigen::Vector3d& u) { return j == holed && inHole (u); });
  const auto result = reconstruct (scene, ReconstructionMode::fill);
  ASSERT_TRUE (result.success);
  const std::vector<Eigen::Vector3d> hole = trueSamples (shape ()[0], inHole);
  ASSERT_GT (hole.size (), 100u);
  const double s0 = result.input_spacing;
  EXPECT_GE (coverage (result, holed, hole, 2.0 * s0), 0.9);
  // The new points of the holed instance lie on the true surface (within 3 x the noise).
  const std::vector<double> fresh =
      surfaceDistances (*result.cloud, result.symmetry, &result.is_new, holed + 1);
  ASSERT_GT (fresh.size (), 20u);
  EXPECT_LE (*std::max_element (fresh.begin (), fresh.end ()), 3.0 * kNoise);
  // Every output point knows its instance; new points are flagged and have no source.
  ASSERT_EQ (result.instance_ids.size (), result.cloud->size ());
  ASSERT_EQ (result.is_new.size (), result.cloud->size ());
  std::size_t flagged = 0;
  for (std::size_t i = 0; i < result.cloud->size (); ++i)
    if (result.is_new[i]) {
      ++flagged;
      EXPECT_EQ (result.source_indices[i], -1);
      EXPECT_NE (result.instance_ids[i], 0u);
    }
  EXPECT_EQ (flagged, result.num_new);
}

TEST (SurfaceProjection, APointNearAnEdgeStaysOnItsOwnSparseFace)
{
  // The kept points within 7 cm of a point of the reveal of window_a on the generated facade at
  // 250k points (bench_reconstruction; urshape frame shifted by (-2.2, -0.12, -4.45), rounded
  // to 0.1 mm): the reveal x = 0 (y < 0, seen at a grazing angle: sparse, little noise along
  // its normal) and the frame front y = 0 (x > 0) meet in a convex edge. The query, 1.1 mm
  // off the reveal and 1.8 cm from the edge, has points of both faces among its 16 nearest:
  // both first starts fitted a bevel between the faces, and the point went 1.16 cm into it.
  const std::vector<Eigen::Vector3f> points{
      {-0.0006f, -0.0719f, -0.0078f},
      {0.0011f, -0.0183f, 0.0033f},
      {0.0241f, -0.0015f, 0.0041f},
      {-0.0002f, -0.0726f, 0.0218f},
      {0.0f, -0.0164f, 0.0339f},
      {0.0215f, 0.0031f, 0.0354f},
      {0.0578f, -0.0036f, 0.0295f},
      {0.0004f, -0.0171f, 0.0637f},
      {0.0251f, -0.0033f, 0.0636f},
      {-0.0004f, -0.0487f, -0.0039f},
      {0.0146f, 0.0005f, 0.0085f},
      {0.0407f, -0.001f, 0.0066f},
      {0.0657f, 0.002f, 0.0059f},
      {0.0004f, -0.0521f, 0.0221f},
      {0.0154f, -0.0033f, 0.0345f},
      {0.0408f, -0.0019f, 0.0334f},
      {-0.0003f, -0.0492f, 0.0499f},
      {0.014f, 0.0035f, 0.0635f},
      {0.0209f, -0.0007f, 0.0246f},
      {0.0461f, 0.0006f, 0.026f},
      {0.0209f, -0.0001f, 0.0516f},
      {0.046f, -0.0001f, 0.0526f},
      {-0.0008f, -0.0716f, 0.0213f},
      {0.0016f, -0.0576f, 0.0397f},
      {0.0212f, 0.002f, 0.0609f}};
  const auto distance_to_corner = [] (const Eigen::Vector3f& p) {
    const double reveal = std::hypot (p.x (), std::max (0.0f, p.y ()));
    const double front = std::hypot (p.y (), std::min (0.0f, p.x ()));
    return std::min (reveal, front);
  };
  const double noise = 0.0023; // the bench's estimate for window_a at 250k points
  const pcl_symmetry::PointKdTree tree (points);
  pcl_symmetry::SurfaceProjectionOptions options;
  options.radius = 0.055; // 2 x the input spacing
  options.residual_scale = 2.5 * noise;
  const Eigen::Vector3f& query = points[1];
  ASSERT_LT (distance_to_corner (query), 0.0015);
  const auto samples = pcl_symmetry::projectOntoSurface (tree, {query}, options);
  ASSERT_TRUE (samples[0].valid);
  EXPECT_LE (distance_to_corner (samples[0].point), 3.0 * noise)
      << samples[0].point.transpose ();
  EXPECT_LT (std::abs (samples[0].point.x ()), 3.0 * noise) << "on the reveal";
}

TEST (SymmetricReconstruction, FillPutsNoPointBetweenTheFacesOfAnEdgeOrAStep)
{
  // 8 instances of the frame corner (2.75 cm spacing, 3 mm noise), each missing a different
  // 12 cm band of height: the fill takes it from the others, and no new point may lie between
  // the faces (farther than 3 x the noise from the true surface).
  constexpr double kSpacing = 0.0275;
  constexpr int kCorners = 8;
  std::mt19937 random (5);
  Synthetic scene;
  pcl_symmetry::InstanceSet set;
  set.id = 1;
  set.name = "corner";
  const auto in_band = [] (int j, const Eigen::Vector3d& u) {
    const double low = 0.05 + 0.04 * j;
    return u.z () >= low && u.z () < low + 0.12;
  };
  for (int j = 0; j < kCorners; ++j) {
    pcl_symmetry::Instance instance;
    instance.id = j + 1;
    instance.transform = Eigen::Matrix4d::Identity ();
    instance.transform (0, 3) = 0.6 * j;
    for (const Eigen::Vector3d& u :
         noisySamples (frameCorner (), kSpacing, kNoise, random,
                       [&] (const Eigen::Vector3d& v) { return !in_band (j, v); })) {
      pcl::PointNormal point;
      point.getVector3fMap () = (u + instance.transform.topRightCorner<3, 1> ()).cast<float> ();
      point.normal_x = point.normal_y = point.normal_z = std::numeric_limits<float>::quiet_NaN ();
      instance.point_indices.push_back (static_cast<int> (scene.cloud->size ()));
      scene.cloud->push_back (point);
    }
    instance.num_points = instance.point_indices.size ();
    set.instances.push_back (instance);
  }
  scene.cloud->width = static_cast<std::uint32_t> (scene.cloud->size ());
  scene.cloud->height = 1;
  scene.symmetry.instance_sets.push_back (set);
  scene.symmetry.num_input_points = scene.cloud->size ();

  const auto result = reconstruct (scene, ReconstructionMode::fill, -1.0);
  ASSERT_TRUE (result.success);
  double worst = 0.0;
  std::size_t fresh = 0;
  for (int j = 0; j < kCorners; ++j) {
    const auto& instance = result.symmetry.instance_sets[0].instances[static_cast<std::size_t> (j)];
    for (int i : instance.point_indices) {
      if (!result.is_new[static_cast<std::size_t> (i)])
        continue;
      const Eigen::Vector3d u = (*result.cloud)[static_cast<std::size_t> (i)].getVector3fMap ().cast<double> () -
                                instance.transform.topRightCorner<3, 1> ();
      worst = std::max (worst, distanceToRects (frameCorner (), u));
      ++fresh;
    }
  }
  // The bands (about 12 / 50 of each instance) came back.
  EXPECT_GE (fresh, static_cast<std::size_t> (kCorners) * 30);
  EXPECT_LE (worst, 3.0 * kNoise) << fresh << " new points";
}

TEST (SymmetricReconstruction, UntouchedPointsStayBitIdentical)
{
  const Synthetic scene = makeScene ();
  for (ReconstructionMode mode :
       {ReconstructionMode::denoise, ReconstructionMode::superres, ReconstructionMode::fill}) {
    const auto result = reconstruct (scene, mode);
    ASSERT_TRUE (result.success) << pcl_symmetry::toString (mode);
    EXPECT_EQ (result.num_untouched, scene.clutter.size ());
    std::vector<int> seen;
    for (std::size_t i = 0; i < result.cloud->size (); ++i)
      if (result.instance_ids[i] == 0) {
        const int source = result.source_indices[i];
        seen.push_back (source);
        ASSERT_GE (source, 0);
        EXPECT_EQ (std::memcmp (&(*result.cloud)[i], &(*scene.cloud)[static_cast<std::size_t> (source)],
                                sizeof (pcl::PointNormal)),
                   0)
            << "point " << source << " changed in mode " << pcl_symmetry::toString (mode);
      }
    EXPECT_EQ (seen, scene.clutter) << "untouched points keep their order";
  }
}

TEST (SymmetricReconstruction, CoOccurrenceDropsAPointSeenInOneInstanceOnly)
{
  Synthetic scene = makeScene ();
  // A stray return 30 cm in front of instance 3's wall: no other instance has anything there.
  auto& instance = scene.symmetry.instance_sets[0].instances[3];
  const Eigen::Vector3d p = instance.transform.topLeftCorner<3, 3> () * Eigen::Vector3d (0.5, -0.3, 0.5) +
                            instance.transform.topRightCorner<3, 1> ();
  pcl::PointNormal stray;
  stray.getVector3fMap () = p.cast<float> ();
  const int stray_index = static_cast<int> (scene.cloud->size ());
  scene.cloud->push_back (stray);
  scene.cloud->width = static_cast<std::uint32_t> (scene.cloud->size ());
  instance.point_indices.push_back (stray_index);
  instance.num_points = instance.point_indices.size ();
  scene.symmetry.num_input_points = scene.cloud->size ();

  const auto result = reconstruct (scene, ReconstructionMode::denoise);
  ASSERT_TRUE (result.success);
  EXPECT_EQ (result.num_outliers, 1u);
  EXPECT_EQ (std::count (result.source_indices.begin (), result.source_indices.end (), stray_index), 0);
  // With the default (0.2: 4 of the 16 instances) and with a share so small that it asks for
  // the point's own instance only (0.05 x 16 < 1), the point must still be seen by another.
  for (const double share : {-1.0, 0.05}) {
    SCOPED_TRACE ("min support " + std::to_string (share));
    const auto small = reconstruct (scene, ReconstructionMode::denoise, share);
    ASSERT_TRUE (small.success);
    EXPECT_EQ (small.num_outliers, 1u);
    EXPECT_EQ (std::count (small.source_indices.begin (), small.source_indices.end (), stray_index), 0);
  }
  // Without the test (support 0) it stays.
  const auto kept = reconstruct (scene, ReconstructionMode::denoise, 0.0);
  ASSERT_TRUE (kept.success);
  EXPECT_EQ (kept.num_outliers, 0u);
  EXPECT_EQ (std::count (kept.source_indices.begin (), kept.source_indices.end (), stray_index), 1);
}

TEST (SymmetricReconstruction, AMirroredInstanceGetsTheMirroredUrshape)
{
  const int mirrored = 14; // column 2: det = -1
  const Eigen::Matrix3d linear = instanceTransform (mirrored).topLeftCorner<3, 3> ();
  ASSERT_LT (linear.determinant (), 0.0);
  const auto on_fin = [] (const Eigen::Vector3d& u) { return std::abs (u.x () - 0.75) < 1e-9 && u.y () < -1e-9; };
  const Synthetic scene =
      makeScene ([&] (int j, const Eigen::Vector3d& u) { return j == mirrored && on_fin (u); });
  const auto result = reconstruct (scene, ReconstructionMode::fill);
  ASSERT_TRUE (result.success);
  // The fin comes back on the mirrored side: at x = tx + 0.25, not tx + 0.75.
  const std::vector<Eigen::Vector3d> fin =
      trueSamples (shape ()[3], [] (const Eigen::Vector3d&) { return true; });
  EXPECT_GE (coverage (result, mirrored, fin, 2.0 * result.input_spacing), 0.9);
  const std::vector<double> fresh =
      surfaceDistances (*result.cloud, result.symmetry, &result.is_new, mirrored + 1);
  ASSERT_GT (fresh.size (), 50u);
  EXPECT_LE (*std::max_element (fresh.begin (), fresh.end ()), 3.0 * kNoise);
  // Their normals are the mirrored fin's: along x.
  const double fin_x = 1.5 * 2 + 1.0 - 0.75;
  std::size_t on_mirrored_fin = 0, along_x = 0;
  for (std::size_t i = 0; i < result.cloud->size (); ++i)
    if (result.is_new[i] && result.instance_ids[i] == static_cast<std::uint32_t> (mirrored + 1) &&
        std::abs ((*result.cloud)[i].x - fin_x) < 3.0 * kNoise && (*result.cloud)[i].y < -0.02f) {
      ++on_mirrored_fin;
      along_x += std::abs ((*result.cloud)[i].normal_x) > 0.95f ? 1 : 0;
    }
  EXPECT_GT (on_mirrored_fin, 50u);
  EXPECT_GE (static_cast<double> (along_x), 0.9 * static_cast<double> (on_mirrored_fin));
}

TEST (SymmetricReconstruction, SuperResolutionRaisesASparseInstanceToTheBestDensity)
{
  std::mt19937 random (11);
  std::uniform_real_distribution<double> keep (0.0, 1.0);
  // Instance 0 keeps a quarter of its samples: twice the spacing.
  const Synthetic scene =
      makeScene ([&] (int j, const Eigen::Vector3d&) { return j == 0 && keep (random) > 0.25; });
  const auto spacing_of = [] (const pcl::PointCloud<pcl::PointNormal>& cloud,
                              const std::vector<int>& indices) {
    std::vector<Eigen::Vector3f> points;
    for (int i : indices)
      points.push_back (cloud[static_cast<std::size_t> (i)].getVector3fMap ());
    return pcl_symmetry::medianPointSpacing (pcl_symmetry::PointKdTree (points));
  };
  const auto& input_instances = scene.symmetry.instance_sets[0].instances;
  const double sparse = spacing_of (*scene.cloud, input_instances[0].point_indices);
  const double best = spacing_of (*scene.cloud, input_instances[1].point_indices);
  ASSERT_GT (sparse, 1.5 * best);
  const auto result = reconstruct (scene, ReconstructionMode::superres);
  ASSERT_TRUE (result.success);
  const auto& output_instances = result.symmetry.instance_sets[0].instances;
  EXPECT_LE (spacing_of (*result.cloud, output_instances[0].point_indices), 1.1 * best);
  EXPECT_GT (output_instances[0].point_indices.size (), 2 * input_instances[0].point_indices.size ());
  EXPECT_LE (result.spacing, 1.05 * best);
  EXPECT_LE (rms (surfaceDistances (*result.cloud, result.symmetry)), kNoise / 2.0);
}

TEST (SymmetricReconstruction, OtherPointTypesKeepTheirFields)
{
  Synthetic scene = makeScene ([] (int j, const Eigen::Vector3d& u) { return j == 5 && inHole (u); });
  pcl::PointCloud<pcl::PointXYZRGB>::Ptr cloud (new pcl::PointCloud<pcl::PointXYZRGB>);
  pcl::copyPointCloud (*scene.cloud, *cloud);
  for (auto& p : *cloud) {
    p.r = 10;
    p.g = 200;
    p.b = 30;
  }
  SymmetricReconstruction<pcl::PointXYZRGB> reconstruction;
  reconstruction.setInputCloud (cloud);
  reconstruction.setSymmetrySet (scene.symmetry);
  reconstruction.setMode (ReconstructionMode::fill);
  const auto result = reconstruction.reconstruct ();
  ASSERT_TRUE (result.success);
  ASSERT_GT (result.num_new, 0u);
  for (std::size_t i = 0; i < result.cloud->size (); ++i)
    EXPECT_EQ ((*result.cloud)[i].g, 200);

  const auto xyz = reconstruct<pcl::PointXYZ> (scene, ReconstructionMode::denoise);
  ASSERT_TRUE (xyz.success);
  EXPECT_LE (rms (surfaceDistances (*xyz.cloud, xyz.symmetry)), kNoise / 2.0);
}

TEST (SymmetricReconstruction, GeneratedFacadeKeepsUninstancedPointsAndReducesNoise)
{
  pcl_symmetry::GenerateOptions options;
  options.num_points = 30000;
  const pcl_symmetry::GeneratedScene scene = pcl_symmetry::generateScene ("facade", options);
  SymmetricReconstruction<pcl::PointNormal> reconstruction;
  reconstruction.setInputCloud (scene.cloud);
  reconstruction.setSymmetrySet (scene.truth);
  const auto result = reconstruction.reconstruct ();
  ASSERT_TRUE (result.success);
  const std::vector<std::uint32_t> labels = scene.truth.labels (scene.cloud->size ());
  std::size_t untouched = 0;
  for (std::uint32_t label : labels)
    untouched += label == 0 ? 1 : 0;
  EXPECT_EQ (result.num_untouched, untouched);
  for (std::size_t i = 0; i < result.cloud->size (); ++i) {
    if (result.instance_ids[i] == 0) {
      ASSERT_EQ (std::memcmp (&(*result.cloud)[i],
                              &(*scene.cloud)[static_cast<std::size_t> (result.source_indices[i])],
                              sizeof (pcl::PointNormal)),
                 0);
    }
  }
  EXPECT_EQ (result.cloud->size (), scene.cloud->size () - result.num_outliers);
  // The instance points move by about the noise (3 mm range noise), not by a spacing.
  std::vector<double> moved;
  for (std::size_t i = 0; i < result.cloud->size (); ++i)
    if (result.instance_ids[i] != 0) {
      const auto& q = (*scene.cloud)[static_cast<std::size_t> (result.source_indices[i])];
      moved.push_back (((*result.cloud)[i].getVector3fMap () - q.getVector3fMap ()).norm ());
    }
  ASSERT_GT (moved.size (), 0u);
  std::nth_element (moved.begin (), moved.begin () + static_cast<long> (moved.size () / 2), moved.end ());
  EXPECT_LT (moved[moved.size () / 2], 0.006);
  EXPECT_GT (moved[moved.size () / 2], 0.0005);
}

TEST (SymmetricReconstruction, BadInputGivesTheDocumentedError)
{
  const Synthetic scene = makeScene ();
  SymmetricReconstruction<pcl::PointNormal> reconstruction;
  // No input cloud.
  EXPECT_FALSE (reconstruction.reconstruct ().success);
  // Empty cloud.
  reconstruction.setInputCloud (pcl::PointCloud<pcl::PointNormal>::Ptr (new pcl::PointCloud<pcl::PointNormal>));
  reconstruction.setSymmetrySet (scene.symmetry);
  EXPECT_FALSE (reconstruction.reconstruct ().success);
  // No symmetry.
  reconstruction.setInputCloud (scene.cloud);
  reconstruction.setSymmetrySet (pcl_symmetry::SymmetrySet ());
  const auto none = reconstruction.reconstruct ();
  EXPECT_FALSE (none.success);
  EXPECT_TRUE (none.cloud && none.cloud->empty ());
  EXPECT_TRUE (none.instance_ids.empty ());
  // Indices beyond the cloud.
  pcl_symmetry::SymmetrySet beyond = scene.symmetry;
  beyond.instance_sets[0].instances[2].point_indices.push_back (static_cast<int> (scene.cloud->size ()) + 5);
  reconstruction.setSymmetrySet (beyond);
  EXPECT_FALSE (reconstruction.reconstruct ().success);
  // A singular transform.
  pcl_symmetry::SymmetrySet singular = scene.symmetry;
  singular.instance_sets[0].instances[1].transform.topLeftCorner<3, 3> ().setZero ();
  reconstruction.setSymmetrySet (singular);
  EXPECT_FALSE (reconstruction.reconstruct ().success);
  // Impossible parameters throw ParameterError, and leave the setting as it was.
  EXPECT_THROW (reconstruction.setSpacing (0.0), pcl_symmetry::ParameterError);
  EXPECT_THROW (reconstruction.setSpacing (-0.01), pcl_symmetry::ParameterError);
  EXPECT_THROW (reconstruction.setSpacing (std::numeric_limits<double>::quiet_NaN ()),
                pcl_symmetry::ParameterError);
  EXPECT_DOUBLE_EQ (reconstruction.getSpacing (), 0.0);
  EXPECT_THROW (reconstruction.setSupportRadius (0.0), pcl_symmetry::ParameterError);
  EXPECT_THROW (reconstruction.setSearchRadius (-1.0), pcl_symmetry::ParameterError);
  EXPECT_THROW (reconstruction.setHoleRadius (0.0), pcl_symmetry::ParameterError);
  EXPECT_THROW (reconstruction.setMinSupport (1.5), pcl_symmetry::ParameterError);
  EXPECT_THROW (reconstruction.setPolynomialOrder (3), pcl_symmetry::ParameterError);
  reconstruction.setSpacing (0.01);
  EXPECT_DOUBLE_EQ (reconstruction.getSpacing (), 0.01);
}

