#include <pcl_symmetry/evaluation/image_instance_evaluation.h>

#include <pcl_symmetry/common/errors.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>
#include <tuple>
#include <utility>

namespace pcl_symmetry {

namespace {

/** \a numerator / \a denominator; \a empty when the denominator is 0. */
double
ratio (std::size_t numerator, std::size_t denominator, double empty)
{
  return denominator == 0 ? empty
                          : static_cast<double> (numerator) / static_cast<double> (denominator);
}

bool
isInk (const pcl::RGB& pixel)
{
  return pixel.r < 128 || pixel.g < 128 || pixel.b < 128;
}

} // namespace

std::string
ImageInstanceScore::summary () const
{
  char line[256];
  std::snprintf (line, sizeof (line),
                 "recall %.3f (%zu/%zu stamps), precision %.3f (%zu/%zu instances), pixel recall "
                 "%.3f, pixel precision %.3f, mixed sets %zu/%zu",
                 recall, matched_stamps, true_stamps, precision, correct_instances,
                 detected_instances, pixel_recall, pixel_precision, mixed_sets, detected_sets);
  return line;
}

ImageInstanceScore
evaluateImageInstances (const CircuitImage& truth,
                        const std::vector<std::uint32_t>& instance_of_pixel,
                        const std::vector<std::uint32_t>& set_of_instance)
{
  const std::size_t num_pixels = truth.image.size ();
  const std::string who = "evaluateImageInstances: ";
  if (instance_of_pixel.size () != num_pixels)
    throw ParameterError (who + "instance_of_pixel has " +
                          std::to_string (instance_of_pixel.size ()) + " entries, the image " +
                          std::to_string (num_pixels) + " pixels");
  if (truth.stamp_of_pixel.size () != num_pixels)
    throw ParameterError (who + "truth.stamp_of_pixel has " +
                          std::to_string (truth.stamp_of_pixel.size ()) +
                          " entries, the image " + std::to_string (num_pixels) + " pixels");
  const std::size_t width = truth.image.width == 0 ? 1 : truth.image.width;
  auto pixelName = [&] (std::size_t i) {
    return "pixel (" + std::to_string (i % width) + ", " + std::to_string (i / width) + ")";
  };

  // Counts over counted pixels.
  const std::size_t num_stamps = truth.stamps.size ();
  std::vector<std::size_t> stamp_pixels (num_stamps, 0);
  std::map<std::uint32_t, std::size_t> instance_pixels;
  std::map<std::pair<std::size_t, std::uint32_t>, std::size_t> shared; // (stamp, instance)
  std::size_t stamp_ink = 0, stamp_ink_labelled = 0, labelled = 0;
  for (std::size_t i = 0; i < num_pixels; ++i) {
    const std::uint32_t stamp = truth.stamp_of_pixel[i];
    const std::uint32_t instance = instance_of_pixel[i];
    if (stamp > num_stamps)
      throw ParameterError (who + "truth.stamp_of_pixel names stamp " + std::to_string (stamp) +
                            " at " + pixelName (i) + ", there are " +
                            std::to_string (num_stamps) + " stamps");
    if (instance != 0 && instance >= set_of_instance.size ())
      throw ParameterError (who + "instance " + std::to_string (instance) + " at " +
                            pixelName (i) + " has no entry in set_of_instance (" +
                            std::to_string (set_of_instance.size ()) + " entries)");
    if (stamp == 0 && !isInk (truth.image[i]))
      continue;
    if (stamp != 0) {
      ++stamp_pixels[stamp - 1];
      ++stamp_ink;
    }
    if (instance == 0)
      continue;
    ++instance_pixels[instance];
    ++labelled;
    if (stamp != 0) {
      ++stamp_ink_labelled;
      ++shared[{stamp - 1, instance}];
    }
  }

  ImageInstanceScore score;
  for (const std::size_t n : stamp_pixels)
    score.true_stamps += n > 0 ? 1 : 0;
  score.detected_instances = instance_pixels.size ();

  // Greedy one-to-one matching by decreasing IoU.
  std::vector<std::tuple<double, std::size_t, std::uint32_t>> candidates;
  for (const auto& entry : shared) {
    const std::size_t stamp = entry.first.first;
    const std::uint32_t instance = entry.first.second;
    const std::size_t both = entry.second;
    const std::size_t either = stamp_pixels[stamp] + instance_pixels[instance] - both;
    const double iou = static_cast<double> (both) / static_cast<double> (either);
    if (iou >= 0.5)
      candidates.emplace_back (iou, stamp, instance);
  }
  std::sort (candidates.begin (), candidates.end (), [] (const auto& a, const auto& b) {
    if (std::get<0> (a) != std::get<0> (b))
      return std::get<0> (a) > std::get<0> (b);
    if (std::get<1> (a) != std::get<1> (b))
      return std::get<1> (a) < std::get<1> (b);
    return std::get<2> (a) < std::get<2> (b);
  });
  std::vector<bool> stamp_taken (num_stamps, false);
  std::set<std::uint32_t> instance_taken;
  for (const auto& candidate : candidates) {
    const std::size_t stamp = std::get<1> (candidate);
    const std::uint32_t instance = std::get<2> (candidate);
    if (stamp_taken[stamp] || instance_taken.count (instance) != 0)
      continue;
    stamp_taken[stamp] = true;
    instance_taken.insert (instance);
    score.matches.push_back ({stamp, instance, std::get<0> (candidate)});
  }
  std::sort (score.matches.begin (), score.matches.end (),
             [] (const ImageInstanceMatch& a, const ImageInstanceMatch& b) {
               return a.stamp < b.stamp;
             });
  score.matched_stamps = score.correct_instances = score.matches.size ();
  score.recall = ratio (score.matched_stamps, score.true_stamps, 1.0);
  score.precision = ratio (score.correct_instances, score.detected_instances,
                           score.true_stamps == 0 ? 1.0 : 0.0);
  score.pixel_recall = ratio (stamp_ink_labelled, stamp_ink, 1.0);
  score.pixel_precision = ratio (stamp_ink_labelled, labelled, stamp_ink == 0 ? 1.0 : 0.0);

  // Sets: which symbols their matched instances show.
  std::map<std::uint32_t, std::set<int>> symbols_of_set;
  for (const auto& entry : instance_pixels)
    symbols_of_set[set_of_instance[entry.first]];
  for (const ImageInstanceMatch& match : score.matches)
    symbols_of_set[set_of_instance[match.instance]].insert (truth.stamps[match.stamp].symbol);
  score.detected_sets = symbols_of_set.size ();
  for (const auto& entry : symbols_of_set)
    score.mixed_sets += entry.second.size () > 1 ? 1 : 0;
  return score;
}

} // namespace pcl_symmetry
