#include "cloud2_fields.h"

#include <pcl_symmetry/common/errors.h>

#include <pcl/PCLPointField.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>

namespace pcl_symmetry {
namespace detail {

namespace {

std::size_t
typeSize (std::uint8_t datatype)
{
  switch (datatype)
  {
  case pcl::PCLPointField::INT8:
  case pcl::PCLPointField::UINT8:
    return (1);
  case pcl::PCLPointField::INT16:
  case pcl::PCLPointField::UINT16:
    return (2);
  case pcl::PCLPointField::INT32:
  case pcl::PCLPointField::UINT32:
  case pcl::PCLPointField::FLOAT32:
    return (4);
  case pcl::PCLPointField::INT64:
  case pcl::PCLPointField::UINT64:
  case pcl::PCLPointField::FLOAT64:
    return (8);
  default:
    return (0);
  }
}

template <typename T>
double
load (const std::uint8_t* p)
{
  T value;
  std::memcpy (&value, p, sizeof (T));
  return (static_cast<double> (value));
}

/** Value number \a element of \a field in the point starting at \a point, as a double. */
double
fieldValue (const std::uint8_t* point, const pcl::PCLPointField& field, std::size_t element = 0)
{
  const std::uint8_t* p = point + field.offset + element * typeSize (field.datatype);
  switch (field.datatype)
  {
  case pcl::PCLPointField::INT8:
    return (load<std::int8_t> (p));
  case pcl::PCLPointField::UINT8:
    return (load<std::uint8_t> (p));
  case pcl::PCLPointField::INT16:
    return (load<std::int16_t> (p));
  case pcl::PCLPointField::UINT16:
    return (load<std::uint16_t> (p));
  case pcl::PCLPointField::INT32:
    return (load<std::int32_t> (p));
  case pcl::PCLPointField::UINT32:
    return (load<std::uint32_t> (p));
  case pcl::PCLPointField::INT64:
    return (load<std::int64_t> (p));
  case pcl::PCLPointField::UINT64:
    return (load<std::uint64_t> (p));
  case pcl::PCLPointField::FLOAT32:
    return (load<float> (p));
  case pcl::PCLPointField::FLOAT64:
    return (load<double> (p));
  default:
    return (std::numeric_limits<double>::quiet_NaN ());
  }
}

bool
isFloating (const pcl::PCLPointField& field)
{
  return (field.datatype == pcl::PCLPointField::FLOAT32 ||
          field.datatype == pcl::PCLPointField::FLOAT64);
}

/** Fields by name, each checked to fit in a point. */
class FieldTable
{
public:
  FieldTable (const pcl::PCLPointCloud2& cloud, const std::string& source) : cloud_ (cloud)
  {
    for (const pcl::PCLPointField& field : cloud.fields)
    {
      const std::size_t size = typeSize (field.datatype);
      if (size == 0)
        throw InputError (source + ": field '" + field.name + "' has an unknown data type (" +
                          std::to_string (static_cast<int> (field.datatype)) + ")");
      if (field.count == 0 ||
          static_cast<std::size_t> (field.offset) + size * field.count > cloud.point_step)
        throw InputError (source + ": field '" + field.name + "' does not fit in a point of " +
                          std::to_string (cloud.point_step) + " bytes");
    }
  }

