/** \file test_symmetry_editor.cpp  SymmetryEditor (thesis ch. 2.9.1): a brush stroke or a point
  * set on one instance edits the same region of every instance of its set, mirrored instances
  * included; displacements are rotated (and mirrored) into each instance; deletion removes only
  * the regions; undo restores the cloud bit for bit; bad input gives the documented errors. */

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/common/symmetry_set.h>
#include <pcl_symmetry/filters/symmetry_editor.h>
#include <pcl_symmetry/generation/generate_scene.h>

#include <pcl/common/io.h>
#include <pcl/console/print.h>
#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iostream>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

using pcl_symmetry::EditKind;
using pcl_symmetry::EditRegion;
using pcl_symmetry::EditResult;
using pcl_symmetry::EditSource;
using pcl_symmetry::Instance;
using pcl_symmetry::InstanceSet;
using pcl_symmetry::SymmetryEditor;
using pcl_symmetry::SymmetrySet;

namespace {

using CloudRGB = pcl::PointCloud<pcl::PointXYZRGB>;

Eigen::Vector3f
position (const pcl::PointXYZRGB& p)
{
  return Eigen::Vector3f (p.x, p.y, p.z);
}

/** \a transform^-1 applied to \a p, in double. */
Eigen::Vector3d
inverseApply (const Eigen::Matrix4d& transform, const Eigen::Vector3f& p)
{
  const Eigen::Matrix4d inverse = transform.inverse ();
  return inverse.topLeftCorner<3, 3> () * p.cast<double> () + inverse.topRightCorner<3, 1> ();
}

/** The facade of generateScene ("facade") as PointXYZRGB, every point grey. */
struct Facade
{
  CloudRGB::Ptr cloud{new CloudRGB};
  SymmetrySet truth;
};

const Facade&
facade ()
{
  static const Facade scene = [] {
    pcl_symmetry::GenerateOptions options;
    options.num_points = 100000;
    options.seed = 5;
    const pcl_symmetry::GeneratedScene generated = pcl_symmetry::generateScene ("facade", options);
    Facade result;
    pcl::copyPointCloud (*generated.cloud, *result.cloud);
    for (auto& p : *result.cloud) {
      p.r = p.g = p.b = 128;
      p.a = 255;
    }
    result.truth = generated.truth;
    return result;
  }();
  return scene;
}

const InstanceSet&
setNamed (const SymmetrySet& symmetry, const std::string& name)
{
  for (const InstanceSet& set : symmetry.instance_sets)
    if (set.name == name)
      return set;
  throw std::runtime_error ("no set " + name);
}

/** A point of \a instance near the lower left corner of its x-z bounding box. */
Eigen::Vector3f
lowerLeftPoint (const CloudRGB& cloud, const Instance& instance)
{
  Eigen::Vector3f lo = Eigen::Vector3f::Constant (1e30f), hi = -lo;
  for (const int i : instance.point_indices) {
    lo = lo.cwiseMin (position (cloud[i]));
    hi = hi.cwiseMax (position (cloud[i]));
  }
  const Eigen::Vector3f target (lo[0] + 0.25f, 0.5f * (lo[1] + hi[1]), lo[2] + 0.25f);
  int best = instance.point_indices.front ();
  for (const int i : instance.point_indices)
    if ((position (cloud[i]) - target).norm () < (position (cloud[best]) - target).norm ())
      best = i;
  return position (cloud[best]);
}

/** A brush stroke on instance \a source_k of \a set_name: every instance j gets exactly its
  * points whose urshape coordinates f_j^-1 (p) lie within the radius of f_i^-1 (centre). */
void
checkFacadeStroke (const std::string& set_name, std::size_t source_k, bool expect_mirrored)
{
  const Facade& scene = facade ();
  CloudRGB::Ptr cloud (new CloudRGB (*scene.cloud));
  const InstanceSet& set = setNamed (scene.truth, set_name);
  ASSERT_GT (set.instances.size (), source_k);
  bool any_mirrored = false;
  for (const Instance& instance : set.instances)
    any_mirrored = any_mirrored || instance.isReflection ();
  EXPECT_EQ (any_mirrored, expect_mirrored);

  const Instance& source = set.instances[source_k];
  const Eigen::Vector3f centre = lowerLeftPoint (*cloud, source);
  const float radius = 0.3f;
  const Eigen::Vector3d urshape_centre = inverseApply (source.transform, centre);

  SymmetryEditor<pcl::PointXYZRGB> editor;
  editor.setInputCloud (cloud);
  editor.setSymmetrySet (scene.truth);
  const EditResult result =
      editor.paint (EditSource::instance (source.id), EditRegion::brush (centre, radius), 255, 0, 0);
  ASSERT_TRUE (result.success);
  EXPECT_EQ (result.kind, EditKind::color);
  ASSERT_EQ (result.instances.size (), set.instances.size ());

  std::vector<std::size_t> counts;
  std::size_t total = 0;
  for (std::size_t k = 0; k < set.instances.size (); ++k) {
    const Instance& instance = set.instances[k];
    const std::vector<int>& painted = result.instances[k].indices;
    EXPECT_EQ (result.instances[k].instance_id, instance.id);
    EXPECT_TRUE (std::is_sorted (painted.begin (), painted.end ()));
    const std::set<int> painted_set (painted.begin (), painted.end ());
    // Every painted point maps back into the brush...
    for (const int i : painted) {
      EXPECT_LE ((inverseApply (instance.transform, position ((*cloud)[i])) - urshape_centre).norm (),
                 radius + 1e-4)
          << "instance " << instance.id << " point " << i;
      EXPECT_EQ ((*cloud)[i].r, 255);
    }
    // ... and every instance point well inside the brush is painted.
    std::size_t expected = 0;
    for (const int i : instance.point_indices) {
      const double d =
          (inverseApply (instance.transform, position ((*cloud)[i])) - urshape_centre).norm ();
      if (d < radius - 1e-4) {
        ++expected;
        EXPECT_TRUE (painted_set.count (i)) << "instance " << instance.id << " point " << i;
      }
    }
    counts.push_back (painted.size ());
    total += painted.size ();
    EXPECT_GE (painted.size (), expected);
  }
  EXPECT_EQ (result.num_changed, total);

  // Nothing else changed colour.
  std::size_t red = 0;
  for (const auto& p : *cloud)
    red += p.r == 255 ? 1 : 0;
  EXPECT_EQ (red, total);

  // Comparable counts: the brush covers the same urshape region, so apart from the density
  // (range, incidence) and occlusion the counts agree. Most windows lie within a factor of 4
  // of the median.
  std::vector<std::size_t> sorted = counts;
  std::sort (sorted.begin (), sorted.end ());
  const double median = static_cast<double> (sorted[sorted.size () / 2]);
  ASSERT_GT (median, 5.0);
  std::size_t comparable = 0;
  std::cout << "[ stroke   ] " << set_name << " counts per instance:";
  for (const std::size_t c : counts) {
    std::cout << " " << c;
    comparable += (c >= median / 4.0 && c <= median * 4.0) ? 1 : 0;
  }
  std::cout << "\n";
  EXPECT_GE (comparable * 4, counts.size () * 3);
}

/** A small chiral shape (a tilted grid, z = 0.05 x y + 0.02 x^2) and three copies: B mirrored
  * (x -> 3 - x), C rotated 90 degrees about z, E scaled by 2. Set 1 = {A, B, C, E} (ids
  * 1, 2, 3, 4), set 2 = two copies of a small square (ids 5, 6), then background points. */
template <typename PointT>
struct MirrorScene
{
  typename pcl::PointCloud<PointT>::Ptr cloud{new pcl::PointCloud<PointT>};
  SymmetrySet symmetry;
  std::size_t shape_size = 0;
  std::vector<Eigen::Matrix4d, Eigen::aligned_allocator<Eigen::Matrix4d>> transforms;
  std::vector<Eigen::Vector3f> shape;
  std::size_t background_begin = 0;
};

template <typename PointT>
MirrorScene<PointT>
makeMirrorScene (const Eigen::Vector3d& offset = Eigen::Vector3d::Zero ())
{
  MirrorScene<PointT> scene;
  for (int ix = 0; ix <= 20; ++ix)
    for (int iy = 0; iy <= 12; ++iy) {
      const float x = 0.05f * ix, y = 0.05f * iy;
      scene.shape.emplace_back (x, y, 0.05f * x * y + 0.02f * x * x);
    }
  scene.shape_size = scene.shape.size ();

  Eigen::Matrix4d a = Eigen::Matrix4d::Identity ();
  Eigen::Matrix4d b = Eigen::Matrix4d::Identity ();
  b (0, 0) = -1.0;
  b (0, 3) = 3.0;
  Eigen::Matrix4d c = Eigen::Matrix4d::Identity ();
  c.topLeftCorner<3, 3> () = Eigen::AngleAxisd (M_PI / 2, Eigen::Vector3d::UnitZ ()).toRotationMatrix ();
  c (0, 3) = 5.0;
  Eigen::Matrix4d e = Eigen::Matrix4d::Identity ();
  e.topLeftCorner<3, 3> () *= 2.0;
  e (1, 3) = 3.0;
  scene.transforms = {a, b, c, e};

  auto add = [&scene, &offset] (const Eigen::Vector3d& local) {
    PointT p;
    p.x = static_cast<float> (local[0] + offset[0]);
    p.y = static_cast<float> (local[1] + offset[1]);
    p.z = static_cast<float> (local[2] + offset[2]);
    if constexpr (pcl::traits::has_color_v<PointT>) {
      p.r = 10;
      p.g = 20;
      p.b = 30;
      p.a = 255;
    }
    if constexpr (pcl::traits::has_label_v<PointT>)
      p.label = 7;
    scene.cloud->push_back (p);
    return static_cast<int> (scene.cloud->size () - 1);
  };

  InstanceSet set;
  set.id = 1;
  set.name = "chiral";
  for (std::size_t k = 0; k < scene.transforms.size (); ++k) {
    Instance instance;
    instance.id = static_cast<int> (k + 1);
    instance.transform = scene.transforms[k];
    const Eigen::Matrix4d f = scene.transforms[k];
    for (const Eigen::Vector3f& s : scene.shape) {
      const Eigen::Vector3d q = f.topLeftCorner<3, 3> () * s.cast<double> () + f.topRightCorner<3, 1> ();
      instance.point_indices.push_back (add (q));
    }
    instance.num_points = instance.point_indices.size ();
    set.instances.push_back (instance);
  }
  scene.symmetry.instance_sets.push_back (set);

  InstanceSet squares;
  squares.id = 2;
  for (int k = 0; k < 2; ++k) {
    Instance instance;
    instance.id = 5 + k;
    instance.transform = Eigen::Matrix4d::Identity ();
    instance.transform (0, 3) = 2.0 * k;
    for (int ix = 0; ix < 5; ++ix)
      for (int iy = 0; iy < 5; ++iy)
        instance.point_indices.push_back (
            add (Eigen::Vector3d (0.05 * ix + 2.0 * k, -2.0 + 0.05 * iy, 0.0)));
    instance.num_points = instance.point_indices.size ();
    squares.instances.push_back (instance);
  }
  scene.symmetry.instance_sets.push_back (squares);

  // Background: a row right next to A (inside any brush near A's right edge) and a wall below.
  scene.background_begin = scene.cloud->size ();
  for (int iy = 0; iy <= 12; ++iy)
    add (Eigen::Vector3d (1.05, 0.05 * iy, 0.0));
  for (int ix = 0; ix < 40; ++ix)
    for (int iy = 0; iy < 10; ++iy)
      add (Eigen::Vector3d (0.2 * ix - 1.0, 0.2 * iy - 0.5, -0.5));
  scene.cloud->width = static_cast<std::uint32_t> (scene.cloud->size ());
  scene.cloud->height = 1;
  scene.symmetry.offset = offset;
  scene.symmetry.num_input_points = scene.cloud->size ();
  return scene;
}

/** The shape indices k (0 .. shape_size) of the painted points of each instance of set 1. */
std::vector<std::set<std::size_t>>
shapeIndices (const EditResult& result, std::size_t shape_size)
{
  std::vector<std::set<std::size_t>> out;
  for (std::size_t k = 0; k < result.instances.size (); ++k) {
    std::set<std::size_t> s;
    for (const int i : result.instances[k].indices)
      s.insert (static_cast<std::size_t> (i) - k * shape_size);
    out.push_back (s);
  }
  return out;
}

/** The shape indices within \a radius of shape point \a centre (brute force). */
std::set<std::size_t>
shapeBall (const std::vector<Eigen::Vector3f>& shape, const Eigen::Vector3f& centre, float radius)
{
  std::set<std::size_t> out;
  for (std::size_t k = 0; k < shape.size (); ++k)
    if ((shape[k] - centre).norm () <= radius)
      out.insert (k);
  return out;
}

/** The bits of \a value. */
std::uint32_t
bits (float value)
{
  std::uint32_t out;
  std::memcpy (&out, &value, sizeof (out));
  return out;
}

/** Every field of \a a and \a b has the same bits (x y z, and rgba / label / normal). */
template <typename PointT>
bool
samePoint (const PointT& a, const PointT& b)
{
  bool same = bits (a.x) == bits (b.x) && bits (a.y) == bits (b.y) && bits (a.z) == bits (b.z);
  if constexpr (pcl::traits::has_color_v<PointT>)
    same = same && a.rgba == b.rgba;
  if constexpr (pcl::traits::has_label_v<PointT>)
    same = same && a.label == b.label;
  if constexpr (pcl::traits::has_normal_v<PointT>)
    same = same && bits (a.normal_x) == bits (b.normal_x) &&
           bits (a.normal_y) == bits (b.normal_y) && bits (a.normal_z) == bits (b.normal_z) &&
           bits (a.curvature) == bits (b.curvature);
  return same;
}

template <typename PointT>
bool
bitIdentical (const pcl::PointCloud<PointT>& a, const pcl::PointCloud<PointT>& b)
{
  if (a.size () != b.size ())
    return false;
  for (std::size_t i = 0; i < a.size (); ++i)
    if (!samePoint (a[i], b[i]))
      return false;
  return true;
}

} // namespace

