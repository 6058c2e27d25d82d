#pragma once

/** \file scene.h  What pcl_symmetry_viewer shows: the finite points of the scan and one
  * colour per point for each colour layer (raw, instances, residuals, paint), plus the
  * detection result the layers come from. */

#include <pcl_symmetry/common/symmetry_set.h>
#include <pcl_symmetry/io/detection_visuals.h>
#include <pcl_symmetry/io/feature_graph_file.h>
#include <pcl_symmetry/io/scan.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace pcl_symmetry {
namespace viewer {

using Colours = std::vector<Rgb>;

/** The colour layers, in the order of their keys (1, 2, ...). */
enum Layer : std::size_t
{
  kRaw = 0,
  kInstances,
  kResiduals,
  kPaint,
  kNumLayers
};

/** "raw", "instances", "residuals", "paint". */
const std::string&
layerName (std::size_t layer);

/** The layer called \a name, or kNumLayers. */
std::size_t
layerByName (const std::string& name);

/** Everything read from disk for one view. */
struct ViewerInput
{
  std::string input_path;
  Scan scan;
  /** The symmetry file (empty without one), its set in the scan's local frame with
    * point_indices, and per scan point the (set index, instance index) or (-1, -1). */
  std::string symmetry_path;
  std::optional<SymmetrySet> symmetry;
  std::vector<std::array<int, 2>> instance_of;
  /** residuals.ply beside the symmetry file: one residual per scan point (NaN = none). */
  std::string residuals_path;
  std::vector<double> residuals;
  double residual_scale = 1.0;
  /** features.json beside the symmetry file, in the scan's local frame. */
  std::string features_path;
  std::optional<FeatureGraphFile> features;
  /** A reconstructed cloud to show beside or over the scan (pcl_symmetry_reconstruct's
    * output), in the scan's local frame. */
  std::string reconstructed_path;
  pcl::PointCloud<pcl::PointXYZ>::Ptr reconstructed;
  /** Per reconstructed point: 1 when the reconstruction added it (its "new" field), else 0;
    * empty when the file has no such field. */
  std::vector<std::uint8_t> reconstructed_new;
  /** Why a part is missing, for the help ("needs --symmetry FILE", "... is missing"). */
  std::string missing_residuals = "needs --symmetry FILE";
  std::string missing_features = "needs --symmetry FILE";
};

/** Reads INPUT and, when given, the symmetry file and what pcl_symmetry_detect wrote beside
  * it (labels.pcd, checked point by point against INPUT; residuals.ply; features.json) and a
  * reconstructed cloud. \throws InputError naming the file that does not fit. */
ViewerInput
readViewerInput (const std::string& input, const std::string& symmetry_path,
                 const std::string& reconstructed_path);

/** The shown points (the finite points of the scan, local frame) and the colour layers. */
struct Scene
{
  pcl::PointCloud<pcl::PointXYZ>::Ptr points{new pcl::PointCloud<pcl::PointXYZ>};
  /** The scan index of each shown point. */
  std::vector<std::size_t> scan_indices;
  std::array<Colours, kNumLayers> colours;
  /** One line per layer for the help: what its colours mean, or why it is not available. */
  std::array<std::string, kNumLayers> legend;

  bool
  available (std::size_t layer) const
  {
    return !colours[layer].empty ();
  }
};

/** Builds the scene of \a input: every layer its data allows (the paint layer starts as the
  * raw layer). \throws InputError when the scan has no finite point. */
Scene
makeScene (const ViewerInput& input);

/** The instances layer with the instances of set \a set_index in their colours and every
  * other point a pale grey (the highlight of a pick). */
Colours
highlightSet (const ViewerInput& input, const Scene& scene, std::size_t set_index);

} // namespace viewer
} // namespace pcl_symmetry
