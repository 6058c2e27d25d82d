/** \file compress.cpp  pcl_symmetry_compress: store a scan by its symmetry (thesis ch. 2.9.3).
  *
  *   pcl_symmetry_compress INPUT --symmetry SYMMETRY.json --output OUT.psym [--tolerance T]
  *                         [--urshape reconstructed|merged|first] [--encoding int16|int32|float32|float64]
  *
  * reads INPUT (readScan) and its symmetry set (symmetry.json with "points", or with the
  * labels.pcd beside it, as pcl_symmetry_detect and pcl_symmetry_generate write them), and
  * writes OUT.psym (docs/psym_format.md) atomically: one urshape per instance set, one
  * transform per instance, the uncovered points verbatim. Then reads the file back and prints
  * the sizes and the reconstruction error of the covered points. */

#include "common/app_main.h"
#include "common/symmetry_input.h"

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/filters/psym_format.h>
#include <pcl_symmetry/filters/reconstruction_error.h>
#include <pcl_symmetry/filters/symmetry_compressor.h>
#include <pcl_symmetry/io/atomic_file.h>
#include <pcl_symmetry/io/detection_output.h>
#include <pcl_symmetry/io/scan_io.h>
#include <pcl_symmetry/io/symmetry_json.h>

#include <pcl/common/io.h>
#include <pcl/io/pcd_io.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const char* const kAppName = "pcl_symmetry_compress";

template <typename PointT>
int
compressAs (const std::string& input, const pcl_symmetry::Scan& scan,
            const pcl_symmetry::SymmetrySet& symmetry, const std::string& output,
            double tolerance, pcl_symmetry::UrshapeMode mode, pcl_symmetry::PsymEncoding encoding)
{
  typename pcl::PointCloud<PointT>::Ptr cloud (new pcl::PointCloud<PointT>);
  pcl::copyPointCloud (*scan.cloud, *cloud);

  pcl_symmetry::apps::StageTimer timer;
  pcl_symmetry::SymmetryCompressor<PointT> compressor;
  compressor.setInputCloud (cloud);
  compressor.setSymmetrySet (symmetry);
  compressor.setTolerance (tolerance);
  compressor.setUrshapeMode (mode);
  compressor.setEncoding (encoding);
  compressor.setStoreColor (scan.has_color);
  pcl_symmetry::apps::LibraryLog log;
  const pcl_symmetry::CompressionResult result = compressor.compress ();
  const std::string messages = log.release ();
  if (!result.success)
    throw pcl_symmetry::InputError (input + ": cannot compress: " +
                                    pcl_symmetry::apps::LibraryLog::reason (messages));
  std::cerr << messages;
  std::size_t num_instances = result.data.instances.size ();
  std::map<std::string, std::size_t> encodings;
  for (const auto& urshape : result.data.urshapes)
    ++encodings[pcl_symmetry::toString (urshape.encoding)];
  std::string used;
  for (const auto& [name, count] : encodings)
    used += (used.empty () ? "" : ", ") + std::to_string (count) + " " + name;
  std::printf ("Compressed: %zu urshapes (%zu points; %s), %zu transforms, %zu uncovered points "
               "(tolerance %.6g m) ",
               result.data.urshapes.size (), result.num_urshape_points,
               used.empty () ? "none" : used.c_str (), num_instances,
               result.data.numUncovered (), result.tolerance);
  timer.done (cloud->size ());

  pcl_symmetry::writePsymFile (output, result.data);
  std::cout << "Wrote " << output << " ";
  timer.done (result.num_urshape_points + result.data.numUncovered ());

  // What a reader gets back: the file itself, decompressed.
  const pcl_symmetry::DecompressionResult<PointT> restored =
      pcl_symmetry::SymmetryCompressor<PointT>::decompress (pcl_symmetry::readPsymFile (output));
  if (!restored.success)
    throw std::runtime_error (output + ": the written file does not decompress");
  std::vector<Eigen::Vector3f> input_points, output_points;
  input_points.reserve (cloud->size ());
  for (const PointT& p : *cloud)
    input_points.emplace_back (p.x, p.y, p.z);
  output_points.reserve (restored.cloud->size ());
  for (const PointT& p : *restored.cloud)
    output_points.emplace_back (p.x, p.y, p.z);
  const pcl_symmetry::ReconstructionError error = pcl_symmetry::measureReconstructionError (
      input_points, symmetry, output_points, restored.symmetry);
  std::cout << "Decompressed and measured ";
  timer.done (restored.cloud->size ());

  const std::size_t pcd_size = pcl_symmetry::binaryPcdSize (*cloud);
  const std::size_t psym_size = static_cast<std::size_t> (fs::file_size (output));
  std::printf ("Sizes: input as binary PCD %zu bytes, .psym %zu bytes, ratio %.2f\n", pcd_size,
               psym_size, static_cast<double> (pcd_size) / static_cast<double> (psym_size));
  std::printf ("Covered points: %zu of %zu, replaced by %zu points (%zu instance points the "
               "urshape does not represent kept verbatim)\n", result.num_covered,
               cloud->size (), restored.cloud->size () - restored.num_uncovered,
               result.num_unrepresented);
  std::printf ("Reconstruction error (nearest-point distance, m): each covered input point to "
               "its instance's restored points: RMS %.6g, max %.6g; restored to input: RMS "
               "%.6g, max %.6g\n",
               error.input_to_output.rms, error.input_to_output.max, error.output_to_input.rms,
               error.output_to_input.max);
  std::fflush (stdout);
  return 0;
}

} // namespace

