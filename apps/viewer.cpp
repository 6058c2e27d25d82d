/** \file viewer.cpp  pcl_symmetry_viewer: look at a scan and at a detection result.
  *
  *   pcl_symmetry_viewer INPUT [--result DIR] [--layer raw|instances|residuals]
  *                       [--screenshot FILE.png] [--size WxH] [--point-size N]
  *                       [--background R,G,B] [--camera front|top|iso]
  *
  * Shows INPUT (anything readScan reads) in a PCLVisualizer window, coloured by one of three
  * layers: raw (the scan's own colours, else a height colour map), instances (a colour per
  * instance of the detection output in DIR, as in pcl_symmetry_detect's instances.ply, grey
  * for uncovered points) and residuals (DIR/residuals.ply as pcl_symmetry_detect wrote it;
  * nothing is recomputed). Keys 1, 2, 3 switch layers, h prints the help, and pcl_viewer's
  * camera keys work as usual.
  *
  * --screenshot is the headless switch: the scene is rendered off-screen at --size and written
  * to one PNG (atomically), then the app exits. Rendering still needs an X display: on a
  * machine without one, run it under xvfb-run. */

#include "common/app_main.h"

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/io/atomic_file.h>
#include <pcl_symmetry/io/detection_output.h>
#include <pcl_symmetry/io/detection_visuals.h>
#include <pcl_symmetry/io/scan_io.h>

#include <pcl/visualization/pcl_visualizer.h>

#include <vtkCamera.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

namespace fs = std::filesystem;

namespace {

const char* const kAppName = "pcl_symmetry_viewer";

/** The layers, in the order of their keys (1, 2, 3) and of the cloud's colour handlers. */
constexpr std::size_t kNumLayers = 3;
const std::array<std::string, kNumLayers> kLayerNames{{"raw", "instances", "residuals"}};
constexpr std::size_t kRaw = 0, kInstances = 1, kResiduals = 2;

/** The id of the one cloud the viewer shows. */
const char* const kCloudId = "scan";

constexpr double kPi = 3.14159265358979323846;

using Colours = std::vector<pcl_symmetry::Rgb>;
static_assert (sizeof (pcl_symmetry::Rgb) == 3, "Rgb must be 3 packed bytes");

/** What is shown: the finite points of the scan (local frame) and, for each layer, a colour
  * per shown point, or why the layer is not available. */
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

/** A layer's colours handed to PCLVisualizer, which switches between the colour handlers of
  * a cloud with the keys 1..9 and lists them (by field name) with the key l. */
class LayerColourHandler : public pcl::visualization::PointCloudColorHandler<pcl::PCLPointCloud2>
{
public:
  LayerColourHandler (std::string name, const Colours& colours)
    : pcl::visualization::PointCloudColorHandler<pcl::PCLPointCloud2> (
          pcl::PCLPointCloud2::ConstPtr (new pcl::PCLPointCloud2))
    , name_ (std::move (name))
    , colours_ (colours)
  {
    capable_ = true;
  }

  std::string
  getName () const override
  {
    return "LayerColourHandler";
  }

  std::string
  getFieldName () const override
  {
    return name_;
  }

