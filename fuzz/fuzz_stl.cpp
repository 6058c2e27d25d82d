/* libFuzzer harness: readScanFromMemory () on STL, ASCII and binary (detail::readStl), then makeScan ()'s
 * recentring and checks. Seeds: fuzz/corpus/stl/. */

#include "fuzz_support.h"

#include <pcl_symmetry/io/scan_io.h>

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int
LLVMFuzzerTestOneInput (const std::uint8_t* data, std::size_t size)
{
  const std::string source = "fuzz.stl";
  const std::string bytes (reinterpret_cast<const char*> (data), size);
  try
  {
    pcl_symmetry::fuzz::checkScan (pcl_symmetry::readScanFromMemory (bytes, ".stl", source));
  }
  catch (const pcl_symmetry::InputError& e)
  {
    pcl_symmetry::fuzz::checkInputError (e, source);
  }
  return (0);
}
