#pragma once

/** \file pixel_region_growing.h  Simultaneous region growing of the instances of a set on
  * the pixel grid (thesis ch. 2.7: ch. 2.5's growing with the 4-neighbourhood of the pixels
  * and without MLS projection). */

#include <pcl_symmetry/exports.h>
#include <pcl_symmetry/image/rgb_image.h>

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace pcl_symmetry {

/** \brief Parameters of PixelRegionGrowing (see ImageSymmetryParameters for their meaning). */
struct PCL_SYMMETRY_EXPORT PixelGrowingParameters
{
  int colour_tolerance = 40;
  double agreement_share = 0.8;
  int background_margin = 2;
  std::size_t min_instance_pixels = 64;
};

/** \brief Grows instance sets over the pixels of one image; pixels taken by one set are not
  * available to the next.
  *
  * \code
  * pcl_symmetry::PixelRegionGrowing growing (image, parameters);
  * // transforms: pixel (u, v, 1) of the first instance -> the others', first = identity
  * const auto pixels = growing.grow (transforms, seeds);   // per instance, its pixel indices
  * \endcode
  */
class PCL_SYMMETRY_EXPORT PixelRegionGrowing
{
public:
  /** Keeps a reference to \a image: it must outlive this object. */
  PixelRegionGrowing (const RgbImage& image, const PixelGrowingParameters& parameters);

  /** The image's most frequent colour, which background_margin applies to. */
  const pcl::RGB&
  getBackground () const
  {
    return background_;
  }

  /** \brief Grow one set from \a seeds (pixels (u, v) of the first instance) through
    * \a transforms (3 x 3, homogeneous pixel coordinates, first instance -> instance i; the
    * first is the identity).
    *
    * Breadth first over the 4-neighbourhood from the seeds: a free pixel p of the first
    * instance joins when, for at least agreement_share of the instances, its image
    * round (T_i p) is inside the image, free, not the image of p in another instance, and of
    * p's colour within colour_tolerance; it then joins those instances. Background-coloured
    * pixels farther than background_margin from any other colour do not join. Instances
    * with fewer than half the pixels of the largest, or fewer than min_instance_pixels, are
    * dropped (their pixels freed); when fewer than two remain, all are.
    *
    * \return per instance (parallel to \a transforms) its pixel indices v * width + u, sorted;
    *   empty for dropped instances. The returned pixels are taken. */
  std::vector<std::vector<int>>
  grow (const std::vector<Eigen::Matrix3d>& transforms,
        const std::vector<std::array<int, 2>>& seeds);

  /** \brief How well each of \a transforms (3 x 3, homogeneous pixel coordinates) maps the
    * \a pixels (indices v * width + u) of the first instance onto their images: of those
    * pixels p where p or round (T p) is not background, the number whose colours agree within
    * colour_tolerance minus the number whose colours do not (an image outside the image
    * disagrees). The identity scores the ink pixels among \a pixels, the most any can. Whether
    * pixels are taken does not matter. */
  std::vector<long>
  agreements (const std::vector<Eigen::Matrix3d>& transforms, const std::vector<int>& pixels) const;

  /** Make \a pixels (indices v * width + u) free again. */
  void
  release (const std::vector<int>& pixels);

  /** \brief How many pixels each instance would get from grow (\a transforms, \a seeds),
    * before the small ones are dropped; nothing is taken. */
  std::vector<std::size_t>
  trial (const std::vector<Eigen::Matrix3d>& transforms,
         const std::vector<std::array<int, 2>>& seeds) const;

private:
  /** The growing of grow (), marking the pixels it takes in \a taken. */
  std::vector<std::vector<int>>
  growInto (const std::vector<Eigen::Matrix3d>& transforms,
            const std::vector<std::array<int, 2>>& seeds, std::vector<std::uint8_t>& taken) const;

  const RgbImage& image_;
  PixelGrowingParameters parameters_;
  pcl::RGB background_;
  /** Per pixel: not of the background colour (within colour_tolerance). */
  std::vector<std::uint8_t> ink_;
  /** Per pixel: may join (not background, or within the margin of a non-background pixel). */
  std::vector<std::uint8_t> joinable_;
  /** Per pixel: taken by a grown instance. */
  std::vector<std::uint8_t> taken_;
};

} // namespace pcl_symmetry
