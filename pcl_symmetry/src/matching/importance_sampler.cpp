#include "importance_sampler.h"

#include <cmath>

namespace pcl_symmetry {
namespace matching_detail {

ImportanceSampler::ImportanceSampler (const std::vector<double>& weights) : weights_ (weights)
{
  for (double& w : weights_)
    if (!(std::isfinite (w) && w > 0.0))
      w = 0.0;
  while (top_bit_ * 2 <= weights_.size ())
    top_bit_ *= 2;
  rebuild ();
}

void
ImportanceSampler::rebuild ()
{
  // tree_[k] (1-based) holds the sum of weights (k - lowbit (k), k].
  tree_.assign (weights_.size () + 1, 0.0);
  alive_ = 0;
  for (std::size_t i = 0; i < weights_.size (); ++i) {
    alive_ += weights_[i] > 0.0;
    for (std::size_t k = i + 1; k <= weights_.size (); k += k & (~k + 1))
      tree_[k] += weights_[i];
  }
}

double
ImportanceSampler::total () const
{
  double sum = 0.0;
  for (std::size_t k = weights_.size (); k > 0; k -= k & (~k + 1))
    sum += tree_[k];
  return sum;
}

void
ImportanceSampler::kill (std::size_t i)
{
  if (weights_[i] == 0.0)
    return;
  const double w = weights_[i];
  weights_[i] = 0.0;
  --alive_;
  for (std::size_t k = i + 1; k <= weights_.size (); k += k & (~k + 1))
    tree_[k] -= w;
}

std::size_t
ImportanceSampler::draw (std::mt19937& rng)
{
  for (int attempt = 0; attempt < 2; ++attempt) {
    const double sum = total ();
    if (sum > 0.0) {
      std::uniform_real_distribution<double> uniform (0.0, sum);
      double target = uniform (rng);
      // Descend: the largest position whose prefix sum is <= target, plus one.
      std::size_t position = 0;
      for (std::size_t bit = top_bit_; bit > 0; bit /= 2) {
        const std::size_t next = position + bit;
        if (next <= weights_.size () && tree_[next] <= target) {
          position = next;
          target -= tree_[next];
        }
      }
      if (position < weights_.size () && weights_[position] > 0.0)
        return position;
    }
    // Rounding left the tree inconsistent with the weights (many kills): rebuild and retry.
    rebuild ();
  }
  for (std::size_t i = 0; i < weights_.size (); ++i)
    if (weights_[i] > 0.0)
      return i;
  return 0;
}

} // namespace matching_detail
} // namespace pcl_symmetry
