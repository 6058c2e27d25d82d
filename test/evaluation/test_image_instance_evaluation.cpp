#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/evaluation/image_instance_evaluation.h>
#include <pcl_symmetry/generation/circuit_image.h>

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace pcl_symmetry;

namespace {

constexpr std::uint32_t kWidth = 12;

/** A hand-made 12 x 3 truth:
  *   row 0: stamp 0 (symbol 0) at u = 0..3, a wire at u = 4, 5, stamp 1 (symbol 0) at 6..9
  *   row 1: white
  *   row 2: stamp 2 (symbol 1) at u = 0..3, a wire at u = 4..6
  * Every other pixel is white. */
CircuitImage
handMade ()
{
  CircuitImage truth;
  pcl::RGB white;
  white.r = white.g = white.b = white.a = 255;
  pcl::RGB black;
  black.r = black.g = black.b = 0;
  black.a = 255;
  truth.image = RgbImage (kWidth, 3, white);
  truth.stamp_of_pixel.assign (kWidth * 3, 0);
  auto ink = [&] (std::uint32_t u, std::uint32_t v, std::uint32_t stamp) {
    truth.image.at (int (u), int (v)) = black;
    truth.stamp_of_pixel[v * kWidth + u] = stamp;
  };
  for (std::uint32_t u = 0; u < 4; ++u) {
    ink (u, 0, 1);
    ink (6 + u, 0, 2);
    ink (u, 2, 3);
  }
  ink (4, 0, 0);
  ink (5, 0, 0);
  for (std::uint32_t u = 4; u < 7; ++u)
    ink (u, 2, 0);
  truth.stamps.resize (3);
  truth.stamps[0].symbol = 0;
  truth.stamps[1].symbol = 0;
  truth.stamps[2].symbol = 1;
  truth.symbol_names = {"a", "b"};
  return truth;
}

/** Labels of the hand-made image: \a rows[v][u] is the instance of pixel (u, v). */
std::vector<std::uint32_t>
labels (const std::vector<std::vector<std::uint32_t>>& rows)
{
  std::vector<std::uint32_t> result;
  for (const auto& row : rows) {
    EXPECT_EQ (row.size (), kWidth);
    result.insert (result.end (), row.begin (), row.end ());
  }
  return result;
}

} // namespace

TEST (ImageInstanceEvaluation, TheTruthItselfIsPerfect)
{
  const CircuitImage truth = handMade ();
  const ImageInstanceScore score =
      evaluateImageInstances (truth, truth.stamp_of_pixel, {0, 1, 1, 2});
  EXPECT_EQ (score.true_stamps, 3u);
  EXPECT_EQ (score.detected_instances, 3u);
  EXPECT_EQ (score.matched_stamps, 3u);
  EXPECT_EQ (score.correct_instances, 3u);
  EXPECT_DOUBLE_EQ (score.recall, 1.0);
  EXPECT_DOUBLE_EQ (score.precision, 1.0);
  EXPECT_DOUBLE_EQ (score.pixel_recall, 1.0);
  EXPECT_DOUBLE_EQ (score.pixel_precision, 1.0);
  EXPECT_EQ (score.detected_sets, 2u);
  EXPECT_EQ (score.mixed_sets, 0u);
  ASSERT_EQ (score.matches.size (), 3u);
  EXPECT_EQ (score.matches[2].stamp, 2u);
  EXPECT_EQ (score.matches[2].instance, 3u);
  EXPECT_DOUBLE_EQ (score.matches[2].iou, 1.0);
  EXPECT_EQ (score.summary (), "recall 1.000 (3/3 stamps), precision 1.000 (3/3 instances), "
                               "pixel recall 1.000, pixel precision 1.000, mixed sets 0/2");
}

TEST (ImageInstanceEvaluation, GeneratedTruthIsPerfect)
{
  CircuitImageParameters parameters;
  parameters.noise_sigma = 8.0;
  const CircuitImage truth = generateCircuitImage (parameters);
  std::vector<std::uint32_t> set_of_instance (truth.stamps.size () + 1, 0);
  for (std::size_t s = 0; s < truth.stamps.size (); ++s)
    set_of_instance[s + 1] = static_cast<std::uint32_t> (truth.stamps[s].symbol) + 1;
  const ImageInstanceScore score =
      evaluateImageInstances (truth, truth.stamp_of_pixel, set_of_instance);
  EXPECT_EQ (score.true_stamps, 30u);
  EXPECT_DOUBLE_EQ (score.recall, 1.0);
  EXPECT_DOUBLE_EQ (score.precision, 1.0);
  EXPECT_DOUBLE_EQ (score.pixel_recall, 1.0);
  EXPECT_DOUBLE_EQ (score.pixel_precision, 1.0);
  EXPECT_EQ (score.detected_sets, 5u);
  EXPECT_EQ (score.mixed_sets, 0u);
  // One set for everything mixes all types.
  const ImageInstanceScore one_set = evaluateImageInstances (
      truth, truth.stamp_of_pixel, std::vector<std::uint32_t> (truth.stamps.size () + 1, 1));
  EXPECT_EQ (one_set.detected_sets, 1u);
  EXPECT_EQ (one_set.mixed_sets, 1u);
}

