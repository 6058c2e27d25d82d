// A program outside the source tree that uses the installed libraries (pcl_symmetry and
// pcl_symmetry_filters).
#include <pcl_symmetry/filters/psym_format.h>
#include <pcl_symmetry/io/symmetry_json.h>
#include <pcl_symmetry/version.h>

#include <iostream>

int
main ()
{
  pcl_symmetry::SymmetrySet symmetry;
  symmetry.instance_sets.push_back ({1, "demo", {pcl_symmetry::Instance ()}});
  symmetry.instance_sets[0].instances[0].id = 1;
  const pcl_symmetry::SymmetrySet read =
      pcl_symmetry::symmetryFromJson (pcl_symmetry::symmetryToJson (symmetry));
  // An empty .psym round trip through the filters library.
  const pcl_symmetry::PsymData restored = pcl_symmetry::decodePsym (pcl_symmetry::encodePsym ({}));
  std::cout << "pcl_symmetry " << PCL_SYMMETRY_VERSION_STRING << ": " << read.numInstances ()
            << " instance, " << restored.uncovered_xyz.size () / 3 << " uncovered points\n";
  return read.numInstances () == 1 ? 0 : 1;
}
