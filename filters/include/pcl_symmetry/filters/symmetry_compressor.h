#pragma once

/** \file symmetry_compressor.h  Symmetry-based compression of a point cloud (thesis ch. 2.9.3):
  * every instance set is stored as one urshape plus one transform per instance; the points no
  * instance covers are kept verbatim. The container is the .psym format (psym_format.h,
  * docs/psym_format.md). */

#include <pcl_symmetry/common/symmetry_set.h>
#include <pcl_symmetry/filters/exports.h>
#include <pcl_symmetry/filters/psym_format.h>
#include <pcl_symmetry/filters/urshape_builder.h>

#include <pcl/common/io.h>
#include <pcl/io/pcd_io.h>
#include <pcl/memory.h>
#include <pcl/pcl_macros.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace pcl_symmetry {

/** \brief What SymmetryCompressor::compress () produced. */
struct PCL_SYMMETRY_FILTERS_EXPORT CompressionResult
{
  /** false when a precondition failed (logged with PCL_ERROR); data is then empty. */
  bool success = false;
  /** The file content: write it with writePsymFile (). */
  PsymData data;
  /** Input points that belong to an instance and that the urshape represents (replaced by
    * urshape copies). */
  std::size_t num_covered = 0;
  /** Instance points the urshape does not represent (urshapeCoverage ()): stored verbatim,
    * with the uncovered points. */
  std::size_t num_unrepresented = 0;
  /** Points stored in all urshapes together. */
  std::size_t num_urshape_points = 0;
  /** The tolerance used (metres, local units): the given one, or the automatic one. */
  double tolerance = 0.0;
};

/** \brief What SymmetryCompressor::decompress () restored. */
template <typename PointT>
struct DecompressionResult
{
  /** false when the data was inconsistent (logged with PCL_ERROR); the cloud is then empty. */
  bool success = false;
  /** The points, local frame (file coordinates = point + symmetry.offset): first the points
    * stored verbatim, exactly as compressed, in input order (the uncovered points, and the
    * instance points the urshape does not represent), then each instance's transformed
    * urshape (the part of it the instance had, PsymInstance::restore), in instance order.
    * Never null. */
  typename pcl::PointCloud<PointT>::Ptr cloud{new pcl::PointCloud<PointT>};
  /** The instance sets and transforms of the file, point_indices into cloud. */
  SymmetrySet symmetry;
  /** Per point of cloud, the global id of the instance it belongs to; 0 = uncovered. */
  std::vector<std::uint32_t> instance_ids;
  /** The number of points stored verbatim (the first ones of cloud). */
  std::size_t num_uncovered = 0;
};

/** \brief The size in bytes of \a cloud written by pcl::io::savePCDFileBinary (header plus
  * packed fields): the size compression ratios are measured against. */
template <typename PointT>
std::size_t
binaryPcdSize (const pcl::PointCloud<PointT>& cloud)
{
  std::size_t point_bytes = 0;
  for (const pcl::PCLPointField& field : pcl::getFields<PointT> ())
    if (field.name != "_")
      point_bytes += pcl::getFieldSize (field.datatype) * field.count;
  const std::string header = pcl::PCDWriter::generateHeader<PointT> (cloud) + "DATA binary\n";
  return header.size () + point_bytes * cloud.size ();
}

/** \brief Compress a point cloud by its symmetry, and restore it.
  *
  * compress (): for each instance set of the SymmetrySet, the urshape (see UrshapeMode; by
  * default the set's symmetry-based reconstruction, thesis ch. 2.9.3) is stored once,
  * relative to a per-set origin, quantised to integer multiples of a step (setEncoding: a
  * quarter of the tolerance, for the reconstructed urshape at most half the set's noise),
  * with one 4x4 transform urshape -> instance per instance (mirrored instances, det = -1,
  * included) and which urshape points the instance had (urshapeCoverage ()). Points no
  * instance covers, and instance points the urshape does not represent (no urshape point of
  * their instance within the tolerance: a shape that differs there, a wrong transform), are
  * stored with their exact float values (NaN points too). Colour is kept when the point type
  * has it (per urshape point from the input, exact for verbatim points).
  *
  * decompress (): the cloud back, verbatim points bit-identical, covered regions as the
  * transformed urshape of their instance (the part the instance had), with the instance of
  * every point and the SymmetrySet of the new cloud. With PointXYZL / PointXYZRGBL the label
  * field is set to that instance id, as in labels.pcd.
  *
  * Point types (explicitly instantiated): pcl::PointXYZ, pcl::PointXYZRGB, pcl::PointXYZL,
  * pcl::PointXYZRGBL; other types need PCL_SYMMETRY_NO_PRECOMPILE.
  *
  * \code
  * pcl_symmetry::SymmetryCompressor<pcl::PointXYZ> compressor;
  * compressor.setInputCloud (cloud);            // the scan, local frame
  * compressor.setSymmetrySet (symmetry);        // with point_indices, same frame
  * compressor.setTolerance (0.005);             // urshape spacing (m); 0 = point spacing
  * pcl_symmetry::CompressionResult result = compressor.compress ();
  * if (result.success)
  *   pcl_symmetry::writePsymFile ("scan.psym", result.data);
  *
  * pcl_symmetry::DecompressionResult<pcl::PointXYZ> restored =
  *     pcl_symmetry::SymmetryCompressor<pcl::PointXYZ>::decompress (
  *         pcl_symmetry::readPsymFile ("scan.psym"));
  * \endcode
  *
  * Errors: compress () and decompress () never throw; they log PCL_ERROR and return
  * success == false for no or empty input cloud, an invalid SymmetrySet (validate () against
  * the cloud), an instance without point indices, a non-invertible transform, or (decompress)
  * data whose instances name a set without urshape. Setters throw ParameterError.
  */
