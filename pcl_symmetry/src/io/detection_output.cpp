#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/io/atomic_file.h>
#include <pcl_symmetry/io/detection_output.h>
#include <pcl_symmetry/io/output_commit.h>
#include <pcl_symmetry/io/symmetry_json.h>

#include "readers/pcd_check.h"

#include <pcl/common/io.h>
#include <pcl/io/pcd_io.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace pcl_symmetry {

namespace {

constexpr const char* kSymmetryFileName = "symmetry.json";
constexpr const char* kLabelsFileName = "labels.pcd";

std::string
inDirectory (const std::string& dir, const char* name)
{
  return (std::filesystem::path (dir) / name).string ();
}

} // namespace

void
writeDetectionOutput (const std::string& dir, const pcl::PointCloud<pcl::PointXYZ>& points,
                      const SymmetrySet& symmetry)
{
  const std::string problem = symmetry.validate (points.size ());
  if (!problem.empty ())
    throw std::invalid_argument ("cannot write an invalid symmetry set: " + problem);
  prepareOutputDirectory (dir);

  const std::vector<std::uint32_t> labels = symmetry.labels (points.size ());
  pcl::PointCloud<pcl::PointXYZL> labelled;
  labelled.resize (points.size ());
  for (std::size_t i = 0; i < points.size (); ++i) {
    const pcl::PointXYZ& p = points[i];
    pcl::PointXYZL& q = labelled[i];
    q.x = static_cast<float> (static_cast<double> (p.x) + symmetry.offset.x ());
    q.y = static_cast<float> (static_cast<double> (p.y) + symmetry.offset.y ());
    q.z = static_cast<float> (static_cast<double> (p.z) + symmetry.offset.z ());
    q.label = labels[i];
  }
  labelled.width = static_cast<std::uint32_t> (points.size ());
  labelled.height = 1;
  labelled.is_dense = points.is_dense;

  const std::string labels_path = inDirectory (dir, kLabelsFileName);
  writeFileAtomically (labels_path, [&] (const std::string& temporary) {
    // An empty cloud is a valid result of an empty input; PCL's binary writer cannot map
    // zero bytes, so write the header alone in that case.
    if (labelled.empty ()) {
      const std::string header = pcl::PCDWriter::generateHeader (labelled) + "DATA ascii\n";
      std::FILE* file = std::fopen (temporary.c_str (), "wb");
      if (!file)
        return false;
      const bool ok = std::fwrite (header.data (), 1, header.size (), file) == header.size ();
      return (std::fclose (file) == 0) && ok;
    }
    return pcl::io::savePCDFileBinary (temporary, labelled) == 0;
  });

  SymmetrySet recorded = symmetry;
  recorded.num_input_points = points.size ();
  writeSymmetryFile (inDirectory (dir, kSymmetryFileName), recorded);
}

void
writeDetectionOutput (const std::string& dir, const Scan& scan, const SymmetrySet& symmetry)
{
  if (!scan.offset.isApprox (symmetry.offset, 1e-12) &&
      !(scan.offset.isZero () && symmetry.offset.isZero ()))
    throw std::invalid_argument ("the symmetry set's offset differs from the scan's offset");
  pcl::PointCloud<pcl::PointXYZ> points;
  pcl::copyPointCloud (*scan.cloud, points);
  writeDetectionOutput (dir, points, symmetry);
}

DetectionOutput
readDetectionOutput (const std::string& dir)
{
  if (!std::filesystem::is_directory (dir))
    throw InputError (dir + ": not a directory (expected a folder with symmetry.json and "
                            "labels.pcd)");
  // A writer killed after its commit point left the new result half moved: finish it.
  finishInterruptedCommitBeforeReading (dir);
  DetectionOutput output;
  output.symmetry = readSymmetryFile (inDirectory (dir, kSymmetryFileName));

  const std::string labels_path = inDirectory (dir, kLabelsFileName);
  if (!std::filesystem::exists (labels_path))
    throw InputError (labels_path + ": missing");
  // Our own checks first: PCL's reader reports a truncated or malformed file on the console
  // (and may allocate what the header claims) before it fails.
  std::error_code error;
  const std::uintmax_t file_size = std::filesystem::file_size (labels_path, error);
  if (error)
    throw InputError (labels_path + ": cannot read (" + error.message () + ")");
  detail::checkPcdFile (labels_path, file_size);
  pcl::PCLPointCloud2 header;
  pcl::PCDReader reader;
  if (reader.readHeader (labels_path, header) != 0)
    throw InputError (labels_path + ": not a readable PCD file");
  for (const char* field : {"x", "y", "z", "label"})
    if (pcl::getFieldIndex (header, field) < 0)
      throw InputError (labels_path + ": has no field \"" + field + "\"");
  // No points: nothing to read (PCL 1.13's conversion takes &cloud[0] of the empty cloud,
  // undefined behaviour that UBSan reports).
  if (static_cast<std::uint64_t> (header.width) * header.height == 0)
    output.labels.clear ();
  else if (reader.read (labels_path, output.labels) != 0)
    throw InputError (labels_path + ": cannot read the point data");

  const std::size_t expected = output.symmetry.num_input_points;
  if (expected != 0 && output.labels.size () != expected)
    throw InputError (labels_path + ": has " + std::to_string (output.labels.size ()) +
                      " points but symmetry.json says num_input_points = " +
                      std::to_string (expected));
  std::vector<std::uint32_t> labels (output.labels.size ());
  for (std::size_t i = 0; i < labels.size (); ++i)
    labels[i] = output.labels[i].label;
  try {
    output.symmetry.assignPointsFromLabels (labels);
  }
  catch (const std::invalid_argument& e) {
    throw InputError (labels_path + ": " + e.what ());
  }
  output.symmetry.num_input_points = labels.size ();
  return output;
}

} // namespace pcl_symmetry
