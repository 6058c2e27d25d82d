#include <pcl_symmetry/matching/rigid_fit.h>

#include <Eigen/LU>
#include <Eigen/SVD>

#include <cmath>

namespace pcl_symmetry {

RigidFit
fitRigidTransform (const Eigen::Matrix3Xd& src, const Eigen::Matrix3Xd& dst,
                   const Eigen::Matrix3Xd& src_normals, const Eigen::Matrix3Xd& dst_normals,
                   const RigidFitOptions& options)
{
  RigidFit fit;
  const Eigen::Index n = src.cols ();
  if (n == 0 || dst.cols () != n || !src.allFinite () || !dst.allFinite ())
    return fit;
  const bool use_normals = options.normal_weight > 0.0 && src_normals.cols () == n &&
                           dst_normals.cols () == n && src_normals.allFinite () &&
                           dst_normals.allFinite ();

  const Eigen::Vector3d src_mean = src.rowwise ().mean ();
  const Eigen::Vector3d dst_mean = dst.rowwise ().mean ();
  // Cross-covariance of the centred positions plus the weighted normal pairs (normals are
  // directions: they do not move the centroids).
  Eigen::Matrix3d covariance = (dst.colwise () - dst_mean) * (src.colwise () - src_mean).transpose ();
  if (use_normals)
    covariance += options.normal_weight * dst_normals * src_normals.transpose ();

  const Eigen::JacobiSVD<Eigen::Matrix3d> svd (covariance, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Vector3d sigma = svd.singularValues ();
  // Determined when the second singular value is non-zero: the third direction then follows
  // from the other two (up to the mirror, which the sign rule below decides).
  if (!(sigma (1) > 1e-12 * std::max (sigma (0), 1e-300)))
    return fit;

  Eigen::Matrix3d correction = Eigen::Matrix3d::Identity ();
  const double det = (svd.matrixU () * svd.matrixV ().transpose ()).determinant ();
  if (options.force_reflection) {
    if (det > 0.0)
      correction (2, 2) = -1.0;
  }
  else if (options.allow_reflection) {
    // The best orthogonal map is U V^T; when the third singular value is (numerically) zero
    // both signs fit equally well and the proper rotation is preferred.
    if (det < 0.0 && !(sigma (2) > 1e-9 * sigma (0)))
      correction (2, 2) = -1.0;
  }
  else if (det < 0.0)
    correction (2, 2) = -1.0;
  const Eigen::Matrix3d rotation = svd.matrixU () * correction * svd.matrixV ().transpose ();

  fit.transform.setIdentity ();
  fit.transform.topLeftCorner<3, 3> () = rotation;
  fit.transform.topRightCorner<3, 1> () = dst_mean - rotation * src_mean;
  const Eigen::Matrix3Xd moved = (rotation * src).colwise () + fit.transform.topRightCorner<3, 1> ();
  fit.rms = std::sqrt ((moved - dst).colwise ().squaredNorm ().mean ());
  fit.valid = true;
  return fit;
}

} // namespace pcl_symmetry
