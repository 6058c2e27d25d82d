#pragma once

/** \file image_symmetry_detector.h  Symmetry detection in bitmap images (thesis ch. 2.7):
  * Harris corners with colour histograms as features, the same feature graph and RANSAC
  * subgraph matcher as for scans, region growing on the pixel grid. */

#include <pcl_symmetry/common/symmetry_set.h>
#include <pcl_symmetry/exports.h>
#include <pcl_symmetry/image/colour_histogram.h>
#include <pcl_symmetry/image/harris_corners.h>
#include <pcl_symmetry/image/rgb_image.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace pcl_symmetry {

/** \brief Parameters of ImageSymmetryDetector. Lengths are in pixels. */
struct PCL_SYMMETRY_EXPORT ImageSymmetryParameters
{
  HarrisParameters corners;
  ColourHistogramParameters descriptor;
  /** Neighbours of each corner in the feature graph (default 20, the thesis' k; >= 1). */
  int graph_neighbours = 20;
  /** Corresponding corners may be this far (pixels) from where the transform puts them
    * (default 1.5). */
  double position_tolerance = 1.5;
  /** Largest L2 distance between the descriptors of corresponding corners (default 0.25;
    * each ring's histogram sums to 1: a ring with a tenth of its pixels changed from one colour
    * to another moves by ~0.14). */
  double descriptor_tolerance = 0.25;
  /** Also find mirrored copies (default true: the symbols of drawings are placed mirrored). */
  bool allow_reflections = true;
  /** RANSAC iterations of the matcher (default 10, the thesis'). */
  int iterations = 10;
  /** Matching passes (default 1, >= 1): after a pass has grown its sets, the matcher runs
    * again on the corners that no instance took (ch. 2.4.5: "search for them in the
    * remaining data"), until a pass grows nothing. More passes find the pieces the first
    * missed and more of the repeated wiring of drawings: on the 20 generated circuits, 3
    * passes gave mean recall 0.998 and precision 0.950, against 0.998 and 0.972 with 1. */
  int passes = 1;
  /** Smallest instance, in matched corners (default 5: with 4, constellations of wire bends
    * and junctions recur by chance in drawings on a grid). */
  int min_features = 5;
  /** Snap each transform to the nearest motion of the pixel grid (quarter turns, mirrors,
    * whole-pixel shifts) when its rotation is within 5 degrees of a quarter turn (default
    * true): copies of a drawing are exact there, while a rotation fitted to a few corners a few
    * pixels apart is off by degrees, which would shift the far pixels of the grown copies. */
  bool snap_to_pixel_grid = true;
  /** Two pixels agree when no colour channel differs by more than this (default 40, 0-255). */
  int colour_tolerance = 40;
  /** A pixel joins when it agrees in at least this share of the set's instances (default
    * 0.8; ch. 2.6 lets 20 % of the instances disagree). The pixel joins the instances where
    * it agrees; instances left with less than half the pixels of the largest are dropped. */
  double agreement_share = 0.8;
  /** Background pixels (the image's most frequent colour, within colour_tolerance) join only
    * within this many pixels (Chebyshev) of a non-background pixel (default 2), so an instance
    * is the drawn symbol and a margin, not the empty paper around it; negative: no limit (the
    * thesis' plain growing, which fills the background up to the next disagreement). */
  int background_margin = 2;
  /** Smallest instance after growing, in pixels (default 64, an 8 x 8 block: on pure noise,
    * colours within colour_tolerance agree by chance over a few dozen connected pixels). */
  std::size_t min_instance_pixels = 64;
  std::uint32_t seed = 1;
  /** Threads of the matcher (0 = OpenMP's default). */
  unsigned threads = 0;
};

/** \brief What ImageSymmetryDetector::detect () returns. */
struct PCL_SYMMETRY_EXPORT ImageSymmetryResult
{
  /** false when detection could not run (error says why, one line); an image without
    * repetition is a success with no instance sets. */
  bool success = false;
  std::string error;
  /** The instance sets. Instance::point_indices are pixel indices v * width + u (sorted),
    * Instance::feature_indices indices into corners (-1 where missing), transforms the 2D
    * motion of pixel coordinates (u, v) embedded in a 4x4 matrix (z unchanged), from the set's
    * first instance (identity) to the instance; num_input_points = width x height. */
  SymmetrySet symmetry;
  /** Per pixel (row-major): the global instance id, 0 = none. */
  std::vector<std::uint32_t> pixel_labels;
  /** The features. */
  std::vector<HarrisCorner> corners;
  std::size_t graph_edges = 0;
  /** The background colour the growing used (the most frequent colour). */
  pcl::RGB background;
};

/** \brief Finds repeated, rotated and mirrored sub-images (symbols of a circuit diagram,
  * characters of a text) in an RGB image: the thesis' ch. 2.7 on images.
  *
  * 1. features: Harris corners (detectHarrisCorners), each described by its colour ring
  *    histogram (colourRingHistogram), as FeatureNodes at (u, v, 0) with normal (0, 0, 1) and
  *    scale = the descriptor radius;
  * 2. the k-nearest-neighbour FeatureGraph of the corners;
  * 3. the FeatureGraphMatcher of the point clouds, unchanged: its rigid fit of planar
  *    features with normals gives the 2D motions, the mirrored ones as reflections (det = -1);
  *    with passes > 1, after growing (5.), steps 2-5 run again on the corners no instance took;
  * 4. the motions checked on the pixels: with snap_to_pixel_grid, each is replaced by the
  *    motion of the pixel grid (any quarter turn and mirror, shifts up to twice the descriptor
  *    radius) that maps the pixels around the corners best onto the copy, which corrects the
  *    motions that nearly symmetric symbols let the corners fit wrongly; instances whose
  *    pixels agree less than half as well as the best are split off into a set of their own
  *    (a set that joined different symbols through a shared motif);
  * 5. region growing on the 4-neighbourhood of the pixel grid, all instances of a set at
  *    once from their matched corners: a pixel of the first instance joins when its images in
  *    the others have its colour (no MLS projection: pixels are exact samples); then the
  *    motions are checked once more on the grown first instance, and the set grown again if
  *    one changed. Instances are disjoint; sets with more instances claim pixels first.
  * Deterministic for a given seed at any thread count.
  *
  * \code
  * const pcl_symmetry::RgbImage image = pcl_symmetry::readImage ("circuit.png");
  * pcl_symmetry::ImageSymmetryDetector detector;
  * const pcl_symmetry::ImageSymmetryResult result = detector.detect (image);
  * if (result.success)
  *   std::cout << result.symmetry.numInstances () << " instances\n";
  * \endcode
  */
class PCL_SYMMETRY_EXPORT ImageSymmetryDetector
{
public:
  /** \throws ParameterError naming the field when a parameter is out of range. */
  void
  setParameters (const ImageSymmetryParameters& parameters);
  const ImageSymmetryParameters&
  getParameters () const
  {
    return parameters_;
  }

  /** Asked between stages and during matching; return true to stop (detect () then returns
    * success = false with error "cancelled"). */
  void
  setCancelCallback (std::function<bool ()> cancelled)
  {
    cancelled_ = std::move (cancelled);
  }

  /** \brief Run the detection on \a image (never throws; failures are reported in the
    * result). */
  ImageSymmetryResult
  detect (const RgbImage& image) const;

private:
  ImageSymmetryParameters parameters_;
  std::function<bool ()> cancelled_;
};

} // namespace pcl_symmetry
