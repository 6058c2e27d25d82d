#pragma once

/** \file icp_candidate_verifier.h  The ICP check of a candidate instance (thesis ch. 2.4.5,
  * "Robustness to noise"): copy a small piece of geometry with the candidate transform onto
  * the target features and take the candidate only if ICP converges there. */

#include <pcl_symmetry/exports.h>
#include <pcl_symmetry/features/point_kdtree.h>
#include <pcl_symmetry/graph/feature_graph.h>

#include <pcl/memory.h>
#include <pcl/point_cloud.h>

#include <Eigen/Core>

#include <atomic>
#include <cstddef>
#include <limits>
#include <memory>
#include <vector>

namespace pcl_symmetry {

/** \brief Why IcpCandidateVerifier accepted or rejected a candidate: the first check that
  * failed, in the order of this list. */
enum class IcpVerificationStatus
{
  kAccepted,          ///< every check passed; the refined transform was written back
  kNoInput,           ///< no (or an empty) input cloud, or no graph
  kInvalidCandidate,  ///< source / target of different sizes, empty, a node index out of
                      ///< range, or a transform that is not finite or not orthogonal
  kEmptySourcePatch,  ///< fewer than 3 cloud points around the source features
  kEmptyTargetPatch,  ///< fewer than 3 cloud points around the target features
  kNoOverlap,         ///< too few source patch points near the target patch at the candidate
  kNotConverged,      ///< ICP did not converge (lost its correspondences)
  kFitness,           ///< mean squared distance above (fitness tolerance x scale)^2
  kRotationChange,    ///< ICP rotated the candidate by more than the allowed angle
  kTranslationChange  ///< ICP moved a source feature further than allowed
};

/** \return the enumerator's name without the k, e.g. "Fitness". */
inline const char*
toString (IcpVerificationStatus status)
{
  switch (status) {
  case IcpVerificationStatus::kAccepted:
    return "Accepted";
  case IcpVerificationStatus::kNoInput:
    return "NoInput";
  case IcpVerificationStatus::kInvalidCandidate:
    return "InvalidCandidate";
  case IcpVerificationStatus::kEmptySourcePatch:
    return "EmptySourcePatch";
  case IcpVerificationStatus::kEmptyTargetPatch:
    return "EmptyTargetPatch";
  case IcpVerificationStatus::kNoOverlap:
    return "NoOverlap";
  case IcpVerificationStatus::kNotConverged:
    return "NotConverged";
  case IcpVerificationStatus::kFitness:
    return "Fitness";
  case IcpVerificationStatus::kRotationChange:
    return "RotationChange";
  case IcpVerificationStatus::kTranslationChange:
    return "TranslationChange";
  }
  return "Unknown";
}

/** \brief Everything IcpCandidateVerifier::verify () measured for one candidate. */
struct IcpVerificationResult
{
  IcpVerificationStatus status = IcpVerificationStatus::kNoInput;
  /** The refined transform source -> target when accepted; the candidate otherwise. */
  Eigen::Matrix4d transform = Eigen::Matrix4d::Identity ();
  /** true when the candidate was mirrored (det < 0; verified as the class doc says). */
  bool mirrored = false;
  /** Mean scale of the source features (metres): the unit of every relative parameter. */
  double scale = 0.0;
  /** Points in the source / target patch after subsampling. */
  std::size_t source_points = 0;
  std::size_t target_points = 0;
  /** Share of source patch points within the max correspondence distance of a target patch
    * point, at the candidate transform (before ICP). */
  double initial_overlap = 0.0;
  /** pcl::IterativeClosestPoint::hasConverged (). */
  bool converged = false;
  /** Mean squared distance (m^2) from every ICP-aligned source patch point to its nearest
    * target patch point (pcl::Registration::getFitnessScore ()), and the threshold it was
    * held to. */
  double fitness = std::numeric_limits<double>::infinity ();
  double fitness_threshold = 0.0;
  /** Angle (degrees) of the rotation ICP added to the candidate. */
  double rotation_change_deg = 0.0;
  /** Largest distance (metres) between a source feature mapped by the candidate and by the
    * refined transform. */
  double translation_change = 0.0;