  vtkSmartPointer<vtkDataArray>
  getColor () const override
  {
    auto scalars = vtkSmartPointer<vtkUnsignedCharArray>::New ();
    scalars->SetNumberOfComponents (3);
    scalars->SetNumberOfTuples (static_cast<vtkIdType> (colours_.size ()));
    if (!colours_.empty ())
      std::memcpy (scalars->GetPointer (0), colours_.data (), 3 * colours_.size ());
    return scalars;
  }

private:
  std::string name_;
  const Colours& colours_;
};

// --- Command line values ----------------------------------------------------------------------

/** Parses "WxH" (16..16384 each). */
bool
parseSize (const std::string& text, int& width, int& height)
{
  char x = 0;
  char rest = 0;
  if (std::sscanf (text.c_str (), "%d%c%d%c", &width, &x, &height, &rest) != 3 ||
      (x != 'x' && x != 'X'))
    return false;
  return width >= 16 && width <= 16384 && height >= 16 && height <= 16384;
}

/** Parses "R,G,B", each 0..255. */
bool
parseColour (const std::string& text, std::array<int, 3>& rgb)
{
  char rest = 0;
  if (std::sscanf (text.c_str (), "%d,%d,%d%c", &rgb[0], &rgb[1], &rgb[2], &rest) != 3)
    return false;
  return std::all_of (rgb.begin (), rgb.end (), [] (int c) { return c >= 0 && c <= 255; });
}

std::string
lowerCase (std::string text)
{
  for (char& c : text)
    c = static_cast<char> (std::tolower (static_cast<unsigned char> (c)));
  return text;
}

/** "1 set", "2 sets". */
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

// --- The layers -------------------------------------------------------------------------------

/** Chooses the points to show: every point with finite coordinates, in scan order. */
void
selectFinitePoints (const pcl_symmetry::Scan& scan, Scene& scene)
{
  const auto& cloud = *scan.cloud;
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
}

/** Value at fraction \a q of \a values (sorted in place). */
float
quantile (std::vector<float>& values, double q)
{
  const auto at = values.begin () + static_cast<std::ptrdiff_t> (q * (values.size () - 1));
  std::nth_element (values.begin (), at, values.end ());
  return *at;
}

/** The raw layer: the scan's colours, or, without colour, its height (z) from the 1st to the
  * 99th percentile through the residual colour map (dark blue low, dark red high). */
void
makeRawLayer (const pcl_symmetry::Scan& scan, Scene& scene)
{
  Colours& colours = scene.colours[kRaw];
  colours.reserve (scene.scan_indices.size ());
  if (scan.has_color) {
    for (const std::size_t i : scene.scan_indices) {
      const auto& p = (*scan.cloud)[i];
      colours.push_back (pcl_symmetry::Rgb{{p.r, p.g, p.b}});
    }
    scene.legend[kRaw] = "the scan's own colours";
    return;
  }
  if (scene.points->empty ())
    return;
  std::vector<float> heights;
  heights.reserve (scene.points->size ());
  for (const auto& p : *scene.points)
    heights.push_back (p.z);
  const float low = quantile (heights, 0.01);
  const float high = quantile (heights, 0.99);
  const double span = high > low ? high - low : 1.0;
  for (const auto& p : *scene.points)
    colours.push_back (pcl_symmetry::residualColour ((p.z - low) / span));
  scene.legend[kRaw] = "height colour map: z " + formatNumber (low + scan.offset.z ()) +
                       " (dark blue) to " + formatNumber (high + scan.offset.z ()) +
                       " (dark red)";
}

/** \throws pcl_symmetry::InputError unless \a result labels exactly the points of \a scan: the
  * same count, and the same coordinates up to 1e-3 of the scan's size (labels.pcd stores them
  * as float). */
void
checkResultMatchesScan (const std::string& input, const std::string& labels_path,
                        const pcl_symmetry::Scan& scan, const pcl_symmetry::DetectionOutput& result)
{
  const std::size_t scan_points = scan.cloud->size ();
  const std::size_t label_points = result.labels.size ();
  if (label_points != scan_points)
    throw pcl_symmetry::InputError (
        labels_path + ": has " + std::to_string (label_points) + " points but " + input +
        " has " + std::to_string (scan_points) + " points: the result of another cloud");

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
    const auto& l = result.labels[i];
    const Eigen::Vector3d q (l.x, l.y, l.z);
    const bool same = p.allFinite () ? q.allFinite () && (p - q).norm () <= tolerance
                                     : !q.allFinite ();
    if (!same) {
      std::ostringstream message;
      message << labels_path << ": point " << i << " is (" << q.x () << ", " << q.y () << ", "
              << q.z () << ") but in " << input << " it is (" << p.x () << ", " << p.y ()
              << ", " << p.z () << "): the result of another cloud";
      throw pcl_symmetry::InputError (message.str ());
    }
  }
}

