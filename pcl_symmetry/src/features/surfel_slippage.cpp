#include <pcl_symmetry/features/slippage_analysis.h>
#include <pcl_symmetry/features/surfel_slippage.h>

#include <omp.h>

#include <cmath>
#include <limits>

namespace pcl_symmetry {

namespace {

int
threadCount (int num_threads)
{
  return num_threads > 0 ? num_threads : omp_get_max_threads ();
}

} // namespace

std::vector<float>
surfelUniqueness (const SurfelLevel& level, const PointKdTree& tree, double radius,
                  int min_neighbors, int num_threads)
{
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t> (level.size ());
  std::vector<float> uniqueness (level.size (), std::numeric_limits<float>::quiet_NaN ());
#pragma omp parallel num_threads(threadCount (num_threads))
  {
    std::vector<PointKdTree::Match> found;
#pragma omp for schedule(dynamic, 512)
    for (std::ptrdiff_t s = 0; s < n; ++s) {
      const Eigen::Vector3f& centre = level.positions[s];
      tree.radiusSearch (centre, static_cast<float> (radius), found);
      if (static_cast<int> (found.size ()) < min_neighbors)
        continue;
      SlippageMoments moments;
      for (const auto& match : found)
        moments.add ((level.positions[match.first] - centre).cast<double> (),
                     level.normals[match.first].cast<double> ());
      uniqueness[s] = static_cast<float> (slippageUniqueness (slippageMatrix (moments, radius)));
    }
  }
  return uniqueness;
}

std::vector<int>
measureMaxima (const PointKdTree& tree, const std::vector<float>& measure, double radius,
               float min_measure, int num_threads)
{
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t> (measure.size ());
  std::vector<char> is_maximum (measure.size (), 0);
#pragma omp parallel num_threads(threadCount (num_threads))
  {
    std::vector<PointKdTree::Match> found;
#pragma omp for schedule(dynamic, 512)
    for (std::ptrdiff_t s = 0; s < n; ++s) {
      const float value = measure[s];
      if (!(value >= min_measure))
        continue;
      tree.radiusSearch (tree.points ()[s], static_cast<float> (radius), found);
      bool maximum = true;
      for (const auto& match : found) {
        const auto other = static_cast<std::ptrdiff_t> (match.first);
        const float v = measure[other];
        if (other != s && (v > value || (v == value && other < s))) {
          maximum = false;
          break;
        }
      }
      is_maximum[s] = maximum;
    }
  }
  std::vector<int> maxima;
  for (std::ptrdiff_t s = 0; s < n; ++s)
    if (is_maximum[s])
      maxima.push_back (static_cast<int> (s));
  return maxima;
}

} // namespace pcl_symmetry
