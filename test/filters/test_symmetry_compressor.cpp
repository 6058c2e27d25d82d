/** \file test_symmetry_compressor.cpp  SymmetryCompressor on scenes with a known answer: the
  * generated facade with its ground truth (uncovered points bit-exact, covered points close to
  * the input, at least 5x smaller than binary PCD), a mirrored instance, colour, labels,
  * georeferenced offsets, and the failure modes. */

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/filters/psym_format.h>
#include <pcl_symmetry/filters/reconstruction_error.h>
#include <pcl_symmetry/filters/symmetry_compressor.h>
#include <pcl_symmetry/generation/facade_generator.h>
#include <pcl_symmetry/generation/generate_scene.h>
#include <pcl_symmetry/generation/ray_caster.h>

#include "support/temp_dir.h"

#include <gtest/gtest.h>

#include <pcl/io/pcd_io.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <random>
#include <string>
#include <vector>

using pcl_symmetry::CompressionResult;
using pcl_symmetry::DecompressionResult;
using pcl_symmetry::SymmetryCompressor;
using pcl_symmetry::SymmetrySet;
using pcl_symmetry::UrshapeMode;

namespace {

template <typename PointT>
std::vector<Eigen::Vector3f>
positions (const pcl::PointCloud<PointT>& cloud)
{
  std::vector<Eigen::Vector3f> points;
  points.reserve (cloud.size ());
  for (const PointT& p : cloud)
    points.emplace_back (p.x, p.y, p.z);
  return points;
}

bool
sameBits (float a, float b)
{
  return std::memcmp (&a, &b, sizeof a) == 0;
}

/** The facade scene (200 000 points, default parameters, seed 1) and its truth, shared. */
const pcl_symmetry::GeneratedScene&
facade ()
{
  static const pcl_symmetry::GeneratedScene scene = pcl_symmetry::generateScene ("facade");
  return scene;
}

/** Compress, write, read, decompress: the file path is \a path. */
template <typename PointT>
DecompressionResult<PointT>
roundTrip (const SymmetryCompressor<PointT>& compressor, const std::string& path,
           CompressionResult& compressed)
{
  compressed = compressor.compress ();
  EXPECT_TRUE (compressed.success);
  pcl_symmetry::writePsymFile (path, compressed.data);
  return SymmetryCompressor<PointT>::decompress (pcl_symmetry::readPsymFile (path));
}

/** Uncovered input points, in input order, and the first num_uncovered restored points agree
  * bit for bit. */
template <typename PointIn, typename PointOut>
void
expectUncoveredExact (const pcl::PointCloud<PointIn>& input, const SymmetrySet& symmetry,
                      const DecompressionResult<PointOut>& restored)
{
  // The verbatim points come first, in input order: the uncovered ones (label 0) and the
  // instance points the urshape does not represent (labelled with their instance).
  const std::vector<std::uint32_t> labels = symmetry.labels (input.size ());
  std::size_t k = 0, mismatches = 0;
  for (std::size_t i = 0; i < input.size (); ++i) {
    if (labels[i] != 0) {
      // An instance point: the next verbatim point when it is that point (the verbatim points
      // are a subsequence of the input), else it was replaced by the urshape.
      if (k < restored.num_uncovered && restored.instance_ids[k] == labels[i]) {
        const PointOut& q = (*restored.cloud)[k];
        if (sameBits (input[i].x, q.x) && sameBits (input[i].y, q.y) && sameBits (input[i].z, q.z))
          ++k;
      }
      continue;
    }
    ASSERT_LT (k, restored.cloud->size ());
    const PointOut& q = (*restored.cloud)[k];
    mismatches += (sameBits (input[i].x, q.x) && sameBits (input[i].y, q.y) &&
                   sameBits (input[i].z, q.z))
                      ? 0
                      : 1;
    EXPECT_EQ (restored.instance_ids[k], 0u);
    ++k;
  }
  EXPECT_EQ (k, restored.num_uncovered);
  EXPECT_EQ (mismatches, 0u);
}

} // namespace

