#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/features/slippage_keypoint.h>

#include <gtest/gtest.h>

#include <pcl/console/print.h>

#include <Eigen/Geometry>

#include <cmath>
#include <limits>

using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using Normals = pcl::PointCloud<pcl::Normal>;
using Keypoints = pcl::PointCloud<pcl_symmetry::PointKeypoint>;
using Detector = pcl_symmetry::SlippageKeypoint<pcl::PointXYZ, pcl::Normal>;

namespace {

/** The surface of an axis-aligned box [0, edge]^3 sampled at spacing edge / m on each face
  * (cell centres, so no duplicates), moved by \a motion. */
void
sampleBox (double edge, int m, Cloud& cloud, Normals& normals,
           const Eigen::Affine3d& motion = Eigen::Affine3d::Identity ())
{
  cloud.clear ();
  normals.clear ();
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side)
      for (int i = 0; i < m; ++i)
        for (int j = 0; j < m; ++j) {
          Eigen::Vector3d p;
          p[axis] = side * edge;
          p[(axis + 1) % 3] = (i + 0.5) * edge / m;
          p[(axis + 2) % 3] = (j + 0.5) * edge / m;
          Eigen::Vector3d n = Eigen::Vector3d::Zero ();
          n[axis] = side ? 1.0 : -1.0;
          p = motion * p;
          n = motion.linear () * n;
          cloud.push_back (pcl::PointXYZ (p.x (), p.y (), p.z ()));
          normals.push_back (pcl::Normal (n.x (), n.y (), n.z ()));
        }
}

struct Detection
{
  Keypoints keypoints;
  pcl::Indices indices;
  std::vector<double> scales;
};

Detection
detect (const Cloud::Ptr& cloud, const Normals::Ptr& normals, unsigned int threads = 0)
{
  Detector detector;
  detector.setInputCloud (cloud);
  detector.setNormals (normals);
  detector.setNumberOfThreads (threads);
  Detection d;
  detector.compute (d.keypoints);
  d.indices = detector.getKeypointsIndices ()->indices;
  d.scales = detector.getScales ();
  return d;
}

/** Distance from \a p (box frame) to the nearest box corner. */
double
cornerDistance (const Eigen::Vector3d& p, double edge)
{
  double best = std::numeric_limits<double>::infinity ();
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d corner ((c & 1) * edge, ((c >> 1) & 1) * edge, ((c >> 2) & 1) * edge);
    best = std::min (best, (p - corner).norm ());
  }
  return best;
}

/** Number of box corners with a keypoint within \a radius. */
int
cornersFound (const Keypoints& keypoints, double edge, double radius,
              const Eigen::Affine3d& motion = Eigen::Affine3d::Identity ())
{
  int found = 0;
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d corner =
        motion * Eigen::Vector3d ((c & 1) * edge, ((c >> 1) & 1) * edge, ((c >> 2) & 1) * edge);
    for (const auto& k : keypoints)
      if ((k.getVector3fMap ().cast<double> () - corner).norm () < radius) {
        ++found;
        break;
      }
  }
  return found;
}

// 1.5 m box at 1 cm spacing: eps_1 = 8 cm .. eps_4 = 64 cm < half the edge.
constexpr double kEdge = 1.5;
constexpr int kSamples = 150;

} // namespace

