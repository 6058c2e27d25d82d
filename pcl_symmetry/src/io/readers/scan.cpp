#include <pcl_symmetry/io/scan.h>

namespace pcl_symmetry {

const std::vector<double>*
Scan::findScalarField (const std::string& name) const
{
  for (const auto& field : scalar_fields)
    if (field.first == name)
      return (&field.second);
  return (nullptr);
}

Eigen::Vector3d
Scan::filePoint (std::size_t i) const
{
  const pcl::PointXYZRGBNormal& p = cloud->at (i);
  return (Eigen::Vector3d (static_cast<double> (p.x), static_cast<double> (p.y),
                           static_cast<double> (p.z)) +
          offset);
}

} // namespace pcl_symmetry
