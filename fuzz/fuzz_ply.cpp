/* libFuzzer harness: readScan () on a .ply file: our header and ASCII body checks
 * (checkPlyFile), which must stop every file PCL's reader would crash on, then PCL's
 * reader and our field conversion (rawScanFromCloud2). PCL reads files only, so each input is
 * written to a scratch file first. Seeds: fuzz/corpus/ply/. */

#include "fuzz_support.h"

#include <pcl_symmetry/io/scan_io.h>

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int
LLVMFuzzerTestOneInput (const std::uint8_t* data, std::size_t size)
{
  static const pcl_symmetry::fuzz::ScratchFile file ("fuzz.ply");
  const std::string& path = file.write (data, size);
  try
  {
    pcl_symmetry::fuzz::checkScan (pcl_symmetry::readScan (path));
  }
  catch (const pcl_symmetry::InputError& e)
  {
    pcl_symmetry::fuzz::checkInputError (e, path);
  }
  return (0);
}
