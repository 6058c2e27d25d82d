#include "overlays.h"

#include <vtkCellArray.h>
#include <vtkLookupTable.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <Eigen/Geometry>

#include <cmath>
#include <map>

namespace pcl_symmetry {
namespace viewer {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kCircleSegments = 24;
constexpr Rgb kNoInstance{{20, 20, 20}};
constexpr Rgb kGraphEdge{{110, 110, 130}};

/** Lines with one RGB colour per point, filled segment by segment. */
class LineBuilder
{
public:
  LineBuilder ()
  {
    colours_->SetNumberOfComponents (3);
    colours_->SetName ("colours");
  }

  vtkIdType
  addPoint (const Eigen::Vector3d& p, const Rgb& colour)
  {
    colours_->InsertNextTypedTuple (colour.data ());
    return points_->InsertNextPoint (p.data ());
  }

  void
  addSegment (vtkIdType a, vtkIdType b)
  {
    const vtkIdType ids[2] = {a, b};
    lines_->InsertNextCell (2, ids);
  }

  vtkSmartPointer<vtkPolyData>
  build ()
  {
    auto data = vtkSmartPointer<vtkPolyData>::New ();
    data->SetPoints (points_);
    data->SetLines (lines_);
    data->GetPointData ()->SetScalars (colours_);
    return data;
  }

private:
  vtkSmartPointer<vtkPoints> points_ = vtkSmartPointer<vtkPoints>::New ();
  vtkSmartPointer<vtkCellArray> lines_ = vtkSmartPointer<vtkCellArray>::New ();
  vtkSmartPointer<vtkUnsignedCharArray> colours_ = vtkSmartPointer<vtkUnsignedCharArray>::New ();
};

/** Per keypoint, the (set index, instance index) whose feature it is, or (-1, -1). */
std::vector<std::array<int, 2>>
featureOwners (const ViewerInput& input)
{
  std::vector<std::array<int, 2>> owner (input.features->keypoints.size (), {{-1, -1}});
  if (!input.symmetry)
    return owner;
  const auto& sets = input.symmetry->instance_sets;
  for (std::size_t s = 0; s < sets.size (); ++s)
    for (std::size_t k = 0; k < sets[s].instances.size (); ++k)
      for (const int f : sets[s].instances[k].feature_indices)
        if (f >= 0 && static_cast<std::size_t> (f) < owner.size ())
          owner[static_cast<std::size_t> (f)] = {{static_cast<int> (s), static_cast<int> (k)}};
  return owner;
}

/** The instance's colour at half brightness, so that lines stand out on the instances layer
  * (which colours the points in the full colour). */
Rgb
ownerColour (const std::array<int, 2>& owner)
{
  if (owner[0] < 0)
    return kNoInstance;
  Rgb colour = instanceColour (static_cast<std::size_t> (owner[0]),
                               static_cast<std::size_t> (owner[1]));
  for (auto& c : colour)
    c = static_cast<std::uint8_t> (c / 2);
  return colour;
}

Eigen::Vector3d
keypointPosition (const ViewerInput& input, int k)
{
  return input.features->keypoints[static_cast<std::size_t> (k)].position;
}

} // namespace

vtkSmartPointer<vtkPolyData>
keypointCircles (const ViewerInput& input)
{
  if (!input.features)
    return nullptr;
  const auto owner = featureOwners (input);
  LineBuilder lines;
  for (std::size_t i = 0; i < input.features->keypoints.size (); ++i) {
    const StoredKeypoint& k = input.features->keypoints[i];
    Eigen::Vector3d normal = k.normal.cast<double> ();
    if (!(normal.norm () > 0.0))
      normal = Eigen::Vector3d::UnitZ ();
    normal.normalize ();
    const Eigen::Vector3d u = normal.unitOrthogonal ();
    const Eigen::Vector3d v = normal.cross (u);
    const Rgb colour = ownerColour (owner[i]);
    const vtkIdType first = lines.addPoint (k.position + k.scale * u, colour);
    vtkIdType previous = first;
    for (int s = 1; s < kCircleSegments; ++s) {
      const double angle = 2.0 * kPi * s / kCircleSegments;
      const vtkIdType next = lines.addPoint (
          k.position + k.scale * (std::cos (angle) * u + std::sin (angle) * v), colour);
      lines.addSegment (previous, next);
      previous = next;
    }
    lines.addSegment (previous, first);
  }
  return lines.build ();
}

vtkSmartPointer<vtkPolyData>
graphEdges (const ViewerInput& input)
{
  if (!input.features)
    return nullptr;
  LineBuilder lines;
  std::map<int, vtkIdType> ids;
  const auto id_of = [&] (int k) {
    const auto found = ids.find (k);
    if (found != ids.end ())
      return found->second;
    return ids[k] = lines.addPoint (keypointPosition (input, k), kGraphEdge);
  };
  for (const auto& [a, b] : input.features->edges)
    lines.addSegment (id_of (a), id_of (b));
  return lines.build ();
}

vtkSmartPointer<vtkPolyData>
matchedSubgraphs (const ViewerInput& input)
{
  if (!input.features || !input.symmetry)
    return nullptr;
  const auto owner = featureOwners (input);
  LineBuilder lines;
  for (const auto& [a, b] : input.features->edges) {
    const auto& oa = owner[static_cast<std::size_t> (a)];
    if (oa[0] < 0 || oa != owner[static_cast<std::size_t> (b)])
      continue;
    const Rgb colour = ownerColour (oa);
    lines.addSegment (lines.addPoint (keypointPosition (input, a), colour),
                      lines.addPoint (keypointPosition (input, b), colour));
  }
  return lines.build ();
}

vtkSmartPointer<vtkScalarBarActor>
residualColourBar (double scale)
{
  constexpr int kEntries = 256;
  auto table = vtkSmartPointer<vtkLookupTable>::New ();
  table->SetNumberOfTableValues (kEntries);
  table->SetRange (0.0, scale);
  for (int i = 0; i < kEntries; ++i) {
    const Rgb c = residualColour (static_cast<double> (i) / (kEntries - 1));
    table->SetTableValue (i, c[0] / 255.0, c[1] / 255.0, c[2] / 255.0, 1.0);
  }
  table->Build ();
  auto bar = vtkSmartPointer<vtkScalarBarActor>::New ();
  bar->SetLookupTable (table);
  bar->SetTitle ("residual (m)");
  bar->SetNumberOfLabels (5);
  bar->SetLabelFormat ("%.3g");
  bar->SetPosition (0.9, 0.1);
  bar->SetWidth (0.08);
  bar->SetHeight (0.8);
  for (vtkTextProperty* text : {bar->GetTitleTextProperty (), bar->GetLabelTextProperty ()}) {
    text->SetColor (0.1, 0.1, 0.1);
    text->SetShadow (0);
    text->SetItalic (0);
    text->SetBold (0);
  }
  return bar;
}

Colours
reconstructedColours (const ViewerInput& input)
{
  constexpr Rgb kKept{{70, 110, 170}};
  constexpr Rgb kNew{{240, 140, 20}};
  Colours colours (input.reconstructed ? input.reconstructed->size () : 0, kKept);
  for (std::size_t i = 0; i < input.reconstructed_new.size () && i < colours.size (); ++i)
    if (input.reconstructed_new[i])
      colours[i] = kNew;
  return colours;
}

} // namespace viewer
} // namespace pcl_symmetry
