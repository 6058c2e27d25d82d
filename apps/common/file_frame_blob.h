#pragma once

/** \file file_frame_blob.h  A binary PCD blob whose x y z are in the input file's coordinates:
  * float32 when the scan was not recentred, float64 (offset + local) when it was, so that
  * georeferenced clouds stay exact. The apps that write a point cloud of their own fields
  * (pcl_symmetry_decompress, pcl_symmetry_reconstruct) build their output with it. */

#include <pcl/PCLPointCloud2.h>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

namespace pcl_symmetry {
namespace apps {

class FileFrameBlob
{
public:
  /** x y z first; \a offset is the scan's recentring (Scan::offset). */
  explicit FileFrameBlob (const Eigen::Vector3d& offset);

  /** Append a field of one element after the ones added so far (before resize ()).
    * \return its byte offset within a point. */
  std::uint32_t
  addField (const char* name, std::uint8_t datatype, std::uint32_t size);

  /** Allocate \a points points (after the last addField ()). */
  void
  resize (std::size_t points, bool is_dense);

  /** Point \a i's position from local (recentred) coordinates. */
  void
  setPosition (std::size_t i, float x, float y, float z);

  /** Copy \a size bytes of \a value into point \a i at the field offset \a at. */
  void
  setBytes (std::size_t i, std::uint32_t at, const void* value, std::size_t size)
  {
    std::memcpy (blob_.data.data () + i * blob_.point_step + at, value, size);
  }

  const pcl::PCLPointCloud2&
  blob () const
  {
    return blob_;
  }

private:
  Eigen::Vector3d offset_;
  bool wide_;
  pcl::PCLPointCloud2 blob_;
  std::uint32_t point_step_ = 0;
};

/** Write \a blob to \a path as a binary PCD, atomically (writeFileAtomically); a cloud of no
  * points gets a header-only file (PCL's writer complains about those on stderr).
  * \throws pcl_symmetry::OutputError naming \a path. */
void
writeBinaryPcd (const std::string& path, const pcl::PCLPointCloud2& blob);

} // namespace apps
} // namespace pcl_symmetry