  bool
  accepted () const
  {
    return status == IcpVerificationStatus::kAccepted;
  }
};

/** \brief IcpCandidateVerifier checks a candidate instance of FeatureGraphMatcher with ICP
  * on the point cloud the graph was built from (thesis ch. 2.4.5: "we use the transformation
  * matrix to copy a small piece of geometry to the target edge. Only if ICP converges there,
  * the edge is taken.").
  *
  * For a candidate transform T mapping the \a source nodes onto the \a target nodes (node
  * indices of the graph; pairs where either index is -1 are skipped), with s = the mean
  * scale of the source features (FeatureNode::scale):
  *  1. source patch: the cloud points within patch radius x scale_i of each source feature i;
  *     target patch: the points within target patch factor x patch radius x scale_i (the
  *     source feature's scale) of the corresponding target feature (larger, so that it
  *     holds the image of the source patch despite the error of T). The source patch is
  *     subsampled deterministically (an even stride over the points in cloud order) to at
  *     most max patch points; the target patch keeps the cloud's density (up to 20 x max
  *     patch points), because the fitness is a nearest-point distance, which thinning the
  *     target would inflate;
  *  2. the source patch is mapped by T; a candidate that leaves less than the min overlap
  *     share of it within the max correspondence distance of the target patch is rejected
  *     without running ICP;
  *  3. pcl::IterativeClosestPoint (point to point, Scalar double, max correspondence
  *     distance x s, at most max iterations) aligns the mapped patch to the target patch
  *     from the identity, giving a small proper correction D; the refined transform is D T.
  *     Its correspondences are searched in a nanoflann tree (PointKdTree): PCL's FLANN tree
  *     opens an OpenMP region per query, which made a verification about 5x slower;
  *  4. accepted when ICP converged, its fitness (mean squared distance of all source patch
  *     points to the target patch) <= (fitness tolerance x s)^2, D rotates by at most the
  *     max rotation change and moves no source feature by more than max translation change
  *     x s (so ICP cannot slide the patch to another place). On acceptance operator ()
  *     writes D T back into the transform.
  *
  * Mirrored candidates (det T = -1): PCL's ICP estimates proper rotations only. Because T
  * is applied to the source patch first and ICP only estimates the proper correction D from
  * the identity, mirrored candidates are verified like proper ones and D T keeps det = -1.
  * For a proper T this is the same as pcl::IterativeClosestPoint::align (output, T), done in
  * double precision.
  *
  * Cost: two radius searches in the cloud, a kd-tree over the target patch and at most max
  * iterations x max patch points nearest-point queries: about 2-10 ms per candidate with the
  * defaults.
  *
  * Thread safety: operator () and verify () are const and may be called concurrently (as
  * FeatureGraphMatcher does). setInputCloud () copies the finite point positions into a
  * PointKdTree, whose const queries are thread safe; every call builds its own patches,
  * target kd-tree and pcl::IterativeClosestPoint. The setters are not thread safe. Copies
  * of a verifier share the cloud, the tree and the graph (cheap to copy, so it can be handed
  * to setCandidateVerifier by value). Deterministic: the same input gives the same result,
  * bit for bit, at any thread count.
  *
  * \code
  * auto verifier = pcl_symmetry::IcpCandidateVerifier<pcl::PointNormal> (cloud, graph);
  * verifier.setFitnessTolerance (0.1);         // RMS distance <= 0.1 x feature scale
  * matcher.setInputGraph (graph);
  * matcher.setCandidateVerifier (verifier);    // copied; shares cloud, tree and graph
  * // or check one candidate yourself:
  * Eigen::Matrix4d transform = candidate;      // maps nodes {3, 7} onto nodes {12, 15}
  * if (verifier (transform, {3, 7}, {12, 15}))
  *   use (transform);                          // refined by ICP
  * \endcode
  *
  * Errors: without a cloud (or with one without finite points) or a graph, every call
  * returns false; the first such call logs PCL_ERROR, later ones PCL_DEBUG. An invalid
  * candidate (see IcpVerificationStatus::kInvalidCandidate) logs PCL_ERROR and returns
  * false. Rejections are not errors: they log nothing (PCL_DEBUG at most).
  */
template <typename PointT>
class IcpCandidateVerifier
{
public:
  using Ptr = std::shared_ptr<IcpCandidateVerifier<PointT>>;
  using ConstPtr = std::shared_ptr<const IcpCandidateVerifier<PointT>>;
  using PointCloud = pcl::PointCloud<PointT>;
  using PointCloudConstPtr = typename PointCloud::ConstPtr;

  /** Defaults: patch radius 1 x scale, target patch factor 1.5, at most 500 patch points,
    * 20 ICP iterations, max correspondence distance 0.25 x scale, fitness tolerance 0.1 x
    * scale, max translation change 0.5 x scale, max rotation change 10 degrees, min overlap
    * 0.1. No cloud, no graph. */
  IcpCandidateVerifier ();

  /** The same, with the input cloud and the graph set. */
  IcpCandidateVerifier (const PointCloudConstPtr& cloud, std::shared_ptr<const FeatureGraph> graph);