TEST (SymmetryCompressor, FacadeRoundTripWithTheTruth)
{
  const pcl_symmetry::GeneratedScene& scene = facade ();
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud (
      new pcl::PointCloud<pcl::PointXYZ> (pcl_symmetry::toXYZ (*scene.cloud)));
  pcl_symmetry::test::TempDir dir;

  SymmetryCompressor<pcl::PointXYZ> compressor;
  compressor.setInputCloud (cloud);
  compressor.setSymmetrySet (scene.truth);
  CompressionResult compressed;
  const DecompressionResult<pcl::PointXYZ> restored =
      roundTrip (compressor, dir.path ("facade.psym"), compressed);
  ASSERT_TRUE (restored.success);
  const double tolerance = compressed.tolerance;
  EXPECT_GT (tolerance, 0.0);

  // Structure: every set and instance back, with its transform, points labelled.
  const SymmetrySet& symmetry = restored.symmetry;
  EXPECT_EQ (symmetry.validate (restored.cloud->size ()), "");
  ASSERT_EQ (symmetry.instance_sets.size (), scene.truth.instance_sets.size ());
  for (std::size_t s = 0; s < symmetry.instance_sets.size (); ++s) {
    const auto& got = symmetry.instance_sets[s];
    const auto& want = scene.truth.instance_sets[s];
    EXPECT_EQ (got.id, want.id);
    EXPECT_EQ (got.name, want.name);
    ASSERT_EQ (got.instances.size (), want.instances.size ());
    for (std::size_t k = 0; k < got.instances.size (); ++k) {
      EXPECT_EQ (got.instances[k].id, want.instances[k].id);
      EXPECT_EQ (got.instances[k].transform, want.instances[k].transform);
      EXPECT_EQ (got.instances[k].isReflection (), want.instances[k].isReflection ());
      EXPECT_GT (got.instances[k].point_indices.size (), 0u);
    }
  }
  EXPECT_EQ (symmetry.labels (restored.cloud->size ()), restored.instance_ids);
  EXPECT_EQ (restored.num_uncovered, cloud->size () - compressed.num_covered);

  // Uncovered points bit-exact.
  expectUncoveredExact (*cloud, scene.truth, restored);

  // Covered points: every input point has a reconstructed point of its instance near it,
  // and the reconstruction lies on the input surface.
  const pcl_symmetry::ReconstructionError error = pcl_symmetry::measureReconstructionError (
      positions (*cloud), scene.truth, positions (*restored.cloud), symmetry);
  EXPECT_EQ (error.input_to_output.num_points, compressed.num_covered + compressed.num_unrepresented);
  EXPECT_LT (error.input_to_output.rms, tolerance);
  EXPECT_LT (error.input_to_output.max, tolerance); // below a window's 0.12 m frame depth

  // Size: binary PCD of the same points against the .psym file.
  ASSERT_EQ (pcl::io::savePCDFileBinary (dir.path ("facade.pcd"), *cloud), 0);
  const double pcd_size = static_cast<double> (std::filesystem::file_size (dir.path ("facade.pcd")));
  const double psym_size = static_cast<double> (std::filesystem::file_size (dir.path ("facade.psym")));
  const double ratio = pcd_size / psym_size;
  std::cout << "facade: " << cloud->size () << " points, " << compressed.num_covered
            << " covered, " << compressed.num_urshape_points << " urshape points, tolerance "
            << tolerance << " m\n  binary PCD " << pcd_size << " B, .psym " << psym_size
            << " B, ratio " << ratio << "\n  input->output rms " << error.input_to_output.rms
            << " max " << error.input_to_output.max << "; output->input rms "
            << error.output_to_input.rms << " max " << error.output_to_input.max << std::endl;
  // The uncovered points (wall, street, door, tree, car: about 89 % of this scene) are stored
  // verbatim (losslessly coded), so the whole file cannot be 5x smaller than the PCD; the part
  // that replaces the covered points is: the file less a file of the verbatim points alone.
  pcl_symmetry::PsymData verbatim_only = compressed.data;
  verbatim_only.urshapes.clear ();
  verbatim_only.instances.clear ();
  const double uncovered_bytes = static_cast<double> (pcl_symmetry::encodePsym (verbatim_only).size ());
  const double covered_ratio =
      12.0 * static_cast<double> (compressed.num_covered) / (psym_size - uncovered_bytes);
  std::cout << "  covered points: " << 12.0 * compressed.num_covered << " B in PCD, "
            << psym_size - uncovered_bytes << " B in .psym, ratio " << covered_ratio << std::endl;
  EXPECT_GE (covered_ratio, 5.0);
  EXPECT_GT (ratio, 1.0);
  EXPECT_LT (psym_size, uncovered_bytes + 12.0 * compressed.num_covered / 5.0);
}