TEST (SymmetryEditor, FacadePaintStrokeReachesEveryWindow)
{
  checkFacadeStroke ("window_a", 4, false);
}

TEST (SymmetryEditor, FacadePaintStrokeOnMirroredShopWindows)
{
  // window_b: the bays right of the door hold mirrored copies; paint on the last one (mirrored).
  const InstanceSet& set = setNamed (facade ().truth, "window_b");
  checkFacadeStroke ("window_b", set.instances.size () - 1, true);
}

TEST (SymmetryEditor, PaintLandsOnMirroredRotatedAndScaledCounterparts)
{
  MirrorScene<pcl::PointXYZRGB> scene = makeMirrorScene<pcl::PointXYZRGB> ();
  SymmetryEditor<pcl::PointXYZRGB> editor;
  editor.setInputCloud (scene.cloud);
  editor.setSymmetrySet (scene.symmetry);
  const std::size_t n = scene.shape_size;

  // On A near its (chiral) lower-right corner: the brush also covers the background row at
  // x = 1.05, which belongs to no instance and must stay untouched.
  const std::size_t corner = 20 * 13 + 2; // x = 1.0, y = 0.1
  const float radius = 0.16f;
  const std::set<std::size_t> ball = shapeBall (scene.shape, scene.shape[corner], radius);
  EditResult result = editor.paint (EditSource::instance (1),
                                    EditRegion::brush (scene.shape[corner], radius), 200, 0, 0);
  ASSERT_TRUE (result.success);
  ASSERT_EQ (result.instances.size (), 4u);
  for (const std::set<std::size_t>& painted : shapeIndices (result, n))
    EXPECT_EQ (painted, ball);
  EXPECT_EQ (result.num_changed, 4 * ball.size ());
  for (std::size_t i = scene.background_begin; i < scene.cloud->size (); ++i)
    EXPECT_EQ ((*scene.cloud)[i].r, 10) << "background point " << i;
  // The mirrored counterpart of A's right edge is B's left edge (x = 2), not its right edge.
  for (const int i : result.instances[1].indices)
    EXPECT_LT ((*scene.cloud)[i].x, 2.2f);

  // A stroke on the mirrored instance B lands on the same shape points of A, C and E.
  const std::size_t other = 5 * 13 + 9;
  const Eigen::Vector3f on_b =
      (scene.transforms[1].topLeftCorner<3, 3> () * scene.shape[other].cast<double> () +
       scene.transforms[1].topRightCorner<3, 1> ()).cast<float> ();
  result = editor.paint (EditSource::instance (2), EditRegion::brush (on_b, 0.11f), 0, 200, 0);
  ASSERT_TRUE (result.success);
  for (const std::set<std::size_t>& painted : shapeIndices (result, n))
    EXPECT_EQ (painted, shapeBall (scene.shape, scene.shape[other], 0.11f));

  // On the urshape: f_j maps it to every instance (E gets twice the radius, it is 2x larger).
  result = editor.paint (EditSource::urshape (1), EditRegion::brush (scene.shape[0], 0.12f), 0, 0, 200);
  ASSERT_TRUE (result.success);
  for (const std::set<std::size_t>& painted : shapeIndices (result, n))
    EXPECT_EQ (painted, shapeBall (scene.shape, scene.shape[0], 0.12f));

  // The other set is never touched.
  for (const int i : scene.symmetry.instance_sets[1].instances[0].point_indices)
    EXPECT_EQ ((*scene.cloud)[i].r, 10);
}