/** The instances layer: instanceColour () of each point's instance, grey when uncovered. */
void
makeInstancesLayer (const pcl_symmetry::DetectionOutput& result, std::size_t num_scan_points,
                    Scene& scene)
{
  std::vector<pcl_symmetry::Rgb> by_point (num_scan_points, pcl_symmetry::kUncoveredColour);
  const auto& sets = result.symmetry.instance_sets;
  std::size_t covered = 0;
  for (std::size_t s = 0; s < sets.size (); ++s)
    for (std::size_t k = 0; k < sets[s].instances.size (); ++k) {
      const pcl_symmetry::Rgb colour = pcl_symmetry::instanceColour (s, k);
      for (const int index : sets[s].instances[k].point_indices) {
        by_point[static_cast<std::size_t> (index)] = colour;
        ++covered;
      }
    }
  Colours& colours = scene.colours[kInstances];
  colours.reserve (scene.scan_indices.size ());
  for (const std::size_t i : scene.scan_indices)
    colours.push_back (by_point[i]);
  scene.legend[kInstances] = "a colour per instance (" +
                             counted (result.symmetry.numInstances (), "instance") + " in " +
                             counted (sets.size (), "set") + ", " + std::to_string (covered) +
                             " of " + std::to_string (num_scan_points) +
                             " points covered), grey = no instance";
}

/** The top of the residual colour map, as pcl_symmetry_detect chose it for residuals.ply: the
  * growing's distance tolerance recorded in symmetry.json, else the 95th percentile of the
  * residuals, else 1. */
double
residualScale (const pcl_symmetry::SymmetrySet& symmetry, const std::vector<double>& residuals)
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

/** The residuals layer, from the "residual" property of \a path (residuals.ply). */
void
makeResidualsLayer (const std::string& path, const std::string& input,
                    const pcl_symmetry::SymmetrySet& symmetry, std::size_t num_scan_points,
                    Scene& scene)
{
  const pcl_symmetry::Scan residuals = pcl_symmetry::readScan (path);
  if (residuals.cloud->size () != num_scan_points)
    throw pcl_symmetry::InputError (path + ": has " + std::to_string (residuals.cloud->size ()) +
                                    " points but " + input + " has " +
                                    std::to_string (num_scan_points) +
                                    " points: the result of another cloud");
  const std::vector<double>* values = residuals.findScalarField ("residual");
  if (!values)
    throw pcl_symmetry::InputError (path + ": has no \"residual\" property");
  const double scale = residualScale (symmetry, *values);
  Colours& colours = scene.colours[kResiduals];
  colours.reserve (scene.scan_indices.size ());
  for (const std::size_t i : scene.scan_indices)
    colours.push_back (pcl_symmetry::residualColour ((*values)[i] / scale));
  scene.legend[kResiduals] = "matching residual, 0 (dark blue) to " + formatNumber (scale) +
                             " m (dark red), grey = no instance";
}

// --- The camera -------------------------------------------------------------------------------

/** Where the default view looks from: the principal axes of the shown points. The camera
  * sits on the side \a back of the axis of least variance (a facade is seen from the front),
  * \a up is the other axis closest to the vertical (+z), \a right = the view direction x up. */
struct ViewFrame
{
  Eigen::Vector3d centre = Eigen::Vector3d::Zero ();
  Eigen::Vector3d back = -Eigen::Vector3d::UnitY ();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ ();
  Eigen::Vector3d right = Eigen::Vector3d::UnitX ();
};

/** \return the component of \a v of largest magnitude is positive: \a v or -v. */
Eigen::Vector3d
largestComponentPositive (const Eigen::Vector3d& v)
{
  Eigen::Index at = 0;
  v.cwiseAbs ().maxCoeff (&at);
  return v[at] < 0.0 ? Eigen::Vector3d (-v) : v;
}

