#pragma once

#include <pcl_symmetry/exports.h>
#include <pcl_symmetry/generation/scene.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace pcl_symmetry {

/** \brief The knobs every scene kind shares (the options of pcl_symmetry_generate). All other
  * parameters keep the defaults of the kind's parameter struct. */
struct PCL_SYMMETRY_EXPORT GenerateOptions
{
  /** Seed (--seed). */
  std::uint32_t seed = 1;
  /** Points wanted (--points). */
  std::size_t num_points = 200000;
  /** Noise (--noise); unset: the kind's default. Its unit depends on the kind:
    *  - facade: range noise std along each ray, metres (default 0.003);
    *  - relief, none: std of the height noise as a fraction of the glyph amplitude (0);
    *  - parts: std of isotropic point noise, metres (0). */
  std::optional<double> noise;
};

/** \return the scene kinds generateScene() knows: "facade", "relief", "parts", "none". */
PCL_SYMMETRY_EXPORT std::vector<std::string>
sceneKinds ();

/** \brief Generate the scene of kind \a kind (see sceneKinds()) with the kind's default
  * parameters overridden by \a options: generateFacade(), generateRelief(), generateParts()
  * or, for "none", generateClutter().
  *
  * \code
  * pcl_symmetry::GenerateOptions options;
  * options.seed = 3;
  * options.num_points = 100000;
  * pcl_symmetry::GeneratedScene scene = pcl_symmetry::generateScene ("relief", options);
  * pcl_symmetry::writeGeneratedScene ("out/relief", scene);
  * \endcode
  * \throws ParameterError for an unknown kind (the message lists the valid ones) or a
  *         parameter out of range. */
PCL_SYMMETRY_EXPORT GeneratedScene
generateScene (const std::string& kind, const GenerateOptions& options = GenerateOptions ());

/** The paths writeGeneratedScene() wrote. */
struct PCL_SYMMETRY_EXPORT GeneratedFiles
{
  std::string scan;
  std::string symmetry;
  std::string labels;
};

/** \brief Write a scene as a scan plus its ground truth in the detection output format:
  * DIR/scan.pcd (binary; pcl::PointXYZ, or pcl::PointNormal when \a with_normals), and
  * DIR/symmetry.json + DIR/labels.pcd (writeDetectionOutput()). Every file is written
  * atomically; \a dir is created when missing.
  * \throws OutputError naming the file that could not be written. */
PCL_SYMMETRY_EXPORT GeneratedFiles
writeGeneratedScene (const std::string& dir, const GeneratedScene& scene,
                     bool with_normals = false);

} // namespace pcl_symmetry
