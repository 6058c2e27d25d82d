#include "camera.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl_symmetry {
namespace viewer {

namespace {

constexpr double kPi = 3.14159265358979323846;

/** \return the component of \a v of largest magnitude is positive: \a v or -v. */
Eigen::Vector3d
largestComponentPositive (const Eigen::Vector3d& v)
{
  Eigen::Index at = 0;
  v.cwiseAbs ().maxCoeff (&at);
  return v[at] < 0.0 ? Eigen::Vector3d (-v) : v;
}

} // namespace

ViewFrame
viewFrame (const Scan& scan, const Scene& scene)
{
  ViewFrame frame;
  const auto& points = *scene.points;
  if (points.empty ())
    return frame;
  for (const auto& p : points)
    frame.centre += p.getVector3fMap ().cast<double> ();
  frame.centre /= static_cast<double> (points.size ());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero ();
  for (const auto& p : points) {
    const Eigen::Vector3d d = p.getVector3fMap ().cast<double> () - frame.centre;
    covariance += d * d.transpose ();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver (covariance);
  const Eigen::Vector3d least = solver.eigenvectors ().col (0);
  const Eigen::Vector3d middle = solver.eigenvectors ().col (1);
  const Eigen::Vector3d largest = solver.eigenvectors ().col (2);

  // Up: the in-plane axis closer to the vertical, pointing up; when both are nearly
  // horizontal (the cloud lies flat and is seen from above), the middle axis, so that the
  // longest extent runs across the wide picture.
  constexpr double kSteep = 0.5;
  if (std::max (std::abs (largest.z ()), std::abs (middle.z ())) >= kSteep) {
    frame.up = std::abs (largest.z ()) >= std::abs (middle.z ()) ? largest : middle;
    if (frame.up.z () < 0.0)
      frame.up = -frame.up;
  }
  else
    frame.up = largestComponentPositive (middle);

  // The camera side: where most normals point when the scan has them; else above a flat
  // cloud; else the side from which the picture's right runs along +x (or +y), as in an
  // elevation drawing.
  frame.back = least;
  double votes = 0.0;
  if (scan.has_normals)
    for (const std::size_t i : scene.scan_indices) {
      const Eigen::Vector3d n = (*scan.cloud)[i].getNormalVector3fMap ().cast<double> ();
      if (n.allFinite ())
        votes += n.dot (least) >= 0.0 ? 1.0 : -1.0;
    }
  if (votes != 0.0)
    frame.back = votes > 0.0 ? least : Eigen::Vector3d (-least);
  else if (std::abs (least.z ()) >= 0.7)
    frame.back = least.z () >= 0.0 ? least : Eigen::Vector3d (-least);
  else {
    const Eigen::Vector3d right = (-least).cross (frame.up);
    if (largestComponentPositive (right) != right)
      frame.back = -least;
  }
  frame.right = (-frame.back).cross (frame.up).normalized ();
  return frame;
}

CameraPose
fitCamera (const Scene& scene, const ViewFrame& frame, const std::string& kind, double aspect)
{
  const Eigen::Vector3d vertical = Eigen::Vector3d::UnitZ ();
  Eigen::Vector3d direction = -frame.back; // camera -> focal point
  Eigen::Vector3d up = frame.up;
  if (kind == "top") {
    direction = -vertical;
    // Screen up points away from the front camera, so the front is at the bottom.
    Eigen::Vector3d away = -frame.back;
    away -= vertical * vertical.dot (away);
    if (away.norm () < 0.3) {
      away = frame.up - vertical * vertical.dot (frame.up);
      if (away.norm () < 0.3)
        away = Eigen::Vector3d::UnitY ();
    }
    up = away;
  }
  else if (kind == "iso")
    direction = -(frame.back + frame.right + frame.up);
  direction.normalize ();
  // When up is about vertical, the vertical itself: verticals stay vertical in the picture
  // (the principal axes of a facade lean a little with the ground and occluders in the scan).
  if (kind != "top" && std::abs (frame.up.z ()) >= 0.5 && std::abs (direction.z ()) < 0.9)
    up = vertical;
  up = (up - direction * direction.dot (up)).normalized ();
  const Eigen::Vector3d right = direction.cross (up);

  CameraPose pose;
  pose.view_up = up;
  const double tan_half = std::tan (0.5 * pose.view_angle_deg * kPi / 180.0) / 1.06;
  if (scene.points->empty ()) {
    pose.focal_point = frame.centre;
    pose.position = frame.centre - direction;
    return pose;
  }
  // Screen coordinates of the points relative to the centre: x right, y up, z depth.
  Eigen::Vector3d low = Eigen::Vector3d::Constant (std::numeric_limits<double>::max ());
  Eigen::Vector3d high = -low;
  for (const auto& p : *scene.points) {
    const Eigen::Vector3d d = p.getVector3fMap ().cast<double> () - frame.centre;
    const Eigen::Vector3d s (right.dot (d), up.dot (d), direction.dot (d));
    low = low.cwiseMin (s);
    high = high.cwiseMax (s);
  }
  const double cx = 0.5 * (low.x () + high.x ());
  const double cy = 0.5 * (low.y () + high.y ());
  const double size = std::max ((high - low).norm (), 1e-3);
  // The distance from the camera to the focal plane (depth 0) at which every point is inside
  // the view: a point at depth z is at distance + z from the camera.
  double distance = -low.z () + 0.05 * size;
  for (const auto& p : *scene.points) {
    const Eigen::Vector3d d = p.getVector3fMap ().cast<double> () - frame.centre;
    const double z = direction.dot (d);
    distance = std::max (distance, std::abs (right.dot (d) - cx) / (tan_half * aspect) - z);
    distance = std::max (distance, std::abs (up.dot (d) - cy) / tan_half - z);
  }
  pose.focal_point = frame.centre + right * cx + up * cy;
  pose.position = pose.focal_point - direction * distance;
  return pose;
}

} // namespace viewer
} // namespace pcl_symmetry
