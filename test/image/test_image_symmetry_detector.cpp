/** Tests of ImageSymmetryDetector (issue #9): the generated circuit diagrams with their truth
  * (recall and precision >= 0.9), mirrored copies, determinism, an image without repetition,
  * and PixelRegionGrowing's rules on hand-made images. */

#include "image/image_transforms.h"

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/evaluation/image_instance_evaluation.h>
#include <pcl_symmetry/generation/circuit_image.h>
#include <pcl_symmetry/image/image_symmetry_detector.h>
#include <pcl_symmetry/image/pixel_region_growing.h>

#include <gtest/gtest.h>

#include <map>
#include <random>
#include <set>

using namespace pcl_symmetry;

namespace {

/** set_of_instance for evaluateImageInstances (): per global instance id, its set's id. */
std::vector<std::uint32_t>
setsOfInstances (const SymmetrySet& symmetry)
{
  std::vector<std::uint32_t> sets (symmetry.numInstances () + 1, 0);
  for (const InstanceSet& set : symmetry.instance_sets)
    for (const Instance& instance : set.instances) {
      if (static_cast<std::size_t> (instance.id) >= sets.size ())
        sets.resize (static_cast<std::size_t> (instance.id) + 1, 0);
      sets[static_cast<std::size_t> (instance.id)] = static_cast<std::uint32_t> (set.id);
    }
  return sets;
}

ImageSymmetryResult
detectOn (const RgbImage& image, ImageSymmetryParameters parameters = {})
{
  ImageSymmetryDetector detector;
  detector.setParameters (parameters);
  return detector.detect (image);
}

ImageInstanceScore
score (const CircuitImage& scene, const ImageSymmetryResult& result)
{
  return evaluateImageInstances (scene, result.pixel_labels, setsOfInstances (result.symmetry));
}

/** The motion of pixel coordinates from the symbol's bitmap to \a stamp in the image. */
Eigen::Matrix3d
stampMotion (const CircuitStamp& stamp)
{
  const auto o = stamp.toImage (0, 0), x = stamp.toImage (1, 0), y = stamp.toImage (0, 1);
  Eigen::Matrix3d m = Eigen::Matrix3d::Identity ();
  m << double (x[0]) - o[0], double (y[0]) - o[0], o[0], double (x[1]) - o[1],
      double (y[1]) - o[1], o[1], 0, 0, 1;
  return m;
}

/** The stamp (index + 1) most of \a instance's pixels are ink of, 0 for none. */
std::uint32_t
stampOf (const CircuitImage& scene, const Instance& instance)
{
  std::map<std::uint32_t, std::size_t> votes;
  for (const int p : instance.point_indices)
    if (const std::uint32_t stamp = scene.stamp_of_pixel[static_cast<std::size_t> (p)])
      ++votes[stamp];
  std::uint32_t best = 0;
  std::size_t best_votes = 0;
  for (const auto& [stamp, count] : votes)
    if (count > best_votes) {
      best = stamp;
      best_votes = count;
    }
  return best;
}

} // namespace

TEST (ImageSymmetryDetector, CircuitDiagramsAreFoundWithRecallAndPrecisionAboveNinetyPercent)
{
  // Three scenes: the default, another seed, coloured symbols with noise.
  std::vector<CircuitImageParameters> scenes (3);
  scenes[1].seed = 7;
  scenes[2].seed = 3;
  scenes[2].coloured_symbols = true;
  scenes[2].noise_sigma = 4.0;
  for (const CircuitImageParameters& parameters : scenes) {
    SCOPED_TRACE ("seed " + std::to_string (parameters.seed) +
                  (parameters.noise_sigma > 0 ? ", coloured with noise" : ""));
    const CircuitImage scene = generateCircuitImage (parameters);
    const ImageSymmetryResult result = detectOn (scene.image);
    ASSERT_TRUE (result.success) << result.error;
    EXPECT_EQ (result.symmetry.validate (scene.image.size ()), "");
    const ImageInstanceScore s = score (scene, result);
    std::cout << "  " << s.summary () << "\n";
    EXPECT_GE (s.recall, 0.9) << s.summary ();
    EXPECT_GE (s.precision, 0.9) << s.summary ();
    EXPECT_EQ (s.mixed_sets, 0u) << s.summary ();
    // Mirrored stamps of asymmetric symbols are found as reflections.
    std::size_t reflections = 0;
    for (const InstanceSet& set : result.symmetry.instance_sets)
      for (const Instance& instance : set.instances)
        reflections += instance.isReflection ();
    EXPECT_GT (reflections, 0u);
  }
}

