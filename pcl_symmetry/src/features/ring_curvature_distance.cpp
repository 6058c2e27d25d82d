#include <pcl_symmetry/features/ring_curvature_distance.h>

#include <cmath>
#include <limits>

namespace pcl_symmetry {

namespace {

constexpr float kCdfScale = 1.0f / (kRingCurvatureRings * (kRingCurvatureBins - 1));

} // namespace

float
ringCurvatureDistance (const RingCurvatureSignature32& a, const RingCurvatureSignature32& b)
{
  float total = 0.0f;
  for (int ring = 0; ring < kRingCurvatureRings; ++ring) {
    float cdf_a = 0.0f, cdf_b = 0.0f;
    for (int bin = 0; bin < kRingCurvatureBins; ++bin) {
      const int i = ring * kRingCurvatureBins + bin;
      cdf_a += a.histogram[i];
      cdf_b += b.histogram[i];
      total += std::abs (cdf_a - cdf_b);
    }
  }
  // A NaN bin makes the total NaN (an infinite one, inf or NaN); either way not finite.
  if (!std::isfinite (total))
    return std::numeric_limits<float>::infinity ();
  return total * kCdfScale;
}

RingCurvatureCdfRepresentation::RingCurvatureCdfRepresentation ()
{
  nr_dimensions_ = RingCurvatureSignature32::descriptorSize ();
  trivial_ = false;
}

void
RingCurvatureCdfRepresentation::copyToFloatArray (const RingCurvatureSignature32& p,
                                                  float* out) const
{
  for (int ring = 0; ring < kRingCurvatureRings; ++ring) {
    float cdf = 0.0f;
    for (int bin = 0; bin < kRingCurvatureBins; ++bin) {
      const int i = ring * kRingCurvatureBins + bin;
      cdf += p.histogram[i];
      out[i] = cdf * kCdfScale;
    }
  }
}

} // namespace pcl_symmetry
