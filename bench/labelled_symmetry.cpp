#include "labelled_symmetry.h"

#include <pcl_symmetry/detection/symmetry_detector.h>
#include <pcl_symmetry/evaluation/labelled_truth.h>
#include <pcl_symmetry/features/point_kdtree.h>
#include <pcl_symmetry/features/point_spacing.h>
#include <pcl_symmetry/io/scan_io.h>

#include <Eigen/SVD>
#include <pcl/common/io.h>
#include <pcl/registration/icp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <vector>

namespace pcl_symmetry {
namespace bench {

namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

Cloud::Ptr
instanceCloud (const Scan& scan, const Instance& instance)
{
  Cloud::Ptr cloud (new Cloud);
  for (const int i : instance.point_indices) {
    const auto& p = (*scan.cloud)[static_cast<std::size_t> (i)];
    if (std::isfinite (p.x) && std::isfinite (p.y) && std::isfinite (p.z))
      cloud->push_back (pcl::PointXYZ (p.x, p.y, p.z));
  }
  return cloud;
}

Eigen::Vector4f
centroidOf (const Cloud& cloud)
{
  Eigen::Vector4f sum = Eigen::Vector4f::Zero ();
  for (const auto& p : cloud)
    sum += Eigen::Vector4f (p.x, p.y, p.z, 1.0f);
  return sum / std::max (1.0f, sum.w ());
}

} // namespace

SymmetrySet
labelledSymmetry (const Scan& scan, const std::string& class_field,
                  const std::string& instance_field, const std::map<int, std::string>& class_names)
{
  SymmetrySet labelled = truthFromLabels (scan, class_field, instance_field, class_names);
  labelled.producer = "labelledSymmetry";
  std::vector<Eigen::Vector3f> finite;
  for (const auto& p : *scan.cloud)
    if (std::isfinite (p.x) && std::isfinite (p.y) && std::isfinite (p.z))
      finite.emplace_back (p.x, p.y, p.z);
  const double spacing = finite.size () >= 2 ? medianPointSpacing (PointKdTree (finite)) : 0.0;
  std::vector<InstanceSet> kept_sets;
  for (InstanceSet& set : labelled.instance_sets) {
    if (set.instances.size () < 2)
      continue;
    std::stable_sort (set.instances.begin (), set.instances.end (),
                      [] (const Instance& a, const Instance& b) {
                        return a.point_indices.size () > b.point_indices.size ();
                      });
    const Cloud::Ptr reference = instanceCloud (scan, set.instances.front ());
    const Eigen::Vector4f reference_centre = centroidOf (*reference);
    std::vector<Instance> kept{set.instances.front ()};
    kept.front ().transform.setIdentity ();
    for (std::size_t k = 1; k < set.instances.size (); ++k) {
      Instance instance = set.instances[k];
      const Cloud::Ptr target = instanceCloud (scan, instance);
      if (target->size () < 10)
        continue;
      Eigen::Matrix4f guess = Eigen::Matrix4f::Identity ();
      guess.block<3, 1> (0, 3) = (centroidOf (*target) - reference_centre).head<3> ();
      pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> icp;
      icp.setInputSource (reference);
      icp.setInputTarget (target);
      icp.setMaximumIterations (50);
      icp.setTransformationEpsilon (1e-10);
      Cloud aligned;
      for (const double reach : {5.0, 2.0}) {
        icp.setMaxCorrespondenceDistance (reach * spacing);
        icp.align (aligned, guess);
        guess = icp.getFinalTransformation ();
      }
      // Kept when at least half the reference lands within 2 spacings of the instance.
      std::vector<Eigen::Vector3f> target_points;
      for (const auto& p : *target)
        target_points.emplace_back (p.x, p.y, p.z);
      const PointKdTree tree (target_points);
      std::vector<PointKdTree::Match> found;
      std::size_t landed = 0;
      const float reach2 = static_cast<float> (4.0 * spacing * spacing);
      for (const auto& p : aligned)
        landed += tree.nearestKSearch (p.getVector3fMap (), 1, found) == 1 && found[0].second <= reach2;
      if (!icp.hasConverged () || 2 * landed < aligned.size ())
        continue;
      // ICP works in float: make the rotation exactly orthonormal again.
      instance.transform = guess.cast<double> ();
      const Eigen::JacobiSVD<Eigen::Matrix3d> svd (instance.transform.topLeftCorner<3, 3> (),
                                                   Eigen::ComputeFullU | Eigen::ComputeFullV);
      instance.transform.topLeftCorner<3, 3> () = svd.matrixU () * svd.matrixV ().transpose ();
      kept.push_back (instance);
    }
    if (kept.size () < 2)
      continue;
    set.instances = kept;
    kept_sets.push_back (set);
  }
  labelled.instance_sets = kept_sets;
  return labelled;
}

SymmetrySet
labelledWindowsAndDoors (const Scan& scan)
{
  const SymmetrySet windows =
      labelledSymmetry (scan, "column_4", "column_5", {{1, "window"}, {2, "door"}});
  std::printf ("\nLabelled windows and doors, ICP transforms (labelledSymmetry): %zu sets,",
               windows.instance_sets.size ());
  for (const auto& set : windows.instance_sets)
    std::printf (" %s %zu instances", set.name.c_str (), set.instances.size ());
  std::printf ("\n\n");
  return windows;
}

void
measureRealScene (const std::string& name, const std::string& path, bool labelled,
                  const RealSymmetryMeasure& measure)
{
  std::printf ("\n## %s (%s)\n\n", name.c_str (), path.c_str ());
  if (!std::filesystem::exists (path)) {
    std::printf ("missing, skipped\n");
    return;
  }
  const Scan scan = readScan (path);
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud (new pcl::PointCloud<pcl::PointXYZ>);
  pcl::copyPointCloud (*scan.cloud, *cloud);
  const auto start = std::chrono::steady_clock::now ();
  const DetectionResult detection = SymmetryDetector ().detect (scan);
  const double detect_ms =
      std::chrono::duration<double, std::milli> (std::chrono::steady_clock::now () - start).count ();
  std::printf ("%zu points. Detector's symmetry set (%.0f ms): %zu sets, %zu instances, %zu "
               "points covered\n\n", cloud->size (), detect_ms, detection.symmetry.instance_sets.size (),
               detection.symmetry.numInstances (), detection.points_covered);
  if (detection.symmetry.numInstances () > 0)
    measure (cloud, detection.symmetry);
  if (!labelled)
    return;
  const SymmetrySet windows = labelledWindowsAndDoors (scan);
  if (windows.numInstances () > 0)
    measure (cloud, windows);
}

} // namespace bench
} // namespace pcl_symmetry