TEST (ImageSymmetryDetector, TransformsMapTheFirstInstanceOntoTheOthersExactly)
{
  const CircuitImage scene = generateCircuitImage (CircuitImageParameters ());
  const ImageSymmetryResult result = detectOn (scene.image);
  ASSERT_TRUE (result.success);
  ASSERT_FALSE (result.symmetry.instance_sets.empty ());
  std::size_t checked = 0, agreeing = 0;
  for (const InstanceSet& set : result.symmetry.instance_sets) {
    const Instance& first = set.instances.front ();
    EXPECT_TRUE (first.transform.isIdentity ());
    for (const Instance& instance : set.instances) {
      // Snapped: a quarter turn, maybe mirrored, and a whole-pixel shift, z untouched.
      const Eigen::Matrix4d& t = instance.transform;
      for (int r = 0; r < 2; ++r)
        for (int c = 0; c < 2; ++c)
          EXPECT_EQ (t (r, c), std::round (t (r, c)));
      EXPECT_EQ (t (0, 3), std::round (t (0, 3)));
      EXPECT_EQ (t (2, 2), 1.0);
      // The first instance's ink lands on ink of the same colour.
      for (std::size_t k = 0; k < first.point_indices.size (); k += 7) {
        const int p = first.point_indices[k];
        const Eigen::Vector4d q =
            t * Eigen::Vector4d (p % scene.image.width, p / scene.image.width, 0, 1);
        const pcl::RGB& a = scene.image[static_cast<std::size_t> (p)];
        const pcl::RGB& b = scene.image.at (static_cast<int> (q.x ()), static_cast<int> (q.y ()));
        ++checked;
        agreeing += a.r == b.r && a.g == b.g && a.b == b.b;
      }
    }
  }
  EXPECT_GT (checked, 100u);
  EXPECT_GE (static_cast<double> (agreeing) / checked, 0.97);
}

TEST (ImageSymmetryDetector, NearlySymmetricSymbolsGetTheirTrueMotions)
{
  // The resistor's zigzag is nearly symmetric: mirrored, it is itself shifted by a pixel, and
  // shifted by one tooth (8 pixels) most of it lands on itself. Constellations of its corners
  // fit such wrong motions as well as the true one, which refinement on the pixels finds. On
  // these seeds the matcher's motions were wrong by a mirror or a tooth before that.
  for (const std::uint32_t seed : {4u, 11u, 12u}) {
    SCOPED_TRACE ("seed " + std::to_string (seed));
    CircuitImageParameters parameters;
    parameters.seed = seed;
    const CircuitImage scene = generateCircuitImage (parameters);
    const ImageSymmetryResult result = detectOn (scene.image);
    ASSERT_TRUE (result.success) << result.error;
    std::set<std::uint32_t> stamps;
    for (const InstanceSet& set : result.symmetry.instance_sets) {
      const std::uint32_t first = stampOf (scene, set.instances.front ());
      if (first == 0)
        continue; // repeated wiring
      const Eigen::Matrix3d from_first = stampMotion (scene.stamps[first - 1]).inverse ();
      for (const Instance& instance : set.instances) {
        const std::uint32_t stamp = stampOf (scene, instance);
        if (stamp == 0 || scene.stamps[stamp - 1].symbol != scene.stamps[first - 1].symbol)
          continue; // repeated wiring, not a symbol
        stamps.insert (stamp);
        const Eigen::Matrix3d truth = stampMotion (scene.stamps[stamp - 1]) * from_first;
        Eigen::Matrix3d found = Eigen::Matrix3d::Identity ();
        found.topLeftCorner<2, 2> () = instance.transform.topLeftCorner<2, 2> ();
        found.block<2, 1> (0, 2) = instance.transform.block<2, 1> (0, 3);
        EXPECT_LT ((found - truth).cwiseAbs ().maxCoeff (), 1e-9)
            << "instance " << instance.id << " on stamp " << stamp << ":\n"
            << found << "\ntrue:\n"
            << truth;
      }
    }
    EXPECT_GE (10 * stamps.size (), 9 * scene.stamps.size ()) << "90 % of the stamps in an instance";
  }
}