template <typename PointT>
class SymmetryCompressor
{
public:
  using Ptr = pcl::shared_ptr<SymmetryCompressor<PointT>>;
  using ConstPtr = pcl::shared_ptr<const SymmetryCompressor<PointT>>;
  using PointCloud = pcl::PointCloud<PointT>;
  using PointCloudConstPtr = typename PointCloud::ConstPtr;

  /** Defaults: tolerance 0 (automatic: the median point spacing of the covered points),
    * UrshapeMode::reconstructed, min support 0, encoding int16 (int32 or float64 when a set is too
    * large for it), colour stored when PointT has colour, unit 1 m. */
  SymmetryCompressor ();

  /** The cloud to compress, in the local frame of the SymmetrySet. */
  void
  setInputCloud (const PointCloudConstPtr& cloud)
  {
    input_ = cloud;
  }

  const PointCloudConstPtr&
  getInputCloud () const
  {
    return input_;
  }

  /** The symmetry of the cloud: instances with point_indices into it, transforms urshape ->
    * instance in its local frame; its offset is written to the file. */
  void
  setSymmetrySet (const SymmetrySet& symmetry)
  {
    symmetry_ = symmetry;
  }

  const SymmetrySet&
  getSymmetrySet () const
  {
    return symmetry_;
  }

  /** \brief The urshape's sample spacing (metres, local units): the voxel edge of the
    * reconstructed or merged urshape, and the distance within which an instance point counts
    * as represented; quantisation uses a step of tolerance / 4 (reconstructed: at most half
    * the noise). 0 = automatic (the median spacing of the covered points).
    * \throws ParameterError when \a tolerance is negative or not finite. */
  void
  setTolerance (double tolerance);

  double
  getTolerance () const
  {
    return tolerance_;
  }

  void
  setUrshapeMode (UrshapeMode mode)
  {
    mode_ = mode;
  }

  UrshapeMode
  getUrshapeMode () const
  {
    return mode_;
  }

  /** \brief The fraction of a set's instances that must have a point in a merged urshape
    * cell's 3 x 3 x 3 neighbourhood for the cell to be kept; at least one instance always.
    * Default 0 (keep every cell): the thesis' 30 % (ch. 2.9.2) removes outliers of detected
    * instances, but in a scan from one position the reveals of a window are seen by few
    * instances, and dropping them doubles the error (docs/psym_format.md). \throws ParameterError unless 0 <= \a fraction <= 1. */
  void
  setMinSupport (double fraction);

  double
  getMinSupport () const
  {
    return min_support_;
  }

  /** The encoding of urshape points (PsymEncoding). int16 / int32 are quantised; int16 falls
    * back to int32, and int32 to float64, for a set whose extent does not fit. */
  void
  setEncoding (PsymEncoding encoding)
  {
    encoding_ = encoding;
  }

  PsymEncoding
  getEncoding () const
  {
    return encoding_;
  }

  /** Store colour (only meaningful when PointT has r g b; default: it has). */
  void
  setStoreColor (bool store)
  {
    store_color_ = store;
  }

  bool
  getStoreColor () const
  {
    return store_color_;
  }

  /** \brief Size of one coordinate unit in metres, written to the header (default 1).
    * \throws ParameterError when negative or not finite (0 = unknown). */
  void
  setUnitInMetres (double unit);

  double
  getUnitInMetres () const
  {
    return unit_in_metres_;
  }

  /** \brief Compress the input cloud. Never throws (see the class documentation). */
  CompressionResult
  compress () const;

  /** \brief Restore a cloud from \a data. Never throws (see the class documentation). */
  static DecompressionResult<PointT>
  decompress (const PsymData& data);

private:
  PointCloudConstPtr input_;
  SymmetrySet symmetry_;
  double tolerance_ = 0.0;
  UrshapeMode mode_ = UrshapeMode::reconstructed;
  double min_support_ = 0.0;
  PsymEncoding encoding_ = PsymEncoding::int16;
  bool store_color_;
  double unit_in_metres_ = 1.0;

public:
  PCL_MAKE_ALIGNED_OPERATOR_NEW
};

} // namespace pcl_symmetry

#if defined(PCL_NO_PRECOMPILE) || defined(PCL_SYMMETRY_NO_PRECOMPILE)
#include <pcl_symmetry/filters/impl/symmetry_compressor.hpp>
#endif
