#include "scene.h"

#include "common/symmetry_input.h"

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/io/scan_io.h>

#include <pcl/io/pcd_io.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>
#include <system_error>
#include <variant>

namespace fs = std::filesystem;

namespace pcl_symmetry {
namespace viewer {

namespace {

const std::array<std::string, kNumLayers> kLayerNames{{"raw", "instances", "residuals", "paint"}};

std::string
counted (std::size_t count, const std::string& noun)
{
  return std::to_string (count) + " " + noun + (count == 1 ? "" : "s");
}

std::string
formatNumber (double value)
{
  std::ostringstream text;
  text.precision (3);
  text << value;
  return text.str ();
}

/** Value at fraction \a q of \a values (reordered). */
float
quantile (std::vector<float>& values, double q)
{
  const auto at = values.begin () + static_cast<std::ptrdiff_t> (q * (values.size () - 1));
  std::nth_element (values.begin (), at, values.end ());
  return *at;
}

bool
fileExists (const fs::path& path)
{
  std::error_code error;
  return fs::exists (path, error);
}

/** \throws InputError unless \a labels_path (labels.pcd) holds exactly the points of the scan:
  * the same count, the same coordinates up to 1e-3 of the scan's size (labels.pcd stores
  * them as float). */
void
checkLabelsMatchScan (const std::string& input, const std::string& labels_path, const Scan& scan)
{
  pcl::PointCloud<pcl::PointXYZL> labels;
  pcl::PCDReader reader;
  if (reader.read (labels_path, labels) != 0)
    throw InputError (labels_path + ": cannot be read as a PCD file of x y z label");
  const std::size_t scan_points = scan.cloud->size ();
  if (labels.size () != scan_points)
    throw InputError (labels_path + ": has " + std::to_string (labels.size ()) + " points but " +
                      input + " has " + std::to_string (scan_points) +
                      " points: the result of another cloud");
  Eigen::Vector3d low = Eigen::Vector3d::Constant (std::numeric_limits<double>::max ());
  Eigen::Vector3d high = -low;
  for (std::size_t i = 0; i < scan_points; ++i) {
    const Eigen::Vector3d p = scan.filePoint (i);
    if (p.allFinite ()) {
      low = low.cwiseMin (p);
      high = high.cwiseMax (p);
    }
  }
  const double tolerance = low.x () <= high.x () ? 1e-3 * (high - low).norm () + 1e-6 : 1e-6;
  for (std::size_t i = 0; i < scan_points; ++i) {
    const Eigen::Vector3d p = scan.filePoint (i);
    const Eigen::Vector3d q (labels[i].x, labels[i].y, labels[i].z);
    const bool same = p.allFinite () ? q.allFinite () && (p - q).norm () <= tolerance
                                     : !q.allFinite ();
    if (!same) {
      std::ostringstream message;
      message << labels_path << ": point " << i << " is (" << q.x () << ", " << q.y () << ", "
              << q.z () << ") but in " << input << " it is (" << p.x () << ", " << p.y ()
              << ", " << p.z () << "): the result of another cloud";
      throw InputError (message.str ());
    }
  }
}

/** The top of the residual colour map, as pcl_symmetry_detect chose it for residuals.ply: the
  * growing's distance tolerance recorded in symmetry.json, else the 95th percentile of the
  * residuals, else 1. */
double
residualScale (const SymmetrySet& symmetry, const std::vector<double>& residuals)
{
  const auto recorded = symmetry.parameters.find ("growing.distance_tolerance");
  if (recorded != symmetry.parameters.end ()) {
    if (const double* value = std::get_if<double> (&recorded->second); value && *value > 0.0)
      return *value;
  }
  std::vector<float> finite;
  for (const double r : residuals)
    if (std::isfinite (r))
      finite.push_back (static_cast<float> (r));
  if (!finite.empty ()) {
    const float top = quantile (finite, 0.95);
    if (top > 0.0f)
      return top;
  }
  return 1.0;
}

void
readResiduals (const std::string& path, ViewerInput& view)
{
  const Scan residuals = readScan (path);
  if (residuals.cloud->size () != view.scan.cloud->size ())
    throw InputError (path + ": has " + std::to_string (residuals.cloud->size ()) +
                      " points but " + view.input_path + " has " +
                      std::to_string (view.scan.cloud->size ()) +
                      " points: the result of another cloud");
  const std::vector<double>* values = residuals.findScalarField ("residual");
  if (!values)
    throw InputError (path + ": has no \"residual\" property");
  view.residuals = *values;
  view.residuals_path = path;
  view.residual_scale = residualScale (*view.symmetry, view.residuals);
}

void
readFeatures (const std::string& path, ViewerInput& view)
{
  FeatureGraphFile features = readFeaturesFile (path);
  for (auto& k : features.keypoints)
    k.position -= view.scan.offset;
  for (const auto& set : view.symmetry->instance_sets)
    for (const auto& instance : set.instances)
      for (const int f : instance.feature_indices)
        if (f >= static_cast<int> (features.keypoints.size ()))
          throw InputError (view.symmetry_path + ": instance " + std::to_string (instance.id) +
                            " names keypoint " + std::to_string (f) + " but " + path +
                            " has " + std::to_string (features.keypoints.size ()) +
                            " keypoints: the files of different runs");
  view.features = std::move (features);
  view.features_path = path;
}

void
readReconstructed (const std::string& path, ViewerInput& view)
{
  const Scan cloud = readScan (path);
  view.reconstructed.reset (new pcl::PointCloud<pcl::PointXYZ>);
  const Eigen::Vector3d shift = cloud.offset - view.scan.offset;
  const std::vector<double>* is_new = cloud.findScalarField ("new");
  for (std::size_t i = 0; i < cloud.cloud->size (); ++i) {
    const auto& p = (*cloud.cloud)[i];
    if (!(std::isfinite (p.x) && std::isfinite (p.y) && std::isfinite (p.z)))
      continue;
    if (is_new)
      view.reconstructed_new.push_back ((*is_new)[i] != 0.0 ? 1 : 0);
    view.reconstructed->push_back (pcl::PointXYZ (static_cast<float> (p.x + shift.x ()),
                                                    static_cast<float> (p.y + shift.y ()),
                                                    static_cast<float> (p.z + shift.z ())));
  }
  if (view.reconstructed->empty ())
    throw InputError (path + ": no point with finite coordinates to show");
  view.reconstructed_path = path;
}

} // namespace

const std::string&
layerName (std::size_t layer)
{
  return kLayerNames.at (layer);
}

std::size_t
layerByName (const std::string& name)
{
  return static_cast<std::size_t> (std::find (kLayerNames.begin (), kLayerNames.end (), name) -
                                   kLayerNames.begin ());
}

ViewerInput
readViewerInput (const std::string& input, const std::string& symmetry_path,
                 const std::string& reconstructed_path)
{
  ViewerInput view;
  view.input_path = input;
  view.scan = readScan (input);
  if (!symmetry_path.empty ()) {
    view.symmetry_path = symmetry_path;
    view.symmetry = apps::readSymmetryForScan (symmetry_path, input, view.scan);
    view.instance_of.assign (view.scan.cloud->size (), {{-1, -1}});
    const auto& sets = view.symmetry->instance_sets;
    for (std::size_t s = 0; s < sets.size (); ++s)
      for (std::size_t k = 0; k < sets[s].instances.size (); ++k)
        for (const int index : sets[s].instances[k].point_indices)
          view.instance_of[static_cast<std::size_t> (index)] = {
              {static_cast<int> (s), static_cast<int> (k)}};

    const fs::path dir = fs::path (symmetry_path).parent_path ();
    if (fileExists (dir / "labels.pcd"))
      checkLabelsMatchScan (input, (dir / "labels.pcd").string (), view.scan);
    const fs::path residuals = dir / "residuals.ply";
    if (fileExists (residuals))
      readResiduals (residuals.string (), view);
    else
      view.missing_residuals = residuals.string () + " is missing";
    const fs::path features = dir / "features.json";
    if (fileExists (features))
      readFeatures (features.string (), view);
    else
      view.missing_features = features.string () + " is missing (pcl_symmetry_detect writes it)";
  }
  if (!reconstructed_path.empty ())
    readReconstructed (reconstructed_path, view);
  return view;
}

Scene
makeScene (const ViewerInput& input)
{
  Scene scene;
  const auto& cloud = *input.scan.cloud;
  for (std::size_t i = 0; i < cloud.size (); ++i) {
    const auto& p = cloud[i];
    if (std::isfinite (p.x) && std::isfinite (p.y) && std::isfinite (p.z)) {
      scene.points->push_back (pcl::PointXYZ (p.x, p.y, p.z));
      scene.scan_indices.push_back (i);
    }
  }
  scene.points->width = static_cast<std::uint32_t> (scene.points->size ());
  scene.points->height = 1;
  scene.points->is_dense = true;
  if (scene.points->empty ())
    throw InputError (input.input_path + ": no point with finite coordinates to show");

  // Raw: the scan's colours, else its height (z) from the 1st to the 99th percentile through
  // the residual colour map.
  Colours& raw = scene.colours[kRaw];
  raw.reserve (scene.scan_indices.size ());
  if (input.scan.has_color) {
    for (const std::size_t i : scene.scan_indices)
      raw.push_back (Rgb{{cloud[i].r, cloud[i].g, cloud[i].b}});
    scene.legend[kRaw] = "the scan's own colours";
  }
  else {
    std::vector<float> heights;
    heights.reserve (scene.points->size ());
    for (const auto& p : *scene.points)
      heights.push_back (p.z);
    const float low = quantile (heights, 0.01);
    const float high = quantile (heights, 0.99);
    const double span = high > low ? high - low : 1.0;
    for (const auto& p : *scene.points)
      raw.push_back (residualColour ((p.z - low) / span));
    scene.legend[kRaw] = "height colour map: z " + formatNumber (low + input.scan.offset.z ()) +
                         " (dark blue) to " + formatNumber (high + input.scan.offset.z ()) +
                         " (dark red)";
  }

  scene.legend[kInstances] = "needs --symmetry FILE";
  scene.legend[kResiduals] = input.missing_residuals;
  scene.legend[kPaint] = "needs --symmetry FILE";
  if (!input.symmetry)
    return scene;

  const auto& sets = input.symmetry->instance_sets;
  Colours& instances = scene.colours[kInstances];
  instances.reserve (scene.scan_indices.size ());
  std::size_t covered = 0;
  for (const std::size_t i : scene.scan_indices) {
    const auto [s, k] = input.instance_of[i];
    covered += s >= 0;
    instances.push_back (s >= 0 ? instanceColour (static_cast<std::size_t> (s),
                                                  static_cast<std::size_t> (k))
                                : kUncoveredColour);
  }
  scene.legend[kInstances] = "a colour per instance (" +
                             counted (input.symmetry->numInstances (), "instance") + " in " +
                             counted (sets.size (), "set") + ", " + std::to_string (covered) +
                             " of " + std::to_string (scene.points->size ()) +
                             " shown points covered), grey = no instance";

  if (!input.residuals.empty ()) {
    Colours& residuals = scene.colours[kResiduals];
    residuals.reserve (scene.scan_indices.size ());
    for (const std::size_t i : scene.scan_indices)
      residuals.push_back (residualColour (input.residuals[i] / input.residual_scale));
    scene.legend[kResiduals] = "matching residual, 0 (dark blue) to " +
                               formatNumber (input.residual_scale) +
                               " m (dark red), grey = no instance";
  }

  scene.colours[kPaint] = raw; // the session puts its paint base here
  scene.legend[kPaint] = "the paint strokes on the scan's colours, else on light grey (paint "
                         "mode: d)";
  return scene;
}

Colours
highlightSet (const ViewerInput& input, const Scene& scene, std::size_t set_index)
{
  constexpr Rgb kPale{{225, 225, 225}};
  Colours colours;
  colours.reserve (scene.scan_indices.size ());
  for (const std::size_t i : scene.scan_indices) {
    const auto [s, k] = input.instance_of.empty () ? std::array<int, 2>{{-1, -1}}
                                                   : input.instance_of[i];
    colours.push_back (s == static_cast<int> (set_index)
                           ? instanceColour (set_index, static_cast<std::size_t> (k))
                           : kPale);
  }
  return colours;
}

} // namespace viewer
} // namespace pcl_symmetry
