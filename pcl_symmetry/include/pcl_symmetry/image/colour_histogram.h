#pragma once

/** \file colour_histogram.h  The descriptor of an image feature (thesis ch. 2.7): a histogram
  * of the colours in a disc around it, here split into concentric rings. */

#include <pcl_symmetry/exports.h>
#include <pcl_symmetry/image/rgb_image.h>

#include <vector>

namespace pcl_symmetry {

/** \brief Parameters of colourRingHistogram (). */
struct PCL_SYMMETRY_EXPORT ColourHistogramParameters
{
  /** Disc radius in pixels (default 6, the thesis'; in [1, 100]). */
  double radius = 6.0;
  /** Concentric rings of equal width, one histogram each (default 3, in [1, 16]). 1 is the
    * thesis' plain disc histogram; rings keep where in the disc a colour is, which tells
    * apart the corners of black-on-white drawings, whose discs hold the same two colours. */
  int rings = 3;
  /** Bins per colour channel (default 4, in [2, 16]): bins^3 bins a ring. */
  int bins_per_channel = 4;
};

/** \return descriptorSize () of \a parameters: rings x bins^3. */
PCL_SYMMETRY_EXPORT int
colourHistogramSize (const ColourHistogramParameters& parameters);

/** \brief The colour histogram of the pixels of \a image whose centres lie within
  * parameters.radius of (u, v) (pixel centres at integers), one per ring.
  *
  * Each colour is spread over the 8 nearest bins of the RGB cube (trilinear weights), so a
  * small change of colour changes the histogram a little; each ring's histogram sums to 1
  * (the share of its pixels of each colour), independent of the ring's pixel count. Pixels
  * outside the image do not count (a ring with none is all zero). Invariant under the
  * rotations and mirrors that map (u, v) and the pixel grid onto themselves.
  *
  * \return colourHistogramSize (parameters) values, ring after ring.
  * \throws ParameterError naming the parameter when one is out of range. */
PCL_SYMMETRY_EXPORT std::vector<float>
colourRingHistogram (const RgbImage& image, double u, double v,
                     const ColourHistogramParameters& parameters = {});

} // namespace pcl_symmetry
