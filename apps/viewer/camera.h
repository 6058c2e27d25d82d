#pragma once

/** \file camera.h  Where pcl_symmetry_viewer's camera starts: fitted to the shown points
  * so that a facade is seen from the front with its verticals vertical. */

#include "scene.h"

#include <Eigen/Core>

#include <string>

namespace pcl_symmetry {
namespace viewer {

/** The principal axes of the shown points. The camera sits on the side \a back of the axis
  * of least variance (a facade is seen from the front), \a up is the other axis closest to
  * the vertical (+z), \a right = the view direction x up. */
struct ViewFrame
{
  Eigen::Vector3d centre = Eigen::Vector3d::Zero ();
  Eigen::Vector3d back = -Eigen::Vector3d::UnitY ();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ ();
  Eigen::Vector3d right = Eigen::Vector3d::UnitX ();
};

/** The frame of the scene's points; the side the camera looks from is where most of the
  * scan's normals point, when it has them. */
ViewFrame
viewFrame (const Scan& scan, const Scene& scene);

struct CameraPose
{
  Eigen::Vector3d position;
  Eigen::Vector3d focal_point;
  Eigen::Vector3d view_up;
  double view_angle_deg = 30.0;
};

/** A camera of kind \a kind ("front", "top", "iso") that fits every shown point in a picture
  * of aspect \a aspect (width / height), with a small margin. */
CameraPose
fitCamera (const Scene& scene, const ViewFrame& frame, const std::string& kind, double aspect);

} // namespace viewer
} // namespace pcl_symmetry