TEST (SlippageKeypoint, BoxCornersAreKeypointsFacesAreNot)
{
  Cloud::Ptr cloud (new Cloud);
  Normals::Ptr normals (new Normals);
  sampleBox (kEdge, kSamples, *cloud, *normals);
  const Detection d = detect (cloud, normals);
  ASSERT_EQ (d.scales.size (), 4u);
  EXPECT_NEAR (d.scales[0], 8.0 * kEdge / kSamples, 0.1 * 8.0 * kEdge / kSamples);
  for (std::size_t i = 1; i < d.scales.size (); ++i)
    EXPECT_DOUBLE_EQ (d.scales[i], 2.0 * d.scales[i - 1]);
  EXPECT_EQ (cornersFound (d.keypoints, kEdge, d.scales[0]), 8);
  ASSERT_EQ (d.indices.size (), d.keypoints.size ());
  for (std::size_t i = 0; i < d.keypoints.size (); ++i) {
    const auto& k = d.keypoints[i];
    // Every keypoint sits at a corner, within its own scale; none on a face or an edge.
    EXPECT_LT (cornerDistance (k.getVector3fMap ().cast<double> (), kEdge), 0.5 * k.scale) << k;
    EXPECT_GE (k.scale, d.scales.front () * 0.999);
    EXPECT_LE (k.scale, d.scales.back () * 1.001);
    EXPECT_GE (k.measure, 0.01f);
    // The keypoint is the input point it claims to be, with its normal.
    EXPECT_EQ (k.x, (*cloud)[d.indices[i]].x);
    EXPECT_EQ (k.normal_z, (*normals)[d.indices[i]].normal_z);
    if (i > 0) {
      EXPECT_LT (d.indices[i - 1], d.indices[i]);
    }
  }
  EXPECT_LE (d.keypoints.size (), 16u);
}

TEST (SlippageKeypoint, ScaleFollowsObjectScale)
{
  Cloud::Ptr small (new Cloud), large (new Cloud);
  Normals::Ptr small_normals (new Normals), large_normals (new Normals);
  // The same samples scaled by 2 (spacing included): every length doubles.
  sampleBox (kEdge, kSamples, *small, *small_normals);
  sampleBox (2.0 * kEdge, kSamples, *large, *large_normals);
  const Detection a = detect (small, small_normals);
  const Detection b = detect (large, large_normals);
  ASSERT_EQ (a.scales.size (), b.scales.size ());
  EXPECT_NEAR (b.scales[0] / a.scales[0], 2.0, 1e-3);
  ASSERT_EQ (a.indices, b.indices);
  ASSERT_FALSE (a.indices.empty ());
  for (std::size_t i = 0; i < a.keypoints.size (); ++i) {
    EXPECT_NEAR (b.keypoints[i].scale / a.keypoints[i].scale, 2.0, 1e-3);
    EXPECT_NEAR (b.keypoints[i].measure, a.keypoints[i].measure, 1e-3);
  }
}

TEST (SlippageKeypoint, RepeatableUnderRigidMotion)
{
  const Eigen::Affine3d motion = Eigen::Translation3d (3.0, -2.0, 0.5) *
                                 Eigen::AngleAxisd (0.7, Eigen::Vector3d (1, 2, 3).normalized ());
  Cloud::Ptr cloud (new Cloud);
  Normals::Ptr normals (new Normals);
  sampleBox (kEdge, kSamples, *cloud, *normals, motion);
  const Detection d = detect (cloud, normals);
  ASSERT_FALSE (d.scales.empty ());
  EXPECT_EQ (cornersFound (d.keypoints, kEdge, d.scales[0], motion), 8);
  for (const auto& k : d.keypoints)
    EXPECT_LT (cornerDistance (motion.inverse () * k.getVector3fMap ().cast<double> (), kEdge),
               0.5 * k.scale);
}

TEST (SlippageKeypoint, DeterministicAtAnyThreadCount)
{
  Cloud::Ptr cloud (new Cloud);
  Normals::Ptr normals (new Normals);
  sampleBox (kEdge, 80, *cloud, *normals,
             Eigen::Affine3d (Eigen::AngleAxisd (0.3, Eigen::Vector3d::UnitZ ())));
  const Detection a = detect (cloud, normals, 1);
  const Detection b = detect (cloud, normals, 2);
  const Detection c = detect (cloud, normals, 3);
  EXPECT_EQ (a.indices, b.indices);
  EXPECT_EQ (a.indices, c.indices);
  ASSERT_EQ (a.keypoints.size (), b.keypoints.size ());
  for (std::size_t i = 0; i < a.keypoints.size (); ++i) {
    EXPECT_EQ (a.keypoints[i].scale, b.keypoints[i].scale);
    EXPECT_EQ (a.keypoints[i].measure, c.keypoints[i].measure);
  }
}