TEST (SymmetryEditor, PointSetPaintUsesTheMatchRadius)
{
  MirrorScene<pcl::PointXYZRGBNormal> scene = makeMirrorScene<pcl::PointXYZRGBNormal> ();
  SymmetryEditor<pcl::PointXYZRGBNormal> editor;
  editor.setInputCloud (scene.cloud);
  editor.setSymmetrySet (scene.symmetry);
  const std::size_t n = scene.shape_size;
  // B is given as the source (mirrored) by its own indices n + k.
  std::vector<int> indices;
  std::set<std::size_t> chosen;
  for (std::size_t k = 0; k < n; k += 7) {
    indices.push_back (static_cast<int> (n + k));
    chosen.insert (k);
  }
  // A small match radius: exactly the counterparts.
  editor.setMatchRadius (0.01);
  EditResult result = editor.paint (EditSource::instance (2), EditRegion::points (indices), 1, 2, 3);
  ASSERT_TRUE (result.success);
  for (std::size_t k = 0; k < 4; ++k) {
    std::set<std::size_t> painted;
    for (const int i : result.instances[k].indices)
      painted.insert (static_cast<std::size_t> (i) - k * n);
    EXPECT_EQ (painted, chosen) << "instance " << result.instances[k].instance_id;
  }
  // Automatic radius (the point spacing): the counterparts plus at most their grid neighbours.
  editor.setMatchRadius (0.0);
  result = editor.paint (EditSource::instance (2), EditRegion::points (indices), 4, 5, 6);
  ASSERT_TRUE (result.success);
  for (std::size_t k = 0; k < 4; ++k) {
    if (k == 1) {
      EXPECT_EQ (result.instances[k].indices.size (), indices.size ());
      continue;
    }
    std::set<std::size_t> painted;
    for (const int i : result.instances[k].indices)
      painted.insert (static_cast<std::size_t> (i) - k * n);
    for (const std::size_t c : chosen)
      EXPECT_TRUE (painted.count (c));
    for (const std::size_t p : painted) {
      float nearest = 1e30f;
      for (const std::size_t c : chosen)
        nearest = std::min (nearest, (scene.shape[p] - scene.shape[c]).norm ());
      EXPECT_LE (nearest, 0.05f * 1.01f);
    }
  }
}

