#pragma once

/** \file growing_context.h  (private) The state the region growing stages share: the points
  * and their kd-tree, the derived tolerances, the instances being grown with their transforms,
  * their seed points, and the per-point labels. */

#include <pcl_symmetry/features/point_kdtree.h>
#include <pcl_symmetry/segmentation/region_growing_parameters.h>
#include <pcl_symmetry/segmentation/symmetric_region_growing.h>

#include <Eigen/Geometry>

#include <cstdint>
#include <memory>
#include <vector>

namespace pcl_symmetry {
namespace growing_detail {

/** No instance. */
constexpr int kUnlabelled = -1;

/** One instance being grown. Transforms are in the cloud's (local) frame. */
struct GrowInstance
{
  /** Index of its set in Context::sets. */
  int set = 0;
  /** Urshape -> instance, and its inverse. */
  Eigen::Affine3f from_urshape = Eigen::Affine3f::Identity ();
  Eigen::Affine3f to_urshape = Eigen::Affine3f::Identity ();
  /** Seed points (indices into Context::points). */
  std::vector<int> seeds;
  /** The largest scale of its seed features (metres); 0 when not given. */
  float seed_radius = 0.0f;
  /** false once the seed-support check dropped it (or its set): it grows no more. */
  bool active = true;
  /** The transform as given (double), kept exactly unless ICP refined it. */
  Eigen::Matrix4d given = Eigen::Matrix4d::Identity ();
  bool refined = false;
};

/** One instance set: its instances' indices into Context::instances. */
struct GrowSet
{
  std::vector<int> members;
};

/** Tolerances in use (derived where the parameter is 0). */
struct Tolerances
{
  float distance = 0.0f;
  /** cos of the normal tolerance (grid) and of the point-wise normal tolerance. */
  float normal_cos = 1.0f;
  float point_normal_cos = 1.0f;
  float mls_sigma = 0.0f;
  float cell_size = 0.0f;
  /** Radius of the comparison spheres of grid growing: 2 x the cell diagonal. */
  float comparison_radius = 0.0f;
};

struct Context
{
  const std::vector<Eigen::Vector3f>* points = nullptr;
  /** Unit normals parallel to points (estimated where the input had none). */
  std::vector<Eigen::Vector3f> normals;
  /** The kd-tree over points (given by the caller or built here). */
  std::shared_ptr<const PointKdTree> search;
  const PointKdTree&
  tree () const
  {
    return *search;
  }
  /** The caller's median spacing of points (0 = compute it). */
  double spacing = 0.0;
  /** OpenMP threads of every parallel loop (>= 1). */
  int threads = 1;
  /** May a stage give an instance a mirrored transform it did not have? */
  bool allow_reflections = true;
  RegionGrowingParameters parameters;
  Tolerances tolerances;
  GrowingStatistics statistics;

  std::vector<GrowInstance> instances;
  std::vector<GrowSet> sets;

  /** Every feature the seeds were chosen from (matched or not): its point (index into points,
    * -1 when it has none) and scale (metres, 0 when not given). */
  std::vector<int> feature_points;
  std::vector<float> feature_scales;

  /** Per point: index into instances, or kUnlabelled. */
  std::vector<int> labels;

  /** Mapping of instance a's frame into instance b's: T_b T_a^-1. */
  Eigen::Affine3f
  relative (int a, int b) const
  {
    return instances[b].from_urshape * instances[a].to_urshape;
  }
};

/** Each instance's points (indices into context.points, from context.labels), ascending. */
std::vector<std::vector<int>>
regionsOf (const Context& context);

/** Update to_urshape from from_urshape (after a refinement). */
void
updateInverse (GrowInstance& instance);

/** Outcome of comparing one piece of geometry with its image in another instance. */
enum class Comparison
{
  match,
  mismatch,
  hole
};

/** \brief The acceptance rule shared by both growing methods: with \a matches, \a mismatches
  * and \a holes among the other instances of a set, accept when at least one other instance
  * matches, mismatches <= outlier_share x (matches + mismatches) and holes <= hole_share x
  * (all others). */
bool
accept (int matches, int mismatches, int holes, const RegionGrowingParameters& parameters);

/** \brief Make \a normals usable: resized to the points, valid entries normalised, and
  * entries that are missing, not finite or near zero replaced by the PCA normal of the \a k
  * nearest neighbours (oriented arbitrarily). Parallel over points with \a threads threads. */
void
repairNormals (const PointKdTree& tree, int k, int threads, std::vector<Eigen::Vector3f>& normals);

/** \brief Noise estimate: the median distance of a sampled point to the plane of its
  * \a k nearest neighbours (at most \a samples points at a fixed stride). */
double
estimateNoise (const PointKdTree& tree, int k, std::size_t samples = 4096);

} // namespace growing_detail
} // namespace pcl_symmetry
