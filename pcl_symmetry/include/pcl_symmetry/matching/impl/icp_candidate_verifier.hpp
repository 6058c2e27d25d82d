#pragma once

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/matching/icp_candidate_verifier.h>

#include <pcl/common/point_tests.h>
#include <pcl/console/print.h>
#include <pcl/point_types.h>
#include <pcl/registration/icp.h>
#include <pcl/search/kdtree.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>

namespace pcl_symmetry {

namespace detail {

/** \brief The points of \a tree within radii[i] of any centres[i], sorted by index, then
  * thinned to at most \a max_points by an even stride (deterministic).
  * \param[in] centres  query positions (metres), one per radius.
  * \param[in] radii  search radii (metres, > 0). */
inline std::vector<std::uint32_t>
icpPatch (const PointKdTree& tree, const std::vector<Eigen::Vector3f>& centres,
          const std::vector<float>& radii, std::size_t max_points)
{
  std::vector<std::uint32_t> indices;
  std::vector<PointKdTree::Match> found;
  for (std::size_t i = 0; i < centres.size (); ++i) {
    tree.radiusSearch (centres[i], radii[i], found);
    for (const PointKdTree::Match& match : found)
      indices.push_back (match.first);
  }
  std::sort (indices.begin (), indices.end ());
  indices.erase (std::unique (indices.begin (), indices.end ()), indices.end ());
  if (indices.size () <= max_points)
    return indices;
  std::vector<std::uint32_t> thinned (max_points);
  for (std::size_t i = 0; i < max_points; ++i)
    thinned[i] = indices[(i * indices.size ()) / max_points];
  return thinned;
}

/** Throws ParameterError ("IcpCandidateVerifier::<setter>: <name> = <value> must be <rule>")
  * unless \a ok. */
inline void
checkIcpVerifierParameter (bool ok, const char* setter, const char* name, double value,
                           const char* rule)
{
  if (!ok)
    throw ParameterError (std::string ("IcpCandidateVerifier::") + setter + ": " + name +
                          " = " + std::to_string (value) + " must be " + rule);
}

/** \brief The pcl::search::KdTree interface over a PointKdTree (nanoflann), for the
  * correspondence search of pcl::IterativeClosestPoint and its fitness score. PCL's FLANN
  * tree enters an OpenMP parallel region for every query, which cost more than the search
  * itself (about half of a verification). Exact, results nearest first. */
class IcpTargetSearch : public pcl::search::KdTree<pcl::PointXYZ>
{
public:
  IcpTargetSearch () : pcl::search::KdTree<pcl::PointXYZ> (true) {}

  void
  setInputCloud (const PointCloudConstPtr& cloud,
                 const IndicesConstPtr& indices = IndicesConstPtr ()) override
  {
    input_ = cloud;
    indices_ = indices;
    std::vector<Eigen::Vector3f> points;
    if (cloud) {
      if (indices)
        for (const pcl::index_t index : *indices)
          points.push_back ((*cloud)[index].getVector3fMap ());
      else
        for (const pcl::PointXYZ& point : *cloud)
          points.push_back (point.getVector3fMap ());
    }
    points_ = PointKdTree (std::move (points));
  }

  int
  nearestKSearch (const pcl::PointXYZ& point, int k, pcl::Indices& k_indices,
                  std::vector<float>& k_sqr_distances) const override
  {
    std::vector<PointKdTree::Match> found;
    if (k > 0 && points_.size () > 0)
      points_.nearestKSearch (point.getVector3fMap (), static_cast<std::size_t> (k), found);
    return copy (found, k_indices, k_sqr_distances);
  }