TEST (SymmetryEditor, TranslationIsMirroredRotatedAndScaled)
{
  MirrorScene<pcl::PointXYZRGB> scene = makeMirrorScene<pcl::PointXYZRGB> ();
  const CloudRGB before = *scene.cloud;
  SymmetryEditor<pcl::PointXYZRGB> editor;
  editor.setInputCloud (scene.cloud);
  editor.setSymmetrySet (scene.symmetry);
  const std::size_t n = scene.shape_size;
  const Eigen::Vector3f v (0.01f, 0.02f, 0.03f);
  const std::size_t centre = 8 * 13 + 6;
  // The edit is made on C (rotated): v is in C's frame.
  const Eigen::Matrix4d& fc = scene.transforms[2];
  const Eigen::Vector3f on_c =
      (fc.topLeftCorner<3, 3> () * scene.shape[centre].cast<double> () + fc.topRightCorner<3, 1> ())
          .cast<float> ();
  const EditResult result = editor.translate (EditSource::instance (3), EditRegion::brush (on_c, 0.12f), v);
  ASSERT_TRUE (result.success);
  EXPECT_EQ (result.kind, EditKind::displacement);
  const std::set<std::size_t> ball = shapeBall (scene.shape, scene.shape[centre], 0.12f);
  std::set<int> moved_expected;
  for (std::size_t k = 0; k < 4; ++k) {
    // Instance k moves by L_k L_c^-1 v.
    const Eigen::Matrix3d linear =
        scene.transforms[k].topLeftCorner<3, 3> () * fc.topLeftCorner<3, 3> ().inverse ();
    const Eigen::Vector3f expected = (linear * v.cast<double> ()).cast<float> ();
    std::set<std::size_t> moved;
    for (const int i : result.instances[k].indices) {
      moved.insert (static_cast<std::size_t> (i) - k * n);
      moved_expected.insert (i);
      const Eigen::Vector3f d = position ((*scene.cloud)[i]) - position (before[i]);
      EXPECT_LT ((d - expected).norm (), 1e-5f) << "instance " << k + 1 << ": " << d.transpose ()
                                               << " vs " << expected.transpose ();
    }
    EXPECT_EQ (moved, ball);
  }
  // B is mirrored in x: its x displacement has the opposite sign of A's.
  const int a_point = result.instances[0].indices.front ();
  const int b_point = result.instances[1].indices.front ();
  EXPECT_LT (((*scene.cloud)[a_point].x - before[a_point].x) * ((*scene.cloud)[b_point].x - before[b_point].x), 0.0f);
  for (std::size_t i = 0; i < before.size (); ++i) {
    if (!moved_expected.count (static_cast<int> (i))) {
      EXPECT_TRUE (samePoint (before[i], (*scene.cloud)[i])) << "point " << i;
    }
  }
}

