#include <pcl_symmetry/features/ring_curvature_binning.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <utility>

namespace pcl_symmetry {

namespace {

/** Soft (linear) binning of coordinate \a s in bin-centre units (centre of bin b at s = b)
  * over \a n bins: bins \a low and \a low + 1 get 1 - \a high_weight and \a high_weight
  * (at the ends one bin takes everything: high_weight = 0). */
void
softBin (float s, int n, int& low, float& high_weight)
{
  if (s <= 0.0f) {
    low = 0;
    high_weight = 0.0f;
  }
  else if (s >= static_cast<float> (n - 1)) {
    low = n - 1;
    high_weight = 0.0f;
  }
  else {
    low = static_cast<int> (s);
    high_weight = s - static_cast<float> (low);
  }
}

} // namespace

ShapeOperatorFit::ShapeOperatorFit (const Eigen::Vector3f& normal)
: normal_ (normal), e1_ (normal.unitOrthogonal ()), e2_ (normal.cross (e1_))
{}

bool
ShapeOperatorFit::add (const Eigen::Vector3f& offset, const Eigen::Vector3f& neighbour_normal)
{
  if (!offset.allFinite () || !neighbour_normal.allFinite ())
    return false;
  const float x = offset.dot (e1_), y = offset.dot (e2_);
  const float squared = x * x + y * y;
  if (!(squared > 1e-20f))
    return false;
  // A neighbour normal clearly opposite to n (more than 120 degrees apart: an orientation
  // flip of the estimator, e.g. across a thin wall) is flipped back. The threshold is far from
  // 0 on purpose: at a sharp edge the two sides' normals are orthogonal, and a sign test on
  // their dot product would be decided by rounding.
  const Eigen::Vector3f n = neighbour_normal.dot (normal_) < kRingCurvatureFlipCosine
                                ? Eigen::Vector3f (-neighbour_normal)
                                : neighbour_normal;
  const Eigen::Vector3f change = n - normal_;
  const float u = change.dot (e1_), v = change.dot (e2_);
  // Two equations per neighbour: [x y 0] (S11 S12 S22)^T = u and [0 x y] (...)^T = v.
  const float w = 1.0f / squared;
  const Eigen::Vector3f row1 (x, y, 0.0f), row2 (0.0f, x, y);
  lhs_.noalias () += w * (row1 * row1.transpose () + row2 * row2.transpose ());
  rhs_.noalias () += w * (row1 * u + row2 * v);
  ++count_;
  return true;
}

bool
ShapeOperatorFit::solve (float& kappa_max, float& kappa_min) const
{
  if (count_ < 2)
    return false;
  // lhs_ is a sum of count_ matrices of trace <= 2 (unit-direction rows); all offsets on one
  // line make it singular.
  const float scale = lhs_.trace ();
  if (!(lhs_.determinant () > 1e-5f * scale * scale * scale))
    return false;
  const Eigen::Vector3f s = lhs_.ldlt ().solve (rhs_);
  Eigen::Matrix2f shape;
  shape << s[0], s[1], s[1], s[2];
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2f> eigen (shape, Eigen::EigenvaluesOnly);
  const float high = eigen.eigenvalues ()[1], low = eigen.eigenvalues ()[0];
  if (!std::isfinite (high) || !std::isfinite (low))
    return false;
  kappa_max = high;
  kappa_min = low;
  return true;
}

float
ringCurvatureCoordinate (float c)
{
  return static_cast<float> (2.0 / M_PI) * std::atan (c);
}

bool
RingCurvatureAccumulator::add (float u, float c_max, float c_min)
{
  if (!std::isfinite (u) || !std::isfinite (c_max) || !std::isfinite (c_min) || u < 0.0f ||
      u > 1.01f)
    return false;
  if (c_max < c_min)
    std::swap (c_max, c_min);
  constexpr int R = kRingCurvatureRings, B = kRingCurvatureBins;
  int ring;
  float ring_high;
  softBin (std::min (u, 1.0f) * R - 0.5f, R, ring, ring_high);
  int i, j;
  float i_high, j_high;
  softBin ((ringCurvatureCoordinate (c_max) + 1.0f) * (0.5f * B) - 0.5f, B, i, i_high);
  softBin ((ringCurvatureCoordinate (c_min) + 1.0f) * (0.5f * B) - 0.5f, B, j, j_high);
  const float ring_share[2] = {1.0f - ring_high, ring_high};
  const float i_share[2] = {1.0f - i_high, i_high};
  const float j_share[2] = {1.0f - j_high, j_high};
  for (int dr = 0; dr < 2; ++dr) {
    if (ring_share[dr] <= 0.0f)
      continue;
    ring_weights_[ring + dr] += ring_share[dr];
    for (int di = 0; di < 2; ++di) {
      if (i_share[di] <= 0.0f)
        continue;
      for (int dj = 0; dj < 2; ++dj) {
        if (j_share[dj] <= 0.0f)
          continue;
        const int a = i + di, b = j + dj;
        weights_[ringCurvatureCellIndex (ring + dr, std::max (a, b), std::min (a, b))] +=
            ring_share[dr] * i_share[di] * j_share[dj];
      }
    }
  }
  ++count_;
  return true;
}

void
RingCurvatureAccumulator::reset ()
{
  weights_.fill (0.0f);
  ring_weights_.fill (0.0f);
  count_ = 0;
}

void
RingCurvatureAccumulator::finish (RingCurvatureSignature56& out) const
{
  for (int ring = 0; ring < kRingCurvatureRings; ++ring) {
    const float inverse = ring_weights_[ring] > 0.0f ? 1.0f / ring_weights_[ring] : 0.0f;
    for (int cell = 0; cell < kRingCurvatureCells; ++cell) {
      const int index = ring * kRingCurvatureCells + cell;
      out.histogram[index] = std::sqrt (std::max (0.0f, weights_[index] * inverse));
    }
  }
}

} // namespace pcl_symmetry
