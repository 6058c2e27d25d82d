#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/features/slippage_feature.h>

#include <gtest/gtest.h>

#include <pcl/console/print.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstring>
#include <functional>
#include <limits>

using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using Normals = pcl::PointCloud<pcl::Normal>;
using Signatures = pcl::PointCloud<pcl_symmetry::SlippageSignature>;
using Feature = pcl_symmetry::SlippageFeature<pcl::PointXYZ, pcl::Normal>;

namespace {

/** A surface as point and unit normal for parameters (u, v) in [-1, 1]^2. */
using Surface = std::function<void (double u, double v, Eigen::Vector3d& p, Eigen::Vector3d& n)>;

/** A grid x grid sampling of \a surface; point 0 is the parameter centre (0, 0). */
void
sample (const Surface& surface, Cloud& cloud, Normals& normals, int grid = 60,
        double scale = 1.0)
{
  cloud.clear ();
  normals.clear ();
  auto add = [&] (double u, double v) {
    Eigen::Vector3d p, n;
    surface (u, v, p, n);
    p *= scale;
    cloud.push_back (pcl::PointXYZ (p.x (), p.y (), p.z ()));
    normals.push_back (pcl::Normal (n.x (), n.y (), n.z ()));
  };
  add (0.0, 0.0);
  for (int i = 0; i < grid; ++i)
    for (int j = 0; j < grid; ++j)
      add (-1.0 + 2.0 * (i + 0.5) / grid, -1.0 + 2.0 * (j + 0.5) / grid);
}

void
plane (double u, double v, Eigen::Vector3d& p, Eigen::Vector3d& n)
{
  p = Eigen::Vector3d (u, v, 0.0);
  n = Eigen::Vector3d::UnitZ ();
}

void
sphere (double u, double v, Eigen::Vector3d& p, Eigen::Vector3d& n)
{
  const double theta = 0.6 * M_PI * u, phi = 0.5 * M_PI + 0.4 * M_PI * v;
  n = Eigen::Vector3d (std::cos (theta) * std::sin (phi), std::sin (theta) * std::sin (phi),
                       std::cos (phi));
  p = 1.5 * n;
}

void
cylinder (double u, double v, Eigen::Vector3d& p, Eigen::Vector3d& n)
{
  const double theta = 0.8 * M_PI * u;
  n = Eigen::Vector3d (std::cos (theta), std::sin (theta), 0.0);
  p = Eigen::Vector3d (0.0, 0.0, v) + 0.7 * n;
}

void
helicoid (double u, double v, Eigen::Vector3d& p, Eigen::Vector3d& n)
{
  const double r = 1.0 + 0.6 * u, t = 1.5 * v, pitch = 0.3;
  p = Eigen::Vector3d (r * std::cos (t), r * std::sin (t), pitch * t);
  const Eigen::Vector3d dr (std::cos (t), std::sin (t), 0.0);
  const Eigen::Vector3d dt (-r * std::sin (t), r * std::cos (t), pitch);
  n = dr.cross (dt).normalized ();
}

/** Three faces of a cube meeting at (0.5, 0.5, 0.5)... sampled so that the centre (0, 0) is
  * the corner: each face is a quarter turn of the parameter plane. */
void
corner (double u, double v, Eigen::Vector3d& p, Eigen::Vector3d& n)
{
  const double a = std::abs (u), b = std::abs (v);
  if (u >= 0.0 && v >= 0.0) {
    p = Eigen::Vector3d (a, b, 0.0);
    n = Eigen::Vector3d::UnitZ ();
  }
  else if (u < 0.0 && v >= 0.0) {
    p = Eigen::Vector3d (0.0, b, a);
    n = Eigen::Vector3d::UnitX ();
  }
  else {
    p = Eigen::Vector3d (a, 0.0, b);
    n = Eigen::Vector3d::UnitY ();
  }
}

Signatures
analyse (const Surface& surface, double radius, double scale = 1.0, unsigned int threads = 0,
         bool centre_only = false)
{
  Cloud::Ptr cloud (new Cloud);
  Normals::Ptr normals (new Normals);
  sample (surface, *cloud, *normals, 60, scale);
  Feature feature;
  feature.setInputCloud (cloud);
  feature.setInputNormals (normals);
  feature.setRadiusSearch (radius * scale);
  feature.setNumberOfThreads (threads);
  if (centre_only)
    feature.setIndices (pcl::IndicesPtr (new pcl::Indices{0}));
  Signatures out;
  feature.compute (out);
  return out;
}

} // namespace

