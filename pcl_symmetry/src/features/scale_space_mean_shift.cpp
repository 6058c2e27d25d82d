#include <pcl_symmetry/features/scale_space_mean_shift.h>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace pcl_symmetry {

namespace {

struct KernelSums
{
  double weight = 0.0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero ();
  double level = 0.0;
};

KernelSums
kernelSums (const std::vector<ScaleSpaceLevel>& levels, const Eigen::Vector3f& x, double level,
            double bandwidth, std::vector<PointKdTree::Match>& found)
{
  KernelSums sums;
  const int last = static_cast<int> (levels.size ()) - 1;
  const int lo = std::max (0, static_cast<int> (std::ceil (level - bandwidth)));
  const int hi = std::min (last, static_cast<int> (std::floor (level + bandwidth)));
  const double h = levels[0].scale * std::exp2 (level);
  const double inv_h2 = 1.0 / (h * h);
  for (int j = lo; j <= hi; ++j) {
    const double dl = (j - level) / bandwidth;
    const double k_scale = 1.0 - dl * dl;
    if (!(k_scale > 0.0))
      continue;
    const ScaleSpaceLevel& samples = levels[j];
    samples.tree->radiusSearch (x, static_cast<float> (h), found);
    const auto& positions = samples.tree->points ();
    for (const auto& match : found) {
      const float u = (*samples.measure)[match.first];
      if (!(u > 0.0f))
        continue;
      const double k_space = 1.0 - match.second * inv_h2;
      if (!(k_space > 0.0))
        continue;
      const double w = u * samples.weight * k_space * k_scale;
      sums.weight += w;
      sums.position += w * positions[match.first].cast<double> ();
      sums.level += w * j;
    }
  }
  return sums;
}

} // namespace

std::vector<ScaleSpaceMode>
scaleSpaceMeanShift (const std::vector<ScaleSpaceLevel>& levels,
                     const std::vector<ScaleSpaceSeed>& seeds,
                     const ScaleSpaceMeanShiftParameters& parameters)
{
  std::vector<ScaleSpaceMode> modes (seeds.size ());
  if (levels.empty ())
    return {};
  const double last = static_cast<double> (levels.size () - 1);
  const double b = parameters.scale_bandwidth;
  const std::ptrdiff_t num_seeds = static_cast<std::ptrdiff_t> (seeds.size ());
  std::vector<char> valid (seeds.size (), 0);

#pragma omp parallel num_threads(parameters.num_threads > 0 ? parameters.num_threads : omp_get_max_threads ())
  {
    std::vector<PointKdTree::Match> found;
#pragma omp for schedule(dynamic, 16)
    for (std::ptrdiff_t s = 0; s < num_seeds; ++s) {
      const ScaleSpaceSeed& seed = seeds[s];
      Eigen::Vector3f x = levels[seed.level].tree->points ()[seed.index];
      double level = seed.level;
      KernelSums sums;
      for (int iteration = 0; iteration < parameters.max_iterations; ++iteration) {
        sums = kernelSums (levels, x, level, b, found);
        if (!(sums.weight > 0.0))
          break;
        const Eigen::Vector3f next_x = (sums.position / sums.weight).cast<float> ();
        const double next_level = std::clamp (sums.level / sums.weight, 0.0, last);
        const double h = levels[0].scale * std::exp2 (level);
        const bool converged = (next_x - x).norm () < parameters.tolerance * h &&
                               std::abs (next_level - level) < parameters.tolerance;
        x = next_x;
        level = next_level;
        if (converged)
          break;
      }
      if (!(sums.weight > 0.0))
        continue;
      sums = kernelSums (levels, x, level, b, found);
      modes[s].position = x;
      modes[s].level = level;
      modes[s].density = sums.weight;
      modes[s].seed = static_cast<int> (s);
      valid[s] = sums.weight > 0.0;
    }
  }

  // Densest first; ties by seed.
  std::vector<ScaleSpaceMode> converged;
  for (std::size_t s = 0; s < modes.size (); ++s)
    if (valid[s])
      converged.push_back (modes[s]);
  std::sort (converged.begin (), converged.end (),
             [] (const ScaleSpaceMode& a, const ScaleSpaceMode& c) {
               return a.density > c.density || (a.density == c.density && a.seed < c.seed);
             });

  // Greedy merge, through a kd-tree over the accepted modes rebuilt in batches would be
  // faster; the mode count (thousands) keeps the quadratic scan cheap next to the shift.
  std::vector<ScaleSpaceMode> merged;
  const double merge_levels = b / 1.5;
  for (const ScaleSpaceMode& mode : converged) {
    bool duplicate = false;
    for (const ScaleSpaceMode& kept : merged) {
      const double eps = levels[0].scale * std::exp2 (std::min (mode.level, kept.level));
      if (std::abs (mode.level - kept.level) < merge_levels &&
          (mode.position - kept.position).squaredNorm () <
              parameters.merge_distance * parameters.merge_distance * eps * eps) {
        duplicate = true;
        break;
      }
    }
    if (!duplicate)
      merged.push_back (mode);
  }
  return merged;
}

} // namespace pcl_symmetry
