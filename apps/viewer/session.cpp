#include "session.h"

#include "common/file_frame_blob.h"
#include "overlays.h"

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/io/atomic_file.h>

#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>

#include <vtkCamera.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkScalarBarActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <sstream>

namespace fs = std::filesystem;

namespace pcl_symmetry {
namespace viewer {

namespace {

const char* const kCloudId = "scan";
const char* const kReconstructedId = "reconstructed";
const char* const kTextId = "pick";
/** The base colour of the paint layer for a scan without colours. */
constexpr Rgb kUnpainted{{205, 205, 205}};
const std::array<const char*, 3> kOverlayNames{{"keypoints", "graph", "matches"}};
const std::array<Rgb, 6> kPaintColours{{{{230, 30, 30}},
                                        {{30, 160, 40}},
                                        {{30, 80, 230}},
                                        {{250, 200, 0}},
                                        {{200, 40, 200}},
                                        {{20, 20, 20}}}};

vtkSmartPointer<vtkUnsignedCharArray>
toScalars (const Colours& colours)
{
  auto scalars = vtkSmartPointer<vtkUnsignedCharArray>::New ();
  scalars->SetNumberOfComponents (3);
  scalars->SetNumberOfTuples (static_cast<vtkIdType> (colours.size ()));
  if (!colours.empty ())
    std::memcpy (scalars->GetPointer (0), colours.data (), 3 * colours.size ());
  return scalars;
}

/** A layer's colours handed to PCLVisualizer (which asks for them when it (re)colours the
  * cloud, e.g. on the key 1). */
class ColoursHandler : public pcl::visualization::PointCloudColorHandler<pcl::PointXYZ>
{
public:
  ColoursHandler (const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud, std::string name,
                  const Colours& colours)
    : pcl::visualization::PointCloudColorHandler<pcl::PointXYZ> (cloud)
    , name_ (std::move (name))
    , colours_ (colours)
  {
    capable_ = true;
  }

  std::string
  getName () const override
  {
    return "ColoursHandler";
  }

  std::string
  getFieldName () const override
  {
    return name_;
  }

