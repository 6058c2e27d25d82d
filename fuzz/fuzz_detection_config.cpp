/* libFuzzer harness: detectionConfigFromJson (), the --config file of pcl_symmetry_detect
 * (readDetectionConfig () reads the file and calls it). Parameters it accepts must survive a
 * round trip through detectionConfigToJson (). Seeds: fuzz/corpus/detection_config/. */

#include "fuzz_support.h"

#include <pcl_symmetry/io/detection_config.h>

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int
LLVMFuzzerTestOneInput (const std::uint8_t* data, std::size_t size)
{
  const std::string source = "config.json";
  const std::string text (reinterpret_cast<const char*> (data), size);
  pcl_symmetry::DetectionParameters parameters;
  try
  {
    parameters = pcl_symmetry::detectionConfigFromJson (text, source);
  }
  catch (const pcl_symmetry::InputError& e)
  {
    pcl_symmetry::fuzz::checkInputError (e, source);
    return (0);
  }
  const std::string written = pcl_symmetry::detectionConfigToJson (parameters);
  try
  {
    const std::string again = pcl_symmetry::detectionConfigToJson (
        pcl_symmetry::detectionConfigFromJson (written, "written"));
    if (again != written)
      pcl_symmetry::fuzz::fail ("config round trip changes the text:\n" + written + "\n" + again);
  }
  catch (const pcl_symmetry::InputError& e)
  {
    pcl_symmetry::fuzz::fail (std::string ("detectionConfigToJson wrote what "
                                           "detectionConfigFromJson refuses: ") + e.what ());
  }
  return (0);
}
