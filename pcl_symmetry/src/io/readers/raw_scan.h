#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <pcl/Vertices.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace pcl_symmetry {
namespace detail {

/** \brief What a format reader extracts from a file, before recentring: coordinates in
  * double precision, in file units and file order.
  *
  * Every per-point vector is either empty (the file does not have that field) or has one
  * entry per point. makeScan () turns it into a Scan.
  */
struct RawScan
{
  /** Point coordinates as stored in the file (NaN / inf kept). */
  std::vector<Eigen::Vector3d> points;

  /** Per-point normals, or empty. */
  std::vector<Eigen::Vector3f> normals;

  /** Per-point colour packed as PCL does (0xAARRGGBB), or empty. */
  std::vector<std::uint32_t> colors;

  /** Other per-point scalar fields, in file order. */
  std::vector<std::pair<std::string, std::vector<double>>> scalar_fields;

  /** Faces (indices into points); validated by makeScan (). */
  std::vector<pcl::Vertices> polygons;

  /** Organised dimensions (width x height == points.size (), height > 1), or 0 x 0. */
  std::uint32_t width = 0;
  std::uint32_t height = 0;

  /** Acquisition viewpoint in file coordinates (PCD VIEWPOINT), when the file has one. */
  bool has_sensor_pose = false;
  Eigen::Vector3d sensor_origin = Eigen::Vector3d::Zero ();
  Eigen::Quaternionf sensor_orientation = Eigen::Quaternionf::Identity ();
};

/** \brief Pack an 8-bit colour as PCL's rgba field (0xAARRGGBB). */
inline std::uint32_t
packRgba (std::uint8_t r, std::uint8_t g, std::uint8_t b, std::uint8_t a = 255)
{
  return (static_cast<std::uint32_t> (a) << 24) | (static_cast<std::uint32_t> (r) << 16) |
         (static_cast<std::uint32_t> (g) << 8) | static_cast<std::uint32_t> (b);
}

} // namespace detail
} // namespace pcl_symmetry