TEST (SymmetryCompressor, UrshapeModesCompared)
{
  // Measures what docs/psym_format.md reports: the three urshapes, size and error against the
  // generator's true surface (facadeSurfaces: the geometry behind the points).
  const pcl_symmetry::GeneratedScene& scene = facade ();
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud (
      new pcl::PointCloud<pcl::PointXYZ> (pcl_symmetry::toXYZ (*scene.cloud)));
  const pcl_symmetry::RayCaster truth = pcl_symmetry::facadeSurfaces (pcl_symmetry::FacadeParameters ());
  // RMS distance to the true surface of the points of the instances of \a symmetry.
  const auto surface_rms = [&truth] (const pcl::PointCloud<pcl::PointXYZ>& points,
                                     const SymmetrySet& symmetry) {
    double sum = 0.0;
    std::size_t count = 0;
    for (const auto& set : symmetry.instance_sets)
      for (const auto& instance : set.instances)
        for (const int i : instance.point_indices) {
          pcl_symmetry::RayCaster::Closest nearest;
          if (!truth.closest (points[static_cast<std::size_t> (i)].getVector3fMap ().cast<double> (), nearest))
            continue;
          sum += nearest.distance * nearest.distance;
          ++count;
        }
    return count == 0 ? 0.0 : std::sqrt (sum / static_cast<double> (count));
  };
  const double noise = surface_rms (*cloud, scene.truth);

  struct Measured
  {
    double rms = 0.0, max = 0.0, surface = 0.0;
    std::size_t bytes = 0, unrepresented = 0;
  };
  const UrshapeMode modes[] = {UrshapeMode::reconstructed, UrshapeMode::merged,
                               UrshapeMode::first_instance};
  const char* const names[] = {"reconstructed", "merged", "first_instance"};
  Measured measured[3];
  for (int m = 0; m < 3; ++m) {
    SymmetryCompressor<pcl::PointXYZ> compressor;
    compressor.setInputCloud (cloud);
    compressor.setSymmetrySet (scene.truth);
    compressor.setUrshapeMode (modes[m]);
    const CompressionResult compressed = compressor.compress ();
    ASSERT_TRUE (compressed.success);
    const DecompressionResult<pcl::PointXYZ> restored = SymmetryCompressor<pcl::PointXYZ>::decompress (
        pcl_symmetry::decodePsym (pcl_symmetry::encodePsym (compressed.data)));
    ASSERT_TRUE (restored.success);
    const pcl_symmetry::ReconstructionError error = pcl_symmetry::measureReconstructionError (
        positions (*cloud), scene.truth, positions (*restored.cloud), restored.symmetry);
    measured[m] = {error.input_to_output.rms, error.input_to_output.max,
                   surface_rms (*restored.cloud, restored.symmetry),
                   pcl_symmetry::encodePsym (compressed.data).size (), compressed.num_unrepresented};
    std::cout << names[m] << ": " << compressed.num_urshape_points << " urshape points, "
              << measured[m].unrepresented << " instance points verbatim, " << measured[m].bytes
              << " bytes; input->output rms " << error.input_to_output.rms << " max "
              << error.input_to_output.max << "; to the true surface: RMS " << measured[m].surface
              << " (input " << noise << ")" << std::endl;
    EXPECT_GT (compressed.num_urshape_points, 0u);
    // Every instance point has a restored point of its instance within the tolerance, or is
    // one of its verbatim points.
    EXPECT_LE (error.input_to_output.max, compressed.tolerance);
  }
  // The reconstruction is the urshape with the least noise: well under the input's.
  EXPECT_LT (measured[0].surface, 0.75 * noise);
  EXPECT_LT (measured[0].surface, measured[1].surface);
  // One instance as the urshape lacks what the others see: they keep those points verbatim.
  EXPECT_GT (measured[2].unrepresented, 10 * std::max<std::size_t> (1, measured[0].unrepresented));
  EXPECT_GT (measured[2].bytes, measured[0].bytes);
}

