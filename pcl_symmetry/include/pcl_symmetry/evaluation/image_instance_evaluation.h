#pragma once

/** \file image_instance_evaluation.h  Scoring a per-pixel instance labelling of an image
  * against the truth of a generated circuit image (generateCircuitImage ()). */

#include <pcl_symmetry/exports.h>
#include <pcl_symmetry/generation/circuit_image.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace pcl_symmetry {

/** \brief One true stamp and the detected instance matched to it. */
struct PCL_SYMMETRY_EXPORT ImageInstanceMatch
{
  /** Index into CircuitImage::stamps. */
  std::size_t stamp = 0;
  /** Global id of the detected instance (>= 1). */
  std::uint32_t instance = 0;
  /** Intersection over union of their counted pixels, in [0.5, 1]. */
  double iou = 0.0;
};

/** \brief The scores of evaluateImageInstances() (definitions there). Ratios are in [0, 1]. */
struct PCL_SYMMETRY_EXPORT ImageInstanceScore
{
  /** Stamps of the truth with at least one ink pixel (the recall denominator). */
  std::size_t true_stamps = 0;
  /** Detected instances with at least one counted pixel (the precision denominator). */
  std::size_t detected_instances = 0;
  /** Stamps matched to a detected instance. */
  std::size_t matched_stamps = 0;
  /** Detected instances matched to a stamp (= matched_stamps: the matching is one to one). */
  std::size_t correct_instances = 0;
  /** matched_stamps / true_stamps; 1 when the truth has no stamp. */
  double recall = 0.0;
  /** correct_instances / detected_instances; when nothing is detected: 1 if the truth has no
    * stamp, else 0. */
  double precision = 0.0;
  /** Stamp ink pixels with a label / stamp ink pixels; 1 when there is no stamp ink. */
  double pixel_recall = 0.0;
  /** Labelled counted pixels that are stamp ink / labelled counted pixels; when nothing
    * counted is labelled: 1 if there is no stamp ink, else 0. */
  double pixel_precision = 0.0;
  /** Detected sets holding at least one counted instance. */
  std::size_t detected_sets = 0;
  /** Detected sets whose matched instances come from more than one symbol type. */
  std::size_t mixed_sets = 0;
  /** The matches, in stamp order. */
  std::vector<ImageInstanceMatch> matches;

  /** \return one line: "recall 0.967 (29/30 stamps), precision 0.935 (29/31 instances),
    * pixel recall 0.950, pixel precision 0.990, mixed sets 0/5". */
  std::string
  summary () const;
};

/** \brief Score a labelling of the pixels of \a truth.image by instances and sets.
  *
  * Definitions (over the image of width w and height h, pixel index v * w + u):
  *  - a pixel is \e ink when any of its channels in truth.image is below 128 (dark); stamp
  *    ink is the pixels with truth.stamp_of_pixel != 0;
  *  - a pixel is \e counted when it is stamp ink or ink: stamp ink plus detected pixels on
  *    wires (a detected instance may hold wire stubs); background-coloured pixels that are not
  *    stamp ink are ignored entirely, since a grown region may hold some white margin;
  *  - a detected instance matches a stamp when the intersection over union of their counted
  *    pixels is >= 0.5; pairs are taken greedily by decreasing IoU (ties: lower stamp index,
  *    then lower instance id), each stamp and each instance at most once;
  *  - recall = matched stamps / true stamps; precision = matched instances / detected
  *    instances (instances with at least one counted pixel);
  *  - pixel_recall = stamp ink pixels with a label / stamp ink pixels; pixel_precision =
  *    labelled counted pixels that are stamp ink / labelled counted pixels;
  *  - mixed_sets = detected sets whose matched instances' stamps have more than one symbol.
  *
  * \code
  * const pcl_symmetry::CircuitImage scene = pcl_symmetry::generateCircuitImage ({});
  * // ... detect on scene.image: instance_of_pixel (size w * h), set_of_instance ...
  * const pcl_symmetry::ImageInstanceScore score =
  *     pcl_symmetry::evaluateImageInstances (scene, instance_of_pixel, set_of_instance);
  * std::cout << score.summary () << "\n";
  * \endcode
  *
  * \param[in] truth the generated image and its truth
  * \param[in] instance_of_pixel the global instance id of every pixel (w * h entries, index
  *            v * w + u), 0 = no instance
  * \param[in] set_of_instance the set index of every global instance id (entry 0 unused);
  *            every id used in \a instance_of_pixel must be an index of it
  * \throws ParameterError "evaluateImageInstances: ..." when instance_of_pixel does not have
  *         w * h entries, truth.stamp_of_pixel does not either or names a stamp that does not
  *         exist, or an instance id has no entry in set_of_instance (naming the pixel). */
PCL_SYMMETRY_EXPORT ImageInstanceScore
evaluateImageInstances (const CircuitImage& truth,
                        const std::vector<std::uint32_t>& instance_of_pixel,
                        const std::vector<std::uint32_t>& set_of_instance);

} // namespace pcl_symmetry
