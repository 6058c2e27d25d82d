#include "file_frame_blob.h"

#include <pcl_symmetry/io/atomic_file.h>

#include <pcl/io/pcd_io.h>

#include <fstream>

namespace pcl_symmetry {
namespace apps {

FileFrameBlob::FileFrameBlob (const Eigen::Vector3d& offset) : offset_ (offset), wide_ (!offset.isZero ())
{
  const std::uint8_t type = wide_ ? pcl::PCLPointField::FLOAT64 : pcl::PCLPointField::FLOAT32;
  const std::uint32_t size = wide_ ? 8 : 4;
  addField ("x", type, size);
  addField ("y", type, size);
  addField ("z", type, size);
}

std::uint32_t
FileFrameBlob::addField (const char* name, std::uint8_t datatype, std::uint32_t size)
{
  pcl::PCLPointField field;
  field.name = name;
  field.offset = point_step_;
  field.datatype = datatype;
  field.count = 1;
  blob_.fields.push_back (field);
  point_step_ += size;
  return field.offset;
}

void
FileFrameBlob::resize (std::size_t points, bool is_dense)
{
  blob_.point_step = point_step_;
  blob_.width = static_cast<std::uint32_t> (points);
  blob_.height = 1;
  blob_.row_step = blob_.point_step * blob_.width;
  blob_.is_dense = is_dense;
  blob_.data.assign (static_cast<std::size_t> (blob_.row_step), 0);
}

void
FileFrameBlob::setPosition (std::size_t i, float x, float y, float z)
{
  const float local[3] = {x, y, z};
  for (int d = 0; d < 3; ++d) {
    if (wide_) {
      const double value = offset_[d] + static_cast<double> (local[d]);
      setBytes (i, static_cast<std::uint32_t> (8 * d), &value, 8);
    }
    else
      setBytes (i, static_cast<std::uint32_t> (4 * d), &local[d], 4);
  }
}

void
writeBinaryPcd (const std::string& path, const pcl::PCLPointCloud2& blob)
{
  writeFileAtomically (path, [&] (const std::string& temporary) {
    pcl::PCDWriter writer;
    if (!blob.data.empty ())
      return writer.writeBinary (temporary, blob) == 0;
    std::ofstream file (temporary, std::ios::binary);
    file << writer.generateHeaderBinary (blob, Eigen::Vector4f::Zero (),
                                         Eigen::Quaternionf::Identity ());
    return static_cast<bool> (file.flush ());
  });
}

} // namespace apps
} // namespace pcl_symmetry
