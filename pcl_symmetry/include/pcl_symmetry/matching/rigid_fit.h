#pragma once

/** \file rigid_fit.h  Least-squares rigid (optionally mirroring) transform between corresponding
  * oriented points: the transform of the subgraph distance (thesis ch. 2.4.2). */

#include <pcl_symmetry/exports.h>

#include <Eigen/Core>

namespace pcl_symmetry {

/** \brief Options of fitRigidTransform (). */
struct RigidFitOptions
{
  /** Allow an improper rotation (det = -1): the best orthogonal map, mirrored when that fits
    * better. When false the rotation is proper (Kabsch / Umeyama's sign correction). */
  bool allow_reflection = false;
  /** Force an improper rotation (det = -1): the best mirrored map, whatever fits best. Takes
    * precedence over allow_reflection. */
  bool force_reflection = false;
  /** Weight of every normal correspondence relative to a position correspondence, in m^2
    * (the normals are unit vectors): a normal pair counts like a pair of points at
    * sqrt (normal_weight) from the centroid. 0 ignores the normals. */
  double normal_weight = 0.0;
};

/** \brief Result of fitRigidTransform (). */
struct RigidFit
{
  /** src -> dst, a rigid motion or (with allow_reflection) a mirrored one; identity when the
    * fit is not determined (valid == false). */
  Eigen::Matrix4d transform = Eigen::Matrix4d::Identity ();
  /** Root mean square distance between transformed source and target positions (metres). */
  double rms = 0.0;
  /** false when there are no correspondences or the rotation is not determined (all
    * positions collinear and no normal off that line), or the input is not finite. */
  bool valid = false;
};

/** \brief Least-squares rigid transform T minimising
  * sum |T src_i - dst_i|^2 + normal_weight * sum |R src_normal_i - dst_normal_i|^2.
  *
  * \param[in] src, dst  3 x n corresponding positions (metres), n >= 1.
  * \param[in] src_normals, dst_normals  3 x n unit normals parallel to src / dst, or empty
  *   (3 x 0) matrices to fit positions only.
  * \param[in] options  reflection and normal weight.
  *
  * Two points with their normals determine a rigid motion; so do three non-collinear points.
  * \code
  * pcl_symmetry::RigidFitOptions options;
  * options.normal_weight = 0.25;   // 0.5 m lever arm
  * const pcl_symmetry::RigidFit fit = pcl_symmetry::fitRigidTransform (a, b, na, nb, options);
  * if (fit.valid) use (fit.transform);
  * \endcode
  */
PCL_SYMMETRY_EXPORT RigidFit
fitRigidTransform (const Eigen::Matrix3Xd& src, const Eigen::Matrix3Xd& dst,
                   const Eigen::Matrix3Xd& src_normals, const Eigen::Matrix3Xd& dst_normals,
                   const RigidFitOptions& options);

} // namespace pcl_symmetry