int
main (int argc, char** argv)
{
  CLI::App cli{"Compress a scan by its symmetry (thesis ch. 2.9.3): each instance set's urshape "
               "once plus a transform per instance, the points no instance covers verbatim. "
               "Writes a .psym file (docs/psym_format.md); pcl_symmetry_decompress reads it.",
               kAppName};
  std::string input, symmetry_path, output, mode_name = "reconstructed", encoding_name = "int16";
  double tolerance = 0.0;
  cli.add_option ("INPUT", input, "Scan: .pcd, .ply, .xyz/.txt/.asc/.pts, .obj, .off, .stl")
      ->required ();
  cli.add_option ("-s,--symmetry", symmetry_path,
                  "symmetry.json of INPUT (with \"points\", or with labels.pcd beside it)")
      ->required ();
  cli.add_option ("-o,--output", output, "The .psym file to write")->required ();
  cli.add_option ("-t,--tolerance", tolerance,
                  "Urshape sample spacing in metres (voxel edge; quantisation step is a quarter "
                  "of it); default: the median spacing of the covered points")
      ->check (pcl_symmetry::apps::finitePositive ());
  cli.add_option ("--urshape", mode_name,
                  "reconstructed: the set's symmetry-based reconstruction, resampled at the "
                  "tolerance (default); merged: all instances merged on the tolerance grid; "
                  "first: the first instance's points")
      ->check (CLI::IsMember ({"reconstructed", "merged", "first"}));
  cli.add_option ("--encoding", encoding_name,
                  "Urshape coordinates: int16 (default; quantised, widened when needed), int32, "
                  "float32, float64")
      ->check (CLI::IsMember ({"int16", "int32", "float32", "float64"}));

  return pcl_symmetry::apps::runApp (kAppName, cli, argc, argv, [&] () {
    // Never overwrite an input, before any work.
    pcl_symmetry::checkNotSameFile (input, output);
    pcl_symmetry::checkNotSameFile (symmetry_path, output);

    pcl_symmetry::apps::StageTimer timer;
    const pcl_symmetry::Scan scan = pcl_symmetry::readScan (input);
    pcl_symmetry::apps::checkScanExtent (scan, input);
    pcl_symmetry::SymmetrySet symmetry = pcl_symmetry::apps::readSymmetryForScan (symmetry_path, input, scan);
    std::cout << "Input: " << input << " (" << symmetry.instance_sets.size ()
              << " instance sets, " << symmetry.numInstances () << " instances from "
              << symmetry_path << ")\nRead ";
    timer.done (scan.cloud->size ());

    const std::map<std::string, pcl_symmetry::UrshapeMode> modes = {
        {"reconstructed", pcl_symmetry::UrshapeMode::reconstructed},
        {"merged", pcl_symmetry::UrshapeMode::merged},
        {"first", pcl_symmetry::UrshapeMode::first_instance}};
    const pcl_symmetry::UrshapeMode mode = modes.at (mode_name);
    const std::map<std::string, pcl_symmetry::PsymEncoding> encodings = {
        {"int16", pcl_symmetry::PsymEncoding::int16},
        {"int32", pcl_symmetry::PsymEncoding::int32},
        {"float32", pcl_symmetry::PsymEncoding::float32},
        {"float64", pcl_symmetry::PsymEncoding::float64}};
    const pcl_symmetry::PsymEncoding encoding = encodings.at (encoding_name);
    if (scan.has_color)
      return compressAs<pcl::PointXYZRGB> (input, scan, symmetry, output, tolerance, mode,
                                           encoding);
    return compressAs<pcl::PointXYZ> (input, scan, symmetry, output, tolerance, mode, encoding);
  });
}
