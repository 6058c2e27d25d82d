#pragma once

#include <pcl_symmetry/exports.h>

#include <Eigen/Core>
#include <pcl/Vertices.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <string>
#include <utility>
#include <vector>

namespace pcl_symmetry {

/** \brief A point cloud or mesh as read from a file, in a local frame.
  *
  * Coordinates are read in double precision and recentred: cloud point = file point - offset,
  * then stored as float. Fields the file does not have are NaN (normals) or 0 (colour), with
  * the has_* flags false. Every input point is kept, in file order, NaN points included.
  */
struct PCL_SYMMETRY_EXPORT Scan
{
  using Cloud = pcl::PointCloud<pcl::PointXYZRGBNormal>;

  /** The points, local frame. Never null. */
  Cloud::Ptr cloud{new Cloud};

  /** file coordinates = local + offset. Zero unless the file's coordinates are large. */
  Eigen::Vector3d offset = Eigen::Vector3d::Zero ();

  bool has_normals = false;
  bool has_color = false;

  /** Faces of a mesh input (indices into cloud), empty for point clouds. */
  std::vector<pcl::Vertices> polygons;

  /** Extra per-point scalar columns, in file order: PLY/PCD fields such as "intensity",
    * "label", "segment_index"; for XYZ text the columns after x y z named "column_3",
    * "column_4", ... (0-based column numbers). Each vector has cloud->size () entries. */
  std::vector<std::pair<std::string, std::vector<double>>> scalar_fields;

  /** The file this came from. */
  std::string path;

  /** \return the scalar field called \a name, or nullptr. */
  const std::vector<double>*
  findScalarField (const std::string& name) const;

  /** \return point \a i in file coordinates (local + offset), in double precision.
    * \throws std::out_of_range when \a i >= cloud->size (). */
  Eigen::Vector3d
  filePoint (std::size_t i) const;
};

} // namespace pcl_symmetry
