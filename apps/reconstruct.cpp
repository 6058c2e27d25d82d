/** \file reconstruct.cpp  pcl_symmetry_reconstruct: improve a scan by its symmetry (thesis
  * ch. 2.9.2).
  *
  *   pcl_symmetry_reconstruct INPUT --symmetry SYMMETRY.json --output OUT.pcd
  *                            [--mode denoise|superres|fill] [--spacing S]
  *                            [--output-symmetry OUT.json] [--keep-outliers]
  *
  * reads INPUT (readScan) and its symmetry set (symmetry.json with "points", or with the
  * labels.pcd beside it), runs SymmetricReconstruction and writes OUT.pcd (binary) atomically:
  * x y z in file coordinates (float32, or float64 when the scan was recentred), rgb when the
  * scan has colour, normal_x normal_y normal_z when it has normals, label = the global id of
  * the instance a point belongs to (0: no instance, copied unchanged) and new = 1 for points
  * that fill surface the instance had no point on. */

#include "common/app_main.h"
#include "common/file_frame_blob.h"
#include "common/symmetry_input.h"

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/filters/symmetric_reconstruction.h>
#include <pcl_symmetry/io/atomic_file.h>
#include <pcl_symmetry/io/detection_output.h>
#include <pcl_symmetry/io/scan_io.h>
#include <pcl_symmetry/io/symmetry_json.h>

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>

namespace fs = std::filesystem;

namespace {

const char* const kAppName = "pcl_symmetry_reconstruct";

/** The output as a binary PCD blob (see the file comment). */
pcl::PCLPointCloud2
toBlob (const pcl_symmetry::ReconstructionResult<pcl::PointXYZRGBNormal>& result,
        const Eigen::Vector3d& offset, bool color, bool normals)
{
  pcl_symmetry::apps::FileFrameBlob blob (offset);
  const std::uint32_t rgb = color ? blob.addField ("rgb", pcl::PCLPointField::FLOAT32, 4) : 0;
  std::uint32_t normal = 0;
  if (normals) {
    normal = blob.addField ("normal_x", pcl::PCLPointField::FLOAT32, 4);
    blob.addField ("normal_y", pcl::PCLPointField::FLOAT32, 4);
    blob.addField ("normal_z", pcl::PCLPointField::FLOAT32, 4);
  }
  const std::uint32_t label = blob.addField ("label", pcl::PCLPointField::UINT32, 4);
  const std::uint32_t fresh = blob.addField ("new", pcl::PCLPointField::UINT8, 1);
  blob.resize (result.cloud->size (), result.cloud->is_dense);
  for (std::size_t i = 0; i < result.cloud->size (); ++i) {
    const pcl::PointXYZRGBNormal& p = (*result.cloud)[i];
    blob.setPosition (i, p.x, p.y, p.z);
    if (color)
      blob.setBytes (i, rgb, &p.rgba, 4);
    if (normals) {
      const float n[3] = {p.normal_x, p.normal_y, p.normal_z};
      blob.setBytes (i, normal, n, 12);
    }
    blob.setBytes (i, label, &result.instance_ids[i], 4);
    blob.setBytes (i, fresh, &result.is_new[i], 1);
  }
  return blob.blob ();
}

} // namespace