  /** \brief The full point cloud the graph's features came from (same frame as the node
    * positions). Its finite positions are copied into a kd-tree here; later changes to the
    * cloud are not seen. nullptr clears it. */
  void
  setInputCloud (const PointCloudConstPtr& cloud);

  const PointCloudConstPtr&
  getInputCloud () const
  {
    return cloud_;
  }

  /** The graph whose node indices the candidates name. */
  void
  setInputGraph (std::shared_ptr<const FeatureGraph> graph)
  {
    graph_ = std::move (graph);
  }

  const std::shared_ptr<const FeatureGraph>&
  getInputGraph () const
  {
    return graph_;
  }

  /** Radius of the source patch around each source feature, relative to its scale
    * (default 1). \throws ParameterError when not finite and > 0. */
  void
  setPatchRadius (double relative);
  double
  getPatchRadius () const
  {
    return patch_radius_;
  }

  /** Target patch radius / source patch radius (default 1.5). \throws ParameterError when
    * not finite and >= 1. */
  void
  setTargetPatchFactor (double factor);
  double
  getTargetPatchFactor () const
  {
    return target_patch_factor_;
  }

  /** Most points of the source patch (default 500; the target patch keeps the cloud's
    * density, up to 20 times as many). \throws ParameterError when < 3. */
  void
  setMaxPatchPoints (int count);
  int
  getMaxPatchPoints () const
  {
    return max_patch_points_;
  }

  /** ICP iterations (default 20). \throws ParameterError when < 1. */
  void
  setMaximumIterations (int iterations);
  int
  getMaximumIterations () const
  {
    return max_iterations_;
  }

  /** ICP's max correspondence distance relative to the scale (default 0.25).
    * \throws ParameterError when not finite and > 0. */
  void
  setMaxCorrespondenceDistance (double relative);
  double
  getMaxCorrespondenceDistance () const
  {
    return max_correspondence_distance_;
  }

  /** Accepted RMS distance relative to the scale (default 0.1): fitness <= (tolerance x
    * scale)^2. \throws ParameterError when not finite and > 0. */
  void
  setFitnessTolerance (double relative);
  double
  getFitnessTolerance () const
  {
    return fitness_tolerance_;
  }

  /** Largest move of a source feature by the ICP correction, relative to the scale (default
    * 0.5). \throws ParameterError when not finite and >= 0. */
  void
  setMaxTranslationChange (double relative);
  double
  getMaxTranslationChange () const
  {
    return max_translation_change_;
  }

  /** Largest rotation angle of the ICP correction in degrees (default 10).
    * \throws ParameterError when not in [0, 180]. */
  void
  setMaxRotationChange (double degrees);
  double
  getMaxRotationChange () const
  {
    return max_rotation_change_deg_;
  }

  /** Smallest share of the mapped source patch within the max correspondence distance of
    * the target patch for ICP to be tried (default 0.1). \throws ParameterError when not in
    * [0, 1]. */
  void
  setMinOverlap (double share);
  double
  getMinOverlap () const
  {
    return min_overlap_;
  }

  /** \brief Check one candidate and report every measurement (does not log rejections).
    * \param[in] transform  candidate source -> target (rigid or mirrored).
    * \param[in] source, target  graph node indices, corresponding pairwise (-1: skipped). */
  IcpVerificationResult
  verify (const Eigen::Matrix4d& transform, const std::vector<int>& source,
          const std::vector<int>& target) const;

  /** \brief The FeatureGraphMatcher::CandidateVerifier: verify (); on acceptance
    * \a transform is replaced by the refined one. \return true when accepted. */
  bool
  operator() (Eigen::Matrix4d& transform, const std::vector<int>& source,
              const std::vector<int>& target) const;

private:
  /** Logs the missing input: PCL_ERROR the first time (shared by copies), then PCL_DEBUG. */
  void
  reportNoInput () const;

  PointCloudConstPtr cloud_;
  std::shared_ptr<const PointKdTree> tree_;
  std::shared_ptr<const FeatureGraph> graph_;
  std::shared_ptr<std::atomic<bool>> no_input_reported_;
  double patch_radius_ = 1.0;
  double target_patch_factor_ = 1.5;
  int max_patch_points_ = 500;
  int max_iterations_ = 20;
  double max_correspondence_distance_ = 0.25;
  double fitness_tolerance_ = 0.1;
  double max_translation_change_ = 0.5;
  double max_rotation_change_deg_ = 10.0;
  double min_overlap_ = 0.1;

public:
  PCL_MAKE_ALIGNED_OPERATOR_NEW
};

} // namespace pcl_symmetry

#if defined(PCL_NO_PRECOMPILE) || defined(PCL_SYMMETRY_NO_PRECOMPILE)
#include <pcl_symmetry/matching/impl/icp_candidate_verifier.hpp>
#endif