TEST (ImageInstanceEvaluation, WhiteMarginIsIgnored)
{
  const CircuitImage truth = handMade ();
  // Stamp 0 grown over all of row 1 (white) and nothing else.
  const ImageInstanceScore score = evaluateImageInstances (
      truth,
      labels ({{1, 1, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0},
               {1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1},
               {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}}),
      {0, 1});
  EXPECT_EQ (score.detected_instances, 1u);
  EXPECT_EQ (score.matched_stamps, 1u);
  EXPECT_DOUBLE_EQ (score.matches[0].iou, 1.0);
  EXPECT_DOUBLE_EQ (score.recall, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ (score.precision, 1.0);
  EXPECT_DOUBLE_EQ (score.pixel_recall, 4.0 / 12.0);
  EXPECT_DOUBLE_EQ (score.pixel_precision, 1.0);
}

TEST (ImageInstanceEvaluation, MergingTwoStamps)
{
  const CircuitImage truth = handMade ();
  // Stamps 0 and 1 and the wire between them as one instance: 10 counted pixels, IoU 4 / 10
  // with either stamp, so neither is found; stamp 2 is.
  const ImageInstanceScore score = evaluateImageInstances (
      truth,
      labels ({{1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1},
               {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0},
               {2, 2, 2, 2, 0, 0, 0, 0, 0, 0, 0, 0}}),
      {0, 1, 1});
  EXPECT_EQ (score.true_stamps, 3u);
  EXPECT_EQ (score.detected_instances, 2u);
  EXPECT_EQ (score.matched_stamps, 1u);
  EXPECT_DOUBLE_EQ (score.recall, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ (score.precision, 0.5);
  EXPECT_DOUBLE_EQ (score.pixel_recall, 1.0);
  EXPECT_DOUBLE_EQ (score.pixel_precision, 12.0 / 14.0);
  EXPECT_EQ (score.detected_sets, 1u);
  EXPECT_EQ (score.mixed_sets, 0u); // only instance 2 (symbol 1) is matched
  ASSERT_EQ (score.matches.size (), 1u);
  EXPECT_EQ (score.matches[0].stamp, 2u);
  EXPECT_EQ (score.matches[0].instance, 2u);
  EXPECT_EQ (score.summary (), "recall 0.333 (1/3 stamps), precision 0.500 (1/2 instances), "
                               "pixel recall 1.000, pixel precision 0.857, mixed sets 0/1");
}

TEST (ImageInstanceEvaluation, SplittingAStamp)
{
  const CircuitImage truth = handMade ();
  // Stamp 0 split 3 + 1: the 3 pixels match (IoU 0.75), the 1 pixel does not.
  const ImageInstanceScore uneven = evaluateImageInstances (
      truth,
      labels ({{1, 1, 1, 2, 0, 0, 3, 3, 3, 3, 0, 0},
               {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0},
               {4, 4, 4, 4, 0, 0, 0, 0, 0, 0, 0, 0}}),
      {0, 1, 1, 1, 2});
  EXPECT_EQ (uneven.detected_instances, 4u);
  EXPECT_EQ (uneven.matched_stamps, 3u);
  EXPECT_DOUBLE_EQ (uneven.recall, 1.0);
  EXPECT_DOUBLE_EQ (uneven.precision, 0.75);
  EXPECT_DOUBLE_EQ (uneven.pixel_recall, 1.0);
  EXPECT_DOUBLE_EQ (uneven.pixel_precision, 1.0);
  EXPECT_DOUBLE_EQ (uneven.matches[0].iou, 0.75);
  EXPECT_EQ (uneven.matches[0].instance, 1u);
  // Split 2 + 2: both halves have IoU 0.5; the tie goes to the lower id, once.
  const ImageInstanceScore even = evaluateImageInstances (
      truth,
      labels ({{2, 2, 1, 1, 0, 0, 3, 3, 3, 3, 0, 0},
               {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0},
               {4, 4, 4, 4, 0, 0, 0, 0, 0, 0, 0, 0}}),
      {0, 1, 1, 1, 2});
  EXPECT_EQ (even.matched_stamps, 3u);
  EXPECT_DOUBLE_EQ (even.precision, 0.75);
  EXPECT_EQ (even.matches[0].instance, 1u);
  EXPECT_DOUBLE_EQ (even.matches[0].iou, 0.5);
  // Stamp 0 and stamp 2 (different symbols) in one set: that set is mixed.
  const ImageInstanceScore mixed = evaluateImageInstances (
      truth,
      labels ({{1, 1, 1, 1, 0, 0, 2, 2, 2, 2, 0, 0},
               {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0},
               {3, 3, 3, 3, 0, 0, 0, 0, 0, 0, 0, 0}}),
      {0, 1, 2, 1});
  EXPECT_DOUBLE_EQ (mixed.recall, 1.0);
  EXPECT_EQ (mixed.detected_sets, 2u);
  EXPECT_EQ (mixed.mixed_sets, 1u);
}

TEST (ImageInstanceEvaluation, LabellingNothing)
{
  const CircuitImage truth = handMade ();
  const ImageInstanceScore score =
      evaluateImageInstances (truth, std::vector<std::uint32_t> (kWidth * 3, 0), {0});
  EXPECT_EQ (score.true_stamps, 3u);
  EXPECT_EQ (score.detected_instances, 0u);
  EXPECT_DOUBLE_EQ (score.recall, 0.0);
  EXPECT_DOUBLE_EQ (score.precision, 0.0);
  EXPECT_DOUBLE_EQ (score.pixel_recall, 0.0);
  EXPECT_DOUBLE_EQ (score.pixel_precision, 0.0);
  EXPECT_EQ (score.detected_sets, 0u);
  EXPECT_EQ (score.mixed_sets, 0u);
  // An empty set_of_instance is fine when no pixel is labelled.
  EXPECT_NO_THROW (evaluateImageInstances (truth, std::vector<std::uint32_t> (kWidth * 3, 0), {}));
}

TEST (ImageInstanceEvaluation, LabellingWires)
{
  const CircuitImage truth = handMade ();
  // Two instances on the wires and one on white pixels only (not counted).
  const ImageInstanceScore score = evaluateImageInstances (
      truth,
      labels ({{0, 0, 0, 0, 1, 1, 0, 0, 0, 0, 0, 0},
               {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 3, 3},
               {0, 0, 0, 0, 2, 2, 2, 0, 0, 0, 0, 0}}),
      {0, 1, 1, 2});
  EXPECT_EQ (score.detected_instances, 2u);
  EXPECT_EQ (score.matched_stamps, 0u);
  EXPECT_DOUBLE_EQ (score.recall, 0.0);
  EXPECT_DOUBLE_EQ (score.precision, 0.0);
  EXPECT_DOUBLE_EQ (score.pixel_recall, 0.0);
  EXPECT_DOUBLE_EQ (score.pixel_precision, 0.0);
  EXPECT_EQ (score.detected_sets, 1u); // set 2 holds only the uncounted instance 3
  EXPECT_EQ (score.mixed_sets, 0u);
}

TEST (ImageInstanceEvaluation, EmptyTruth)
{
  CircuitImageParameters parameters;
  parameters.stamps_per_type = 0;
  const CircuitImage truth = generateCircuitImage (parameters);
  const ImageInstanceScore score = evaluateImageInstances (
      truth, std::vector<std::uint32_t> (truth.image.size (), 0), {0});
  EXPECT_EQ (score.true_stamps, 0u);
  EXPECT_DOUBLE_EQ (score.recall, 1.0);
  EXPECT_DOUBLE_EQ (score.precision, 1.0);
  EXPECT_DOUBLE_EQ (score.pixel_recall, 1.0);
  EXPECT_DOUBLE_EQ (score.pixel_precision, 1.0);
}

TEST (ImageInstanceEvaluation, BadInputIsRefused)
{
  const CircuitImage truth = handMade ();
  EXPECT_THROW (evaluateImageInstances (truth, std::vector<std::uint32_t> (5, 0), {0}),
                ParameterError);
  std::vector<std::uint32_t> labelled (kWidth * 3, 0);
  labelled[kWidth + 2] = 4;
  try {
    evaluateImageInstances (truth, labelled, {0, 1, 1});
    ADD_FAILURE () << "no ParameterError";
  }
  catch (const ParameterError& error) {
    EXPECT_NE (std::string (error.what ()).find ("instance 4 at pixel (2, 1)"), std::string::npos)
        << error.what ();
  }
  CircuitImage broken = truth;
  broken.stamp_of_pixel.pop_back ();
  EXPECT_THROW (evaluateImageInstances (broken, std::vector<std::uint32_t> (kWidth * 3, 0), {0}),
                ParameterError);
  broken = truth;
  broken.stamp_of_pixel[0] = 7;
  EXPECT_THROW (evaluateImageInstances (broken, std::vector<std::uint32_t> (kWidth * 3, 0), {0}),
                ParameterError);
}
