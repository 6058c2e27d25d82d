#pragma once

/** \file overlays.h  The geometry pcl_symmetry_viewer draws over the cloud: keypoints as
  * circles of their scale, the feature graph's edges, the matched subgraphs, the residual
  * colour bar. Each is one VTK object, built once and toggled. */

#include "scene.h"

#include <vtkPolyData.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>

namespace pcl_symmetry {
namespace viewer {

/** Every keypoint of \a input.features as a circle of radius eps(k) (its scale) in the plane
  * normal to its normal, in the colour of the instance whose feature it is (instanceColour ()
  * at half brightness), near-black when it belongs to none. Lines with RGB point colours; nullptr without features. */
vtkSmartPointer<vtkPolyData>
keypointCircles (const ViewerInput& input);

/** The feature graph's edges as grey lines; nullptr without features. */
vtkSmartPointer<vtkPolyData>
graphEdges (const ViewerInput& input);

/** The matched subgraphs: every graph edge whose two keypoints are features of the same
  * instance, in that instance's colour at half brightness; nullptr without features or symmetry. */
vtkSmartPointer<vtkPolyData>
matchedSubgraphs (const ViewerInput& input);

/** A colour bar of the residual colour map from 0 to \a scale metres. */
vtkSmartPointer<vtkScalarBarActor>
residualColourBar (double scale);

/** The colours of the reconstructed cloud: kept points steel blue, points the reconstruction
  * added orange (its "new" field), all steel blue without that field. */
Colours
reconstructedColours (const ViewerInput& input);

} // namespace viewer
} // namespace pcl_symmetry
