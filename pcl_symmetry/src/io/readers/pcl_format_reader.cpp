#include "pcl_format_reader.h"

#include "cloud2_fields.h"
#include "pcd_check.h"
#include "ply_check.h"

#include <pcl_symmetry/common/errors.h>

#include <pcl/PolygonMesh.h>
#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>

#include <exception>

namespace pcl_symmetry {
namespace detail {

namespace {

/** The first line of an exception message, for a one-line InputError. */
std::string
firstLine (const char* what)
{
  std::string text = what ? what : "";
  const std::size_t end = text.find_first_of ("\r\n");
  if (end != std::string::npos)
    text.resize (end);
  return (text);
}

/** Silences PCL's warnings (unhandled PLY face properties, "no HEIGHT given", ...) while a
  * reader runs, so that a good file reads without console noise; PCL's errors still print.
  * The previous verbosity is restored, also when the reader throws. */
class QuietPclWarnings
{
public:
  QuietPclWarnings () : previous_ (pcl::console::getVerbosityLevel ())
  {
    if (previous_ > pcl::console::L_ERROR)
      pcl::console::setVerbosityLevel (pcl::console::L_ERROR);
  }
  ~QuietPclWarnings () { pcl::console::setVerbosityLevel (previous_); }
  QuietPclWarnings (const QuietPclWarnings&) = delete;
  QuietPclWarnings&
  operator= (const QuietPclWarnings&) = delete;

private:
  pcl::console::VERBOSITY_LEVEL previous_;
};

} // namespace

RawScan
readPcdFile (const std::string& path, std::uintmax_t file_size)
{
  checkPcdFile (path, file_size);
  pcl::PCLPointCloud2 cloud;
  Eigen::Vector4f origin = Eigen::Vector4f::Zero ();
  Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity ();
  int version = 0;
  int status = -1;
  try
  {
    const QuietPclWarnings quiet;
    pcl::PCDReader reader;
    status = reader.read (path, cloud, origin, orientation, version);
  }
  catch (const std::exception& e)
  {
    throw InputError (path + ": PCL's PCD reader failed: " + firstLine (e.what ()));
  }
  if (status < 0)
    throw InputError (path + ": malformed PCD file (PCL's PCD reader failed)");

  RawScan raw = rawScanFromCloud2 (cloud, path);
  // PCL writes VIEWPOINT 0 0 0 1 0 0 0 when nothing is known: keep the cloud's default then.
  raw.has_sensor_pose = !origin.head<3> ().isZero () ||
                        !orientation.coeffs ().isApprox (Eigen::Quaternionf::Identity ().coeffs ());
  raw.sensor_origin = origin.head<3> ().cast<double> ();
  raw.sensor_orientation = orientation;
  return (raw);
}

RawScan
readPlyFile (const std::string& path, std::uintmax_t file_size)
{
  checkPlyFile (path, file_size);
  pcl::PolygonMesh mesh;
  Eigen::Vector4f origin = Eigen::Vector4f::Zero ();
  Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity ();
  int version = 0;
  int status = -1;
  try
  {
    const QuietPclWarnings quiet;
    pcl::PLYReader reader;
    status = reader.read (path, mesh, origin, orientation, version);
  }
  catch (const std::exception& e)
  {
    throw InputError (path + ": PCL's PLY reader failed: " + firstLine (e.what ()));
  }
  if (status < 0)
    throw InputError (path + ": malformed PLY file (PCL's PLY reader failed)");

  RawScan raw = rawScanFromCloud2 (mesh.cloud, path);
  raw.polygons = std::move (mesh.polygons);
  return (raw);
}

} // namespace detail
} // namespace pcl_symmetry
