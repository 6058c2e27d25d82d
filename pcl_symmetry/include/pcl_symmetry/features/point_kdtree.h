#pragma once

/** \file point_kdtree.h  A 3D kd-tree over a plain array of points (nanoflann inside, kept out
  * of this header), for the all-points neighbourhood queries of the multi-scale feature stage:
  * about 4x faster than pcl::KdTreeFLANN for all-points kNN on this project's scans. */

#include <pcl_symmetry/exports.h>

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

namespace pcl_symmetry {

/** \brief Exact nearest-neighbour and radius queries on a fixed set of 3D points.
  *
  * Queries are const and thread safe; their results depend only on the points and the query
  * (never on the thread count).
  * \code
  * pcl_symmetry::PointKdTree tree (points);      // std::vector<Eigen::Vector3f>, copied
  * std::vector<std::pair<std::uint32_t, float>> found;
  * tree.radiusSearch (points[0], 0.1f, found);   // (index, squared distance) pairs
  * \endcode
  */
class PCL_SYMMETRY_EXPORT PointKdTree
{
public:
  /** (index into points (), squared distance in m^2). */
  using Match = std::pair<std::uint32_t, float>;

  PointKdTree ();
  /** Build the tree over \a points (metres; copied; all finite). */
  explicit PointKdTree (std::vector<Eigen::Vector3f> points);
  ~PointKdTree ();
  PointKdTree (PointKdTree&&) noexcept;
  PointKdTree&
  operator= (PointKdTree&&) noexcept;

  /** The points the tree was built on. */
  const std::vector<Eigen::Vector3f>&
  points () const;

  std::size_t
  size () const;

  /** \brief All points within \a radius (metres) of \a query, as (index, squared distance)
    * pairs in the tree's traversal order (deterministic). \a found is overwritten.
    * \return the number found. */
  std::size_t
  radiusSearch (const Eigen::Vector3f& query, float radius, std::vector<Match>& found) const;

  /** \brief The \a k nearest points of \a query, nearest first (ties by index).
    * \a found is overwritten. \return the number found (less than k when size () < k). */
  std::size_t
  nearestKSearch (const Eigen::Vector3f& query, std::size_t k, std::vector<Match>& found) const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace pcl_symmetry