  vtkSmartPointer<vtkDataArray>
  getColor () const override
  {
    return toScalars (colours_);
  }

private:
  std::string name_;
  const Colours& colours_;
};

std::string
formatted (double value, int precision = 4)
{
  std::ostringstream text;
  text << std::setprecision (precision) << value;
  return text.str ();
}

std::string
vectorText (const Eigen::Vector3d& v)
{
  return "(" + formatted (v.x (), 10) + ", " + formatted (v.y (), 10) + ", " +
         formatted (v.z (), 10) + ")";
}

vtkRenderer*
rendererOf (pcl::visualization::PCLVisualizer& viewer)
{
  return viewer.getRendererCollection ()->GetFirstRenderer ();
}

/** The default brush: a tenth of the median instance's size, else 2 % of the scene's. */
float
defaultBrushRadius (const ViewerInput& input, const Scene& scene)
{
  const auto extent = [&] (const std::vector<int>& indices) {
    Eigen::Vector3f low = Eigen::Vector3f::Constant (std::numeric_limits<float>::max ());
    Eigen::Vector3f high = -low;
    for (const int i : indices) {
      const auto& p = (*input.scan.cloud)[static_cast<std::size_t> (i)];
      if (std::isfinite (p.x) && std::isfinite (p.y) && std::isfinite (p.z)) {
        low = low.cwiseMin (p.getVector3fMap ());
        high = high.cwiseMax (p.getVector3fMap ());
      }
    }
    return low.x () <= high.x () ? (high - low).norm () : 0.0f;
  };
  std::vector<float> sizes;
  if (input.symmetry)
    for (const auto& set : input.symmetry->instance_sets)
      for (const auto& instance : set.instances)
        if (const float size = extent (instance.point_indices); size > 0.0f)
          sizes.push_back (size);
  if (!sizes.empty ()) {
    std::nth_element (sizes.begin (), sizes.begin () + sizes.size () / 2, sizes.end ());
    return 0.1f * sizes[sizes.size () / 2];
  }
  Eigen::Vector3f low = Eigen::Vector3f::Constant (std::numeric_limits<float>::max ());
  Eigen::Vector3f high = -low;
  for (const auto& p : *scene.points) {
    low = low.cwiseMin (p.getVector3fMap ());
    high = high.cwiseMax (p.getVector3fMap ());
  }
  return std::max (0.02f * (high - low).norm (), 1e-3f);
}

} // namespace

Session::Session (pcl::visualization::PCLVisualizer& viewer, const ViewerInput& input,
                  Scene& scene, const ViewOptions& options)
  : viewer_ (viewer), input_ (input), scene_ (scene), options_ (options)
{
  frame_ = viewFrame (input.scan, scene);
  viewer_.setBackgroundColor (options.background[0] / 255.0, options.background[1] / 255.0,
                              options.background[2] / 255.0);
  layer_ = scene.available (options.layer) ? options.layer : kRaw;
  shown_ = scene.colours[layer_];
  viewer_.addPointCloud<pcl::PointXYZ> (
      scene.points, ColoursHandler (scene.points, "layer", shown_), kCloudId);
  viewer_.setPointCloudRenderingProperties (pcl::visualization::PCL_VISUALIZER_POINT_SIZE,
                                            options.point_size, kCloudId);

  shown_of_.assign (input.scan.cloud->size (), -1);
  for (std::size_t s = 0; s < scene.scan_indices.size (); ++s)
    shown_of_[scene.scan_indices[s]] = static_cast<int> (s);

  // The painted copy: every scan point (local frame), in the scan's colours, else light grey
  // (paint shows on it better than on the height colour map).
  painted_.reset (new pcl::PointCloud<pcl::PointXYZRGB>);
  painted_->resize (input.scan.cloud->size ());
  for (std::size_t i = 0; i < painted_->size (); ++i) {
    const auto& p = (*input.scan.cloud)[i];
    auto& q = (*painted_)[i];
    q.x = p.x;
    q.y = p.y;
    q.z = p.z;
    const Rgb c = input.scan.has_color ? Rgb{{p.r, p.g, p.b}} : kUnpainted;
    q.r = c[0];
    q.g = c[1];
    q.b = c[2];
  }
  painted_->is_dense = false;
  for (std::size_t s = 0; s < scene.colours[kPaint].size (); ++s) {
    const auto& q = (*painted_)[scene.scan_indices[s]];
    scene.colours[kPaint][s] = Rgb{{q.r, q.g, q.b}};
  }
  if (input.symmetry) {
    editor_ = std::make_unique<SymmetryEditor<pcl::PointXYZRGB>> ();
    editor_->setInputCloud (painted_);
    editor_->setSymmetrySet (*input.symmetry);
  }
  brush_radius = defaultBrushRadius (input, scene);

  placeCamera (options.camera);
  if (options.keypoints)
    toggleOverlay ("keypoints");
  if (options.graph)
    toggleOverlay ("graph");
  if (options.matches)
    toggleOverlay ("matches");
  if (options.reconstructed != "off")
    showReconstructed (options.reconstructed);
  showLayer (layer_);
}

Session::~Session () = default;

void
Session::applyColours (const Colours& colours)
{
  shown_ = colours;
  const auto found = viewer_.getCloudActorMap ()->find (kCloudId);
  if (found == viewer_.getCloudActorMap ()->end ())
    return;
  vtkPolyData* data = vtkPolyData::SafeDownCast (found->second.actor->GetMapper ()->GetInput ());
  if (!data)
    return;
  data->GetPointData ()->SetScalars (toScalars (shown_));
  data->Modified ();
}

std::string
Session::showLayer (std::size_t layer)
{
  if (layer >= kNumLayers)
    return "no such layer";
  if (!scene_.available (layer))
    return "Layer " + layerName (layer) + " is not available: " + scene_.legend[layer];
  layer_ = layer;
  applyColours (scene_.colours[layer]);
  vtkRenderer* renderer = rendererOf (viewer_);
  if (layer == kResiduals) {
    if (!colour_bar_) {
      colour_bar_ = residualColourBar (input_.residual_scale);
      const double dark = (options_.background[0] + options_.background[1] +
                           options_.background[2]) < 384 ? 0.95 : 0.1;
      colour_bar_->GetTitleTextProperty ()->SetColor (dark, dark, dark);
      colour_bar_->GetLabelTextProperty ()->SetColor (dark, dark, dark);
    }
    renderer->AddActor2D (colour_bar_);
  }
  else if (colour_bar_)
    renderer->RemoveActor2D (colour_bar_);
  return "Layer " + layerName (layer) + ": " + scene_.legend[layer];
}

std::string
Session::toggleOverlay (const std::string& name)
{
  const auto at = std::find (kOverlayNames.begin (), kOverlayNames.end (), name);
  if (at == kOverlayNames.end ())
    return "no overlay " + name + " (keypoints, graph, matches)";
  const std::size_t o = static_cast<std::size_t> (at - kOverlayNames.begin ());
  if (!input_.features)
    return "The " + name + " overlay is not available: " + input_.missing_features;
  if (!overlay_added_[o]) {
    vtkSmartPointer<vtkPolyData> data = o == 0   ? keypointCircles (input_)
                                        : o == 1 ? graphEdges (input_)
                                                 : matchedSubgraphs (input_);
    if (!data) // the matched subgraphs need the instances
      return "The " + name + " overlay is not available: no symmetry file (--symmetry FILE)";
    overlay_items_[o] = o == 0 ? input_.features->keypoints.size ()
                               : static_cast<std::size_t> (data->GetNumberOfLines ());
    viewer_.addModelFromPolyData (data, kOverlayNames[o]);
    viewer_.setShapeRenderingProperties (pcl::visualization::PCL_VISUALIZER_LINE_WIDTH,
                                         o == 2 ? 3.0 : (o == 0 ? 2.0 : 1.0), kOverlayNames[o]);
    overlay_added_[o] = true;
    overlay_on_[o] = true;
    // Picking goes to the scan's points only.
    const auto shape = viewer_.getShapeActorMap ()->find (kOverlayNames[o]);
    if (shape != viewer_.getShapeActorMap ()->end ())
      shape->second->SetPickable (0);
  }
  else {
    overlay_on_[o] = !overlay_on_[o];
    viewer_.setShapeRenderingProperties (pcl::visualization::PCL_VISUALIZER_OPACITY,
                                         overlay_on_[o] ? 1.0 : 0.0, kOverlayNames[o]);
  }
  const char* what[3] = {" keypoints)", " graph edges)", " matched edges)"};
  return "Overlay " + name + (overlay_on_[o] ? " on" : " off") + " (" +
         std::to_string (overlay_items_[o]) + what[o];
}

std::string
Session::showReconstructed (const std::string& mode)
{
  if (!input_.reconstructed)
    return "No reconstructed cloud: give --reconstructed FILE (pcl_symmetry_reconstruct's "
           "output)";
  std::string next = mode;
  if (mode == "next")
    next = reconstructed_ == "off" ? "over" : (reconstructed_ == "over" ? "beside" : "off");
  if (next != "off" && next != "over" && next != "beside")
    return "reconstructed: expected off, over, beside or next, got " + mode;
  if (!viewer_.contains (kReconstructedId)) {
    reconstructed_colours_ = reconstructedColours (input_);
    viewer_.addPointCloud<pcl::PointXYZ> (
        input_.reconstructed,
        ColoursHandler (input_.reconstructed, "reconstructed", reconstructed_colours_),
        kReconstructedId);
    viewer_.setPointCloudRenderingProperties (pcl::visualization::PCL_VISUALIZER_POINT_SIZE,
                                              options_.point_size, kReconstructedId);
    const auto actor = viewer_.getCloudActorMap ()->find (kReconstructedId);
    if (actor != viewer_.getCloudActorMap ()->end ())
      actor->second.actor->SetPickable (0);
  }
  reconstructed_ = next;
  viewer_.setPointCloudRenderingProperties (pcl::visualization::PCL_VISUALIZER_OPACITY,
                                            next == "off" ? 0.0 : 1.0, kReconstructedId);
  // Beside: shifted to the right of the scan by its width and a gap.
  Eigen::Affine3f pose = Eigen::Affine3f::Identity ();
  if (next == "beside") {
    double low = std::numeric_limits<double>::max (), high = -low;
    for (const auto& p : *scene_.points) {
      const double s = frame_.right.dot (p.getVector3fMap ().cast<double> ());
      low = std::min (low, s);
      high = std::max (high, s);
    }
    pose.translation () = (frame_.right * 1.1 * (high - low)).cast<float> ();
  }
  viewer_.updatePointCloudPose (kReconstructedId, pose);
  placeCamera (options_.camera);
  return "Reconstructed cloud " + input_.reconstructed_path + ": " + next + " (" +
         std::to_string (input_.reconstructed->size ()) +
         " points; orange = added by the reconstruction)";
}

void
Session::placeCamera (const std::string& kind)
{
  int* size = viewer_.getRenderWindow ()->GetSize ();
  const double aspect = size[1] > 0 ? static_cast<double> (size[0]) / size[1]
                                    : static_cast<double> (options_.width) / options_.height;
  CameraPose pose;
  if (reconstructed_ == "beside") {
    // Fit both clouds: the scan and the shifted reconstruction.
    Scene both;
    *both.points = *scene_.points;
    double low = std::numeric_limits<double>::max (), high = -low;
    for (const auto& p : *scene_.points) {
      const double s = frame_.right.dot (p.getVector3fMap ().cast<double> ());
      low = std::min (low, s);
      high = std::max (high, s);
    }
    const Eigen::Vector3f shift = (frame_.right * 1.1 * (high - low)).cast<float> ();
    for (const auto& p : *input_.reconstructed)
      both.points->push_back (pcl::PointXYZ (p.x + shift.x (), p.y + shift.y (), p.z + shift.z ()));
    pose = fitCamera (both, frame_, kind, aspect);
  }
  else
    pose = fitCamera (scene_, frame_, kind, aspect);
  vtkRenderer* renderer = rendererOf (viewer_);
  vtkCamera* camera = renderer->GetActiveCamera ();
  camera->SetViewAngle (pose.view_angle_deg);
  camera->SetFocalPoint (pose.focal_point.data ());
  camera->SetPosition (pose.position.data ());
  camera->SetViewUp (pose.view_up.data ());
  renderer->ResetCameraClippingRange ();
}

std::optional<std::array<int, 2>>
Session::pixelOf (std::size_t scan_index)
{
  if (scan_index >= shown_of_.size () || shown_of_[scan_index] < 0)
    return std::nullopt;
  const auto& p = (*scene_.points)[static_cast<std::size_t> (shown_of_[scan_index])];
  vtkRenderer* renderer = rendererOf (viewer_);
  viewer_.getRenderWindow ()->Render ();
  renderer->SetWorldPoint (p.x, p.y, p.z, 1.0);
  renderer->WorldToDisplay ();
  const double* display = renderer->GetDisplayPoint ();
  const int* size = viewer_.getRenderWindow ()->GetSize ();
  const int x = static_cast<int> (std::lround (display[0]));
  const int y = size[1] - 1 - static_cast<int> (std::lround (display[1]));
  if (x < 0 || y < 0 || x >= size[0] || y >= size[1])
    return std::nullopt;
  return std::array<int, 2>{{x, y}};
}

PickReport
Session::pick (std::size_t shown_index)
{
  PickReport report;
  if (shown_index >= scene_.scan_indices.size ())
    return report;
  report.hit = true;
  report.scan_index = scene_.scan_indices[shown_index];
  report.position = input_.scan.filePoint (report.scan_index);
  std::ostringstream text;
  text << "point " << report.scan_index << " at " << vectorText (report.position) << "\n";
  if (input_.symmetry) {
    const auto [s, k] = input_.instance_of[report.scan_index];
    report.set_index = s;
    report.instance_index = k;
  }
  if (report.set_index < 0) {
    text << (input_.symmetry ? "in no instance" : "no symmetry file (--symmetry FILE)");
    if (input_.symmetry)
      applyColours (scene_.colours[layer_]);
  }
  else {
    const auto& set = input_.symmetry->instance_sets[static_cast<std::size_t> (report.set_index)];
    const auto& instance = set.instances[static_cast<std::size_t> (report.instance_index)];
    text << "set " << set.id << (set.name.empty () ? "" : " (" + set.name + ")") << ", instance "
         << report.instance_index + 1 << " of " << set.instances.size () << " (id "
         << instance.id << (instance.isReflection () ? ", mirrored" : "") << ")\n";
    if (!input_.residuals.empty ()) {
      const double r = input_.residuals[report.scan_index];
      text << "residual " << (std::isfinite (r) ? formatted (r) + " m" : "none") << "\n";
    }
    const Eigen::Matrix4d to_urshape =
        input_.symmetry->toFileFrame (instance.transform).inverse ();
    text << "to the urshape (file coordinates):";
    for (int r = 0; r < 3; ++r) {
      text << "\n  [";
      for (int c = 0; c < 4; ++c)
        text << (c ? " " : "") << std::setw (9)
             << formatted (std::abs (to_urshape (r, c)) < 1e-12 ? 0.0 : to_urshape (r, c), 5);
      text << " ]";
    }
    applyColours (highlightSet (input_, scene_, static_cast<std::size_t> (report.set_index)));
  }
  report.text = text.str ();
  showText (report.text);
  return report;
}

void
Session::showText (const std::string& text)
{
  const double dark = (options_.background[0] + options_.background[1] +
                       options_.background[2]) < 384 ? 0.95 : 0.05;
  if (!text_added_) {
    viewer_.addText (text, 12, 12, 15, dark, dark, dark, kTextId);
    text_added_ = true;
  }
  else
    viewer_.updateText (text, 12, 12, 15, dark, dark, dark, kTextId);
}

std::string
Session::paint (std::size_t shown_index)
{
  if (!editor_)
    return "Painting needs --symmetry FILE: a stroke is carried to every instance of a set";
  if (shown_index >= scene_.scan_indices.size ())
    return "nothing picked";
  const std::size_t i = scene_.scan_indices[shown_index];
  const auto [s, k] = input_.instance_of[i];
  if (s < 0)
    return "point " + std::to_string (i) + " is in no instance: paint on an instance";
  const auto& set = input_.symmetry->instance_sets[static_cast<std::size_t> (s)];
  const int id = set.instances[static_cast<std::size_t> (k)].id;
  const auto& centre = (*scene_.points)[shown_index].getVector3fMap ();
  const EditResult result = editor_->paint (EditSource::instance (id),
                                            EditRegion::brush (centre, brush_radius),
                                            paint_colour[0], paint_colour[1], paint_colour[2]);
  if (!result.success)
    return "the stroke failed (see the error above)";
  std::size_t touched = 0;
  for (const auto& edit : result.instances) {
    touched += !edit.indices.empty ();
    for (const int index : edit.indices) {
      const int shown = shown_of_[static_cast<std::size_t> (index)];
      if (shown >= 0)
        scene_.colours[kPaint][static_cast<std::size_t> (shown)] = paint_colour;
    }
  }
  showLayer (kPaint);
  return "Painted " + std::to_string (result.num_changed) + " points in " +
         std::to_string (touched) + " of " + std::to_string (result.instances.size ()) +
         " instances of set " + std::to_string (set.id) + " (brush " +
         formatted (brush_radius, 3) + " m at point " + std::to_string (i) + ")";
}

std::string
Session::undo ()
{
  if (!editor_)
    return "nothing to undo";
  const EditResult result = editor_->undo ();
  if (!result.success)
    return "nothing to undo";
  for (const auto& edit : result.instances)
    for (const int index : edit.indices) {
      const int shown = shown_of_[static_cast<std::size_t> (index)];
      const auto& p = (*painted_)[static_cast<std::size_t> (index)];
      if (shown >= 0)
        scene_.colours[kPaint][static_cast<std::size_t> (shown)] = Rgb{{p.r, p.g, p.b}};
    }
  showLayer (kPaint);
  return "Undone: " + std::to_string (result.num_changed) + " points back";
}

std::string
Session::savePainted (const std::string& path)
{
  const std::string extension = [&] {
    std::string e = fs::path (path).extension ().string ();
    for (char& c : e)
      c = static_cast<char> (std::tolower (static_cast<unsigned char> (c)));
    return e;
  }();
  if (extension != ".pcd" && extension != ".ply")
    throw OutputError (path + ": expected a .pcd or .ply file name for the painted cloud");
  checkNotSameFile (input_.input_path, path);
  if (!input_.symmetry_path.empty ())
    checkNotSameFile (input_.symmetry_path, path);

  apps::FileFrameBlob blob (input_.scan.offset);
  const bool normals = input_.scan.has_normals;
  std::uint32_t normal_at = 0;
  if (normals) {
    normal_at = blob.addField ("normal_x", pcl::PCLPointField::FLOAT32, 4);
    blob.addField ("normal_y", pcl::PCLPointField::FLOAT32, 4);
    blob.addField ("normal_z", pcl::PCLPointField::FLOAT32, 4);
  }
  const std::uint32_t rgb_at = blob.addField ("rgb", pcl::PCLPointField::FLOAT32, 4);
  blob.resize (painted_->size (), input_.scan.cloud->is_dense);
  for (std::size_t i = 0; i < painted_->size (); ++i) {
    const auto& p = (*painted_)[i];
    blob.setPosition (i, p.x, p.y, p.z);
    if (normals)
      blob.setBytes (i, normal_at, (*input_.scan.cloud)[i].normal, 3 * sizeof (float));
    const std::uint32_t rgb = (static_cast<std::uint32_t> (p.r) << 16) |
                              (static_cast<std::uint32_t> (p.g) << 8) | p.b;
    blob.setBytes (i, rgb_at, &rgb, sizeof (rgb));
  }
  writeFileAtomically (path, [&] (const std::string& temporary) {
    if (extension == ".pcd") {
      pcl::PCDWriter writer;
      return writer.writeBinary (temporary, blob.blob ()) == 0;
    }
    pcl::PLYWriter writer;
    return writer.writeBinary (temporary, blob.blob ()) == 0;
  });
  return "Saved the painted cloud to " + path + " (" + std::to_string (painted_->size ()) +
         " points)";
}

void
Session::screenshot (const std::string& path)
{
  vtkRenderWindow* window = viewer_.getRenderWindow ();
  window->Render ();
  auto grab = vtkSmartPointer<vtkWindowToImageFilter>::New ();
  grab->SetInput (window);
  grab->SetInputBufferTypeToRGB ();
  grab->ReadFrontBufferOff ();
  grab->Update ();
  const int* size = grab->GetOutput ()->GetDimensions ();
  const int* expected = window->GetSize ();
  if (size[0] != expected[0] || size[1] != expected[1])
    throw OutputError (path + ": rendered " + std::to_string (size[0]) + "x" +
                       std::to_string (size[1]) + " pixels instead of " +
                       std::to_string (expected[0]) + "x" + std::to_string (expected[1]));
  auto writer = vtkSmartPointer<vtkPNGWriter>::New ();
  writer->SetCompressionLevel (9);
  writer->SetInputConnection (grab->GetOutputPort ());
  writeFileAtomically (path, [&writer] (const std::string& temporary) {
    writer->SetFileName (temporary.c_str ());
    writer->Write ();
    return writer->GetErrorCode () == 0;
  });
}

std::string
Session::help () const
{
  std::ostringstream text;
  text << "| pcl_symmetry_viewer\n  colour layers (keys):\n";
  for (std::size_t layer = 0; layer < kNumLayers; ++layer) {
    std::string name = layerName (layer);
    name.resize (10, ' ');
    text << "    " << layer + 1 << " : " << name << (layer == layer_ ? "* " : "  ")
         << (scene_.available (layer) ? "" : "(not available) ") << scene_.legend[layer] << "\n";
  }
  text << "  overlays (keys):\n";
  const std::array<char, 3> keys{{'k', 'n', 'm'}};
  const std::array<const char*, 3> what{{"keypoints as circles of their scale",
                                         "the feature graph's edges",
                                         "the matched subgraphs, in the instances' colours"}};
  for (std::size_t o = 0; o < 3; ++o)
    text << "    " << keys[o] << " : " << std::left << std::setw (10) << kOverlayNames[o]
         << (overlay_on_[o] ? "* " : "  ") << what[o]
         << (input_.features ? "" : " (not available: " + input_.missing_features + ")") << "\n";
  text << "    b : reconstructed cloud: off, over, beside ("
       << (input_.reconstructed ? reconstructed_ : "not available: needs --reconstructed FILE")
       << ")\n"
       << "  picking and painting:\n"
       << "    shift + left click : report the point's instance set, instance, transform to "
          "the urshape and residual; highlight its set\n"
       << "    d : paint mode " << (paint_mode ? "(on)" : "(off)")
       << ": shift + left click paints a brush stroke on an instance and on every instance "
          "of its set\n"
       << "    [ / ] : brush radius smaller / larger (now " << formatted (brush_radius, 3)
       << " m);  t : next paint colour;  z : undo the last stroke\n"
       << "    a : save the painted cloud to " << options_.paint_output << "\n"
       << "  pcl_viewer's keys: r reset camera, +/- point size, o perspective/parallel, "
          "j screenshot, c camera parameters, q quit";
  return text.str ();
}

std::string
Session::handleClick (std::size_t shown_index)
{
  ++clicks_handled_;
  return paint_mode ? paint (shown_index) : pick (shown_index).text;
}

std::string
Session::handleKey (char key)
{
  if (key >= '1' && key < static_cast<char> ('1' + kNumLayers))
    return showLayer (static_cast<std::size_t> (key - '1'));
  switch (key) {
  case 'h':
  case 'H':
    return help ();
  case 'k':
    return toggleOverlay ("keypoints");
  case 'n':
    return toggleOverlay ("graph");
  case 'm':
    return toggleOverlay ("matches");
  case 'b':
    return showReconstructed ("next");
  case 'd':
    paint_mode = !paint_mode;
    return std::string ("Paint mode ") + (paint_mode ? "on" : "off") +
           " (shift + left click " + (paint_mode ? "paints)" : "picks)");
  case '[':
  case ']':
    brush_radius *= key == ']' ? 1.25f : 0.8f;
    return "Brush radius " + formatted (brush_radius, 3) + " m";
  case 't': {
    const auto at = std::find (kPaintColours.begin (), kPaintColours.end (), paint_colour);
    paint_colour = (at == kPaintColours.end () || at + 1 == kPaintColours.end ())
                       ? kPaintColours.front ()
                       : *(at + 1);
    return "Paint colour " + std::to_string (paint_colour[0]) + "," +
           std::to_string (paint_colour[1]) + "," + std::to_string (paint_colour[2]);
  }
  case 'z':
    return undo ();
  case 'a':
    try {
      return savePainted (options_.paint_output);
    }
    catch (const std::exception& e) {
      return std::string ("Not saved: ") + e.what ();
    }
  default:
    return "";
  }
}

} // namespace viewer
} // namespace pcl_symmetry