ViewFrame
viewFrame (const pcl_symmetry::Scan& scan, const Scene& scene)
{
  ViewFrame frame;
  const auto& points = *scene.points;
  if (points.empty ())
    return frame;
  for (const auto& p : points)
    frame.centre += p.getVector3fMap ().cast<double> ();
  frame.centre /= static_cast<double> (points.size ());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero ();
  for (const auto& p : points) {
    const Eigen::Vector3d d = p.getVector3fMap ().cast<double> () - frame.centre;
    covariance += d * d.transpose ();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver (covariance);
  const Eigen::Vector3d least = solver.eigenvectors ().col (0);
  const Eigen::Vector3d middle = solver.eigenvectors ().col (1);
  const Eigen::Vector3d largest = solver.eigenvectors ().col (2);

  // Up: the in-plane axis closer to the vertical, pointing up; when both are nearly
  // horizontal (the cloud lies flat and is seen from above), the middle axis, so that the
  // longest extent runs across the wide picture.
  constexpr double kSteep = 0.5;
  if (std::max (std::abs (largest.z ()), std::abs (middle.z ())) >= kSteep) {
    frame.up = std::abs (largest.z ()) >= std::abs (middle.z ()) ? largest : middle;
    if (frame.up.z () < 0.0)
      frame.up = -frame.up;
  }
  else
    frame.up = largestComponentPositive (middle);

  // The camera side: where most normals point when the scan has them; else above a flat
  // cloud; else the side from which the picture's right runs along +x (or +y), as in an
  // elevation drawing.
  frame.back = least;
  double votes = 0.0;
  if (scan.has_normals)
    for (const std::size_t i : scene.scan_indices) {
      const Eigen::Vector3d n = (*scan.cloud)[i].getNormalVector3fMap ().cast<double> ();
      if (n.allFinite ())
        votes += n.dot (least) >= 0.0 ? 1.0 : -1.0;
    }
  if (votes != 0.0)
    frame.back = votes > 0.0 ? least : Eigen::Vector3d (-least);
  else if (std::abs (least.z ()) >= 0.7)
    frame.back = least.z () >= 0.0 ? least : Eigen::Vector3d (-least);
  else {
    const Eigen::Vector3d right = (-least).cross (frame.up);
    if (largestComponentPositive (right) != right)
      frame.back = -least;
  }
  frame.right = (-frame.back).cross (frame.up).normalized ();
  return frame;
}

struct CameraPose
{
  Eigen::Vector3d position;
  Eigen::Vector3d focal_point;
  Eigen::Vector3d view_up;
  double view_angle_deg = 30.0;
};

/** A camera of kind \a kind ("front", "top", "iso") that fits every shown point in a picture
  * of aspect \a aspect (width / height), with a small margin. */
CameraPose
fitCamera (const Scene& scene, const ViewFrame& frame, const std::string& kind, double aspect)
{
  const Eigen::Vector3d vertical = Eigen::Vector3d::UnitZ ();
  Eigen::Vector3d direction = -frame.back; // camera -> focal point
  Eigen::Vector3d up = frame.up;
  if (kind == "top") {
    direction = -vertical;
    // Screen up points away from the front camera, so the front is at the bottom.
    Eigen::Vector3d away = -frame.back;
    away -= vertical * vertical.dot (away);
    if (away.norm () < 0.3) {
      away = frame.up - vertical * vertical.dot (frame.up);
      if (away.norm () < 0.3)
        away = Eigen::Vector3d::UnitY ();
    }
    up = away;
  }
  else if (kind == "iso")
    direction = -(frame.back + frame.right + frame.up);
  direction.normalize ();
  // When up is about vertical, the vertical itself: verticals stay vertical in the picture
  // (the principal axes of a facade lean a little with the ground and occluders in the scan).
  if (kind != "top" && std::abs (frame.up.z ()) >= 0.5 && std::abs (direction.z ()) < 0.9)
    up = vertical;
  up = (up - direction * direction.dot (up)).normalized ();
  const Eigen::Vector3d right = direction.cross (up);

  CameraPose pose;
  pose.view_up = up;
  const double tan_half = std::tan (0.5 * pose.view_angle_deg * kPi / 180.0) / 1.06;
  if (scene.points->empty ()) {
    pose.focal_point = frame.centre;
    pose.position = frame.centre - direction;
    return pose;
  }
  // Screen coordinates of the points relative to the centre: x right, y up, z depth.
  Eigen::Vector3d low = Eigen::Vector3d::Constant (std::numeric_limits<double>::max ());
  Eigen::Vector3d high = -low;
  for (const auto& p : *scene.points) {
    const Eigen::Vector3d d = p.getVector3fMap ().cast<double> () - frame.centre;
    const Eigen::Vector3d s (right.dot (d), up.dot (d), direction.dot (d));
    low = low.cwiseMin (s);
    high = high.cwiseMax (s);
  }
  const double cx = 0.5 * (low.x () + high.x ());
  const double cy = 0.5 * (low.y () + high.y ());
  const double size = std::max ((high - low).norm (), 1e-3);
  // The distance from the camera to the focal plane (depth 0) at which every point is inside
  // the view: a point at depth z is at distance + z from the camera.
  double distance = -low.z () + 0.05 * size;
  for (const auto& p : *scene.points) {
    const Eigen::Vector3d d = p.getVector3fMap ().cast<double> () - frame.centre;
    const double z = direction.dot (d);
    distance = std::max (distance, std::abs (right.dot (d) - cx) / (tan_half * aspect) - z);
    distance = std::max (distance, std::abs (up.dot (d) - cy) / tan_half - z);
  }
  pose.focal_point = frame.centre + right * cx + up * cy;
  pose.position = pose.focal_point - direction * distance;
  return pose;
}

// --- Rendering --------------------------------------------------------------------------------

struct ViewOptions
{
  std::size_t layer = kRaw;
  int width = 1600;
  int height = 900;
  double point_size = 2.0;
  std::array<int, 3> background{{255, 255, 255}};
  std::string camera = "front";
};

/** Adds the cloud with one colour handler per available layer (in key order), shows
  * \a options.layer and places the camera. */
void
setUpViewer (pcl::visualization::PCLVisualizer& viewer, const Scene& scene,
             const ViewFrame& frame, const ViewOptions& options)
{
  viewer.setBackgroundColor (options.background[0] / 255.0, options.background[1] / 255.0,
                             options.background[2] / 255.0);
  for (std::size_t layer = 0; layer < kNumLayers && scene.available (layer); ++layer)
    viewer.addPointCloud<pcl::PointXYZ> (
        scene.points, std::make_shared<LayerColourHandler> (kLayerNames[layer], scene.colours[layer]),
        kCloudId);
  viewer.updateColorHandlerIndex (kCloudId, static_cast<int> (options.layer));
  viewer.setPointCloudRenderingProperties (pcl::visualization::PCL_VISUALIZER_POINT_SIZE,
                                           options.point_size, kCloudId);
  const CameraPose pose = fitCamera (scene, frame, options.camera,
                                     static_cast<double> (options.width) / options.height);
  vtkRenderer* renderer = viewer.getRendererCollection ()->GetFirstRenderer ();
  vtkCamera* camera = renderer->GetActiveCamera ();
  camera->SetViewAngle (pose.view_angle_deg);
  camera->SetFocalPoint (pose.focal_point.data ());
  camera->SetPosition (pose.position.data ());
  camera->SetViewUp (pose.view_up.data ());
  renderer->ResetCameraClippingRange ();
}

/** \throws pcl_symmetry::OutputError when there is no X display to render with. */
void
requireDisplay (const std::string& what)
{
  const char* display = std::getenv ("DISPLAY");
  if (!display || !*display)
    throw pcl_symmetry::OutputError (
        what + ": no X display to render with (DISPLAY is not set); run under xvfb-run");
}

void
writeScreenshot (const std::string& path, const Scene& scene, const ViewFrame& frame,
                 const ViewOptions& options)
{
  requireDisplay (path);
  pcl::visualization::PCLVisualizer viewer (kAppName, false);
  vtkRenderWindow* window = viewer.getRenderWindow ();
  window->SetOffScreenRendering (1);
  viewer.setShowFPS (false);
  viewer.setSize (options.width, options.height);
  setUpViewer (viewer, scene, frame, options);
  window->Render ();

  auto grab = vtkSmartPointer<vtkWindowToImageFilter>::New ();
  grab->SetInput (window);
  grab->SetInputBufferTypeToRGB ();
  grab->ReadFrontBufferOff ();
  grab->Update ();
  int* size = grab->GetOutput ()->GetDimensions ();
  if (size[0] != options.width || size[1] != options.height)
    throw pcl_symmetry::OutputError (path + ": rendered " + std::to_string (size[0]) + "x" +
                                     std::to_string (size[1]) + " pixels instead of " +
                                     std::to_string (options.width) + "x" +
                                     std::to_string (options.height));
  auto writer = vtkSmartPointer<vtkPNGWriter>::New ();
  writer->SetCompressionLevel (9);
  writer->SetInputConnection (grab->GetOutputPort ());
  pcl_symmetry::writeFileAtomically (path, [&writer] (const std::string& temporary) {
    writer->SetFileName (temporary.c_str ());
    writer->Write ();
    return writer->GetErrorCode () == 0;
  });
}

void
printLayerHelp (const Scene& scene, std::size_t shown)
{
  std::cout << "| pcl_symmetry_viewer layers (keys):\n";
  for (std::size_t layer = 0; layer < kNumLayers; ++layer) {
    std::string name = kLayerNames[layer];
    name.resize (10, ' ');
    std::cout << "    " << layer + 1 << " : " << name << (layer == shown ? "* " : "  ")
              << scene.legend[layer] << "\n";
  }
  std::cout << "  (h: this help and pcl_viewer's keys; r: reset the camera; +/-: point size; "
               "j: screenshot; q: quit)"
            << std::endl;
}

void
runInteractive (const Scene& scene, const ViewFrame& frame, const ViewOptions& options)
{
  requireDisplay ("the viewer window");
  pcl::visualization::PCLVisualizer viewer (kAppName);
  viewer.setSize (options.width, options.height);
  setUpViewer (viewer, scene, frame, options);
  std::size_t shown = options.layer;
  // PCLVisualizer switches the colour handlers itself on 1..9 (and reports only the key
  // release): say what is shown, or why a layer is missing.
  viewer.registerKeyboardCallback ([&scene, &shown] (const pcl::visualization::KeyboardEvent& e) {
    if (!e.keyUp ())
      return;
    const char key = e.getKeyCode () ? static_cast<char> (e.getKeyCode ())
                                     : (e.getKeySym ().size () == 1 ? e.getKeySym ()[0] : 0);
    if (key == 'h' || key == 'H')
      printLayerHelp (scene, shown);
    else if (key >= '1' && key < static_cast<char> ('1' + kNumLayers) && !e.isCtrlPressed () &&
             !e.isAltPressed ()) {
      const std::size_t layer = static_cast<std::size_t> (key - '1');
      if (scene.available (layer)) {
        shown = layer;
        std::cout << "Layer " << kLayerNames[layer] << ": " << scene.legend[layer] << std::endl;
      }
      else
        std::cout << "Layer " << kLayerNames[layer] << " is not available: "
                  << scene.legend[layer] << std::endl;
    }
  });
  std::cout << "Showing layer " << kLayerNames[shown] << "; press h for help, 1 raw, "
            << "2 instances, 3 residuals, q to quit" << std::endl;
  viewer.spin ();
}

} // namespace

