#pragma once

#include <pcl_symmetry/exports.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstddef>
#include <limits>
#include <memory>
#include <vector>

namespace pcl_symmetry {

/** \brief Nearest-hit ray casting against a small scene of analytic surfaces, accelerated by
  * a bounding volume hierarchy (BVH).
  *
  * The surfaces are the few shapes a building front and its street furniture need:
  * axis-aligned rectangles (two-sided), axis-aligned solid boxes, spheres and vertical
  * cylinders (side and top cap). Every surface carries an integer label that the hit reports
  * (the facade generator uses the ground-truth instance id). The scene is static: add
  * surfaces, call build(), then call intersect() and closest() from any number of threads.
  *
  * Everything is in double precision and deterministic: the same scene and ray give the same
  * hit on every run and thread. When two surfaces are hit at exactly the same distance, the
  * one added first wins.
  *
  * closest() answers the other question a ground truth needs: the exact distance from any
  * point to the surfaces (all of them, or those of one label), through the same hierarchy.
  *
  * \code
  * pcl_symmetry::RayCaster caster;
  * caster.addRectangle (1, 0.0, Eigen::Vector2d (0, 0), Eigen::Vector2d (20, 12), 0); // wall y = 0
  * caster.addSphere (Eigen::Vector3d (5, -3, 4), 1.5, 0);                              // a crown
  * caster.build ();
  * pcl_symmetry::RayCaster::Hit hit;
  * if (caster.intersect (Eigen::Vector3d (8, -10, 1.6), Eigen::Vector3d (0, 1, 0), hit))
  *   std::cout << hit.distance << " " << hit.label << "\n";
  * pcl_symmetry::RayCaster::Closest nearest;
  * if (caster.closest (Eigen::Vector3d (8, -0.01, 1.6), nearest)) // 0.01 from the wall
  *   std::cout << nearest.distance << " " << nearest.point.transpose () << "\n";
  * \endcode
  */
class PCL_SYMMETRY_EXPORT RayCaster
{
public:
  using Ptr = std::shared_ptr<RayCaster>;
  using ConstPtr = std::shared_ptr<const RayCaster>;

  /** The nearest surface along a ray. */
  struct Hit
  {
    /** Distance along the (unit) direction, > 0. */
    double distance = 0.0;
    /** Unit surface normal at the hit, oriented against the ray (toward its origin). */
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ ();
    /** The label of the surface that was hit. */
    int label = 0;
    /** The index of the surface that was hit (order of the add* calls). */
    int surface = -1;
  };

  /** The nearest surface point to a query point (closest()). */
  struct Closest
  {
    /** Euclidean distance from the query to the surface (m), >= 0. */
    double distance = 0.0;
    /** The nearest point on the surface. */
    Eigen::Vector3d point = Eigen::Vector3d::Zero ();
    /** The label of that surface. */
    int label = 0;
    /** The index of that surface (order of the add* calls). */
    int surface = -1;
  };

  /** The \a label of closest() that accepts every surface. */
  static constexpr int kAnyLabel = std::numeric_limits<int>::min ();

  /** \brief Add the rectangle {p : p[axis] = coordinate, min <= (p[u], p[v]) <= max} where
    * u = (axis + 1) % 3 and v = (axis + 2) % 3 (for axis 1, the plane y = c: u = z, v = x).
    * Two-sided. \return its surface index.
    * \throws ParameterError when axis is not 0, 1 or 2 or the bounds are empty. */
  int
  addRectangle (int axis, double coordinate, const Eigen::Vector2d& min, const Eigen::Vector2d& max,
                int label);

  /** \brief Add the rectangle on plane \a axis spanning the other two coordinates of the 3D
    * points \a corner_min and \a corner_max (their \a axis coordinates must agree). */
  int
  addRectangle (int axis, const Eigen::Vector3d& corner_min, const Eigen::Vector3d& corner_max,
                int label);

  /** \brief Add a solid axis-aligned box (rays from outside hit its entry face).
    * \throws ParameterError when the box is empty or flat. */
  int
  addBox (const Eigen::Vector3d& min, const Eigen::Vector3d& max, int label);

  /** \brief Add a solid sphere. \throws ParameterError when radius <= 0. */
  int
  addSphere (const Eigen::Vector3d& centre, double radius, int label);

  /** \brief Add a vertical cylinder from \a base_centre up by \a height: its side and top cap
    * (the bottom is assumed to stand on something). \throws ParameterError for radius or
    * height <= 0. */
  int
  addVerticalCylinder (const Eigen::Vector3d& base_centre, double radius, double height,
                       int label);

  /** \brief Build the BVH. Must be called after the last add* and before intersect(). */
  void
  build ();

  /** \brief Nearest hit along the ray origin + t direction, 1e-9 < t < max_distance.
    * \param[in] direction must be a unit vector
    * \return false when the ray hits nothing (or build() was not called). */
  bool
  intersect (const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, Hit& hit,
             double max_distance = 1e30) const;

  /** \brief The nearest point to \a query on the surfaces, or on those labelled \a label only.
    *
    * The surfaces are taken whole, as intersect() sees them from every side: a rectangle, the
    * six faces of a box (also from inside: a point in a box is as far from it as from its
    * nearest face), a sphere's shell, a cylinder's side and top cap. Parts that no ray can
    * reach (a box face against a wall, the back of a frame inside the building) count too.
    * When two surfaces are exactly as close, the one added first wins.
    * \param[in] query the point (m)
    * \param[out] nearest the nearest surface point, its distance, label and surface index
    * \param[in] label only surfaces of this label (kAnyLabel: all)
    * \param[in] max_distance search radius (m): farther surfaces are not reported
    * \return false when no surface (of that label) is within max_distance, or build() was not
    *         called. */
  bool
  closest (const Eigen::Vector3d& query, Closest& nearest, int label = kAnyLabel,
           double max_distance = 1e30) const;

  /** \return the number of surfaces added. */
  std::size_t
  size () const
  {
    return surfaces_.size ();
  }

  /** \return the bounding box of all surfaces (empty before the first add*). */
  Eigen::AlignedBox3d
  bounds () const;

private:
  enum class Type
  {
    Rectangle,
    Box,
    Sphere,
    Cylinder
  };

  struct Surface
  {
    Type type;
    /** Rectangle and box: the corners; sphere: a = centre; cylinder: a = base centre. */
    Eigen::Vector3d a;
    Eigen::Vector3d b;
    /** Sphere and cylinder radius; cylinder height in b.z (). */
    double radius;
    /** Rectangle: the normal axis. */
    int axis;
    int label;
  };

  struct Node
  {
    Eigen::AlignedBox3d box;
    /** Inner node: children at left and right; leaf: surfaces order_[first .. first+count). */
    int left = -1;
    int right = -1;
    int first = 0;
    int count = 0;
  };

  Eigen::AlignedBox3d
  surfaceBounds (const Surface& surface) const;

  bool
  intersectSurface (const Surface& surface, const Eigen::Vector3d& origin,
                    const Eigen::Vector3d& direction, double t_max, double& t,
                    Eigen::Vector3d& normal) const;

  /** \return the squared distance from \a query to \a surface, its nearest point in \a point. */
  double
  closestOnSurface (const Surface& surface, const Eigen::Vector3d& query,
                    Eigen::Vector3d& point) const;

  int
  buildNode (int first, int count, const std::vector<Eigen::Vector3d>& centres);

  std::vector<Surface> surfaces_;
  std::vector<Node> nodes_;
  std::vector<int> order_;
  bool built_ = false;
};

} // namespace pcl_symmetry
