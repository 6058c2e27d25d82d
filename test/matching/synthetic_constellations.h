#pragma once

/** \file synthetic_constellations.h  Test-only scenes with a known answer for the subgraph
  * matcher: a random "motif" constellation of features placed as copies under known
  * transforms, with optional noise, dropout and outliers. Header-only.
  *
  * \code
  * pcl_symmetry::test::ConstellationOptions options;
  * options.position_noise = 0.005;
  * const auto scene = pcl_symmetry::test::buildConstellationScene (
  *     {translation (0, 0, 0), translation (2, 0, 0)}, options);
  * graph.buildKnn (scene.nodes, 20);   // scene.copy_of[i], scene.motif_feature[i]: the truth
  * \endcode
  */

#include <pcl_symmetry/graph/feature_graph.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <random>
#include <vector>

namespace pcl_symmetry {
namespace test {

/** How the motif and its copies are made. Lengths in metres. */
struct ConstellationOptions
{
  /** Features of the motif (M). */
  int motif_features = 12;
  /** Side of the box [-extent/2, extent/2]^3 the motif features are drawn in. */
  double motif_extent = 1.0;
  /** Thickness of that box along z (for flat, facade-like motifs); <= 0 means motif_extent. */
  double motif_depth = 0.0;
  /** Smallest distance between two motif features (keeps correspondences unambiguous). */
  double min_separation = 0.25;
  /** Feature scale of every node. */
  float scale = 0.2f;
  /** Descriptor length; entries uniform in [0, 1]. */
  int descriptor_size = 16;
  /** Smallest L2 distance between two motif features' descriptors (distinct per feature). */
  double min_descriptor_distance = 0.6;
  /** false: random unit normals; true: the motif lies on the height field
    * z = 0.15 sin (3 x) cos (2 y) (motif_depth is then unused) and the normals are its
    * normals. */
  bool surface_normals = false;

