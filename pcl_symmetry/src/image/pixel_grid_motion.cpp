#include "pixel_grid_motion.h"

#include <algorithm>
#include <cmath>

namespace pcl_symmetry {
namespace detail {

namespace {

/** The grid motions with the linear parts of gridTurns (\a mirrors) that send \a centre
  * within \a reach pixels (Chebyshev) of \a target. */
std::vector<Eigen::Matrix3d>
gridMotionsNear (const Eigen::Vector2d& centre, const Eigen::Vector2d& target, int reach,
                 bool mirrors)
{
  std::vector<Eigen::Matrix3d> motions;
  for (const Eigen::Matrix2d& g : gridTurns (mirrors)) {
    const Eigen::Vector2d shift = (target - g * centre).array ().round ();
    for (int dv = -reach; dv <= reach; ++dv)
      for (int du = -reach; du <= reach; ++du) {
        Eigen::Matrix3d candidate = Eigen::Matrix3d::Identity ();
        candidate.topLeftCorner<2, 2> () = g;
        candidate.block<2, 1> (0, 2) = shift + Eigen::Vector2d (du, dv);
        motions.push_back (candidate);
      }
  }
  return motions;
}

/** Of \a candidates, the first that agrees best on \a pixels; its agreement in \a score. */
Eigen::Matrix3d
bestOf (const PixelRegionGrowing& growing, const std::vector<Eigen::Matrix3d>& candidates,
        const std::vector<int>& pixels, long& score)
{
  const std::vector<long> scores = growing.agreements (candidates, pixels);
  std::size_t best = 0;
  for (std::size_t i = 1; i < candidates.size (); ++i)
    if (scores[i] > scores[best])
      best = i;
  score = scores[best];
  return candidates[best];
}

} // namespace

std::vector<Eigen::Matrix2d>
gridTurns (bool mirrors)
{
  std::vector<Eigen::Matrix2d> turns;
  const double c[4] = {1, 0, -1, 0}, s[4] = {0, 1, 0, -1};
  for (int mirrored = 0; mirrored < (mirrors ? 2 : 1); ++mirrored)
    for (int k = 0; k < 4; ++k) {
      Eigen::Matrix2d g;
      g << c[k], -s[k], s[k], c[k];
      if (mirrored)
        g = g * Eigen::Vector2d (-1.0, 1.0).asDiagonal ();
      turns.push_back (g);
    }
  return turns;
}

Eigen::Matrix3d
snapToPixelGrid (const Eigen::Matrix3d& motion, const std::vector<Eigen::Vector2d>& from,
                 const std::vector<Eigen::Vector2d>& to)
{
  const Eigen::Matrix2d r = motion.topLeftCorner<2, 2> ();
  const double tolerance = std::sin (5.0 * M_PI / 180.0);
  for (const Eigen::Matrix2d& g : gridTurns (true)) {
    if ((r - g).cwiseAbs ().maxCoeff () > tolerance)
      continue;
    Eigen::Vector2d t = motion.block<2, 1> (0, 2);
    if (!from.empty ()) {
      t.setZero ();
      for (std::size_t i = 0; i < from.size (); ++i)
        t += to[i] - g * from[i];
      t /= static_cast<double> (from.size ());
    }
    Eigen::Matrix3d snapped = Eigen::Matrix3d::Identity ();
    snapped.topLeftCorner<2, 2> () = g;
    snapped.block<2, 1> (0, 2) = t.array ().round ();
    return snapped;
  }
  return motion;
}

std::vector<int>
pixelsNearSeeds (const std::vector<std::array<int, 2>>& seeds, int radius, int width, int height)
{
  std::vector<int> pixels;
  for (const auto& [u, v] : seeds)
    for (int nv = std::max (0, v - radius); nv <= std::min (height - 1, v + radius); ++nv)
      for (int nu = std::max (0, u - radius); nu <= std::min (width - 1, u + radius); ++nu)
        pixels.push_back (nv * width + nu);
  std::sort (pixels.begin (), pixels.end ());
  pixels.erase (std::unique (pixels.begin (), pixels.end ()), pixels.end ());
  return pixels;
}

Eigen::Matrix3d
refineOnPixelGrid (const PixelRegionGrowing& growing, const std::vector<int>& pixels,
                   const Eigen::Matrix3d& motion, const Eigen::Vector2d& centre,
                   const Eigen::Vector2d& target, int reach, bool mirrors, long& agreement)
{
  const long ceiling = growing.agreements ({Eigen::Matrix3d::Identity ()}, pixels).front ();
  std::vector<Eigen::Matrix3d> near{motion};
  for (const Eigen::Matrix3d& candidate :
       gridMotionsNear (centre, target, std::min (reach, 2), mirrors))
    near.push_back (candidate);
  const Eigen::Matrix3d best = bestOf (growing, near, pixels, agreement);
  if (reach <= 2 || agreement >= ceiling)
    return best;

  const std::vector<Eigen::Matrix3d> far = gridMotionsNear (centre, target, reach, mirrors);
  std::vector<int> sparse;
  for (std::size_t i = 0; i < pixels.size (); i += 4)
    sparse.push_back (pixels[i]);
  const std::vector<long> coarse = growing.agreements (far, sparse);
  std::vector<std::size_t> order (far.size ());
  for (std::size_t i = 0; i < order.size (); ++i)
    order[i] = i;
  const std::size_t top = std::min<std::size_t> (16, order.size ());
  std::partial_sort (order.begin (), order.begin () + top, order.end (),
                     [&coarse] (std::size_t a, std::size_t b) {
                       return coarse[a] > coarse[b] || (coarse[a] == coarse[b] && a < b);
                     });
  std::vector<Eigen::Matrix3d> finalists{best};
  for (std::size_t i = 0; i < top; ++i)
    finalists.push_back (far[order[i]]);
  return bestOf (growing, finalists, pixels, agreement);
}

} // namespace detail
} // namespace pcl_symmetry