TEST (ImageSymmetryDetector, WithoutReflectionsNoInstanceIsMirrored)
{
  const CircuitImage scene = generateCircuitImage (CircuitImageParameters ());
  ImageSymmetryParameters parameters;
  parameters.allow_reflections = false;
  const ImageSymmetryResult result = detectOn (scene.image, parameters);
  ASSERT_TRUE (result.success);
  for (const InstanceSet& set : result.symmetry.instance_sets)
    for (const Instance& instance : set.instances)
      EXPECT_FALSE (instance.isReflection ());
}

TEST (ImageSymmetryDetector, DeterministicAtAnyThreadCount)
{
  const CircuitImage scene = generateCircuitImage (CircuitImageParameters ());
  ImageSymmetryParameters one, two;
  one.threads = 1;
  two.threads = 2;
  const ImageSymmetryResult a = detectOn (scene.image, one), b = detectOn (scene.image, two);
  EXPECT_EQ (a.pixel_labels, b.pixel_labels);
  ASSERT_EQ (a.symmetry.instance_sets.size (), b.symmetry.instance_sets.size ());
  for (std::size_t s = 0; s < a.symmetry.instance_sets.size (); ++s)
    for (std::size_t i = 0; i < a.symmetry.instance_sets[s].instances.size (); ++i)
      EXPECT_EQ (a.symmetry.instance_sets[s].instances[i].transform,
                 b.symmetry.instance_sets[s].instances[i].transform);
}

TEST (ImageSymmetryDetector, NothingIsFoundWithoutRepetition)
{
  // One stamp of each symbol type: no symbol repeats; what is found is a motif repeated
  // inside one symbol (the diode's bar with its lead, at the triangle's base and the cathode).
  CircuitImageParameters single;
  single.stamps_per_type = 1;
  single.wires = false;
  const CircuitImage scene = generateCircuitImage (single);
  const ImageSymmetryResult once = detectOn (scene.image);
  ASSERT_TRUE (once.success);
  for (const InstanceSet& set : once.symmetry.instance_sets) {
    std::set<std::uint32_t> stamps;
    for (const Instance& instance : set.instances)
      for (const int p : instance.point_indices)
        if (scene.stamp_of_pixel[static_cast<std::size_t> (p)] != 0)
          stamps.insert (scene.stamp_of_pixel[static_cast<std::size_t> (p)]);
    EXPECT_LE (stamps.size (), 1u) << "set " << set.id << " spans several symbols";
  }
  // Random noise.
  RgbImage noise = test::whiteImage (200, 150);
  std::mt19937 random (5);
  for (pcl::RGB& c : noise)
    c.r = c.g = c.b = static_cast<std::uint8_t> (random () & 0xff);
  const ImageSymmetryResult none = detectOn (noise);
  ASSERT_TRUE (none.success);
  EXPECT_EQ (none.symmetry.numInstances (), 0u);
  // A blank image has no corner at all.
  const ImageSymmetryResult blank = detectOn (test::whiteImage (50, 40));
  ASSERT_TRUE (blank.success);
  EXPECT_TRUE (blank.corners.empty ());
}

TEST (ImageSymmetryDetector, BadImagesAndParameters)
{
  EXPECT_FALSE (detectOn (RgbImage ()).success);
  ImageSymmetryDetector detector;
  ImageSymmetryParameters p;
  p.position_tolerance = 0.0;
  EXPECT_THROW (detector.setParameters (p), ParameterError);
  p = ImageSymmetryParameters ();
  p.agreement_share = 1.5;
  EXPECT_THROW (detector.setParameters (p), ParameterError);
  p = ImageSymmetryParameters ();
  p.descriptor.rings = 0;
  EXPECT_THROW (detector.setParameters (p), ParameterError);
  p = ImageSymmetryParameters ();
  p.colour_tolerance = 300;
  EXPECT_THROW (detector.setParameters (p), ParameterError);
}

