#pragma once

#include <pcl_symmetry/exports.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstddef>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace pcl_symmetry {

/** \brief A solid object built as the union of axis-aligned boxes and z-axis cylinders, whose
  * outer surface can be sampled uniformly (the 3D parts of generateParts()).
  *
  * Sampling picks a primitive with probability proportional to its surface area, a uniform
  * point on it, and rejects points that are not on the outer surface of the union: inside
  * another primitive, on a face that another primitive covers from outside (two solids
  * touching), or on a face that lies in the same plane as an earlier primitive's face (so that
  * such overlaps are not sampled twice). The result is uniform on the union's boundary.
  *
  * \code
  * pcl_symmetry::CompositeSolid mug ("mug");
  * mug.addCylinder (Eigen::Vector3d (0, 0, 0), 0.15, 0.32);
  * mug.addBox (Eigen::Vector3d (0.14, -0.025, 0.17), Eigen::Vector3d (0.24, 0.025, 0.30));
  * std::mt19937 rng (1);
  * std::vector<Eigen::Vector3d> points, normals;
  * mug.sampleSurface (5000, rng, points, normals);
  * \endcode
  */
class PCL_SYMMETRY_EXPORT CompositeSolid
{
public:
  using Ptr = std::shared_ptr<CompositeSolid>;
  using ConstPtr = std::shared_ptr<const CompositeSolid>;

  explicit CompositeSolid (std::string name = std::string ()) : name_ (std::move (name)) {}

  /** \brief Add the box [min, max]. \throws ParameterError when it is empty or flat. */
  void
  addBox (const Eigen::Vector3d& min, const Eigen::Vector3d& max);

  /** \brief Add the cylinder of axis z from \a base_centre up by \a height, with both caps.
    * \throws ParameterError for radius or height <= 0. */
  void
  addCylinder (const Eigen::Vector3d& base_centre, double radius, double height);

  /** \brief Move every primitive by \a offset. */
  void
  translate (const Eigen::Vector3d& offset);

  /** \return the sum of the primitives' surface areas (m^2), hidden parts included: the
    * measure sampleSurface() draws from before rejection. */
  double
  primitiveArea () const;

  /** \return the bounding box of the solid. */
  Eigen::AlignedBox3d
  bounds () const;

  /** \return true when \a point is inside some primitive other than \a except by more than
    * \a margin. */
  bool
  contains (const Eigen::Vector3d& point, int except = -1, double margin = 1e-7) const;

  /** \brief Sample \a n points uniformly on the outer surface, with outward unit normals.
    * \param[out] points, normals resized to n
    * \throws std::logic_error when almost every sample is rejected (a primitive hidden
    *         inside the others is fine, a solid with no outer surface is not). */
  void
  sampleSurface (std::size_t n, std::mt19937& rng, std::vector<Eigen::Vector3d>& points,
                 std::vector<Eigen::Vector3d>& normals) const;

  const std::string&
  name () const
  {
    return name_;
  }

  std::size_t
  numPrimitives () const
  {
    return primitives_.size ();
  }

private:
  struct Primitive
  {
    bool cylinder;
    /** Box: corners; cylinder: a = base centre, b.x () = radius, b.z () = height. */
    Eigen::Vector3d a;
    Eigen::Vector3d b;
  };

  double
  area (const Primitive& primitive) const;

  /** \return true when \a point lies in \a primitive or within \a margin of it. */
  bool
  insideClosed (const Primitive& primitive, const Eigen::Vector3d& point, double margin) const;

  /** \return true when \a point, sampled on primitive \a index with outward \a normal,
    * belongs to the union's outer surface and is not also the sample domain of an earlier
    * primitive (coplanar overlapping faces). */
  bool
  onOuterSurface (const Eigen::Vector3d& point, const Eigen::Vector3d& normal, int index) const;

  void
  samplePrimitive (const Primitive& primitive, std::mt19937& rng, Eigen::Vector3d& point,
                   Eigen::Vector3d& normal) const;

  std::string name_;
  std::vector<Primitive> primitives_;
};

} // namespace pcl_symmetry
