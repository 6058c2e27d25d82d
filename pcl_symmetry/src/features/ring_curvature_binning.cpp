#include <pcl_symmetry/features/ring_curvature_binning.h>

#include <algorithm>
#include <cmath>

namespace pcl_symmetry {

float
ringCurvatureCoordinate (float c)
{
  return static_cast<float> (2.0 / M_PI) * std::atan (c);
}

bool
RingCurvatureAccumulator::add (float u, float c)
{
  constexpr float kInnerSquared = kRingCurvatureInnerRadius * kRingCurvatureInnerRadius;
  if (!std::isfinite (u) || !std::isfinite (c) || u < kInnerSquared || u > 1.01f)
    return false;
  const int ring =
      std::min (static_cast<int> (u * kRingCurvatureRings), kRingCurvatureRings - 1);
  // Bin-centre coordinates: bin b has its centre at s = b.
  const float s = (ringCurvatureCoordinate (c) + 1.0f) * (0.5f * kRingCurvatureBins) - 0.5f;
  float* const bins = weights_.data () + ring * kRingCurvatureBins;
  if (s <= 0.0f)
    bins[0] += 1.0f;
  else if (s >= static_cast<float> (kRingCurvatureBins - 1))
    bins[kRingCurvatureBins - 1] += 1.0f;
  else {
    const int low = static_cast<int> (s);
    const float high_weight = s - static_cast<float> (low);
    bins[low] += 1.0f - high_weight;
    bins[low + 1] += high_weight;
  }
  ++ring_counts_[ring];
  ++count_;
  return true;
}

void
RingCurvatureAccumulator::reset ()
{
  weights_.fill (0.0f);
  ring_counts_.fill (0);
  count_ = 0;
}

void
RingCurvatureAccumulator::finish (RingCurvatureSignature32& out) const
{
  for (int ring = 0; ring < kRingCurvatureRings; ++ring) {
    const float inverse =
        ring_counts_[ring] > 0 ? 1.0f / static_cast<float> (ring_counts_[ring]) : 0.0f;
    for (int bin = 0; bin < kRingCurvatureBins; ++bin) {
      const int i = ring * kRingCurvatureBins + bin;
      out.histogram[i] = weights_[i] * inverse;
    }
  }
}

} // namespace pcl_symmetry