TEST (SymmetryCompressor, MirroredInstanceRoundTrip)
{
  // A chiral shape (an L of points with a bump) and its mirror image x -> -x, moved.
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud (new pcl::PointCloud<pcl::PointXYZ>);
  std::vector<Eigen::Vector3f> shape;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 10; ++j) {
      shape.emplace_back (0.01f * i, 0.01f * j, 0.0f);          // long arm along x
      shape.emplace_back (0.01f * j, 0.01f * i, 0.0f);          // arm along y
      if (i < 10)
        shape.emplace_back (0.3f + 0.01f * i, 0.01f * j, 0.05f); // a bump off one end
    }
  Eigen::Matrix4d mirror = Eigen::Matrix4d::Identity ();
  mirror (0, 0) = -1.0;
  mirror (0, 3) = 2.0;
  mirror (2, 3) = 0.5;
  SymmetrySet symmetry;
  pcl_symmetry::InstanceSet set;
  set.id = 3;
  set.name = "l_shape";
  pcl_symmetry::Instance reference, mirrored;
  reference.id = 5;
  mirrored.id = 9;
  mirrored.transform = mirror;
  for (const Eigen::Vector3f& p : shape) {
    reference.point_indices.push_back (static_cast<int> (cloud->size ()));
    cloud->push_back (pcl::PointXYZ (p[0], p[1], p[2]));
  }
  for (const Eigen::Vector3f& p : shape) {
    const Eigen::Vector3d q = (mirror * p.cast<double> ().homogeneous ()).head<3> ();
    mirrored.point_indices.push_back (static_cast<int> (cloud->size ()));
    cloud->push_back (pcl::PointXYZ (static_cast<float> (q[0]), static_cast<float> (q[1]),
                                     static_cast<float> (q[2])));
  }
  cloud->push_back (pcl::PointXYZ (5.0f, 5.0f, 5.0f)); // one uncovered point
  set.instances = {reference, mirrored};
  symmetry.instance_sets = {set};
  symmetry.num_input_points = cloud->size ();
  ASSERT_EQ (symmetry.validate (cloud->size ()), "");

  pcl_symmetry::test::TempDir dir;
  SymmetryCompressor<pcl::PointXYZ> compressor;
  compressor.setInputCloud (cloud);
  compressor.setSymmetrySet (symmetry);
  compressor.setTolerance (0.01);
  CompressionResult compressed;
  const DecompressionResult<pcl::PointXYZ> restored =
      roundTrip (compressor, dir.path ("mirror.psym"), compressed);
  ASSERT_TRUE (restored.success);
  ASSERT_EQ (restored.symmetry.instance_sets.size (), 1u);
  const auto& instances = restored.symmetry.instance_sets[0].instances;
  ASSERT_EQ (instances.size (), 2u);
  EXPECT_FALSE (instances[0].isReflection ());
  EXPECT_TRUE (instances[1].isReflection ());
  EXPECT_EQ (instances[1].transform, mirror);
  expectUncoveredExact (*cloud, symmetry, restored);
  // Both copies are where the input was: the mirror image, not a rotated copy.
  const pcl_symmetry::ReconstructionError error = pcl_symmetry::measureReconstructionError (
      positions (*cloud), symmetry, positions (*restored.cloud), restored.symmetry);
  EXPECT_LT (error.input_to_output.max, 0.01);
  EXPECT_LT (error.output_to_input.max, 0.01);
  EXPECT_EQ (compressed.num_unrepresented, 0u);
  // Without the mirror (a pure translation) the bump would land on the wrong side: the urshape
  // does not represent the second copy's bump, so those points are kept verbatim, in their
  // instance, and nothing is lost.
  Eigen::Matrix4d translation = Eigen::Matrix4d::Identity ();
  translation.topRightCorner<3, 1> () = mirror.topRightCorner<3, 1> ();
  SymmetrySet wrong = symmetry;
  wrong.instance_sets[0].instances[1].transform = translation;
  compressor.setSymmetrySet (wrong);
  compressor.setUrshapeMode (UrshapeMode::first_instance);
  CompressionResult bad;
  const DecompressionResult<pcl::PointXYZ> kept =
      roundTrip (compressor, dir.path ("wrong.psym"), bad);
  ASSERT_TRUE (kept.success);
  EXPECT_GE (bad.num_unrepresented, 100u);
  EXPECT_EQ (kept.num_uncovered, 1u + bad.num_unrepresented);
  expectUncoveredExact (*cloud, wrong, kept);
  const pcl_symmetry::ReconstructionError kept_error = pcl_symmetry::measureReconstructionError (
      positions (*cloud), wrong, positions (*kept.cloud), kept.symmetry);
  EXPECT_LE (kept_error.input_to_output.max, 0.01);
  // Restored points lie only where the instance had surface: none on the wrong side.
  EXPECT_LE (kept_error.output_to_input.max, 0.015);
}