TEST (SlippageKeypoint, NanPointsAreIgnored)
{
  Cloud::Ptr cloud (new Cloud);
  Normals::Ptr normals (new Normals);
  sampleBox (kEdge, 80, *cloud, *normals);
  const Detection clean = detect (cloud, normals);
  const float nan = std::numeric_limits<float>::quiet_NaN ();
  // NaN points and NaN normals appended: same keypoints, same indices.
  for (int i = 0; i < 50; ++i) {
    cloud->push_back (pcl::PointXYZ (nan, 0.0f, 0.0f));
    normals->push_back (pcl::Normal (0, 0, 1));
    cloud->push_back (pcl::PointXYZ (0.3f, 0.3f, 0.0f));
    normals->push_back (pcl::Normal (nan, nan, nan));
  }
  cloud->is_dense = false;
  const Detection dirty = detect (cloud, normals);
  EXPECT_EQ (clean.indices, dirty.indices);
  EXPECT_FALSE (dirty.indices.empty ());
}

TEST (SlippageKeypoint, FailuresGiveEmptyOutput)
{
  pcl::console::setVerbosityLevel (pcl::console::L_ALWAYS);
  Keypoints out;
  out.resize (2);
  Detector none;
  EXPECT_NO_THROW (none.compute (out)); // no input
  EXPECT_TRUE (out.empty ());

  Detector detector;
  Cloud::Ptr empty (new Cloud);
  detector.setInputCloud (empty);
  detector.setNormals (Normals::Ptr (new Normals));
  out.resize (2);
  EXPECT_NO_THROW (detector.compute (out));
  EXPECT_TRUE (out.empty ());
  EXPECT_TRUE (detector.getKeypointsIndices ()->indices.empty ());
  EXPECT_TRUE (detector.getScales ().empty ());

  Cloud::Ptr cloud (new Cloud);
  Normals::Ptr normals (new Normals);
  sampleBox (kEdge, 20, *cloud, *normals);
  Detector missing;
  missing.setInputCloud (cloud);
  out.resize (2);
  EXPECT_NO_THROW (missing.compute (out)); // missing normals
  EXPECT_TRUE (out.empty ());

  normals->resize (10);
  missing.setNormals (normals);
  EXPECT_NO_THROW (missing.compute (out)); // mismatched sizes
  EXPECT_TRUE (out.empty ());

  // All points NaN: nothing to analyse.
  Cloud::Ptr nans (new Cloud);
  const float nan = std::numeric_limits<float>::quiet_NaN ();
  nans->push_back (pcl::PointXYZ (nan, nan, nan));
  Normals::Ptr nan_normals (new Normals);
  nan_normals->push_back (pcl::Normal (0, 0, 1));
  missing.setInputCloud (nans);
  missing.setNormals (nan_normals);
  EXPECT_NO_THROW (missing.compute (out));
  EXPECT_TRUE (out.empty ());
  pcl::console::setVerbosityLevel (pcl::console::L_INFO);
}

TEST (SlippageKeypoint, Parameters)
{
  Detector detector;
  EXPECT_EQ (detector.getSmallestScale (), 0.0);
  EXPECT_EQ (detector.getNumberOfScales (), 4);
  EXPECT_FLOAT_EQ (detector.getMinMeasure (), 0.01f);
  EXPECT_THROW (detector.setSmallestScale (-1.0), pcl_symmetry::ParameterError);
  EXPECT_THROW (detector.setNumberOfScales (0), pcl_symmetry::ParameterError);
  EXPECT_THROW (detector.setMinMeasure (-0.1f), pcl_symmetry::ParameterError);
  EXPECT_THROW (detector.setMinMeasure (1.5f), pcl_symmetry::ParameterError);
  EXPECT_THROW (detector.setMinNeighbors (3), pcl_symmetry::ParameterError);
  detector.setSmallestScale (0.2);
  detector.setNumberOfScales (3);
  EXPECT_EQ (detector.getSmallestScale (), 0.2);
  EXPECT_EQ (detector.getNumberOfScales (), 3);

  Cloud::Ptr cloud (new Cloud);
  Normals::Ptr normals (new Normals);
  sampleBox (kEdge, 60, *cloud, *normals);
  detector.setInputCloud (cloud);
  detector.setNormals (normals);
  Keypoints out;
  detector.compute (out);
  EXPECT_EQ (detector.getScales (), (std::vector<double>{0.2, 0.4, 0.8}));
}
