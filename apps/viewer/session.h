#pragma once

/** \file session.h  One viewing and editing session of pcl_symmetry_viewer on a
  * PCLVisualizer: the colour layers, the overlays, picking and simultaneous painting (thesis
  * ch. 2.9.1, through SymmetryEditor). The window's keyboard and point picking callbacks call
  * handleKey () and handleClick (); a --script sends its keys and clicks through the same
  * interactor, so a script drives exactly what a user does. */

#include "camera.h"
#include "scene.h"

#include <pcl_symmetry/filters/symmetry_editor.h>

#include <pcl/visualization/pcl_visualizer.h>

#include <array>
#include <memory>
#include <optional>
#include <string>

class vtkActor;
class vtkScalarBarActor;

namespace pcl_symmetry {
namespace viewer {

/** How the window starts. */
struct ViewOptions
{
  std::size_t layer = kRaw;
  int width = 1600;
  int height = 900;
  double point_size = 2.0;
  std::array<int, 3> background{{255, 255, 255}};
  std::string camera = "front";
  /** Overlays shown from the start. */
  bool keypoints = false;
  bool graph = false;
  bool matches = false;
  /** The reconstructed cloud: "off", "over" (in place of the scan) or "beside". */
  std::string reconstructed = "off";
  /** Where the painted cloud is saved (key a). */
  std::string paint_output;
};

/** What a pick found. */
struct PickReport
{
  bool hit = false;
  /** Scan index of the picked point. */
  std::size_t scan_index = 0;
  /** Position in file coordinates. */
  Eigen::Vector3d position = Eigen::Vector3d::Zero ();
  /** -1 when the point belongs to no instance. */
  int set_index = -1;
  int instance_index = -1;
  /** The one-paragraph text printed and shown in the window. */
  std::string text;
};

class Session
{
public:
  /** Sets up \a viewer (background, the cloud, the camera of \a options). \a input and
    * \a scene must outlive the session. */
  Session (pcl::visualization::PCLVisualizer& viewer, const ViewerInput& input, Scene& scene,
           const ViewOptions& options);
  ~Session ();

  /** Shows colour layer \a layer. \return what it shows, or why it is not available. */
  std::string
  showLayer (std::size_t layer);

  std::size_t
  shownLayer () const
  {
    return layer_;
  }

  /** Toggles an overlay: "keypoints", "graph", "matches". \return what happened. */
  std::string
  toggleOverlay (const std::string& name);

  /** The reconstructed cloud "off", "over" or "beside"; "next" cycles. \return what happened. */
  std::string
  showReconstructed (const std::string& mode);

  /** The pixel (origin top left) where scan point \a scan_index is drawn, or none when it is
    * not shown or outside the picture. */
  std::optional<std::array<int, 2>>
  pixelOf (std::size_t scan_index);

  /** Reports the shown point \a shown_index: set, instance, transform to the urshape and
    * residual; highlights every instance of its set and shows the text in the window. */
  PickReport
  pick (std::size_t shown_index);

  /** A paint stroke at the shown point \a shown_index: a brush of brushRadius () on its
    * instance, carried to every instance of the set; shows the paint layer. */
  std::string
  paint (std::size_t shown_index);

  /** Takes back the last paint stroke. */
  std::string
  undo ();

  /** Saves the painted cloud (every scan point, x y z in file coordinates, r g b) to \a path
    * (.pcd or .ply) atomically. \throws OutputError, InputError (path equal to an input). */
  std::string
  savePainted (const std::string& path);

  /** Renders off-screen and writes a PNG atomically. \throws OutputError. */
  void
  screenshot (const std::string& path);

  bool paint_mode = false;
  float brush_radius = 0.0f;
  Rgb paint_colour{{230, 30, 30}};

  /** Places the camera (front, top, iso) fitted to the scene. */
  void
  placeCamera (const std::string& kind);

  /** The help of the layers, overlays and keys. */
  std::string
  help () const;

  /** What a key does in the window (the keyboard callback calls it). \return the message to
    * print, empty when the key is not ours. */
  std::string
  handleKey (char key);

  /** What a shift + click on the shown point \a shown_index does (the point picking callback
    * calls it): a paint stroke in paint mode, else a pick. \return the message to print. */
  std::string
  handleClick (std::size_t shown_index);

  /** How many clicks handleClick () has handled (a click beside every point reaches no
    * callback: a script tells so by this count). */
  std::size_t
  clicksHandled () const
  {
    return clicks_handled_;
  }

private:
  void
  applyColours (const Colours& colours);

  void
  showText (const std::string& text);

  pcl::visualization::PCLVisualizer& viewer_;
  const ViewerInput& input_;
  Scene& scene_;
  ViewOptions options_;
  ViewFrame frame_;
  std::size_t layer_ = kRaw;
  /** The colours on screen (the layer's, or a highlight). */
  Colours shown_;
  std::array<bool, 3> overlay_on_{{false, false, false}};
  std::array<bool, 3> overlay_added_{{false, false, false}};
  /** What each overlay draws: keypoints, graph edges, matched edges (set when added). */
  std::array<std::size_t, 3> overlay_items_{{0, 0, 0}};
  std::string reconstructed_ = "off";
  Colours reconstructed_colours_;
  vtkSmartPointer<vtkScalarBarActor> colour_bar_;
  bool text_added_ = false;
  std::size_t clicks_handled_ = 0;

  /** The painted copy of the scan (local frame, every scan point) and its editor. */
  pcl::PointCloud<pcl::PointXYZRGB>::Ptr painted_;
  std::unique_ptr<SymmetryEditor<pcl::PointXYZRGB>> editor_;
  /** Scan index -> shown index (-1 for a point that is not shown). */
  std::vector<int> shown_of_;
};

} // namespace viewer
} // namespace pcl_symmetry
