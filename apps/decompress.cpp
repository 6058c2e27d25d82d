/** \file decompress.cpp  pcl_symmetry_decompress: restore a cloud from a .psym file.
  *
  *   pcl_symmetry_decompress IN.psym --output OUT.pcd [--symmetry OUT.json]
  *
  * writes OUT.pcd (binary) atomically: x y z in file coordinates (float32, or float64 when the
  * file has a non-zero offset, so georeferenced clouds stay exact), rgb when the file has
  * colour, and label = the global id of the instance a point came from (0: uncovered, stored
  * verbatim), as in labels.pcd. --symmetry also writes the restored symmetry set, with the
  * point indices of OUT.pcd ("points"). */

#include "common/app_main.h"
#include "common/file_frame_blob.h"

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/filters/psym_format.h>
#include <pcl_symmetry/filters/symmetry_compressor.h>
#include <pcl_symmetry/io/atomic_file.h>
#include <pcl_symmetry/io/symmetry_json.h>

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>

#include <cstring>
#include <iostream>
#include <string>

namespace {

const char* const kAppName = "pcl_symmetry_decompress";

/** \a restored as a binary PCD blob in file coordinates (see the file comment). */
pcl::PCLPointCloud2
toBlob (const pcl_symmetry::DecompressionResult<pcl::PointXYZRGBL>& restored, bool color)
{
  pcl_symmetry::apps::FileFrameBlob blob (restored.symmetry.offset);
  const std::uint32_t rgb = color ? blob.addField ("rgb", pcl::PCLPointField::FLOAT32, 4) : 0;
  const std::uint32_t label = blob.addField ("label", pcl::PCLPointField::UINT32, 4);
  blob.resize (restored.cloud->size (), restored.cloud->is_dense);
  for (std::size_t i = 0; i < restored.cloud->size (); ++i) {
    const pcl::PointXYZRGBL& p = (*restored.cloud)[i];
    blob.setPosition (i, p.x, p.y, p.z);
    if (color)
      blob.setBytes (i, rgb, &p.rgba, 4);
    const std::uint32_t id = restored.instance_ids[i];
    blob.setBytes (i, label, &id, 4);
  }
  return blob.blob ();
}

} // namespace

int
main (int argc, char** argv)
{
  CLI::App cli{"Restore a point cloud from a .psym file (pcl_symmetry_compress, "
               "docs/psym_format.md): covered regions as each instance's transformed urshape, "
               "uncovered points bit-identical, and a label per point naming its instance.",
               kAppName};
  std::string input, output, symmetry_output;
  cli.add_option ("INPUT", input, "The .psym file")->required ();
  cli.add_option ("-o,--output", output,
                  "The .pcd to write (binary; x y z [rgb] label, file coordinates)")
      ->required ();
  cli.add_option ("--symmetry", symmetry_output,
                  "Also write the restored symmetry set (symmetry.json with \"points\")");

  return pcl_symmetry::apps::runApp (kAppName, cli, argc, argv, [&] () {
    pcl_symmetry::checkNotSameFile (input, output);
    if (!symmetry_output.empty ()) {
      pcl_symmetry::checkNotSameFile (input, symmetry_output);
      pcl_symmetry::checkNotSameFile (output, symmetry_output);
    }
    pcl_symmetry::apps::StageTimer timer;
    const pcl_symmetry::PsymData data = pcl_symmetry::readPsymFile (input);
    std::cout << "Input: " << input << " (" << data.urshapes.size () << " urshapes, "
              << data.instances.size () << " instances, " << data.numUncovered ()
              << " uncovered points" << (data.has_color ? ", with colour" : "") << ")\nRead ";
    timer.done (data.numUncovered ());

    pcl_symmetry::apps::LibraryLog log;
    const pcl_symmetry::DecompressionResult<pcl::PointXYZRGBL> restored =
        pcl_symmetry::SymmetryCompressor<pcl::PointXYZRGBL>::decompress (data);
    const std::string messages = log.release ();
    if (!restored.success)
      throw pcl_symmetry::InputError (input + ": inconsistent content: " +
                                      pcl_symmetry::apps::LibraryLog::reason (messages));
    std::cerr << messages;
    std::cout << "Decompressed: " << restored.num_uncovered << " uncovered + "
              << restored.cloud->size () - restored.num_uncovered << " restored points ";
    timer.done (restored.cloud->size ());

    const pcl::PCLPointCloud2 blob = toBlob (restored, data.has_color);
    pcl_symmetry::apps::writeBinaryPcd (output, blob);
    if (!symmetry_output.empty ())
      pcl_symmetry::writeSymmetryFile (symmetry_output, restored.symmetry, true);
    std::cout << "Wrote " << output << (symmetry_output.empty () ? "" : " and " + symmetry_output)
              << " ";
    timer.done (restored.cloud->size ());
    return 0;
  });
}