  int
  radiusSearch (const pcl::PointXYZ& point, double radius, pcl::Indices& k_indices,
                std::vector<float>& k_sqr_distances, unsigned int max_nn = 0) const override
  {
    std::vector<PointKdTree::Match> found;
    if (points_.size () > 0)
      points_.radiusSearch (point.getVector3fMap (), static_cast<float> (radius), found);
    std::sort (found.begin (), found.end (),
               [] (const PointKdTree::Match& a, const PointKdTree::Match& b) {
                 return a.second < b.second || (a.second == b.second && a.first < b.first);
               });
    if (max_nn > 0 && found.size () > max_nn)
      found.resize (max_nn);
    return copy (found, k_indices, k_sqr_distances);
  }

private:
  int
  copy (const std::vector<PointKdTree::Match>& found, pcl::Indices& k_indices,
        std::vector<float>& k_sqr_distances) const
  {
    k_indices.resize (found.size ());
    k_sqr_distances.resize (found.size ());
    for (std::size_t i = 0; i < found.size (); ++i) {
      k_indices[i] = indices_ ? (*indices_)[found[i].first]
                              : static_cast<pcl::index_t> (found[i].first);
      k_sqr_distances[i] = found[i].second;
    }
    return static_cast<int> (found.size ());
  }

  PointKdTree points_;
};

/** The target patch keeps the cloud's density up to this many times max patch points: the
  * fitness is a nearest-point distance, which thinning the target would inflate. */
constexpr std::size_t kTargetPointsFactor = 20;

} // namespace detail

template <typename PointT>
IcpCandidateVerifier<PointT>::IcpCandidateVerifier ()
: no_input_reported_ (std::make_shared<std::atomic<bool>> (false))
{}

template <typename PointT>
IcpCandidateVerifier<PointT>::IcpCandidateVerifier (const PointCloudConstPtr& cloud,
                                                    std::shared_ptr<const FeatureGraph> graph)
: IcpCandidateVerifier ()
{
  setInputCloud (cloud);
  setInputGraph (std::move (graph));
}

template <typename PointT>
void
IcpCandidateVerifier<PointT>::setInputCloud (const PointCloudConstPtr& cloud)
{
  cloud_ = cloud;
  tree_.reset ();
  if (!cloud)
    return;
  std::vector<Eigen::Vector3f> positions;
  positions.reserve (cloud->size ());
  for (const PointT& point : *cloud)
    if (pcl::isXYZFinite (point))
      positions.emplace_back (point.x, point.y, point.z);
  if (!positions.empty ())
    tree_ = std::make_shared<const PointKdTree> (std::move (positions));
}

template <typename PointT>
void
IcpCandidateVerifier<PointT>::setPatchRadius (double relative)
{
  detail::checkIcpVerifierParameter (std::isfinite (relative) && relative > 0.0,
                                     "setPatchRadius", "patch_radius", relative,
                                     "finite and > 0");
  patch_radius_ = relative;
}

template <typename PointT>
void
IcpCandidateVerifier<PointT>::setTargetPatchFactor (double factor)
{
  detail::checkIcpVerifierParameter (std::isfinite (factor) && factor >= 1.0,
                                     "setTargetPatchFactor", "factor", factor,
                                     "finite and >= 1");
  target_patch_factor_ = factor;
}

template <typename PointT>
void
IcpCandidateVerifier<PointT>::setMaxPatchPoints (int count)
{
  detail::checkIcpVerifierParameter (count >= 3, "setMaxPatchPoints", "count", count, ">= 3");
  max_patch_points_ = count;
}

template <typename PointT>
void
IcpCandidateVerifier<PointT>::setMaximumIterations (int iterations)
{
  detail::checkIcpVerifierParameter (iterations >= 1, "setMaximumIterations", "iterations",
                                     iterations, ">= 1");
  max_iterations_ = iterations;
}

template <typename PointT>
void
IcpCandidateVerifier<PointT>::setMaxCorrespondenceDistance (double relative)
{
  detail::checkIcpVerifierParameter (std::isfinite (relative) && relative > 0.0,
                                     "setMaxCorrespondenceDistance",
                                     "max_correspondence_distance", relative, "finite and > 0");
  max_correspondence_distance_ = relative;
}

template <typename PointT>
void
IcpCandidateVerifier<PointT>::setFitnessTolerance (double relative)
{
  detail::checkIcpVerifierParameter (std::isfinite (relative) && relative > 0.0,
                                     "setFitnessTolerance", "fitness_tolerance", relative,
                                     "finite and > 0");
  fitness_tolerance_ = relative;
}

template <typename PointT>
void
IcpCandidateVerifier<PointT>::setMaxTranslationChange (double relative)
{
  detail::checkIcpVerifierParameter (std::isfinite (relative) && relative >= 0.0,
                                     "setMaxTranslationChange", "max_translation_change",
                                     relative, "finite and >= 0");
  max_translation_change_ = relative;
}

template <typename PointT>
void
IcpCandidateVerifier<PointT>::setMaxRotationChange (double degrees)
{
  detail::checkIcpVerifierParameter (degrees >= 0.0 && degrees <= 180.0, "setMaxRotationChange",
                                     "degrees", degrees, "in [0, 180]");
  max_rotation_change_deg_ = degrees;
}

template <typename PointT>
void
IcpCandidateVerifier<PointT>::setMinOverlap (double share)
{
  detail::checkIcpVerifierParameter (share >= 0.0 && share <= 1.0, "setMinOverlap", "share",
                                     share, "in [0, 1]");
  min_overlap_ = share;
}

template <typename PointT>
void
IcpCandidateVerifier<PointT>::reportNoInput () const
{
  const char* what = graph_ ? "no input cloud with finite points (setInputCloud)"
                            : (tree_ ? "no input graph (setInputGraph)"
                                     : "no input cloud and no input graph");
  if (!no_input_reported_ || !no_input_reported_->exchange (true))
    PCL_ERROR ("[pcl_symmetry::IcpCandidateVerifier::verify] %s: every candidate is "
               "rejected\n",
               what);
  else
    PCL_DEBUG ("[pcl_symmetry::IcpCandidateVerifier::verify] %s\n", what);
}

template <typename PointT>
IcpVerificationResult
IcpCandidateVerifier<PointT>::verify (const Eigen::Matrix4d& transform,
                                      const std::vector<int>& source,
                                      const std::vector<int>& target) const
{
  IcpVerificationResult result;
  result.transform = transform;
  if (!tree_ || !graph_) {
    result.status = IcpVerificationStatus::kNoInput;
    reportNoInput ();
    return result;
  }

  // The candidate: corresponding node pairs and a finite, orthogonal transform.
  result.status = IcpVerificationStatus::kInvalidCandidate;
  if (source.size () != target.size () || source.empty ()) {
    PCL_ERROR ("[pcl_symmetry::IcpCandidateVerifier::verify] %zu source and %zu target "
               "nodes: need as many of each, at least one\n",
               source.size (), target.size ());
    return result;
  }
  const int num_nodes = static_cast<int> (graph_->numNodes ());
  std::vector<std::pair<int, int>> pairs;
  for (std::size_t i = 0; i < source.size (); ++i) {
    if (source[i] < -1 || source[i] >= num_nodes || target[i] < -1 || target[i] >= num_nodes) {
      PCL_ERROR ("[pcl_symmetry::IcpCandidateVerifier::verify] pair %zu: nodes (%d, %d) not in "
                 "[-1, %d)\n",
                 i, source[i], target[i], num_nodes);
      return result;
    }
    if (source[i] >= 0 && target[i] >= 0)
      pairs.emplace_back (source[i], target[i]);
  }
  const Eigen::Matrix3d linear = transform.topLeftCorner<3, 3> ();
  const bool orthogonal =
      transform.allFinite () &&
      (linear.transpose () * linear - Eigen::Matrix3d::Identity ()).norm () <= 1e-3 &&
      transform.row (3).isApprox (Eigen::RowVector4d (0, 0, 0, 1));
  if (pairs.empty () || !orthogonal) {
    PCL_ERROR ("[pcl_symmetry::IcpCandidateVerifier::verify] %s\n",
               pairs.empty () ? "no pair of nodes without -1"
                              : "the transform is not finite and rigid (orthogonal 3x3, last "
                                "row 0 0 0 1)");
    return result;
  }
  result.mirrored = linear.determinant () < 0.0;

  // The patches around the features.
  std::vector<Eigen::Vector3f> source_centres, target_centres;
  std::vector<float> source_radii, target_radii;
  double scale_sum = 0.0;
  for (const auto& pair : pairs) {
    const FeatureNode& s = graph_->node (static_cast<std::size_t> (pair.first));
    const FeatureNode& t = graph_->node (static_cast<std::size_t> (pair.second));
    const float radius = static_cast<float> (patch_radius_) * s.scale;
    source_centres.push_back (s.position);
    source_radii.push_back (radius);
    target_centres.push_back (t.position);
    target_radii.push_back (static_cast<float> (target_patch_factor_) * radius);
    scale_sum += s.scale;
  }
  const double scale = scale_sum / static_cast<double> (pairs.size ());
  result.scale = scale;
  result.fitness_threshold = (fitness_tolerance_ * scale) * (fitness_tolerance_ * scale);

  const std::size_t max_source = static_cast<std::size_t> (max_patch_points_);
  const std::size_t max_target = detail::kTargetPointsFactor * max_source;
  const std::vector<std::uint32_t> source_patch =
      detail::icpPatch (*tree_, source_centres, source_radii, max_source);
  const std::vector<std::uint32_t> target_patch =
      detail::icpPatch (*tree_, target_centres, target_radii, max_target);
  result.source_points = source_patch.size ();
  result.target_points = target_patch.size ();
  if (source_patch.size () < 3) {
    result.status = IcpVerificationStatus::kEmptySourcePatch;
    return result;
  }
  if (target_patch.size () < 3) {
    result.status = IcpVerificationStatus::kEmptyTargetPatch;
    return result;
  }

  // Both patches in a frame centred on the target features (float precision does not depend
  // on where the cloud lies), the source one already mapped by the candidate: ICP then only
  // estimates a small proper correction, which also verifies mirrored candidates.
  Eigen::Vector3d centre = Eigen::Vector3d::Zero ();
  for (const Eigen::Vector3f& c : target_centres)
    centre += c.cast<double> ();
  centre /= static_cast<double> (target_centres.size ());
  Eigen::Matrix4d to_local = Eigen::Matrix4d::Identity ();
  to_local.topRightCorner<3, 1> () = -centre;
  const Eigen::Matrix4d mapped_to_local = to_local * transform;

  const std::vector<Eigen::Vector3f>& positions = tree_->points ();
  using CloudXYZ = pcl::PointCloud<pcl::PointXYZ>;
  CloudXYZ::Ptr source_cloud (new CloudXYZ);
  CloudXYZ::Ptr target_cloud (new CloudXYZ);
  source_cloud->reserve (source_patch.size ());
  for (const std::uint32_t index : source_patch) {
    const Eigen::Vector3d p = (mapped_to_local * positions[index].cast<double> ().homogeneous ())
                                  .head<3> ();
    source_cloud->push_back (pcl::PointXYZ (static_cast<float> (p.x ()),
                                            static_cast<float> (p.y ()),
                                            static_cast<float> (p.z ())));
  }
  target_cloud->reserve (target_patch.size ());
  for (const std::uint32_t index : target_patch) {
    const Eigen::Vector3d p = positions[index].cast<double> () - centre;
    target_cloud->push_back (pcl::PointXYZ (static_cast<float> (p.x ()),
                                            static_cast<float> (p.y ()),
                                            static_cast<float> (p.z ())));
  }

  const std::shared_ptr<detail::IcpTargetSearch> target_tree =
      std::make_shared<detail::IcpTargetSearch> ();
  target_tree->setInputCloud (target_cloud);
  const double max_distance = max_correspondence_distance_ * scale;
  std::size_t overlapping = 0;
  {
    pcl::Indices nearest (1);
    std::vector<float> squared (1);
    for (const pcl::PointXYZ& point : *source_cloud)
      if (target_tree->nearestKSearch (point, 1, nearest, squared) == 1 &&
          squared[0] <= max_distance * max_distance)
        ++overlapping;
  }
  result.initial_overlap =
      static_cast<double> (overlapping) / static_cast<double> (source_cloud->size ());
  if (overlapping < 3 || result.initial_overlap < min_overlap_) {
    result.status = IcpVerificationStatus::kNoOverlap;
    return result;
  }

  pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ, double> icp;
  icp.setInputSource (source_cloud);
  icp.setInputTarget (target_cloud);
  icp.setSearchMethodTarget (target_tree, true);
  icp.setMaxCorrespondenceDistance (max_distance);
  icp.setMaximumIterations (max_iterations_);
  icp.setTransformationEpsilon ((1e-4 * scale) * (1e-4 * scale)); // squared step, m^2
  icp.setTransformationRotationEpsilon (1.0 - 1e-6);              // cos of a 0.08 deg step
  icp.setEuclideanFitnessEpsilon (1e-6);                          // relative MSE change
  CloudXYZ aligned;
  icp.align (aligned);
  result.converged = icp.hasConverged ();
  result.fitness = icp.getFitnessScore ();

  // The correction in the cloud's frame, D = to_local^-1 D_local to_local.
  const Eigen::Matrix4d correction_local = icp.getFinalTransformation ();
  const Eigen::Matrix4d correction = to_local.inverse () * correction_local * to_local;
  const Eigen::Matrix3d rotation = correction.topLeftCorner<3, 3> ();
  const double cos_angle = std::max (-1.0, std::min (1.0, 0.5 * (rotation.trace () - 1.0)));
  constexpr double kDegreesPerRadian = 57.295779513082320876798;
  result.rotation_change_deg = std::acos (cos_angle) * kDegreesPerRadian;
  for (const Eigen::Vector3f& c : source_centres) {
    const Eigen::Vector4d q = transform * c.cast<double> ().homogeneous ();
    result.translation_change =
        std::max (result.translation_change, ((correction * q) - q).head<3> ().norm ());
  }

  if (!result.converged)
    result.status = IcpVerificationStatus::kNotConverged;
  else if (!(result.fitness <= result.fitness_threshold))
    result.status = IcpVerificationStatus::kFitness;
  else if (result.rotation_change_deg > max_rotation_change_deg_)
    result.status = IcpVerificationStatus::kRotationChange;
  else if (result.translation_change > max_translation_change_ * scale)
    result.status = IcpVerificationStatus::kTranslationChange;
  else {
    result.status = IcpVerificationStatus::kAccepted;
    result.transform = correction * transform;
  }
  PCL_DEBUG ("[pcl_symmetry::IcpCandidateVerifier::verify] %s: %zu -> %zu points, overlap "
             "%.2f, fitness %g (<= %g), rotation change %.2f deg, translation change %g m\n",
             toString (result.status), result.source_points, result.target_points,
             result.initial_overlap, result.fitness, result.fitness_threshold,
             result.rotation_change_deg, result.translation_change);
  return result;
}

template <typename PointT>
bool
IcpCandidateVerifier<PointT>::operator() (Eigen::Matrix4d& transform,
                                          const std::vector<int>& source,
                                          const std::vector<int>& target) const
{
  const IcpVerificationResult result = verify (transform, source, target);
  if (!result.accepted ())
    return false;
  transform = result.transform;
  return true;
}

} // namespace pcl_symmetry

#define PCL_SYMMETRY_INSTANTIATE_IcpCandidateVerifier(T)                                     \
  template class PCL_SYMMETRY_EXPORT pcl_symmetry::IcpCandidateVerifier<T>;
