#include "make_scan.h"

#include "recentre.h"

#include <pcl_symmetry/common/errors.h>

#include <cmath>
#include <limits>

namespace pcl_symmetry {
namespace detail {

namespace {

void
checkFieldSizes (const RawScan& raw, const std::string& source)
{
  const std::size_t n = raw.points.size ();
  if (!raw.normals.empty () && raw.normals.size () != n)
    throw InputError (source + ": internal reader error: " + std::to_string (raw.normals.size ()) +
                      " normals for " + std::to_string (n) + " points");
  if (!raw.colors.empty () && raw.colors.size () != n)
    throw InputError (source + ": internal reader error: " + std::to_string (raw.colors.size ()) +
                      " colours for " + std::to_string (n) + " points");
  for (const auto& field : raw.scalar_fields)
    if (field.second.size () != n)
      throw InputError (source + ": internal reader error: field '" + field.first + "' has " +
                        std::to_string (field.second.size ()) + " values for " +
                        std::to_string (n) + " points");
}

void
checkPolygons (const RawScan& raw, const std::string& source)
{
  const std::size_t n = raw.points.size ();
  for (std::size_t f = 0; f < raw.polygons.size (); ++f)
  {
    const auto& vertices = raw.polygons[f].vertices;
    if (vertices.size () < 3)
      throw InputError (source + ": face " + std::to_string (f) + " has " +
                        std::to_string (vertices.size ()) + " vertices, at least 3 are needed");
    for (const auto v : vertices)
      if (v < 0 || static_cast<std::size_t> (v) >= n)
        throw InputError (source + ": face " + std::to_string (f) + " refers to vertex " +
                          std::to_string (v) + ", but there are " + std::to_string (n) +
                          " vertices");
  }
}

} // namespace

Scan
makeScan (RawScan&& raw, const std::string& source, const ReadOptions& options)
{
  checkFieldSizes (raw, source);
  checkPolygons (raw, source);

  Scan scan;
  scan.path = source;
  scan.offset = chooseOffset (raw.points, options);
  scan.has_normals = !raw.normals.empty ();
  scan.has_color = !raw.colors.empty ();

  const std::vector<double>* curvature = nullptr;
  for (const auto& field : raw.scalar_fields)
    if (field.first == "curvature")
      curvature = &field.second;

  const std::size_t n = raw.points.size ();
  const float nan = std::numeric_limits<float>::quiet_NaN ();
  const double float_max = static_cast<double> (std::numeric_limits<float>::max ());
  Scan::Cloud& cloud = *scan.cloud;
  cloud.resize (n);
  bool dense = true;
  for (std::size_t i = 0; i < n; ++i)
  {
    pcl::PointXYZRGBNormal& p = cloud[i];
    const Eigen::Vector3d& file_point = raw.points[i];
    if (file_point.allFinite ())
    {
      const Eigen::Vector3d local = file_point - scan.offset;
      if (local.cwiseAbs ().maxCoeff () > float_max)
        throw InputError (source + ": point " + std::to_string (i) +
                          ": coordinates too large for float even after recentring");
      p.x = static_cast<float> (local.x ());
      p.y = static_cast<float> (local.y ());
      p.z = static_cast<float> (local.z ());
    }
    else
    {
      // NaN and infinite coordinates are kept as they are (per axis).
      for (int axis = 0; axis < 3; ++axis)
        p.data[axis] = std::isfinite (file_point[axis])
                         ? static_cast<float> (file_point[axis] - scan.offset[axis])
                         : static_cast<float> (file_point[axis]);
      dense = false;
    }

    if (scan.has_normals)
    {
      p.normal_x = raw.normals[i].x ();
      p.normal_y = raw.normals[i].y ();
      p.normal_z = raw.normals[i].z ();
      if (!raw.normals[i].allFinite ())
        dense = false;
    }
    else
    {
      p.normal_x = p.normal_y = p.normal_z = nan;
    }

    p.rgba = scan.has_color ? raw.colors[i] : packRgba (0, 0, 0);
    p.curvature = curvature ? static_cast<float> ((*curvature)[i]) : 0.0f;
  }

  if (raw.height > 1 && static_cast<std::size_t> (raw.width) * raw.height == n)
  {
    cloud.width = raw.width;
    cloud.height = raw.height;
  }
  else
  {
    cloud.width = static_cast<std::uint32_t> (n);
    cloud.height = 1;
  }
  cloud.is_dense = dense;

  if (raw.has_sensor_pose)
  {
    const Eigen::Vector3d sensor_local = raw.sensor_origin - scan.offset;
    cloud.sensor_origin_ = Eigen::Vector4f (static_cast<float> (sensor_local.x ()),
                                            static_cast<float> (sensor_local.y ()),
                                            static_cast<float> (sensor_local.z ()), 0.0f);
    cloud.sensor_orientation_ = raw.sensor_orientation;
  }

  scan.polygons = std::move (raw.polygons);
  scan.scalar_fields = std::move (raw.scalar_fields);
  return (scan);
}

} // namespace detail
} // namespace pcl_symmetry
