#include "growing_context.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl_symmetry {
namespace growing_detail {

namespace {

/** PCA of the neighbours \a found: unit normal (least-variance axis) and the distance of
  * \a query to the plane through their centroid. */
void
fitPlane (const std::vector<Eigen::Vector3f>& points,
          const std::vector<PointKdTree::Match>& found, const Eigen::Vector3f& query,
          Eigen::Vector3f& normal, float& distance)
{
  Eigen::Vector3d mean = Eigen::Vector3d::Zero ();
  for (const auto& m : found)
    mean += (points[m.first] - query).cast<double> ();
  mean /= static_cast<double> (found.size ());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero ();
  for (const auto& m : found) {
    const Eigen::Vector3d d = (points[m.first] - query).cast<double> () - mean;
    covariance.noalias () += d * d.transpose ();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> pca (covariance);
  const Eigen::Vector3d n = pca.eigenvectors ().col (0);
  normal = n.cast<float> ();
  distance = static_cast<float> (std::abs (n.dot (mean)));
}

} // namespace

std::vector<std::vector<int>>
regionsOf (const Context& context)
{
  std::vector<std::vector<int>> out (context.instances.size ());
  for (std::size_t p = 0; p < context.labels.size (); ++p)
    if (context.labels[p] != kUnlabelled)
      out[static_cast<std::size_t> (context.labels[p])].push_back (static_cast<int> (p));
  return out;
}

void
updateInverse (GrowInstance& instance)
{
  instance.to_urshape = instance.from_urshape.inverse (Eigen::Affine);
}

bool
accept (int matches, int mismatches, int holes, const RegionGrowingParameters& parameters)
{
  if (matches < 1)
    return false;
  const int checked = matches + mismatches;
  const int others = checked + holes;
  if (static_cast<double> (mismatches) > parameters.outlier_share * checked + 1e-9)
    return false;
  return static_cast<double> (holes) <= parameters.hole_share * others + 1e-9;
}

void
repairNormals (const PointKdTree& tree, int k, int threads, std::vector<Eigen::Vector3f>& normals)
{
  const auto& points = tree.points ();
  normals.resize (points.size (), Eigen::Vector3f::Constant (std::numeric_limits<float>::quiet_NaN ()));
  const long n = static_cast<long> (points.size ());
#pragma omp parallel num_threads (threads)
  {
    std::vector<PointKdTree::Match> found;
#pragma omp for schedule(static)
    for (long i = 0; i < n; ++i) {
      Eigen::Vector3f& normal = normals[static_cast<std::size_t> (i)];
      if (normal.allFinite () && normal.squaredNorm () > 0.25f) {
        normal.normalize ();
        continue;
      }
      normal = Eigen::Vector3f::UnitZ ();
      tree.nearestKSearch (points[static_cast<std::size_t> (i)],
                           static_cast<std::size_t> (std::max (k, 3)), found);
      if (found.size () < 3)
        continue;
      float distance = 0.0f;
      fitPlane (points, found, points[static_cast<std::size_t> (i)], normal, distance);
    }
  }
}

double
estimateNoise (const PointKdTree& tree, int k, std::size_t samples)
{
  const auto& points = tree.points ();
  if (points.size () < 4)
    return 0.0;
  const std::size_t stride = std::max<std::size_t> (1, points.size () / std::max<std::size_t> (samples, 1));
  std::vector<float> distances;
  std::vector<PointKdTree::Match> found;
  for (std::size_t i = 0; i < points.size (); i += stride) {
    tree.nearestKSearch (points[i], static_cast<std::size_t> (std::max (k, 4)), found);
    if (found.size () < 4)
      continue;
    Eigen::Vector3f normal;
    float distance = 0.0f;
    fitPlane (points, found, points[i], normal, distance);
    distances.push_back (distance);
  }
  if (distances.empty ())
    return 0.0;
  auto middle = distances.begin () + static_cast<long> (distances.size () / 2);
  std::nth_element (distances.begin (), middle, distances.end ());
  return *middle;
}

} // namespace growing_detail
} // namespace pcl_symmetry
