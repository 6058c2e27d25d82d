#pragma once

/** \file importance_sampler.h  (private) Draw indices with probability proportional to their
  * weights, weights set to zero as items die (a Fenwick tree: O(log n) per draw and update). */

#include <cstddef>
#include <random>
#include <vector>

namespace pcl_symmetry {
namespace matching_detail {

class ImportanceSampler
{
public:
  /** \a weights >= 0 (non-finite or negative count as 0). */
  explicit ImportanceSampler (const std::vector<double>& weights);

  /** Items with a non-zero weight left. */
  std::size_t
  alive () const
  {
    return alive_;
  }

  /** Set item i's weight to 0 (no-op when it already is). */
  void
  kill (std::size_t i);

  /** An alive item drawn by weight; requires alive () > 0. */
  std::size_t
  draw (std::mt19937& rng);

private:
  void
  rebuild ();
  double
  total () const;

  std::vector<double> weights_;
  std::vector<double> tree_;
  std::size_t alive_ = 0;
  std::size_t top_bit_ = 1;
};

} // namespace matching_detail
} // namespace pcl_symmetry
