#pragma once

/** \file mls_projection.h  (private) The MLS-style local surface of point-wise region growing
  * (thesis ch. 2.5): a PCA tangent frame and a bivariate quadratic height field fitted by
  * weighted least squares with the Gaussian window w = exp(-|p - x|^2 / sigma^2), and the
  * projection of an arbitrary point onto it. */

#include <pcl_symmetry/features/point_kdtree.h>

#include <Eigen/Core>

#include <vector>

namespace pcl_symmetry {
namespace growing_detail {

/** The projection of a query point onto the local surface. */
struct SurfaceSample
{
  /** false: too few data points near the query (a hole). */
  bool valid = false;
  /** The projected point and the surface normal there (unit, sign arbitrary). */
  Eigen::Vector3f position = Eigen::Vector3f::Zero ();
  Eigen::Vector3f normal = Eigen::Vector3f::Zero ();
};

/** \brief Projects points onto the MLS surface of a point set. Thread safe (const); each thread
  * passes its own scratch vector. */
class MlsProjector
{
public:
  /** \param[in] tree the data points
    * \param[in] sigma the window width (metres, > 0); data within 2 sigma support the fit
    * \param[in] max_neighbours at most this many nearest points are used
    * \param[in] min_points fewer supporting points make the query a hole (>= 3) */
  MlsProjector (const PointKdTree& tree, float sigma, int max_neighbours, int min_points);

  SurfaceSample
  project (const Eigen::Vector3f& query, std::vector<PointKdTree::Match>& scratch) const;

private:
  const PointKdTree& tree_;
  float sigma_;
  float support_radius2_;
  int max_neighbours_;
  int min_points_;
};

} // namespace growing_detail
} // namespace pcl_symmetry