int
main (int argc, char** argv)
{
  CLI::App cli{"Show a scan and a detection result in 3D (PCLVisualizer), or render a PNG "
               "screenshot without a window. Layers: raw (the scan's colours, else a height "
               "colour map), instances (a colour per detected instance, grey for uncovered "
               "points) and residuals (DIR/residuals.ply).",
               kAppName};
  std::string input;
  std::string result_dir;
  std::string layer_name;
  std::string screenshot;
  std::string size_text = "1600x900";
  std::string background_text = "255,255,255";
  ViewOptions options;

  const CLI::Validator size_check (
      [] (std::string& text) {
        int w = 0, h = 0;
        return parseSize (text, w, h) ? std::string ()
                                      : "expected WxH, W and H in 16..16384, got " + text;
      },
      "WxH");
  const CLI::Validator colour_check (
      [] (std::string& text) {
        std::array<int, 3> rgb{};
        return parseColour (text, rgb) ? std::string ()
                                       : "expected R,G,B, each in 0..255, got " + text;
      },
      "R,G,B");
  const CLI::Validator png_check (
      [] (std::string& text) {
        const std::string extension = lowerCase (fs::path (text).extension ().string ());
        return extension == ".png" ? std::string () : "expected a .png file name, got " + text;
      },
      "FILE.png");

  cli.add_option ("INPUT", input,
                  "Scan or mesh to show: .pcd, .ply, .xyz/.txt/.asc/.pts, .obj, .off, .stl")
      ->required ();
  cli.add_option ("-r,--result", result_dir,
                  "Detection output directory of INPUT (symmetry.json, labels.pcd, and "
                  "residuals.ply for the residuals layer)");
  cli.add_option ("-l,--layer", layer_name,
                  "Layer shown first: raw, instances, residuals (default: instances with "
                  "--result, else raw)")
      ->check (CLI::IsMember ({"raw", "instances", "residuals"}));
  cli.add_option ("-s,--screenshot", screenshot,
                  "Render off-screen to this PNG and exit, without a window (needs an X "
                  "display all the same: use xvfb-run on a headless machine)")
      ->check (png_check);
  cli.add_option ("--size", size_text, "Picture or window size in pixels (default: 1600x900)")
      ->check (size_check);
  cli.add_option ("--point-size", options.point_size, "Point size in pixels (default: 2)")
      ->check (CLI::Range (1.0, 64.0));
  cli.add_option ("--background", background_text,
                  "Background colour, 0..255 each (default: 255,255,255, white)")
      ->check (colour_check);
  cli.add_option ("--camera", options.camera,
                  "front: along the cloud's axis of least variance (a facade from the front); "
                  "top: from above; iso: from the front, right and above (default: front)")
      ->check (CLI::IsMember ({"front", "top", "iso"}));
  cli.footer ("Keys in the window: 1, 2, 3 switch layers, h prints the help, and pcl_viewer's "
              "keys work (r reset camera, +/- point size, o perspective/parallel, j screenshot, "
              "q quit).");

  return pcl_symmetry::apps::runApp (kAppName, cli, argc, argv, [&] () {
    parseSize (size_text, options.width, options.height);
    parseColour (background_text, options.background);
    if (layer_name.empty ())
      layer_name = result_dir.empty () ? "raw" : "instances";
    options.layer = static_cast<std::size_t> (
        std::find (kLayerNames.begin (), kLayerNames.end (), layer_name) - kLayerNames.begin ());
    if (options.layer != kRaw && result_dir.empty ()) {
      std::cerr << kAppName << ": error: --layer " << layer_name
                << ": needs --result DIR (see --help)\n";
      return 2;
    }

    pcl_symmetry::apps::StageTimer timer;
    const pcl_symmetry::Scan scan = pcl_symmetry::readScan (input);
    std::cout << "Input: " << input << "\nRead ";
    timer.done (scan.cloud->size ());

    Scene scene;
    selectFinitePoints (scan, scene);
    if (scene.points->empty ())
      throw pcl_symmetry::InputError (input + ": no point with finite coordinates to show");
    makeRawLayer (scan, scene);
    scene.legend[kInstances] = "needs --result DIR";
    scene.legend[kResiduals] = "needs --result DIR";

    std::optional<pcl_symmetry::DetectionOutput> result;
    if (!result_dir.empty ()) {
      result = pcl_symmetry::readDetectionOutput (result_dir);
      checkResultMatchesScan (input, (fs::path (result_dir) / "labels.pcd").string (), scan,
                              *result);
      makeInstancesLayer (*result, scan.cloud->size (), scene);
      const std::string residuals_path = (fs::path (result_dir) / "residuals.ply").string ();
      std::error_code error;
      if (fs::exists (residuals_path, error))
        makeResidualsLayer (residuals_path, input, result->symmetry, scan.cloud->size (), scene);
      else if (options.layer == kResiduals)
        throw pcl_symmetry::InputError (residuals_path +
                                        ": missing (the residuals layer shows the residuals.ply "
                                        "that pcl_symmetry_detect writes)");
      else
        scene.legend[kResiduals] = residuals_path + " is missing";
      std::cout << "Result: " << result_dir << ": " << scene.legend[kInstances] << "\n";
      if (scene.available (kResiduals))
        std::cout << "Residuals: " << residuals_path << ": " << scene.legend[kResiduals] << "\n";
    }
    if (!screenshot.empty ()) {
      pcl_symmetry::checkNotSameFile (input, screenshot);
      if (!result_dir.empty ())
        for (const char* name : {"symmetry.json", "labels.pcd", "residuals.ply"})
          pcl_symmetry::checkNotSameFile ((fs::path (result_dir) / name).string (), screenshot);
    }
    const ViewFrame frame = viewFrame (scan, scene);

    if (screenshot.empty ()) {
      runInteractive (scene, frame, options);
      return 0;
    }
    writeScreenshot (screenshot, scene, frame, options);
    std::cout << "Wrote " << screenshot << " (" << options.width << "x" << options.height
              << ", layer " << kLayerNames[options.layer] << ", camera " << options.camera
              << ") ";
    timer.done (scene.points->size ());
    return 0;
  });
}
