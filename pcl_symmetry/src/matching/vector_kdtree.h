#pragma once

/** \file vector_kdtree.h  (private) Exact L2 k-nearest-neighbour and box search over a flat
  * array of equal-length float vectors, any dimension (nanoflann inside): the descriptors of
  * the feature graph's nodes, and the invariant keys of its edges. */

#include <cstddef>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

namespace pcl_symmetry {
namespace matching_detail {

/** \brief Queries are const and thread safe; their results do not depend on the thread count. */
class VectorKdTree
{
public:
  /** (row index, squared L2 distance). */
  using Match = std::pair<std::uint32_t, float>;

  /** \a data: rows x dimension floats, row-major (moved in); dimension >= 1. */
  VectorKdTree (std::vector<float> data, std::size_t dimension);
  ~VectorKdTree ();

  std::size_t
  rows () const;

  /** Row i (dimension floats). */
  const float*
  row (std::size_t i) const;

  /** The k nearest rows of \a query (dimension floats), nearest first, ties by index. */
  void
  nearestKSearch (const float* query, std::size_t k, std::vector<Match>& found) const;

  /** All rows r with |r[c] - centre[c]| <= half_width[c] in every component c (each
    * dimension floats), in the tree's order (deterministic): an orthogonal range query, which
    * visits far fewer cells in many dimensions than the ball that holds the box. */
  void
  boxSearch (const float* centre, const float* half_width, std::vector<std::uint32_t>& found) const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace matching_detail
} // namespace pcl_symmetry
