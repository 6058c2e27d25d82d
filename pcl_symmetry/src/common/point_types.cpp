#include <pcl_symmetry/point_types.h>

namespace pcl_symmetry {

std::ostream&
operator<< (std::ostream& os, const SlippageSignature& p)
{
  os << "(uniqueness " << p.uniqueness << ", slippable " << p.num_slippable << ", eigenvalues";
  for (const float value : p.eigenvalues)
    os << " " << value;
  return os << ")";
}

std::ostream&
operator<< (std::ostream& os, const PointKeypoint& p)
{
  return os << "(" << p.x << "," << p.y << "," << p.z << " - " << p.normal_x << ","
            << p.normal_y << "," << p.normal_z << " - scale " << p.scale << ", measure "
            << p.measure << ")";
}

std::ostream&
operator<< (std::ostream& os, const RingCurvatureSignature56& p)
{
  os << "(";
  for (int i = 0; i < RingCurvatureSignature56::descriptorSize (); ++i)
    os << (i ? ", " : "") << p.histogram[i];
  return os << ")";
}

} // namespace pcl_symmetry