TEST (SymmetryEditor, DisplacementFieldIsCarriedToEveryInstance)
{
  MirrorScene<pcl::PointXYZRGB> scene = makeMirrorScene<pcl::PointXYZRGB> ();
  const CloudRGB before = *scene.cloud;
  SymmetryEditor<pcl::PointXYZRGB> editor;
  editor.setInputCloud (scene.cloud);
  editor.setSymmetrySet (scene.symmetry);
  editor.setMatchRadius (0.01);
  const std::size_t n = scene.shape_size;
  std::vector<int> indices;
  std::vector<Eigen::Vector3f> field;
  for (std::size_t k = 0; k < n; k += 3) {
    indices.push_back (static_cast<int> (k));
    field.emplace_back (0.02f * scene.shape[k][0], -0.01f, 0.03f * scene.shape[k][1]);
  }
  const EditResult result = editor.displace (EditSource::instance (1), indices, field);
  ASSERT_TRUE (result.success);
  for (std::size_t k = 0; k < 4; ++k) {
    ASSERT_EQ (result.instances[k].indices.size (), indices.size ());
    const Eigen::Matrix3d linear = scene.transforms[k].topLeftCorner<3, 3> ();
    for (std::size_t q = 0; q < indices.size (); ++q) {
      const int i = static_cast<int> (k * n) + indices[q];
      EXPECT_EQ (result.instances[k].indices[q], i);
      const Eigen::Vector3f expected = (linear * field[q].cast<double> ()).cast<float> ();
      const Eigen::Vector3f d = position ((*scene.cloud)[i]) - position (before[i]);
      EXPECT_LT ((d - expected).norm (), 1e-5f) << "instance " << k + 1;
    }
  }
  // The tree is rebuilt after the move: a brush at a moved point of A finds it.
  const int moved = indices[5];
  const EditResult found = editor.findCorrespondingRegions (
      EditSource::instance (1), EditRegion::brush (position ((*scene.cloud)[moved]), 1e-3f));
  ASSERT_TRUE (found.success);
  EXPECT_EQ (found.instances[0].indices, std::vector<int> ({moved}));
}

