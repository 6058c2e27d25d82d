#pragma once

/** \file harris_corners.h  Harris corners of an image (Harris and Stephens 1988), the features
  * of the image modality (thesis ch. 2.7). */

#include <pcl_symmetry/exports.h>
#include <pcl_symmetry/image/rgb_image.h>

#include <vector>

namespace pcl_symmetry {

/** \brief Parameters of detectHarrisCorners (). */
struct PCL_SYMMETRY_EXPORT HarrisParameters
{
  /** Standard deviation (pixels) of the Gaussian window that sums the gradient products into
    * the structure tensor (default 1; the window reaches 3 sigma). > 0. */
  double sigma = 1.0;
  /** Harris' k in R = det (M) - k trace (M)^2 (default 0.04, in (0, 0.25)). */
  double k = 0.04;
  /** A corner's response must be at least this share of the image's largest response
    * (default 0.01, in [0, 1)). */
  double relative_threshold = 0.01;
  /** Non-maximum suppression radius (pixels, default 2, >= 1): a corner is the largest
    * response in the (2 r + 1)^2 square around it. */
  int suppression_radius = 2;
};

/** \brief A corner: sub-pixel position (u = column, v = row, pixel centres at integers; within
  * [0, width - 1] x [0, height - 1]) and its Harris response. */
struct HarrisCorner
{
  double u = 0.0;
  double v = 0.0;
  double response = 0.0;
};

/** \brief The Harris corners of \a image, in row-major order of their pixel.
  *
  * Written for repeated structure rather than taken from PCL's HarrisKeypoint2D, which is
  * unsuitable here (PCL 1.13): its window is asymmetric ([x - r, x + r) in
  * computeSecondMomentMatrix), so a quarter-turned or mirrored copy of a symbol gets its
  * corners elsewhere; it keeps the image width in a function-static variable (wrong from the
  * second image of another size on); and its non-maximum suppression appends from an OpenMP
  * loop, so the corner order changes from run to run.
  *
  * Here every step is symmetric under the eight symmetries of the pixel grid (quarter turns
  * and mirrors): grey = (R + G + B) / 3, Sobel gradients, a Gaussian window, suppression in a
  * square, and the position refined by a parabola through the response in u and in v, which
  * also makes a plateau of two equal maxima give the same point from either pixel. So the
  * corners of a copy are the copy of the corners, to rounding. Deterministic.
  *
  * \throws ParameterError naming the parameter when one is out of range. */
PCL_SYMMETRY_EXPORT std::vector<HarrisCorner>
detectHarrisCorners (const RgbImage& image, const HarrisParameters& parameters = {});

} // namespace pcl_symmetry