TEST (PixelRegionGrowing, GrowsAllInstancesTogetherAndStopsWhereTheyDiffer)
{
  // Two black bars, the second one pixel shorter, 20 pixels apart.
  RgbImage image = test::whiteImage (40, 10);
  test::fillRect (image, 2, 4, 12, 6, 0, 0, 0);
  test::fillRect (image, 22, 4, 31, 6, 0, 0, 0);
  PixelGrowingParameters p;
  p.background_margin = 0; // only the ink
  p.min_instance_pixels = 1;
  p.agreement_share = 1.0;
  PixelRegionGrowing growing (image, p);
  EXPECT_EQ (growing.getBackground ().r, 255);
  Eigen::Matrix3d shift = Eigen::Matrix3d::Identity ();
  shift (0, 2) = 20.0;
  const auto pixels = growing.grow ({Eigen::Matrix3d::Identity (), shift}, {{{3, 4}}});
  ASSERT_EQ (pixels.size (), 2u);
  EXPECT_EQ (pixels[0].size (), 18u) << "2 rows of the 9 columns both bars have";
  ASSERT_EQ (pixels[1].size (), 18u);
  for (std::size_t k = 0; k < pixels[0].size (); ++k)
    EXPECT_EQ (pixels[1][k], pixels[0][k] + 20);
  // Those pixels are taken: growing again finds nothing.
  const auto again = growing.grow ({Eigen::Matrix3d::Identity (), shift}, {{{3, 4}}});
  EXPECT_TRUE (again[0].empty () && again[1].empty ());
}

TEST (PixelRegionGrowing, AgreementOfAMotionCountsTheInkItMapsOntoLikeInk)
{
  // An L of 7 ink pixels and its copy 20 pixels to the right; a grey dot beside the copy.
  RgbImage image = test::whiteImage (40, 12);
  test::fillRect (image, 2, 2, 3, 7, 0, 0, 0); // the bar, (2, 2) - (2, 6)
  test::fillRect (image, 3, 6, 5, 7, 0, 0, 0); // the foot, (3, 6) and (4, 6)
  test::fillRect (image, 22, 2, 23, 7, 0, 0, 0);
  test::fillRect (image, 23, 6, 25, 7, 0, 0, 0);
  test::fillRect (image, 26, 3, 27, 4, 128, 128, 128);
  PixelRegionGrowing growing (image, PixelGrowingParameters ());
  std::vector<int> box; // the L's box and a margin of 2
  for (int v = 0; v <= 8; ++v)
    for (int u = 0; u <= 6; ++u)
      box.push_back (v * 40 + u);
  const auto shifted = [] (double du, double dv) {
    Eigen::Matrix3d m = Eigen::Matrix3d::Identity ();
    m (0, 2) = du;
    m (1, 2) = dv;
    return m;
  };
  Eigen::Matrix3d mirror = Eigen::Matrix3d::Identity (); // u -> 8 - u: the L mirrored in place
  mirror (0, 0) = -1.0;
  mirror (0, 2) = 8.0;
  const std::vector<long> scores =
      growing.agreements ({Eigen::Matrix3d::Identity (), shifted (20, 0), shifted (21, 0),
                           shifted (20, 1), mirror, shifted (-10, 0)},
                          box);
  EXPECT_EQ (scores[0], 7) << "the identity: every ink pixel";
  EXPECT_EQ (scores[1], 7 - 1) << "the copy, and the grey dot on background";
  // One pixel right: 2 of the L's pixels land on ink, 5 do not; 5 + 1 ink pixels of the copy
  // and the dot are under background.
  EXPECT_EQ (scores[2], 2 - 5 - 6);
  // One pixel down: the bar's top 4 pixels agree, 3 do not; 4 of the copy and the dot's ink is
  // under background.
  EXPECT_EQ (scores[3], 4 - 3 - 4);
  // Mirrored in place: only the foot's middle pixel agrees; 6 ink pixels land on background
  // and 6 are under it.
  EXPECT_EQ (scores[4], 1 - 6 - 6);
  EXPECT_EQ (scores[5], -7) << "outside the image: every ink pixel disagrees";
}

TEST (PixelRegionGrowing, BackgroundJoinsOnlyWithinTheMargin)
{
  RgbImage image = test::whiteImage (60, 20);
  test::fillRect (image, 5, 8, 10, 10, 0, 0, 0);
  test::fillRect (image, 35, 8, 40, 10, 0, 0, 0);
  Eigen::Matrix3d shift = Eigen::Matrix3d::Identity ();
  shift (0, 2) = 30.0;
  for (const int margin : {0, 2, -1}) {
    PixelGrowingParameters p;
    p.background_margin = margin;
    p.min_instance_pixels = 1;
    PixelRegionGrowing growing (image, p);
    const auto pixels = growing.grow ({Eigen::Matrix3d::Identity (), shift}, {{{6, 8}}});
    const std::size_t expected = margin == 0 ? 10u : margin == 2 ? 9u * 6u : 30u * 20u;
    EXPECT_EQ (pixels[0].size (), expected) << "margin " << margin;
  }
}