  /** The first field called \a name with count 1, or nullptr. */
  const pcl::PCLPointField*
  find (const std::string& name) const
  {
    for (const pcl::PCLPointField& field : cloud_.fields)
      if (field.name == name && field.count == 1)
        return (&field);
    return (nullptr);
  }

private:
  const pcl::PCLPointCloud2& cloud_;
};

std::uint8_t
toByte (double value, double scale)
{
  if (!std::isfinite (value))
    return (0);
  return (static_cast<std::uint8_t> (std::clamp (std::round (value * scale), 0.0, 255.0)));
}

/** How to bring a red/green/blue/alpha field to 0..255. */
double
channelScale (const pcl::PCLPointField& field, const std::vector<const std::uint8_t*>& points)
{
  switch (field.datatype)
  {
  case pcl::PCLPointField::INT8:
  case pcl::PCLPointField::UINT8:
    return (1.0);
  case pcl::PCLPointField::INT16:
  case pcl::PCLPointField::UINT16:
    return (1.0 / 257.0);
  default:
    break;
  }
  if (isFloating (field))
  {
    for (const std::uint8_t* point : points)
      if (fieldValue (point, field) > 1.0)
        return (1.0);
    return (255.0);
  }
  return (1.0);
}

} // namespace

RawScan
rawScanFromCloud2 (const pcl::PCLPointCloud2& cloud, const std::string& source)
{
  const FieldTable table (cloud, source);
  const std::size_t n = static_cast<std::size_t> (cloud.width) * cloud.height;
  if (cloud.point_step == 0 && n > 0)
    throw InputError (source + ": points have no fields");
  if (cloud.data.size () / std::max<std::size_t> (cloud.point_step, 1) < n)
    throw InputError (source + ": the data holds fewer than the " + std::to_string (n) +
                      " points the header declares");

  const pcl::PCLPointField* x = table.find ("x");
  const pcl::PCLPointField* y = table.find ("y");
  const pcl::PCLPointField* z = table.find ("z");
  if (!x || !y || !z)
    throw InputError (source + ": the points have no x, y and z fields");

  std::vector<const std::uint8_t*> points (n);
  for (std::size_t i = 0; i < n; ++i)
    points[i] = cloud.data.data () + i * cloud.point_step;

  std::set<const pcl::PCLPointField*> used = {x, y, z};
  RawScan raw;
  raw.points.resize (n);
  for (std::size_t i = 0; i < n; ++i)
    raw.points[i] = Eigen::Vector3d (fieldValue (points[i], *x), fieldValue (points[i], *y),
                                     fieldValue (points[i], *z));

  // Normals
  const char* normal_names[2][3] = {{"normal_x", "normal_y", "normal_z"}, {"nx", "ny", "nz"}};
  for (const auto& names : normal_names)
  {
    const pcl::PCLPointField* nx = table.find (names[0]);
    const pcl::PCLPointField* ny = table.find (names[1]);
    const pcl::PCLPointField* nz = table.find (names[2]);
    if (!nx || !ny || !nz)
      continue;
    raw.normals.resize (n);
    for (std::size_t i = 0; i < n; ++i)
      raw.normals[i] = Eigen::Vector3f (static_cast<float> (fieldValue (points[i], *nx)),
                                        static_cast<float> (fieldValue (points[i], *ny)),
                                        static_cast<float> (fieldValue (points[i], *nz)));
    used.insert ({nx, ny, nz});
    break;
  }

  // Colour: packed first, then separate channels.
  const pcl::PCLPointField* packed = table.find ("rgba");
  if (!packed || typeSize (packed->datatype) != 4)
    packed = table.find ("rgb");
  if (packed && typeSize (packed->datatype) == 4)
  {
    const bool has_alpha = packed->name == "rgba";
    raw.colors.resize (n);
    for (std::size_t i = 0; i < n; ++i)
    {
      std::uint32_t bits;
      std::memcpy (&bits, points[i] + packed->offset, sizeof (bits));
      raw.colors[i] = has_alpha ? bits : (bits | 0xff000000u);
    }
    used.insert (packed);
  }
  else
  {
    const pcl::PCLPointField* red = table.find ("red");
    const pcl::PCLPointField* green = table.find ("green");
    const pcl::PCLPointField* blue = table.find ("blue");
    const pcl::PCLPointField* alpha = table.find ("alpha");
    if (red && green && blue)
    {
      const double rs = channelScale (*red, points);
      const double gs = channelScale (*green, points);
      const double bs = channelScale (*blue, points);
      const double as = alpha ? channelScale (*alpha, points) : 1.0;
      raw.colors.resize (n);
      for (std::size_t i = 0; i < n; ++i)
        raw.colors[i] = packRgba (toByte (fieldValue (points[i], *red), rs),
                                  toByte (fieldValue (points[i], *green), gs),
                                  toByte (fieldValue (points[i], *blue), bs),
                                  alpha ? toByte (fieldValue (points[i], *alpha), as) : 255);
      used.insert ({red, green, blue});
      if (alpha)
        used.insert (alpha);
    }
  }

  // Everything else is a scalar field.
  for (const pcl::PCLPointField& field : cloud.fields)
  {
    if (used.count (&field) > 0 || field.name == "_")
      continue;
    for (std::size_t element = 0; element < field.count; ++element)
    {
      const std::string name =
        field.count == 1 ? field.name : field.name + "_" + std::to_string (element);
      std::vector<double> values (n);
      for (std::size_t i = 0; i < n; ++i)
        values[i] = fieldValue (points[i], field, element);
      raw.scalar_fields.emplace_back (name, std::move (values));
    }
  }

  if (cloud.height > 1)
  {
    raw.width = cloud.width;
    raw.height = cloud.height;
  }
  return (raw);
}

} // namespace detail
} // namespace pcl_symmetry
