#pragma once

#include <pcl_symmetry/common/symmetry_set.h>
#include <pcl_symmetry/exports.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstdint>
#include <string>
#include <vector>

namespace pcl_symmetry {

/** \brief A synthetic scene with a known answer: the points a scanner would see, and the true
  * symmetry set.
  *
  * Every generator (generateFacade(), generateRelief(), generateParts(), generateClutter(), or
  * generateScene() by name) returns one. The cloud is in the local frame (truth.offset is
  * zero), with the true, noise-free surface normal of every point (oriented toward the scanner
  * for the facade, outward for solids, up for reliefs). The truth has:
  *  - one InstanceSet per repeated element, named ("window_a", "glyph_b", "chair", ...), whose
  *    first instance is the reference (identity transform), the others carrying the exact
  *    transform reference -> instance (det = -1 for mirrored copies);
  *  - point_indices of every instance filled, num_input_points = cloud->size ();
  *  - producer "pcl_symmetry_generate <kind>" and parameters recording every parameter,
  *    the seed and a few derived values ("derived_*").
  *
  * \code
  * pcl_symmetry::GeneratedScene scene = pcl_symmetry::generateRelief (pcl_symmetry::ReliefParameters ());
  * std::cout << scene.cloud->size () << " points, " << scene.truth.numInstances () << " instances\n";
  * \endcode
  */
struct PCL_SYMMETRY_EXPORT GeneratedScene
{
  using Cloud = pcl::PointCloud<pcl::PointNormal>;

  /** The points with true normals. Never null. */
  Cloud::Ptr cloud{new Cloud};

  /** The ground truth. */
  SymmetrySet truth;

  /** The generator's name ("facade", "relief", "parts", "none"). */
  std::string kind;
};

/** \brief For generator implementations: finish \a scene once its cloud and instance sets
  * (ids and transforms, no points yet) are filled: set the cloud's width/height/is_dense,
  * truth.num_input_points, and every instance's point_indices from \a labels (one global
  * instance id per point, 0 = none), then check the truth with SymmetrySet::validate().
  * \throws std::logic_error when the result is invalid (a generator bug). */
PCL_SYMMETRY_EXPORT void
finalizeGeneratedScene (GeneratedScene& scene, const std::vector<std::uint32_t>& labels);

/** \brief A copy of the x y z of \a scene's cloud (the scanner output has no normals). */
PCL_SYMMETRY_EXPORT pcl::PointCloud<pcl::PointXYZ>
toXYZ (const GeneratedScene::Cloud& cloud);

} // namespace pcl_symmetry