TEST (SymmetryEditor, DeletionRemovesOnlyTheRegions)
{
  MirrorScene<pcl::PointXYZRGB> scene = makeMirrorScene<pcl::PointXYZRGB> ();
  const CloudRGB before = *scene.cloud;
  SymmetryEditor<pcl::PointXYZRGB> editor;
  editor.setInputCloud (scene.cloud);
  editor.setSymmetrySet (scene.symmetry);
  EXPECT_EQ (editor.getKeptIndices ().size (), scene.cloud->size ());
  const std::size_t n = scene.shape_size;
  const std::size_t corner = 20 * 13 + 6;
  const EditResult result =
      editor.remove (EditSource::instance (1), EditRegion::brush (scene.shape[corner], 0.2f));
  ASSERT_TRUE (result.success);
  EXPECT_EQ (result.kind, EditKind::deletion);
  const std::set<std::size_t> ball = shapeBall (scene.shape, scene.shape[corner], 0.2f);
  std::set<int> removed;
  for (std::size_t k = 0; k < 4; ++k)
    for (const int i : result.instances[k].indices) {
      removed.insert (i);
      EXPECT_TRUE (ball.count (static_cast<std::size_t> (i) - k * n));
      EXPECT_TRUE (editor.isDeleted (i));
    }
  EXPECT_EQ (removed.size (), 4 * ball.size ());
  // kept = everything else, in order; the background row beside A's edge is kept.
  std::vector<int> expected_kept;
  for (int i = 0; i < static_cast<int> (scene.cloud->size ()); ++i)
    if (!removed.count (i))
      expected_kept.push_back (i);
  EXPECT_EQ (result.kept_indices, expected_kept);
  EXPECT_EQ (editor.getKeptIndices (), expected_kept);
  // The cloud itself is untouched (indices stay valid).
  EXPECT_TRUE (bitIdentical (before, *scene.cloud));
  // Deleted points are skipped by later edits.
  const EditResult paint =
      editor.paint (EditSource::instance (1), EditRegion::brush (scene.shape[corner], 0.3f), 1, 1, 1);
  ASSERT_TRUE (paint.success);
  for (const auto& edit : paint.instances)
    for (const int i : edit.indices)
      EXPECT_FALSE (removed.count (i));
  EXPECT_GT (paint.num_changed, 0u);
}

TEST (SymmetryEditor, UndoRestoresTheCloudBitForBit)
{
  MirrorScene<pcl::PointXYZRGBL> scene = makeMirrorScene<pcl::PointXYZRGBL> ();
  const pcl::PointCloud<pcl::PointXYZRGBL> before = *scene.cloud;
  SymmetryEditor<pcl::PointXYZRGBL> editor;
  editor.setInputCloud (scene.cloud);
  editor.setSymmetrySet (scene.symmetry);
  const auto brush = EditRegion::brush (scene.shape[100], 0.15f);
  std::vector<int> indices = {3, 50, 51, 52, 120};
  std::vector<Eigen::Vector3f> field (indices.size (), Eigen::Vector3f (0.001f, 0.003f, -0.007f));
  ASSERT_TRUE (editor.paint (EditSource::instance (1), brush, 9, 8, 7).success);
  ASSERT_TRUE (editor.setLabel (EditSource::instance (2), EditRegion::brush (scene.cloud->points[400].getVector3fMap (), 0.1f), 42).success);
  ASSERT_TRUE (editor.translate (EditSource::urshape (1), brush, Eigen::Vector3f (0.1f, 0.0f, 0.0f)).success);
  ASSERT_TRUE (editor.displace (EditSource::instance (1), indices, field).success);
  ASSERT_TRUE (editor.remove (EditSource::instance (3), EditRegion::points ({2 * static_cast<int> (scene.shape_size) + 10})).success);
  ASSERT_TRUE (editor.paint (EditSource::instance (4), EditRegion::brush (Eigen::Vector3f (50, 50, 50), 0.1f), 1, 1, 1).success); // hits nothing: still one step
  EXPECT_EQ (editor.historySize (), 6u);
  EXPECT_FALSE (bitIdentical (before, *scene.cloud));

  const EditKind kinds[] = {EditKind::color, EditKind::deletion, EditKind::displacement,
                            EditKind::displacement, EditKind::label, EditKind::color};
  for (const EditKind kind : kinds) {
    const EditResult undone = editor.undo ();
    ASSERT_TRUE (undone.success);
    EXPECT_EQ (undone.kind, kind);
  }
  EXPECT_EQ (editor.historySize (), 0u);
  EXPECT_TRUE (bitIdentical (before, *scene.cloud));
  EXPECT_EQ (editor.getKeptIndices ().size (), before.size ());
  EXPECT_FALSE (editor.undo ().success); // empty history

  // The history limit drops the oldest edits.
  editor.setHistoryLimit (2);
  for (int k = 0; k < 3; ++k)
    ASSERT_TRUE (editor.paint (EditSource::instance (1), brush, 1, 2, static_cast<std::uint8_t> (k)).success);
  EXPECT_EQ (editor.historySize (), 2u);
}

