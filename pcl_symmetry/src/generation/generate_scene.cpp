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

GeneratedScene
generateScene (const std::string& kind, const GenerateOptions& options)
{
  if (kind == "facade") {
    FacadeParameters parameters;
    parameters.seed = options.seed;
    parameters.num_points = options.num_points;
    if (options.noise)
      parameters.range_noise = *options.noise;
    return generateFacade (parameters);
  }
  if (kind == "relief") {
    ReliefParameters parameters;
    parameters.seed = options.seed;
    parameters.num_points = options.num_points;
    if (options.noise)
      parameters.noise = *options.noise;
    return generateRelief (parameters);
  }
  if (kind == "parts") {
    PartsParameters parameters;
    parameters.seed = options.seed;
    parameters.num_points = options.num_points;
    if (options.noise)
      parameters.noise = *options.noise;
    return generateParts (parameters);
  }
  if (kind == "none") {
    ClutterParameters parameters;
    parameters.seed = options.seed;
    parameters.num_points = options.num_points;
    if (options.noise)
      parameters.noise = *options.noise;
    return generateClutter (parameters);
  }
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
