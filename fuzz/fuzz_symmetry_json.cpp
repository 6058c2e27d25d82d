/* libFuzzer harness: symmetryFromJson (), the symmetry.json reader (readSymmetryFile () reads
 * the file and calls it). What it accepts, written back with symmetryToJson (), must read
 * again (not bit for bit: transforms go through the offset in double precision).
 * Seeds: fuzz/corpus/symmetry_json/. */

#include "fuzz_support.h"

#include <pcl_symmetry/io/symmetry_json.h>

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int
LLVMFuzzerTestOneInput (const std::uint8_t* data, std::size_t size)
{
  const std::string source = "fuzz.json";
  const std::string text (reinterpret_cast<const char*> (data), size);
  pcl_symmetry::SymmetrySet symmetry;
  try
  {
    symmetry = pcl_symmetry::symmetryFromJson (text, source);
  }
  catch (const pcl_symmetry::InputError& e)
  {
    pcl_symmetry::fuzz::checkInputError (e, source);
    return (0);
  }
  // "points" are written back when the file listed them for every instance that has points.
  bool with_points = true;
  for (const auto& set : symmetry.instance_sets)
    for (const auto& instance : set.instances)
      with_points = with_points && (!instance.point_indices.empty () || instance.num_points == 0);
  const std::string written = pcl_symmetry::symmetryToJson (symmetry, with_points);
  try
  {
    pcl_symmetry::symmetryFromJson (written, "written");
  }
  catch (const pcl_symmetry::InputError& e)
  {
    pcl_symmetry::fuzz::fail (std::string ("symmetryToJson wrote what symmetryFromJson "
                                           "refuses: ") + e.what ());
  }
  return (0);
}