TEST (SlippageFeature, KnownSlippableMotions)
{
  // The centre point's neighbourhood covers most of each patch.
  EXPECT_EQ (analyse (plane, 0.8, 1.0, 0, true)[0].num_slippable, 3.0f);
  EXPECT_EQ (analyse (sphere, 2.0, 1.0, 0, true)[0].num_slippable, 3.0f);
  EXPECT_EQ (analyse (cylinder, 0.9, 1.0, 0, true)[0].num_slippable, 2.0f);
  EXPECT_EQ (analyse (helicoid, 3.0, 1.0, 0, true)[0].num_slippable, 1.0f);
  EXPECT_EQ (analyse (corner, 0.9, 1.0, 0, true)[0].num_slippable, 0.0f);
}

TEST (SlippageFeature, SignatureFields)
{
  const Signatures out = analyse (corner, 0.3);
  ASSERT_EQ (out.size (), 60u * 60u + 1u);
  EXPECT_TRUE (out.is_dense);
  const auto& s = out[0];
  EXPECT_GT (s.uniqueness, 0.01f);
  EXPECT_LE (s.uniqueness, 1.0f);
  EXPECT_FLOAT_EQ (s.eigenvalues[5], 1.0f);
  EXPECT_NEAR (s.eigenvalues[0], s.uniqueness, 1e-6);
  for (int e = 1; e < 6; ++e)
    EXPECT_LE (s.eigenvalues[e - 1], s.eigenvalues[e]);
  // A plane slides: uniqueness ~ 0.
  EXPECT_LT (analyse (plane, 0.8, 1.0, 0, true)[0].uniqueness, 1e-6f);
}

TEST (SlippageFeature, ScaleFree)
{
  const Signatures a = analyse (corner, 0.5, 1.0);
  const Signatures b = analyse (corner, 0.5, 2.0);
  ASSERT_EQ (a.size (), b.size ());
  for (std::size_t i = 0; i < a.size (); i += 97)
    EXPECT_NEAR (a[i].uniqueness, b[i].uniqueness, 1e-4) << i;
}

TEST (SlippageFeature, DeterministicAtAnyThreadCount)
{
  const Signatures a = analyse (helicoid, 0.3, 1.0, 1);
  const Signatures b = analyse (helicoid, 0.3, 1.0, 2);
  const Signatures c = analyse (helicoid, 0.3, 1.0, 3);
  ASSERT_EQ (a.size (), b.size ());
  for (std::size_t i = 0; i < a.size (); ++i) {
    EXPECT_EQ (std::memcmp (&a[i], &b[i], sizeof (a[i])), 0) << i;
    EXPECT_EQ (std::memcmp (&a[i], &c[i], sizeof (a[i])), 0) << i;
  }
}