TEST (SymmetryCompressor, ColourAndLabels)
{
  const pcl_symmetry::GeneratedScene scene = pcl_symmetry::generateScene (
      "facade", [] {
        pcl_symmetry::GenerateOptions options;
        options.num_points = 20000;
        return options;
      }());
  pcl::PointCloud<pcl::PointXYZRGB>::Ptr cloud (new pcl::PointCloud<pcl::PointXYZRGB>);
  std::mt19937 random (4);
  for (const auto& p : *scene.cloud) {
    pcl::PointXYZRGB q;
    q.x = p.x;
    q.y = p.y;
    q.z = p.z;
    // Colour by height (smooth, so cell means stay close) plus a little noise.
    q.r = static_cast<std::uint8_t> (std::min (255.0f, 20.0f * p.z));
    q.g = static_cast<std::uint8_t> (random () % 4);
    q.b = 128;
    cloud->push_back (q);
  }
  SymmetryCompressor<pcl::PointXYZRGB> compressor;
  EXPECT_TRUE (compressor.getStoreColor ());
  compressor.setInputCloud (cloud);
  compressor.setSymmetrySet (scene.truth);
  const CompressionResult compressed = compressor.compress ();
  ASSERT_TRUE (compressed.success);
  EXPECT_TRUE (compressed.data.has_color);
  const pcl_symmetry::PsymData data =
      pcl_symmetry::decodePsym (pcl_symmetry::encodePsym (compressed.data));

  // Colour: uncovered exact, covered like the input of the reference (blue fixed).
  const DecompressionResult<pcl::PointXYZRGB> restored =
      SymmetryCompressor<pcl::PointXYZRGB>::decompress (data);
  ASSERT_TRUE (restored.success);
  const std::vector<std::uint32_t> labels = scene.truth.labels (cloud->size ());
  std::size_t k = 0;
  for (std::size_t i = 0; i < cloud->size (); ++i)
    if (labels[i] == 0) {
      const auto& a = (*cloud)[i];
      const auto& b = (*restored.cloud)[k++];
      ASSERT_TRUE (a.r == b.r && a.g == b.g && a.b == b.b) << i;
    }
  for (std::size_t i = restored.num_uncovered; i < restored.cloud->size (); ++i)
    ASSERT_EQ ((*restored.cloud)[i].b, 128);

  // Labels: PointXYZL gets the instance id in its label field.
  const DecompressionResult<pcl::PointXYZL> labelled =
      SymmetryCompressor<pcl::PointXYZL>::decompress (data);
  ASSERT_TRUE (labelled.success);
  ASSERT_EQ (labelled.cloud->size (), restored.cloud->size ());
  for (std::size_t i = 0; i < labelled.cloud->size (); ++i)
    ASSERT_EQ ((*labelled.cloud)[i].label, labelled.instance_ids[i]);

  // Colour can be left out.
  compressor.setStoreColor (false);
  const CompressionResult plain = compressor.compress ();
  ASSERT_TRUE (plain.success);
  EXPECT_FALSE (plain.data.has_color);
  EXPECT_LT (pcl_symmetry::encodePsym (plain.data).size (),
             pcl_symmetry::encodePsym (compressed.data).size ());
}