  /** Standard deviation of the Gaussian noise added to every position of every copy. */
  double position_noise = 0.0;
  /** Standard deviation of the normals' noise, degrees (a random tilt, then renormalised). */
  double normal_noise_deg = 0.0;
  /** Standard deviation of the Gaussian noise added to every descriptor entry of every copy. */
  double descriptor_noise = 0.0;
  /** Share of the copies' features removed (exactly round (share x copies x M), chosen at
    * random over the whole scene). */
  double dropout = 0.0;
  /** Outlier features added, as a share of the copies' remaining features: uniform positions
    * in the scene's bounding box (grown by motif_extent / 2), random normals, random
    * descriptors. */
  double outlier_share = 0.0;
  /** Shuffle the nodes (so that node order says nothing about membership). */
  bool shuffle = true;
  /** Seed of everything random above. */
  std::uint32_t seed = 1;
};

/** A scene: the nodes for FeatureGraph::buildKnn and the truth. */
struct ConstellationScene
{
  std::vector<FeatureNode> nodes;
  /** Motif frame -> copy c (the transforms given to buildConstellationScene). */
  std::vector<Eigen::Matrix4d> truth;
  /** Per node: its copy, -1 for an outlier. */
  std::vector<int> copy_of;
  /** Per node: its motif feature (0..M-1), -1 for an outlier. */
  std::vector<int> motif_feature;
  /** The motif in its own frame (noise free). */
  std::vector<Eigen::Vector3f> motif_positions;
  std::vector<Eigen::Vector3f> motif_normals;
  std::vector<std::vector<float>> motif_descriptors;
  /** Motif size used to make translation errors relative: motif_extent. */
  double motif_size = 1.0;
  /** Nodes per copy after dropout. */
  std::vector<int> copy_sizes;
  int num_outliers = 0;
};

/** A pure translation. */
inline Eigen::Matrix4d
translation (double x, double y, double z)
{
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity ();
  t.topRightCorner<3, 1> () = Eigen::Vector3d (x, y, z);
  return t;
}

/** Rotation by \a angle_deg about \a axis, then translation by (x, y, z). */
inline Eigen::Matrix4d
rotationTranslation (double angle_deg, const Eigen::Vector3d& axis, double x, double y, double z)
{
  Eigen::Matrix4d t = translation (x, y, z);
  t.topLeftCorner<3, 3> () =
      Eigen::AngleAxisd (angle_deg * M_PI / 180.0, axis.normalized ()).toRotationMatrix ();
  return t;
}

/** A uniformly random rotation, then translation by (x, y, z). */
inline Eigen::Matrix4d
randomRotationTranslation (std::mt19937& rng, double x, double y, double z)
{
  std::normal_distribution<double> gauss (0.0, 1.0);
  Eigen::Quaterniond q (gauss (rng), gauss (rng), gauss (rng), gauss (rng));
  q.normalize ();
  Eigen::Matrix4d t = translation (x, y, z);
  t.topLeftCorner<3, 3> () = q.toRotationMatrix ();
  return t;
}

/** The mirror across the plane through the origin with normal \a axis, then \a motion. */
inline Eigen::Matrix4d
mirrored (const Eigen::Vector3d& axis, const Eigen::Matrix4d& motion = Eigen::Matrix4d::Identity ())
{
  const Eigen::Vector3d n = axis.normalized ();
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity ();
  m.topLeftCorner<3, 3> () = Eigen::Matrix3d::Identity () - 2.0 * n * n.transpose ();
  return motion * m;
}

namespace detail {

inline Eigen::Vector3f
randomUnit (std::mt19937& rng)
{
  std::normal_distribution<float> gauss (0.0f, 1.0f);
  Eigen::Vector3f v;
  do
    v = Eigen::Vector3f (gauss (rng), gauss (rng), gauss (rng));
  while (v.norm () < 1e-3f);
  return v.normalized ();
}

inline std::vector<float>
randomDescriptor (std::mt19937& rng, int size)
{
  std::uniform_real_distribution<float> uniform (0.0f, 1.0f);
  std::vector<float> d (static_cast<std::size_t> (size));
  for (float& value : d)
    value = uniform (rng);
  return d;
}

inline double
descriptorDistance (const std::vector<float>& a, const std::vector<float>& b)
{
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size (); ++i)
    sum += double (a[i] - b[i]) * double (a[i] - b[i]);
  return std::sqrt (sum);
}

/** Tilt \a n by a random angle ~ N (0, sigma_deg) about a random axis orthogonal to it. */
inline Eigen::Vector3f
tiltNormal (const Eigen::Vector3f& n, double sigma_deg, std::mt19937& rng)
{
  if (sigma_deg <= 0.0)
    return n;
  std::normal_distribution<double> gauss (0.0, sigma_deg * M_PI / 180.0);
  Eigen::Vector3f axis = n.cross (randomUnit (rng));
  if (axis.norm () < 1e-4f)
    axis = n.unitOrthogonal ();
  const Eigen::AngleAxisf tilt (static_cast<float> (gauss (rng)), axis.normalized ());
  return (tilt * n).normalized ();
}

} // namespace detail

/** \brief Copies of one random motif, one per transform in \a truth (motif frame -> copy),
  * with the noise, dropout and outliers of \a options. */
inline ConstellationScene
buildConstellationScene (const std::vector<Eigen::Matrix4d>& truth,
                         const ConstellationOptions& options = ConstellationOptions ())
{
  std::mt19937 rng (options.seed);
  std::uniform_real_distribution<double> unit (-0.5, 0.5);
  ConstellationScene scene;
  scene.truth = truth;
  scene.motif_size = options.motif_extent;
  const int m = options.motif_features;
  const double depth = options.motif_depth > 0.0 ? options.motif_depth : options.motif_extent;

  // The motif: well separated positions, normals, distinct descriptors.
  int attempts = 0;
  while (static_cast<int> (scene.motif_positions.size ()) < m && attempts < 100000) {
    ++attempts;
    Eigen::Vector3f p (static_cast<float> (unit (rng) * options.motif_extent),
                       static_cast<float> (unit (rng) * options.motif_extent),
                       static_cast<float> (unit (rng) * depth));
    Eigen::Vector3f n;
    if (options.surface_normals) {
      const float x = p.x (), y = p.y ();
      p.z () = 0.15f * std::sin (3.0f * x) * std::cos (2.0f * y);
      const float dzdx = 0.45f * std::cos (3.0f * x) * std::cos (2.0f * y);
      const float dzdy = -0.30f * std::sin (3.0f * x) * std::sin (2.0f * y);
      n = Eigen::Vector3f (-dzdx, -dzdy, 1.0f).normalized ();
    }
    else
      n = detail::randomUnit (rng);
    bool separated = true;
    for (const Eigen::Vector3f& q : scene.motif_positions)
      if ((p - q).norm () < options.min_separation)
        separated = false;
    if (!separated)
      continue;
    std::vector<float> d;
    for (int tries = 0; tries < 1000; ++tries) {
      d = detail::randomDescriptor (rng, options.descriptor_size);
      bool distinct = true;
      for (const std::vector<float>& other : scene.motif_descriptors)
        if (detail::descriptorDistance (d, other) < options.min_descriptor_distance)
          distinct = false;
      if (distinct)
        break;
    }
    scene.motif_positions.push_back (p);
    scene.motif_normals.push_back (n);
    scene.motif_descriptors.push_back (d);
  }

  // The copies.
  std::normal_distribution<float> position_noise (0.0f, static_cast<float> (options.position_noise));
  std::normal_distribution<float> descriptor_noise (0.0f, static_cast<float> (options.descriptor_noise));
  Eigen::Vector3f low = Eigen::Vector3f::Constant (std::numeric_limits<float>::max ());
  Eigen::Vector3f high = -low;
  for (std::size_t c = 0; c < truth.size (); ++c) {
    const Eigen::Matrix4f t = truth[c].cast<float> ();
    const Eigen::Matrix3f linear = t.topLeftCorner<3, 3> ();
    for (int f = 0; f < static_cast<int> (scene.motif_positions.size ()); ++f) {
      FeatureNode node;
      node.position = linear * scene.motif_positions[f] + t.topRightCorner<3, 1> ();
      low = low.cwiseMin (node.position);
      high = high.cwiseMax (node.position);
      if (options.position_noise > 0.0)
        node.position += Eigen::Vector3f (position_noise (rng), position_noise (rng),
                                          position_noise (rng));
      node.normal = detail::tiltNormal ((linear * scene.motif_normals[f]).normalized (),
                                        options.normal_noise_deg, rng);
      node.scale = options.scale;
      node.descriptor = scene.motif_descriptors[f];
      if (options.descriptor_noise > 0.0)
        for (float& value : node.descriptor)
          value += descriptor_noise (rng);
      scene.nodes.push_back (node);
      scene.copy_of.push_back (static_cast<int> (c));
      scene.motif_feature.push_back (f);
    }
  }

  // Dropout: remove exactly round (share x count) nodes.
  if (options.dropout > 0.0 && !scene.nodes.empty ()) {
    std::vector<std::size_t> order (scene.nodes.size ());
    std::iota (order.begin (), order.end (), 0);
    std::shuffle (order.begin (), order.end (), rng);
    const std::size_t drop =
        static_cast<std::size_t> (std::lround (options.dropout * double (scene.nodes.size ())));
    std::vector<bool> dropped (scene.nodes.size (), false);
    for (std::size_t i = 0; i < drop && i < order.size (); ++i)
      dropped[order[i]] = true;
    ConstellationScene kept = scene;
    kept.nodes.clear ();
    kept.copy_of.clear ();
    kept.motif_feature.clear ();
    for (std::size_t i = 0; i < scene.nodes.size (); ++i)
      if (!dropped[i]) {
        kept.nodes.push_back (scene.nodes[i]);
        kept.copy_of.push_back (scene.copy_of[i]);
        kept.motif_feature.push_back (scene.motif_feature[i]);
      }
    scene = std::move (kept);
  }

  // Outliers.
  const int outliers =
      static_cast<int> (std::lround (options.outlier_share * double (scene.nodes.size ())));
  const Eigen::Vector3f margin = Eigen::Vector3f::Constant (static_cast<float> (options.motif_extent / 2));
  low -= margin;
  high += margin;
  std::uniform_real_distribution<float> uniform01 (0.0f, 1.0f);
  for (int o = 0; o < outliers; ++o) {
    FeatureNode node;
    node.position = low + (high - low).cwiseProduct (
                              Eigen::Vector3f (uniform01 (rng), uniform01 (rng), uniform01 (rng)));
    node.normal = detail::randomUnit (rng);
    node.scale = options.scale;
    node.descriptor = detail::randomDescriptor (rng, options.descriptor_size);
    scene.nodes.push_back (node);
    scene.copy_of.push_back (-1);
    scene.motif_feature.push_back (-1);
  }
  scene.num_outliers = outliers;

  if (options.shuffle) {
    std::vector<std::size_t> order (scene.nodes.size ());
    std::iota (order.begin (), order.end (), 0);
    std::shuffle (order.begin (), order.end (), rng);
    ConstellationScene shuffled = scene;
    for (std::size_t i = 0; i < order.size (); ++i) {
      shuffled.nodes[i] = scene.nodes[order[i]];
      shuffled.copy_of[i] = scene.copy_of[order[i]];
      shuffled.motif_feature[i] = scene.motif_feature[order[i]];
    }
    scene = std::move (shuffled);
  }
  for (std::size_t i = 0; i < scene.nodes.size (); ++i)
    scene.nodes[i].source_index = static_cast<int> (i);

  scene.copy_sizes.assign (truth.size (), 0);
  for (const int c : scene.copy_of)
    if (c >= 0)
      ++scene.copy_sizes[static_cast<std::size_t> (c)];
  return scene;
}

/** \brief A scene without any repetition: the same layout as buildConstellationScene
  * (one box per transform) but every box gets its own random motif. */
inline ConstellationScene
buildRandomScene (const std::vector<Eigen::Matrix4d>& boxes,
                  ConstellationOptions options = ConstellationOptions ())
{
  ConstellationScene scene;
  scene.motif_size = options.motif_extent;
  const std::uint32_t seed = options.seed;
  for (std::size_t b = 0; b < boxes.size (); ++b) {
    options.seed = seed * 7919u + static_cast<std::uint32_t> (b) * 104729u + 13u;
    options.shuffle = false;
    const ConstellationScene part = buildConstellationScene ({boxes[b]}, options);
    for (std::size_t i = 0; i < part.nodes.size (); ++i) {
      scene.nodes.push_back (part.nodes[i]);
      scene.copy_of.push_back (-1);
      scene.motif_feature.push_back (-1);
    }
  }
  std::mt19937 rng (seed);
  std::shuffle (scene.nodes.begin (), scene.nodes.end (), rng);
  for (std::size_t i = 0; i < scene.nodes.size (); ++i)
    scene.nodes[i].source_index = static_cast<int> (i);
  scene.num_outliers = static_cast<int> (scene.nodes.size ());
  return scene;
}

} // namespace test
} // namespace pcl_symmetry