TEST (SymmetryEditor, LabelsOnPointXYZL)
{
  MirrorScene<pcl::PointXYZL> scene = makeMirrorScene<pcl::PointXYZL> ();
  SymmetryEditor<pcl::PointXYZL> editor;
  editor.setInputCloud (scene.cloud);
  editor.setSymmetrySet (scene.symmetry);
  const EditResult result = editor.setLabel (EditSource::instance (1), EditRegion::brush (scene.shape[40], 0.1f), 3);
  ASSERT_TRUE (result.success);
  EXPECT_EQ (result.kind, EditKind::label);
  std::size_t labelled = 0;
  for (const auto& p : *scene.cloud)
    labelled += p.label == 3 ? 1 : 0;
  EXPECT_EQ (labelled, 4 * shapeBall (scene.shape, scene.shape[40], 0.1f).size ());
  EXPECT_EQ (result.num_changed, labelled);
  // No colour on PointXYZL: a documented runtime error, nothing changes.
  EXPECT_FALSE (editor.paint (EditSource::instance (1), EditRegion::brush (scene.shape[40], 0.1f), 1, 2, 3).success);
  EXPECT_EQ (editor.historySize (), 1u);
}

TEST (SymmetryEditor, CloudInFileCoordinatesUsesTheOffset)
{
  const Eigen::Vector3d offset (1000.0, -2000.0, 30.0);
  MirrorScene<pcl::PointXYZRGB> local = makeMirrorScene<pcl::PointXYZRGB> ();
  MirrorScene<pcl::PointXYZRGB> file = makeMirrorScene<pcl::PointXYZRGB> (offset);
  SymmetryEditor<pcl::PointXYZRGB> local_editor, file_editor;
  local_editor.setInputCloud (local.cloud);
  local_editor.setSymmetrySet (local.symmetry);
  file_editor.setInputCloud (file.cloud);
  file_editor.setSymmetrySet (file.symmetry); // transforms local, offset set
  file_editor.setCloudInFileFrame (true);
  const Eigen::Vector3f centre = local.shape[150];
  const EditResult a = local_editor.paint (EditSource::instance (2), EditRegion::brush (
      position ((*local.cloud)[local.shape_size + 150]), 0.13f), 1, 1, 1);
  const EditResult b = file_editor.paint (EditSource::instance (2), EditRegion::brush (
      position ((*file.cloud)[file.shape_size + 150]), 0.13f), 1, 1, 1);
  ASSERT_TRUE (a.success);
  ASSERT_TRUE (b.success);
  ASSERT_EQ (a.instances.size (), b.instances.size ());
  for (std::size_t k = 0; k < a.instances.size (); ++k)
    EXPECT_EQ (a.instances[k].indices, b.instances[k].indices);
  EXPECT_EQ (shapeIndices (b, file.shape_size)[0], shapeBall (local.shape, centre, 0.13f));
  // Without the switch the file-frame cloud is read as local: the mapped brush misses.
  SymmetryEditor<pcl::PointXYZRGB> wrong;
  wrong.setInputCloud (file.cloud);
  wrong.setSymmetrySet (file.symmetry);
  const EditResult c = wrong.paint (EditSource::instance (2), EditRegion::brush (
      position ((*file.cloud)[file.shape_size + 150]), 0.13f), 1, 1, 1);
  ASSERT_TRUE (c.success);
  EXPECT_TRUE (c.instances[2].indices.empty ());
}

