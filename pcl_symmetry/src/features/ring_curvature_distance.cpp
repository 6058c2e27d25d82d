#include <pcl_symmetry/features/ring_curvature_distance.h>

#include <cmath>
#include <limits>

namespace pcl_symmetry {

float
ringCurvatureDistance (const RingCurvatureSignature56& a, const RingCurvatureSignature56& b)
{
  float total = 0.0f;
  for (int i = 0; i < RingCurvatureSignature56::descriptorSize (); ++i) {
    const float d = a.histogram[i] - b.histogram[i];
    total += d * d;
  }
  // A NaN value makes the total NaN (an infinite one, inf or NaN); either way not finite.
  if (!std::isfinite (total))
    return std::numeric_limits<float>::infinity ();
  return std::sqrt (total * (0.5f / kRingCurvatureRings));
}

} // namespace pcl_symmetry