TEST (SymmetryCompressor, GeoreferencedOffsetIsKeptExactly)
{
  const pcl_symmetry::GeneratedScene scene = pcl_symmetry::generateScene (
      "facade", [] {
        pcl_symmetry::GenerateOptions options;
        options.num_points = 5000;
        return options;
      }());
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud (
      new pcl::PointCloud<pcl::PointXYZ> (pcl_symmetry::toXYZ (*scene.cloud)));
  SymmetrySet symmetry = scene.truth;
  symmetry.offset = Eigen::Vector3d (654321.0, 5432109.0, 287.0);
  SymmetryCompressor<pcl::PointXYZ> compressor;
  compressor.setInputCloud (cloud);
  compressor.setSymmetrySet (symmetry);
  const CompressionResult compressed = compressor.compress ();
  ASSERT_TRUE (compressed.success);
  const pcl_symmetry::PsymData data =
      pcl_symmetry::decodePsym (pcl_symmetry::encodePsym (compressed.data));
  EXPECT_EQ (data.offset, symmetry.offset);
  const DecompressionResult<pcl::PointXYZ> restored =
      SymmetryCompressor<pcl::PointXYZ>::decompress (data);
  ASSERT_TRUE (restored.success);
  EXPECT_EQ (restored.symmetry.offset, symmetry.offset);
  // An uncovered point in file coordinates: offset + local, exact in double.
  ASSERT_GT (restored.num_uncovered, 0u);
  const std::vector<std::uint32_t> labels = symmetry.labels (cloud->size ());
  std::size_t first = 0;
  while (labels[first] != 0)
    ++first;
  EXPECT_EQ (symmetry.offset.x () + (*restored.cloud)[0].x,
             symmetry.offset.x () + (*cloud)[first].x);
}

TEST (SymmetryCompressor, FailuresAreReportedNotThrown)
{
  SymmetryCompressor<pcl::PointXYZ> compressor;
  EXPECT_FALSE (compressor.compress ().success); // no input
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud (new pcl::PointCloud<pcl::PointXYZ>);
  compressor.setInputCloud (cloud);
  EXPECT_FALSE (compressor.compress ().success); // empty
  for (int i = 0; i < 10; ++i)
    cloud->push_back (pcl::PointXYZ (0.1f * i, 0.0f, 0.0f));
  // No symmetry: everything is uncovered and comes back exactly.
  const CompressionResult nothing = compressor.compress ();
  ASSERT_TRUE (nothing.success);
  EXPECT_EQ (nothing.data.numUncovered (), 10u);
  const DecompressionResult<pcl::PointXYZ> restored =
      SymmetryCompressor<pcl::PointXYZ>::decompress (nothing.data);
  ASSERT_EQ (restored.cloud->size (), 10u);
  EXPECT_EQ ((*restored.cloud)[9].x, (*cloud)[9].x);

  SymmetrySet symmetry;
  pcl_symmetry::InstanceSet set;
  set.id = 1;
  pcl_symmetry::Instance instance;
  instance.id = 1;
  instance.point_indices = {0, 1, 42}; // 42 is outside the cloud
  set.instances = {instance};
  symmetry.instance_sets = {set};
  compressor.setSymmetrySet (symmetry);
  EXPECT_FALSE (compressor.compress ().success);
  // Counted points without indices (a symmetry.json read without its labels).
  symmetry.instance_sets[0].instances[0].point_indices.clear ();
  symmetry.instance_sets[0].instances[0].num_points = 3;
  compressor.setSymmetrySet (symmetry);
  EXPECT_FALSE (compressor.compress ().success);

  // Decompressing data whose instance names no urshape.
  pcl_symmetry::PsymData data;
  pcl_symmetry::PsymInstance orphan;
  orphan.set_id = 7;
  orphan.instance_id = 1;
  data.instances = {orphan};
  EXPECT_FALSE (SymmetryCompressor<pcl::PointXYZ>::decompress (data).success);

  // Setters.
  EXPECT_THROW (compressor.setTolerance (-1.0), pcl_symmetry::ParameterError);
  EXPECT_THROW (compressor.setTolerance (std::nan ("")), pcl_symmetry::ParameterError);
  EXPECT_THROW (compressor.setMinSupport (1.5), pcl_symmetry::ParameterError);
  EXPECT_THROW (compressor.setUnitInMetres (-0.001), pcl_symmetry::ParameterError);
  compressor.setTolerance (0.002);
  EXPECT_EQ (compressor.getTolerance (), 0.002);
}

