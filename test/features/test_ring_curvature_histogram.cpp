#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/features/ring_curvature_histogram.h>
#include <pcl_symmetry/generation/generate_scene.h>

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/kdtree/impl/kdtree_flann.hpp> // KdTreeFLANN<RingCurvatureSignature56> is ours to build
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace {

using Cloud = pcl::PointCloud<pcl::PointNormal>;
using Descriptors = pcl::PointCloud<pcl_symmetry::RingCurvatureSignature56>;
using Rch = pcl_symmetry::RingCurvatureHistogram<pcl::PointNormal, pcl::PointNormal>;
constexpr int kSize = pcl_symmetry::RingCurvatureSignature56::descriptorSize ();

constexpr float kEps = 0.2f;           // the keypoint scale of every synthetic shape, metres
constexpr double kDensity = 40000.0;   // points per square metre (about 5000 in N(k))
constexpr double kPi = 3.14159265358979323846;

/** A surface sampler: a uniformly random point near the keypoint (at the origin) with its
  * unit normal, from two uniform numbers in [0, 1). */
using Sampler = std::function<void (double, double, Eigen::Vector3d&, Eigen::Vector3d&)>;

struct Shape
{
  std::string name;
  double area; // of the sampled region, square metres
  Sampler sample;
};

/** Shapes with the keypoint at the origin, normals outward (or up), sampled within 1.5 eps. */
std::vector<Shape>
shapes ()
{
  const double half = 1.5 * kEps;
  std::vector<Shape> result;
  result.push_back ({"plane", 4 * half * half, [half] (double a, double b, Eigen::Vector3d& p,
                                                        Eigen::Vector3d& n) {
                       p = {(2 * a - 1) * half, (2 * b - 1) * half, 0};
                       n = {0, 0, 1};
                     }});
  for (const double radius : {0.15, 0.4}) {
    // The whole sphere through the origin, centre at (0, 0, -R), outward normals.
    result.push_back ({"sphere " + std::to_string (radius), 4 * kPi * radius * radius,
                       [radius] (double a, double b, Eigen::Vector3d& p, Eigen::Vector3d& n) {
                         const double z = 1 - 2 * a, phi = 2 * kPi * b;
                         const double s = std::sqrt (std::max (0.0, 1 - z * z));
                         n = {s * std::cos (phi), s * std::sin (phi), z};
                         p = radius * n - Eigen::Vector3d (0, 0, radius);
                       }});
  }
  for (const double radius : {0.15, 0.4}) {
    // Cylinder along x through the origin, axis at (y, z) = (0, -R).
    result.push_back ({"cylinder " + std::to_string (radius), 2 * kPi * radius * 2 * half,
                       [radius, half] (double a, double b, Eigen::Vector3d& p, Eigen::Vector3d& n) {
                         const double phi = 2 * kPi * b;
                         n = {0, std::sin (phi), std::cos (phi)};
                         p = {(2 * a - 1) * half, radius * n.y (), radius * n.z () - radius};
                       }});
  }
  // The three faces x = 0, y = 0, z = 0 of the cube [-2 eps, 0]^3 around its corner.
  result.push_back ({"corner", 3 * half * half, [half] (double a, double b, Eigen::Vector3d& p,
                                                         Eigen::Vector3d& n) {
                       const int face = std::min (2, static_cast<int> (a * 3));
                       const double u = -(a * 3 - face) * half, v = -b * half;
                       p = Eigen::Vector3d::Zero ();
                       n = Eigen::Vector3d::Zero ();
                       p[(face + 1) % 3] = u;
                       p[(face + 2) % 3] = v;
                       n[face] = 1;
                     }});
  // The edge between faces z = 0 and y = 0 of a box below them.
  result.push_back ({"edge", 2 * half * 2 * half, [half] (double a, double b, Eigen::Vector3d& p,
                                                           Eigen::Vector3d& n) {
                       const bool top = a < 0.5;
                       const double u = (2 * b - 1) * half, v = -(top ? 2 * a : 2 * a - 1) * half;
                       p = top ? Eigen::Vector3d (u, v, 0) : Eigen::Vector3d (u, 0, v);
                       n = top ? Eigen::Vector3d (0, 0, 1) : Eigen::Vector3d (0, 1, 0);
                     }});
  // A Gaussian bump of height 0.05 m and width 0.08 m on a plane (area ~ the plane's).
  result.push_back ({"bump", 4 * half * half, [half] (double a, double b, Eigen::Vector3d& p,
                                                       Eigen::Vector3d& n) {
                       const double x = (2 * a - 1) * half, y = (2 * b - 1) * half;
                       const double height = 0.05, width = 0.08;
                       const double z = height * std::exp (-(x * x + y * y) / (2 * width * width));
                       p = {x, y, z};
                       n = Eigen::Vector3d (x * z / (width * width), y * z / (width * width), 1)
                               .normalized ();
                     }});
  return result;
}

/** \a shape sampled at \a density points per square metre (point 0 is the keypoint at the
  * origin, with the shape's normal there), moved by \a motion (points and normals). */
Cloud::Ptr
sampleShape (const Shape& shape, double density, std::uint32_t seed,
             const Eigen::Matrix4d& motion = Eigen::Matrix4d::Identity ())
{
  std::mt19937 random (seed);
  std::uniform_real_distribution<double> uniform (0.0, 1.0);
  const int count = static_cast<int> (shape.area * density);
  Cloud::Ptr cloud (new Cloud);
  const Eigen::Matrix3d rotation = motion.topLeftCorner<3, 3> ();
  auto push = [&] (const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
    const Eigen::Vector3d q = rotation * p + motion.topRightCorner<3, 1> ();
    const Eigen::Vector3d m = rotation * n;
    pcl::PointNormal point;
    point.getVector3fMap () = q.cast<float> ();
    point.getNormalVector3fMap () = m.cast<float> ();
    point.curvature = 0.0f;
    cloud->push_back (point);
  };
  // The keypoint: the limit of the shape's normals at the origin.
  Eigen::Vector3d p0, n0;
  if (shape.name == "corner")
    n0 = Eigen::Vector3d (1, 1, 1).normalized ();
  else if (shape.name == "edge")
    n0 = Eigen::Vector3d (0, 1, 1).normalized ();
  else
    n0 = Eigen::Vector3d (0, 0, 1);
  push (Eigen::Vector3d::Zero (), n0);
  for (int i = 0; i < count; ++i) {
    Eigen::Vector3d p, n;
    shape.sample (uniform (random), uniform (random), p, n);
    push (p, n);
  }
  return cloud;
}

/** A random rotation (det +1, or det -1 when \a mirror) and translation. */
Eigen::Matrix4d
randomMotion (std::uint32_t seed, bool mirror)
{
  std::mt19937 random (seed);
  std::normal_distribution<double> gauss;
  const Eigen::Quaterniond q (gauss (random), gauss (random), gauss (random), gauss (random));
  Eigen::Matrix4d motion = Eigen::Matrix4d::Identity ();
  motion.topLeftCorner<3, 3> () = q.normalized ().toRotationMatrix ();
  if (mirror)
    motion.topLeftCorner<3, 3> () *= Eigen::Vector3d (1, -1, 1).asDiagonal ();
  motion.topRightCorner<3, 1> () = Eigen::Vector3d (gauss (random), gauss (random), gauss (random));
  return motion;
}

/** The descriptor of point 0 of \a cloud at scale \a eps. */
pcl_symmetry::RingCurvatureSignature56
describeKeypoint (const Cloud::ConstPtr& cloud, float eps = kEps)
{
  Rch rch;
  rch.setInputCloud (cloud);
  rch.setInputNormals (cloud);
  rch.setIndices (pcl::IndicesPtr (new pcl::Indices{0}));
  rch.setScales ({eps});
  Descriptors out;
  rch.compute (out);
  EXPECT_EQ (out.size (), 1u);
  return out.empty () ? pcl_symmetry::RingCurvatureSignature56 () : out[0];
}

bool
allNaN (const pcl_symmetry::RingCurvatureSignature56& d)
{
  for (const float v : d.histogram)
    if (!std::isnan (v))
      return false;
  return true;
}

void
expectNormalised (const pcl_symmetry::RingCurvatureSignature56& d)
{
  for (int ring = 0; ring < pcl_symmetry::kRingCurvatureRings; ++ring) {
    float sum = 0.0f;
    for (int cell = 0; cell < pcl_symmetry::kRingCurvatureCells; ++cell) {
      const float v = d.histogram[ring * pcl_symmetry::kRingCurvatureCells + cell];
      EXPECT_GE (v, 0.0f);
      sum += v * v;
    }
    EXPECT_NEAR (sum, 1.0f, 1e-4f) << "ring " << ring;
  }
}

/** The soft bins (weights per bin of one axis) of a dimensionless curvature c. */
std::vector<float>
axisBins (float c)
{
  constexpr int kBins = pcl_symmetry::kRingCurvatureBins;
  std::vector<float> bins (kBins, 0.0f);
  const float s = (pcl_symmetry::ringCurvatureCoordinate (c) + 1.0f) * 0.5f * kBins - 0.5f;
  if (s <= 0.0f)
    bins[0] = 1.0f;
  else if (s >= kBins - 1)
    bins[kBins - 1] = 1.0f;
  else {
    const int low = static_cast<int> (std::floor (s));
    bins[low] = 1.0f - (s - low);
    bins[low + 1] = s - low;
  }
  return bins;
}

/** The expected stored cells (square roots of shares) of one ring whose samples all have
  * dimensionless principal curvatures (c_max, c_min). */
std::vector<float>
ringCells (float c_max, float c_min)
{
  constexpr int kBins = pcl_symmetry::kRingCurvatureBins;
  const std::vector<float> a = axisBins (c_max), b = axisBins (c_min);
  std::vector<float> cells (pcl_symmetry::kRingCurvatureCells, 0.0f);
  for (int i = 0; i < kBins; ++i)
    for (int j = 0; j < kBins; ++j)
      cells[pcl_symmetry::ringCurvatureCellIndex (0, std::max (i, j), std::min (i, j))] += a[i] * b[j];
  for (float& v : cells)
    v = std::sqrt (v);
  return cells;
}

// ---------------------------------------------------------------------------------------------

TEST (RingCurvatureBinning, SoftBinsAndNormalisation)
{
  using pcl_symmetry::ringCurvatureCellIndex;
  pcl_symmetry::RingCurvatureAccumulator accumulator;
  EXPECT_FALSE (accumulator.add (-0.1f, 0.0f, 0.0f)); // not a squared distance
  EXPECT_FALSE (accumulator.add (2.0f, 0.0f, 0.0f));  // outside N(k)
  EXPECT_FALSE (accumulator.add (0.5f, std::numeric_limits<float>::quiet_NaN (), 0.0f));
  // Ring 0 whole (u <= 1/4: at or inside ring 0's centre), flat: bin 3 on both axes.
  EXPECT_TRUE (accumulator.add (0.1f, 0.0f, 0.0f));
  // Ring 0 whole, an edge-like sample clamped into (bin 6, bin 3); given in the wrong order.
  EXPECT_TRUE (accumulator.add (0.2f, 0.0f, 1e6f));
  // u = 1/2: halfway between the ring centres, so half a sample in each ring; a concave
  // corner, (bin 0, bin 0).
  EXPECT_TRUE (accumulator.add (0.5f, -1e6f, -1e6f));
  // Ring 1 whole (u >= 3/4; the outer edge belongs to it), a sphere of radius eps:
  // c = 1, t = 1/2, s = 4.75 on both axes.
  EXPECT_TRUE (accumulator.add (1.0f, 1.0f, 1.0f));
  EXPECT_EQ (accumulator.count (), 4);
  pcl_symmetry::RingCurvatureSignature56 d;
  accumulator.finish (d);
  // Ring 0 has weight 2.5: 1 flat, 1 edge, 0.5 corner.
  EXPECT_FLOAT_EQ (d.histogram[ringCurvatureCellIndex (0, 3, 3)], std::sqrt (1.0f / 2.5f));
  EXPECT_FLOAT_EQ (d.histogram[ringCurvatureCellIndex (0, 6, 3)], std::sqrt (1.0f / 2.5f));
  EXPECT_FLOAT_EQ (d.histogram[ringCurvatureCellIndex (0, 0, 0)], std::sqrt (0.5f / 2.5f));
  // Ring 1 has weight 1.5: 0.5 corner, 1 sphere split over (4, 4), (5, 4) + (4, 5), (5, 5).
  EXPECT_FLOAT_EQ (d.histogram[ringCurvatureCellIndex (1, 0, 0)], std::sqrt (0.5f / 1.5f));
  EXPECT_NEAR (d.histogram[ringCurvatureCellIndex (1, 4, 4)], std::sqrt (0.0625f / 1.5f), 1e-5f);
  EXPECT_NEAR (d.histogram[ringCurvatureCellIndex (1, 5, 4)], std::sqrt (0.375f / 1.5f), 1e-5f);
  EXPECT_NEAR (d.histogram[ringCurvatureCellIndex (1, 5, 5)], std::sqrt (0.5625f / 1.5f), 1e-5f);
  expectNormalised (d);

  // An empty ring is all zeros.
  accumulator.reset ();
  EXPECT_EQ (accumulator.count (), 0);
  EXPECT_TRUE (accumulator.add (0.0f, 0.0f, 0.0f));
  accumulator.finish (d);
  for (int cell = 0; cell < pcl_symmetry::kRingCurvatureCells; ++cell)
    EXPECT_EQ (d.histogram[ringCurvatureCellIndex (1, 0, 0) + cell], 0.0f);
  EXPECT_FLOAT_EQ (d.histogram[ringCurvatureCellIndex (0, 3, 3)], 1.0f);
}

/** Fit the principal curvatures at \a p from the exact surface (\a surface: point and normal
  * of parameters a, b) sampled on a small ring of neighbours around it. */
bool
fitOn (const std::function<void (double, double, Eigen::Vector3d&, Eigen::Vector3d&)>& surface,
       const Eigen::Matrix3d& rotation, float& kappa_max, float& kappa_min)
{
  Eigen::Vector3d p, n;
  surface (0.0, 0.0, p, n);
  pcl_symmetry::ShapeOperatorFit fit ((rotation * n).cast<float> ());
  for (int i = 0; i < 12; ++i) {
    const double angle = 2 * kPi * i / 12, r = 0.01 * (1 + i % 3);
    Eigen::Vector3d q, m;
    surface (r * std::cos (angle), r * std::sin (angle), q, m);
    fit.add ((rotation * (q - p)).cast<float> (), (rotation * m).cast<float> ());
  }
  return fit.solve (kappa_max, kappa_min);
}

TEST (RingCurvatureBinning, ShapeOperatorFitKnownValues)
{
  const double radius = 0.5;
  const auto sphere = [radius] (double a, double b, Eigen::Vector3d& p, Eigen::Vector3d& n) {
    // Parameters a, b: tangent offsets at the north pole.
    n = Eigen::Vector3d (a, b, std::sqrt (std::max (0.0, radius * radius - a * a - b * b))) / radius;
    p = radius * n;
  };
  const auto inward = [&sphere] (double a, double b, Eigen::Vector3d& p, Eigen::Vector3d& n) {
    sphere (a, b, p, n);
    n = -n;
  };
  const auto cylinder = [radius] (double a, double b, Eigen::Vector3d& p, Eigen::Vector3d& n) {
    n = Eigen::Vector3d (0, b, std::sqrt (radius * radius - b * b)) / radius;
    p = radius * n + Eigen::Vector3d (a, 0, 0);
  };
  const auto saddle = [] (double a, double b, Eigen::Vector3d& p, Eigen::Vector3d& n) {
    // z = (a^2 - b^2) / 2: principal curvatures +1 and -1 at the origin (normal up, the
    // surface bends toward it along a: negative in our sign, away along b: positive).
    p = Eigen::Vector3d (a, b, 0.5 * (a * a - b * b));
    n = Eigen::Vector3d (-a, b, 1).normalized ();
  };
  const auto plane = [] (double a, double b, Eigen::Vector3d& p, Eigen::Vector3d& n) {
    p = Eigen::Vector3d (a, b, 0.3);
    n = Eigen::Vector3d (0, 0, 1);
  };
  for (const bool mirror : {false, true}) {
    Eigen::Matrix3d rotation =
        Eigen::AngleAxisd (0.7, Eigen::Vector3d (1, 2, 3).normalized ()).toRotationMatrix ();
    if (mirror)
      rotation *= Eigen::Vector3d (1, 1, -1).asDiagonal ();
    float high = 0.0f, low = 0.0f;
    ASSERT_TRUE (fitOn (sphere, rotation, high, low));
    EXPECT_NEAR (high, 2.0f, 1e-3f);
    EXPECT_NEAR (low, 2.0f, 1e-3f);
    ASSERT_TRUE (fitOn (inward, rotation, high, low));
    EXPECT_NEAR (high, -2.0f, 1e-3f);
    EXPECT_NEAR (low, -2.0f, 1e-3f);
    ASSERT_TRUE (fitOn (cylinder, rotation, high, low));
    EXPECT_NEAR (high, 2.0f, 1e-3f);
    EXPECT_NEAR (low, 0.0f, 1e-3f);
    ASSERT_TRUE (fitOn (saddle, rotation, high, low));
    EXPECT_NEAR (high, 1.0f, 2e-3f);
    EXPECT_NEAR (low, -1.0f, 2e-3f);
    ASSERT_TRUE (fitOn (plane, rotation, high, low));
    EXPECT_NEAR (high, 0.0f, 1e-6f);
    EXPECT_NEAR (low, 0.0f, 1e-6f);
  }
  // Degenerate: no neighbour, one, all on one line, or none with a tangential offset.
  pcl_symmetry::ShapeOperatorFit fit (Eigen::Vector3f (0, 0, 1));
  float high = 7.0f, low = 7.0f;
  EXPECT_FALSE (fit.solve (high, low));
  EXPECT_FALSE (fit.add (Eigen::Vector3f (0, 0, 0.1f), Eigen::Vector3f (0, 0, 1)));
  EXPECT_FALSE (fit.add (Eigen::Vector3f (0.1f, 0, 0), Eigen::Vector3f (NAN, 0, 1)));
  EXPECT_TRUE (fit.add (Eigen::Vector3f (0.1f, 0, 0), Eigen::Vector3f (0.1f, 0, 1).normalized ()));
  EXPECT_FALSE (fit.solve (high, low));
  EXPECT_TRUE (fit.add (Eigen::Vector3f (-0.2f, 0, 0), Eigen::Vector3f (-0.2f, 0, 1).normalized ()));
  EXPECT_EQ (fit.count (), 2);
  EXPECT_FALSE (fit.solve (high, low));
  EXPECT_EQ (high, 7.0f);
  EXPECT_EQ (low, 7.0f);
}

TEST (RingCurvatureHistogram, PlaneAndSphereHaveTheirKnownHistograms)
{
  const std::vector<Shape> all = shapes ();
  const pcl_symmetry::RingCurvatureSignature56 plane = describeKeypoint (sampleShape (all[0], kDensity, 1));
  const pcl_symmetry::RingCurvatureSignature56 sphere = describeKeypoint (sampleShape (all[1], kDensity, 1));
  ASSERT_EQ (all[1].name.substr (0, 6), "sphere");
  expectNormalised (plane);
  expectNormalised (sphere);
  // Flat: (bin 3, bin 3) whole; a sphere of radius 0.15 at eps 0.2: c = 4/3 on both axes.
  const std::vector<float> flat = ringCells (0.0f, 0.0f);
  const std::vector<float> round = ringCells (kEps / 0.15f, kEps / 0.15f);
  EXPECT_FLOAT_EQ (flat[pcl_symmetry::ringCurvatureCellIndex (0, 3, 3)], 1.0f);
  for (int ring = 0; ring < pcl_symmetry::kRingCurvatureRings; ++ring)
    for (int cell = 0; cell < pcl_symmetry::kRingCurvatureCells; ++cell) {
      const int i = ring * pcl_symmetry::kRingCurvatureCells + cell;
      EXPECT_NEAR (plane.histogram[i], flat[cell], 1e-5f) << "ring " << ring << " cell " << cell;
      EXPECT_NEAR (sphere.histogram[i], round[cell], 1e-3f) << "ring " << ring << " cell " << cell;
    }
}

TEST (RingCurvatureHistogram, ScaleConsistent)
{
  // The same sphere scaled by 3 with a 3 times larger eps gives the same descriptor.
  const Shape sphere = shapes ()[2];
  const Cloud::Ptr cloud = sampleShape (sphere, kDensity, 5);
  Eigen::Matrix4d scaling = Eigen::Matrix4d::Identity ();
  scaling.topLeftCorner<3, 3> () *= 3.0;
  Cloud::Ptr big (new Cloud (*cloud));
  for (auto& p : *big)
    p.getVector3fMap () *= 3.0f;
  const float d = pcl_symmetry::ringCurvatureDistance (describeKeypoint (cloud),
                                                       describeKeypoint (big, 3 * kEps));
  EXPECT_LT (d, 1e-4f);
}

TEST (RingCurvatureHistogram, InvariantToRigidMotionAndReflectionAndDensity)
{
  const std::vector<Shape> all = shapes ();
  std::vector<pcl_symmetry::RingCurvatureSignature56> reference;
  float worst_same = 0.0f, worst_half = 0.0f;
  for (std::size_t s = 0; s < all.size (); ++s) {
    const Cloud::Ptr cloud = sampleShape (all[s], kDensity, 11);
    reference.push_back (describeKeypoint (cloud));
    expectNormalised (reference.back ());
    for (const bool mirror : {false, true}) {
      const Eigen::Matrix4d motion = randomMotion (static_cast<std::uint32_t> (100 + s), mirror);
      // The same points moved: equal up to rounding.
      const float moved =
          pcl_symmetry::ringCurvatureDistance (reference.back (),
                                               describeKeypoint (sampleShape (all[s], kDensity, 11, motion)));
      EXPECT_LT (moved, 2e-3f) << all[s].name << (mirror ? " mirrored" : " rotated");
      // Another random sample at the same density, moved: close.
      const float resampled = pcl_symmetry::ringCurvatureDistance (
          reference.back (), describeKeypoint (sampleShape (all[s], kDensity, 12, motion)));
      EXPECT_LT (resampled, 0.03f) << all[s].name << (mirror ? " mirrored" : " rotated");
      worst_same = std::max (worst_same, resampled);
      // At half the density: the curvature fits (20 nearest points) reach sqrt 2 times
      // farther, so the bands of high curvature along edges and corners widen; exact for
      // planes, spheres and cylinders.
      const float half = pcl_symmetry::ringCurvatureDistance (
          reference.back (), describeKeypoint (sampleShape (all[s], kDensity / 2, 13, motion)));
      EXPECT_LT (half, 0.1f) << all[s].name << (mirror ? " mirrored" : " rotated");
      worst_half = std::max (worst_half, half);
    }
  }
  // Different shapes are far apart, compared with the same shape resampled.
  float closest_different = std::numeric_limits<float>::infinity ();
  for (std::size_t a = 0; a < all.size (); ++a)
    for (std::size_t b = a + 1; b < all.size (); ++b) {
      const float d = pcl_symmetry::ringCurvatureDistance (reference[a], reference[b]);
      EXPECT_GT (d, 3 * worst_same) << all[a].name << " vs " << all[b].name;
      EXPECT_GT (d, worst_half) << all[a].name << " vs " << all[b].name;
      closest_different = std::min (closest_different, d);
    }
  RecordProperty ("worst_same_shape_distance", std::to_string (worst_same));
  RecordProperty ("worst_half_density_distance", std::to_string (worst_half));
  RecordProperty ("closest_different_shapes_distance", std::to_string (closest_different));
}

TEST (RingCurvatureHistogram, KdTreeFindsTheSameShape)
{
  const std::vector<Shape> all = shapes ();
  Descriptors::Ptr database (new Descriptors);
  for (const Shape& shape : all)
    database->push_back (describeKeypoint (sampleShape (shape, kDensity, 21)));
  pcl::KdTreeFLANN<pcl_symmetry::RingCurvatureSignature56> tree;
  tree.setInputCloud (database);
  for (std::size_t s = 0; s < all.size (); ++s) {
    const pcl_symmetry::RingCurvatureSignature56 query = describeKeypoint (
        sampleShape (all[s], kDensity / 2, 22, randomMotion (static_cast<std::uint32_t> (s), s % 2 == 1)));
    pcl::Indices index;
    std::vector<float> squared_l2;
    ASSERT_EQ (tree.nearestKSearch (query, 1, index, squared_l2), 1);
    EXPECT_EQ (index[0], static_cast<int> (s)) << all[s].name;
    // The kd-tree's L2 is ringCurvatureDistance up to the factor sqrt (2 R).
    EXPECT_NEAR (std::sqrt (squared_l2[0] / (2.0f * pcl_symmetry::kRingCurvatureRings)),
                 pcl_symmetry::ringCurvatureDistance (query, (*database)[index[0]]), 1e-5f);
  }
}

TEST (RingCurvatureDistance, Properties)
{
  const std::vector<Shape> all = shapes ();
  const auto a = describeKeypoint (sampleShape (all[0], kDensity, 1));
  const auto b = describeKeypoint (sampleShape (all[5], kDensity, 1));
  EXPECT_EQ (pcl_symmetry::ringCurvatureDistance (a, a), 0.0f);
  EXPECT_GT (pcl_symmetry::ringCurvatureDistance (a, b), 0.0f);
  EXPECT_EQ (pcl_symmetry::ringCurvatureDistance (a, b), pcl_symmetry::ringCurvatureDistance (b, a));
  EXPECT_LE (pcl_symmetry::ringCurvatureDistance (a, b), 1.0f);

  // All mass in cell 0 vs all in the last cell, every ring: no common cell, the maximum, 1.
  pcl_symmetry::RingCurvatureSignature56 low{}, high{}, empty{};
  for (int ring = 0; ring < pcl_symmetry::kRingCurvatureRings; ++ring) {
    low.histogram[ring * pcl_symmetry::kRingCurvatureCells] = 1.0f;
    high.histogram[(ring + 1) * pcl_symmetry::kRingCurvatureCells - 1] = 1.0f;
  }
  EXPECT_FLOAT_EQ (pcl_symmetry::ringCurvatureDistance (low, high), 1.0f);
  // Empty rings: squared distance 1/2 from any non-empty ring.
  EXPECT_FLOAT_EQ (pcl_symmetry::ringCurvatureDistance (empty, high), std::sqrt (0.5f));
  EXPECT_FLOAT_EQ (pcl_symmetry::ringCurvatureDistance (empty, low), std::sqrt (0.5f));
  EXPECT_EQ (pcl_symmetry::ringCurvatureDistance (empty, empty), 0.0f);

  pcl_symmetry::RingCurvatureSignature56 invalid = a;
  invalid.histogram[9] = std::numeric_limits<float>::quiet_NaN ();
  EXPECT_EQ (pcl_symmetry::ringCurvatureDistance (invalid, a), std::numeric_limits<float>::infinity ());
  EXPECT_EQ (pcl_symmetry::ringCurvatureDistance (a, invalid), std::numeric_limits<float>::infinity ());
}

TEST (RingCurvatureHistogram, NaNAndTooFewNeighboursGiveNaN)
{
  Cloud::Ptr cloud = sampleShape (shapes ()[0], 2000.0, 3); // ~ 250 points in N(k)
  pcl::PointNormal nan_point;
  nan_point.x = nan_point.y = nan_point.z = std::numeric_limits<float>::quiet_NaN ();
  cloud->push_back (nan_point);                              // a NaN query
  pcl::PointNormal lonely = (*cloud)[0];
  lonely.x = 10.0f;
  cloud->push_back (lonely);                                 // no neighbours but itself
  pcl::PointNormal no_normal = (*cloud)[1];
  no_normal.normal_x = std::numeric_limits<float>::quiet_NaN ();
  cloud->push_back (no_normal);                              // a NaN normal: ignored
  cloud->is_dense = false;
  const int n = static_cast<int> (cloud->size ());

  Rch rch;
  rch.setInputCloud (cloud);
  rch.setInputNormals (cloud);
  rch.setIndices (pcl::IndicesPtr (new pcl::Indices{0, n - 3, n - 2, n - 1}));
  rch.setRadiusSearch (kEps);
  Descriptors out;
  rch.compute (out);
  ASSERT_EQ (out.size (), 4u);
  EXPECT_FALSE (out.is_dense);
  expectNormalised (out[0]);
  EXPECT_TRUE (allNaN (out[1]));
  EXPECT_TRUE (allNaN (out[2]));
  expectNormalised (out[3]); // its own normal is not needed: its neighbours have normals
  EXPECT_EQ (pcl_symmetry::ringCurvatureDistance (out[0], out[1]),
             std::numeric_limits<float>::infinity ());

  // More neighbours required than there are: NaN.
  rch.setMinNeighbors (100000);
  rch.compute (out);
  ASSERT_EQ (out.size (), 4u);
  EXPECT_TRUE (allNaN (out[0]));

  // A dense output when every query is valid.
  rch.setMinNeighbors (10);
  rch.setIndices (pcl::IndicesPtr (new pcl::Indices{0, 1, 2}));
  rch.compute (out);
  EXPECT_TRUE (out.is_dense);
}

TEST (RingCurvatureHistogram, SameResultAtAnyThreadCount)
{
  pcl_symmetry::GenerateOptions options;
  options.seed = 4;
  options.num_points = 60000;
  const pcl_symmetry::GeneratedScene scene = pcl_symmetry::generateScene ("facade", options);
  pcl::IndicesPtr queries (new pcl::Indices);
  std::vector<float> scales;
  for (std::size_t i = 0; i < scene.cloud->size (); i += 97) {
    queries->push_back (static_cast<int> (i));
    scales.push_back (0.25f + 0.05f * static_cast<float> (i % 5));
  }
  Descriptors one, two;
  for (const unsigned int threads : {1u, 2u}) {
    Rch rch;
    rch.setInputCloud (scene.cloud);
    rch.setInputNormals (scene.cloud);
    rch.setIndices (queries);
    rch.setScales (scales);
    rch.setNumberOfThreads (threads);
    rch.compute (threads == 1 ? one : two);
  }
  ASSERT_EQ (one.size (), queries->size ());
  ASSERT_EQ (two.size (), queries->size ());
  int valid = 0;
  for (std::size_t i = 0; i < one.size (); ++i) {
    for (int b = 0; b < kSize; ++b) {
      if (std::isnan (one[i].histogram[b]))
        EXPECT_TRUE (std::isnan (two[i].histogram[b]));
      else
        EXPECT_EQ (one[i].histogram[b], two[i].histogram[b]);
    }
    valid += allNaN (one[i]) ? 0 : 1;
  }
  EXPECT_GT (valid, static_cast<int> (one.size ()) / 2);
}

TEST (RingCurvatureHistogram, SeparateSearchSurfaceAndKeypointScales)
{
  // Queries in their own cloud (not surface points), the surface with pcl::Normal normals.
  const Cloud::Ptr surface_with_normals = sampleShape (shapes ()[1], kDensity, 8);
  pcl::PointCloud<pcl::PointXYZ>::Ptr surface (new pcl::PointCloud<pcl::PointXYZ>);
  pcl::PointCloud<pcl::Normal>::Ptr normals (new pcl::PointCloud<pcl::Normal>);
  for (const auto& p : *surface_with_normals) {
    surface->push_back (pcl::PointXYZ (p.x, p.y, p.z));
    normals->push_back (pcl::Normal (p.normal_x, p.normal_y, p.normal_z));
  }
  pcl::PointCloud<pcl::PointXYZ>::Ptr queries (new pcl::PointCloud<pcl::PointXYZ>);
  queries->push_back (pcl::PointXYZ (0, 0, 0));
  queries->push_back (pcl::PointXYZ (0, 0, 0));
  pcl::PointCloud<pcl_symmetry::PointKeypoint> keypoints;
  keypoints.resize (2);
  keypoints[0].scale = kEps;
  keypoints[1].scale = 2 * kEps;

  pcl_symmetry::RingCurvatureHistogram<pcl::PointXYZ, pcl::Normal> rch;
  rch.setInputCloud (queries);
  rch.setSearchSurface (surface);
  rch.setInputNormals (normals);
  rch.setScalesFromKeypoints (keypoints);
  ASSERT_EQ (rch.getScales ().size (), 2u);
  Descriptors out;
  rch.compute (out);
  ASSERT_EQ (out.size (), 2u);
  EXPECT_LT (pcl_symmetry::ringCurvatureDistance (out[0], describeKeypoint (surface_with_normals)), 1e-5f);
  // At twice the scale the sphere looks twice as curved: a different descriptor.
  EXPECT_GT (pcl_symmetry::ringCurvatureDistance (out[0], out[1]), 0.1f);
}

/** Runs compute() on \a rch and expects an empty output and one logged error. */
void
expectLoggedError (Rch& rch, const std::string& what)
{
  Descriptors out;
  out.resize (3);
  testing::internal::CaptureStderr ();
  EXPECT_NO_THROW (rch.compute (out));
  const std::string log = testing::internal::GetCapturedStderr ();
  EXPECT_TRUE (out.empty ()) << what;
  EXPECT_NE (log.find ("[pcl_symmetry::RingCurvatureHistogram::compute]"), std::string::npos)
      << what << ": " << log;
}

TEST (RingCurvatureHistogram, FailureModesLogAndGiveEmptyOutput)
{
  const Cloud::Ptr cloud = sampleShape (shapes ()[0], 2000.0, 3);
  {
    Rch rch; // no input at all
    expectLoggedError (rch, "no input");
  }
  {
    Rch rch;
    rch.setInputCloud (Cloud::Ptr (new Cloud));
    rch.setInputNormals (Cloud::Ptr (new Cloud));
    rch.setRadiusSearch (kEps);
    expectLoggedError (rch, "empty input");
  }
  {
    Rch rch;
    rch.setInputCloud (cloud);
    rch.setRadiusSearch (kEps);
    expectLoggedError (rch, "missing normals");
  }
  {
    Rch rch;
    rch.setInputCloud (cloud);
    Cloud::Ptr fewer (new Cloud (*cloud));
    fewer->resize (10);
    rch.setInputNormals (fewer);
    rch.setRadiusSearch (kEps);
    expectLoggedError (rch, "normals of another size");
  }
  {
    Rch rch;
    rch.setInputCloud (cloud);
    rch.setInputNormals (cloud);
    expectLoggedError (rch, "no scale");
    rch.setKSearch (10);
    expectLoggedError (rch, "k search");
  }
  {
    Rch rch;
    rch.setInputCloud (cloud);
    rch.setInputNormals (cloud);
    rch.setIndices (pcl::IndicesPtr (new pcl::Indices{0, 1}));
    rch.setScales ({kEps});
    expectLoggedError (rch, "scales of another size");
    rch.setScales ({kEps, kEps});
    rch.setIndices (pcl::IndicesPtr (new pcl::Indices{0, static_cast<int> (cloud->size ())}));
    expectLoggedError (rch, "index out of range");
  }
}

TEST (RingCurvatureHistogram, SettersRejectImpossibleValues)
{
  Rch rch;
  EXPECT_EQ (rch.getMinNeighbors (), 10);
  EXPECT_EQ (rch.getCurvatureNeighbors (), 20);
  EXPECT_THROW (rch.setCurvatureNeighbors (2), pcl_symmetry::ParameterError);
  EXPECT_NO_THROW (rch.setCurvatureNeighbors (3));
  EXPECT_EQ (rch.getCurvatureNeighbors (), 3);
  EXPECT_EQ (rch.getClassName (), "RingCurvatureHistogram");
  EXPECT_THROW (rch.setMinNeighbors (2), pcl_symmetry::ParameterError);
  EXPECT_NO_THROW (rch.setMinNeighbors (3));
  EXPECT_THROW (rch.setScales ({0.1f, -0.2f}), pcl_symmetry::ParameterError);
  EXPECT_THROW (rch.setScales ({0.0f}), pcl_symmetry::ParameterError);
  EXPECT_THROW (rch.setScales ({std::numeric_limits<float>::quiet_NaN ()}),
                pcl_symmetry::ParameterError);
  EXPECT_TRUE (rch.getScales ().empty ());
  rch.setScales ({0.1f, 0.2f});
  EXPECT_EQ (rch.getScales ().size (), 2u);
  rch.setScales ({});
  EXPECT_TRUE (rch.getScales ().empty ());
}

} // namespace