TEST (SymmetryEditor, BadInputGivesTheDocumentedErrors)
{
  pcl::console::setVerbosityLevel (pcl::console::L_ALWAYS); // the errors are expected
  MirrorScene<pcl::PointXYZRGB> scene = makeMirrorScene<pcl::PointXYZRGB> ();
  const CloudRGB before = *scene.cloud;
  const auto brush = EditRegion::brush (scene.shape[10], 0.1f);

  {
    SymmetryEditor<pcl::PointXYZRGB> editor; // no cloud
    editor.setSymmetrySet (scene.symmetry);
    EXPECT_FALSE (editor.paint (EditSource::instance (1), brush, 1, 1, 1).success);
    editor.setInputCloud (CloudRGB::Ptr (new CloudRGB)); // empty cloud
    EXPECT_FALSE (editor.paint (EditSource::instance (1), brush, 1, 1, 1).success);
  }
  {
    SymmetryEditor<pcl::PointXYZRGB> editor; // no symmetry
    editor.setInputCloud (scene.cloud);
    EXPECT_FALSE (editor.paint (EditSource::instance (1), brush, 1, 1, 1).success);
    editor.setSymmetrySet (SymmetrySet ());
    EXPECT_FALSE (editor.remove (EditSource::instance (1), brush).success);
  }
  {
    SymmetryEditor<pcl::PointXYZRGB> editor; // an instance index beyond the cloud
    SymmetrySet broken = scene.symmetry;
    broken.instance_sets[0].instances[2].point_indices.push_back (static_cast<int> (scene.cloud->size ()) + 5);
    editor.setInputCloud (scene.cloud);
    editor.setSymmetrySet (broken);
    EXPECT_FALSE (editor.paint (EditSource::instance (1), brush, 1, 1, 1).success);
  }
  {
    SymmetryEditor<pcl::PointXYZRGB> editor; // a singular transform
    SymmetrySet broken = scene.symmetry;
    broken.instance_sets[0].instances[1].transform.topLeftCorner<3, 3> ().setZero ();
    editor.setInputCloud (scene.cloud);
    editor.setSymmetrySet (broken);
    EXPECT_FALSE (editor.paint (EditSource::instance (1), brush, 1, 1, 1).success);
  }
  SymmetryEditor<pcl::PointXYZRGB> editor;
  editor.setInputCloud (scene.cloud);
  editor.setSymmetrySet (scene.symmetry);
  // Negative, zero and NaN radii; a NaN centre.
  EXPECT_FALSE (editor.paint (EditSource::instance (1), EditRegion::brush (scene.shape[10], -0.1f), 1, 1, 1).success);
  EXPECT_FALSE (editor.paint (EditSource::instance (1), EditRegion::brush (scene.shape[10], 0.0f), 1, 1, 1).success);
  EXPECT_FALSE (editor.remove (EditSource::instance (1), EditRegion::brush (scene.shape[10], std::nanf (""))).success);
  EXPECT_FALSE (editor.paint (EditSource::instance (1), EditRegion::brush (Eigen::Vector3f::Constant (std::nanf ("")), 0.1f), 1, 1, 1).success);
  // Unknown instance / set.
  EXPECT_FALSE (editor.paint (EditSource::instance (99), brush, 1, 1, 1).success);
  EXPECT_FALSE (editor.paint (EditSource::urshape (7), brush, 1, 1, 1).success);
  // Point sets: outside the cloud, not on the source instance, on an urshape.
  EXPECT_FALSE (editor.paint (EditSource::instance (1), EditRegion::points ({-1}), 1, 1, 1).success);
  EXPECT_FALSE (editor.paint (EditSource::instance (1), EditRegion::points ({static_cast<int> (scene.cloud->size ())}), 1, 1, 1).success);
  EXPECT_FALSE (editor.paint (EditSource::instance (1), EditRegion::points ({static_cast<int> (scene.shape_size)}), 1, 1, 1).success);
  EXPECT_FALSE (editor.paint (EditSource::urshape (1), EditRegion::points ({0}), 1, 1, 1).success);
  // Displacements: not parallel, twice the same point, not finite.
  EXPECT_FALSE (editor.displace (EditSource::instance (1), {0, 1}, {Eigen::Vector3f::Zero ()}).success);
  EXPECT_FALSE (editor.displace (EditSource::instance (1), {0, 0}, {Eigen::Vector3f::Zero (), Eigen::Vector3f::Zero ()}).success);
  EXPECT_FALSE (editor.displace (EditSource::instance (1), {0}, {Eigen::Vector3f::Constant (INFINITY)}).success);
  EXPECT_FALSE (editor.translate (EditSource::instance (1), brush, Eigen::Vector3f::Constant (std::nanf (""))).success);
  // No label field on PointXYZRGB.
  EXPECT_FALSE (editor.setLabel (EditSource::instance (1), brush, 3).success);
  // Setters throw.
  EXPECT_THROW (editor.setMatchRadius (-1.0), pcl_symmetry::ParameterError);
  EXPECT_THROW (editor.setMatchRadius (INFINITY), pcl_symmetry::ParameterError);
  // None of it changed anything.
  EXPECT_EQ (editor.historySize (), 0u);
  EXPECT_FALSE (editor.undo ().success);
  EXPECT_TRUE (bitIdentical (before, *scene.cloud));
  pcl::console::setVerbosityLevel (pcl::console::L_INFO);
}

TEST (SymmetryEditor, BrushStrokeTimingIsPrinted)
{
  // Prints only: speed is measured, never asserted (CONTRIBUTING.md). The 1M-point figure
  // comes from example_symmetry_editor.
  const Facade& scene = facade ();
  CloudRGB::Ptr cloud (new CloudRGB (*scene.cloud));
  SymmetryEditor<pcl::PointXYZRGB> editor;
  editor.setInputCloud (cloud);
  editor.setSymmetrySet (scene.truth);
  const Instance& source = setNamed (scene.truth, "window_a").instances[0];
  const Eigen::Vector3f centre = lowerLeftPoint (*cloud, source);
  const auto t0 = std::chrono::steady_clock::now ();
  ASSERT_TRUE (editor.paint (EditSource::instance (source.id), EditRegion::brush (centre, 0.3f), 1, 2, 3).success);
  const auto t1 = std::chrono::steady_clock::now ();
  const int strokes = 50;
  for (int k = 0; k < strokes; ++k)
    ASSERT_TRUE (editor.paint (EditSource::instance (source.id),
                               EditRegion::brush (centre + Eigen::Vector3f (0.01f * k, 0.0f, 0.0f), 0.3f), 1, 2, 3).success);
  const auto t2 = std::chrono::steady_clock::now ();
  std::cout << "[ timing   ] " << cloud->size () << " points: first stroke (kd-tree build) "
            << std::chrono::duration<double, std::milli> (t1 - t0).count () << " ms, then "
            << std::chrono::duration<double, std::milli> (t2 - t1).count () / strokes
            << " ms per stroke\n";
}
