#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/generation/clutter_generator.h>
#include <pcl_symmetry/generation/facade_generator.h>
#include <pcl_symmetry/generation/generate_scene.h>
#include <pcl_symmetry/generation/parts_generator.h>
#include <pcl_symmetry/generation/relief_generator.h>
#include <pcl_symmetry/io/atomic_file.h>
#include <pcl_symmetry/io/detection_output.h>

#include <pcl/io/pcd_io.h>

#include <filesystem>

namespace pcl_symmetry {

std::vector<std::string>
sceneKinds ()
{
  return {"facade", "relief", "parts", "none"};
}

namespace {

/** Copy the shared options into a kind's parameter struct (its noise member is \a noise)
  * and run its generator. */
template <typename Parameters>
GeneratedScene
run (const GenerateOptions& options, double Parameters::*noise,
     GeneratedScene (*generate) (const Parameters&))
{
  Parameters parameters;
  parameters.seed = options.seed;
  parameters.num_points = options.num_points;
  if (options.noise)
    parameters.*noise = *options.noise;
  return generate (parameters);
}

} // namespace

GeneratedScene
generateScene (const std::string& kind, const GenerateOptions& options)
{
  if (kind == "facade")
    return run (options, &FacadeParameters::range_noise, &generateFacade);
  if (kind == "relief")
    return run (options, &ReliefParameters::noise, &generateRelief);
  if (kind == "parts")
    return run (options, &PartsParameters::noise, &generateParts);
  if (kind == "none")
    return run (options, &ClutterParameters::noise, &generateClutter);
  std::string valid;
  for (const std::string& name : sceneKinds ())
    valid += (valid.empty () ? "" : ", ") + name;
  throw ParameterError ("generateScene: unknown scene kind \"" + kind + "\" (valid: " + valid + ")");
}

GeneratedFiles
writeGeneratedScene (const std::string& dir, const GeneratedScene& scene, bool with_normals)
{
  prepareOutputDirectory (dir);
  const std::filesystem::path base (dir);
  GeneratedFiles files;
  files.scan = (base / "scan.pcd").string ();
  files.symmetry = (base / "symmetry.json").string ();
  files.labels = (base / "labels.pcd").string ();

  const pcl::PointCloud<pcl::PointXYZ> xyz = toXYZ (*scene.cloud);
  writeFileAtomically (files.scan, [&] (const std::string& temporary) {
    pcl::PCDWriter writer;
    if (with_normals)
      return writer.writeBinary (temporary, *scene.cloud) == 0;
    return writer.writeBinary (temporary, xyz) == 0;
  });
  writeDetectionOutput (dir, xyz, scene.truth);
  return files;
}

} // namespace pcl_symmetry