TEST (SlippageFeature, NanAndTooFewNeighboursGiveNan)
{
  Cloud::Ptr cloud (new Cloud);
  Normals::Ptr normals (new Normals);
  sample (plane, *cloud, *normals, 30);
  const float nan = std::numeric_limits<float>::quiet_NaN ();
  cloud->push_back (pcl::PointXYZ (nan, nan, nan)); // not finite
  normals->push_back (pcl::Normal (0, 0, 1));
  cloud->push_back (pcl::PointXYZ (50, 50, 50)); // isolated
  normals->push_back (pcl::Normal (0, 0, 1));
  (*normals)[1].normal_x = nan; // a neighbour without normal: ignored, not poisonous
  cloud->is_dense = false;
  Feature feature;
  feature.setInputCloud (cloud);
  feature.setInputNormals (normals);
  feature.setRadiusSearch (0.5);
  Signatures out;
  feature.compute (out);
  ASSERT_EQ (out.size (), cloud->size ());
  EXPECT_FALSE (out.is_dense);
  const std::size_t n = cloud->size ();
  for (const std::size_t i : {n - 2, n - 1}) {
    EXPECT_TRUE (std::isnan (out[i].uniqueness));
    EXPECT_TRUE (std::isnan (out[i].num_slippable));
    for (const float e : out[i].eigenvalues)
      EXPECT_TRUE (std::isnan (e));
  }
  EXPECT_EQ (out[0].num_slippable, 3.0f);
  EXPECT_TRUE (std::isfinite (out[1].uniqueness));
}

TEST (SlippageFeature, KSearchAndIndices)
{
  Cloud::Ptr cloud (new Cloud);
  Normals::Ptr normals (new Normals);
  sample (cylinder, *cloud, *normals, 60);
  Feature feature;
  feature.setInputCloud (cloud);
  feature.setInputNormals (normals);
  feature.setKSearch (2000);
  pcl::IndicesPtr indices (new pcl::Indices{0, 5, 7});
  feature.setIndices (indices);
  Signatures out;
  feature.compute (out);
  ASSERT_EQ (out.size (), 3u);
  EXPECT_EQ (out[0].num_slippable, 2.0f);
}

TEST (SlippageFeature, FailuresGiveEmptyOutput)
{
  pcl::console::setVerbosityLevel (pcl::console::L_ALWAYS);
  Feature feature;
  Signatures out;
  out.resize (3);
  feature.setRadiusSearch (0.1);
  EXPECT_NO_THROW (feature.compute (out)); // no input
  EXPECT_TRUE (out.empty ());

  Cloud::Ptr empty (new Cloud);
  Normals::Ptr no_normals (new Normals);
  feature.setInputCloud (empty);
  feature.setInputNormals (no_normals);
  out.resize (3);
  EXPECT_NO_THROW (feature.compute (out));
  EXPECT_TRUE (out.empty ());

  Cloud::Ptr cloud (new Cloud);
  Normals::Ptr normals (new Normals);
  sample (plane, *cloud, *normals, 10);
  Feature missing;
  missing.setInputCloud (cloud);
  missing.setRadiusSearch (0.1);
  out.resize (3);
  EXPECT_NO_THROW (missing.compute (out)); // missing normals
  EXPECT_TRUE (out.empty ());

  normals->resize (5);
  missing.setInputNormals (normals);
  out.resize (3);
  EXPECT_NO_THROW (missing.compute (out)); // mismatched sizes
  EXPECT_TRUE (out.empty ());
  pcl::console::setVerbosityLevel (pcl::console::L_INFO);
}

TEST (SlippageFeature, Parameters)
{
  Feature feature;
  EXPECT_EQ (feature.getMinNeighbors (), 10);
  EXPECT_DOUBLE_EQ (feature.getSlippableRatio (), 0.01);
  EXPECT_EQ (feature.getClassName (), "SlippageFeature");
  EXPECT_THROW (feature.setMinNeighbors (5), pcl_symmetry::ParameterError);
  EXPECT_THROW (feature.setSlippableRatio (0.0), pcl_symmetry::ParameterError);
  EXPECT_THROW (feature.setSlippableRatio (1.0), pcl_symmetry::ParameterError);
  EXPECT_THROW (feature.setSlippableRatio (std::nan ("")), pcl_symmetry::ParameterError);
  feature.setMinNeighbors (6);
  feature.setSlippableRatio (0.05);
  EXPECT_EQ (feature.getMinNeighbors (), 6);
  EXPECT_DOUBLE_EQ (feature.getSlippableRatio (), 0.05);
}