int
main (int argc, char** argv)
{
  CLI::App cli{"Improve a scan by its symmetry (thesis ch. 2.9.2): the points of all instances "
               "of a set are merged in the urshape frame, outliers dropped by co-occurrence, the "
               "rest projected onto a common quadratic MLS surface, resampled and copied back "
               "into every instance. Points of no instance are copied unchanged.",
               kAppName};
  std::string input, symmetry_path, output, symmetry_output, mode_name = "denoise";
  double spacing = 0.0;
  bool keep_outliers = false;
  int threads = 0;
  cli.add_option ("INPUT", input, "Scan: .pcd, .ply, .xyz/.txt/.asc/.pts, .obj, .off, .stl")
      ->required ();
  cli.add_option ("-s,--symmetry", symmetry_path,
                  "symmetry.json of INPUT (with \"points\", or with labels.pcd beside it)")
      ->required ();
  cli.add_option ("-o,--output", output,
                  "The .pcd to write (binary; x y z [rgb] [normal] label new, file coordinates)")
      ->required ();
  cli.add_option ("-m,--mode", mode_name,
                  "denoise: instance points projected onto the common surface (default); "
                  "superres: every instance replaced by the resampled urshape; fill: denoise "
                  "plus new points in holes and occlusion shadows")
      ->check (CLI::IsMember ({"denoise", "superres", "fill"}));
  cli.add_option ("--spacing", spacing,
                  "Target spacing of the resampled urshape in metres (superres, fill); default: "
                  "the median spacing of the instance points (superres: of the best-sampled "
                  "instance)")
      ->check (pcl_symmetry::apps::finitePositive ());
  cli.add_option ("--output-symmetry", symmetry_output,
                  "Also write the output's symmetry set (symmetry.json with \"points\")");
  cli.add_flag ("--keep-outliers", keep_outliers,
                "Keep the points the co-occurrence test rejects (unchanged) instead of dropping "
                "them");
  pcl_symmetry::apps::addThreadsOption (cli, threads);

  return pcl_symmetry::apps::runApp (kAppName, cli, argc, argv, [&] () {
    pcl_symmetry::apps::applyThreads (threads);
    // Never overwrite an input, before any work.
    pcl_symmetry::checkNotSameFile (input, output);
    pcl_symmetry::checkNotSameFile (symmetry_path, output);
    if (!symmetry_output.empty ()) {
      pcl_symmetry::checkNotSameFile (input, symmetry_output);
      pcl_symmetry::checkNotSameFile (symmetry_path, symmetry_output);
      pcl_symmetry::checkNotSameFile (output, symmetry_output);
    }

    pcl_symmetry::apps::StageTimer timer;
    const pcl_symmetry::Scan scan = pcl_symmetry::readScan (input);
    pcl_symmetry::apps::checkScanExtent (scan, input);
    pcl_symmetry::SymmetrySet symmetry = pcl_symmetry::apps::readSymmetryForScan (symmetry_path, input, scan);
    if (symmetry.numInstances () == 0)
      throw pcl_symmetry::InputError (symmetry_path + ": no instances (nothing to reconstruct "
                                                      "from)");
    std::cout << "Input: " << input << " (" << symmetry.instance_sets.size ()
              << " instance sets, " << symmetry.numInstances () << " instances from "
              << symmetry_path << ")\nRead ";
    timer.done (scan.cloud->size ());

    const std::map<std::string, pcl_symmetry::ReconstructionMode> modes = {
        {"denoise", pcl_symmetry::ReconstructionMode::denoise},
        {"superres", pcl_symmetry::ReconstructionMode::superres},
        {"fill", pcl_symmetry::ReconstructionMode::fill}};
    pcl_symmetry::SymmetricReconstruction<pcl::PointXYZRGBNormal> reconstruction;
    reconstruction.setInputCloud (scan.cloud);
    reconstruction.setSymmetrySet (symmetry);
    reconstruction.setMode (modes.at (mode_name));
    if (spacing > 0.0)
      reconstruction.setSpacing (spacing);
    reconstruction.setKeepOutliers (keep_outliers);
    pcl_symmetry::apps::LibraryLog log;
    const pcl_symmetry::ReconstructionResult<pcl::PointXYZRGBNormal> result =
        reconstruction.reconstruct ();
    const std::string messages = log.release ();
    if (!result.success)
      throw pcl_symmetry::InputError (input + ": cannot reconstruct: " +
                                      pcl_symmetry::apps::LibraryLog::reason (messages));
    std::cerr << messages;
    std::printf ("Reconstructed (%s): %zu untouched points, %zu instance points in, %zu out "
                 "(%zu new), %zu outliers %s; spacing %.6g m (input %.6g m), support radius "
                 "%.6g m, MLS radius %.6g m ",
                 mode_name.c_str (), result.num_untouched,
                 scan.cloud->size () - result.num_untouched,
                 result.cloud->size () - result.num_untouched, result.num_new,
                 result.num_outliers, keep_outliers ? "kept" : "dropped", result.spacing,
                 result.input_spacing, result.support_radius, result.search_radius);
    std::fflush (stdout);
    timer.done (result.cloud->size ());

    const pcl::PCLPointCloud2 blob =
        toBlob (result, scan.offset, scan.has_color, scan.has_normals);
    pcl_symmetry::apps::writeBinaryPcd (output, blob);
    if (!symmetry_output.empty ())
      pcl_symmetry::writeSymmetryFile (symmetry_output, result.symmetry, true);
    std::cout << "Wrote " << output << (symmetry_output.empty () ? "" : " and " + symmetry_output)
              << " ";
    timer.done (result.cloud->size ());
    return 0;
  });
}
