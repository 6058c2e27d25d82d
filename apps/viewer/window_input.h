#pragma once

/** \file window_input.h  The window's keyboard and mouse: PCLVisualizer's keyboard and point
  * picking callbacks wired to a Session, and the same events sent by a script through the
  * VTK interactor, so that a script's key or click takes the path a user's does. */

#include "session.h"

#include <pcl/visualization/pcl_visualizer.h>

namespace pcl_symmetry {
namespace viewer {

/** Registers the callbacks on \a viewer (which must have an interactor): a released key goes
  * to Session::handleKey, a shift + click on a point of the scan to Session::handleClick; what
  * they return is printed on stdout. */
void
connectWindowInput (pcl::visualization::PCLVisualizer& viewer, Session& session,
                    const Scene& scene);

/** Sends a shift + left click at pixel (\a x, \a y) (origin top left) to \a viewer's
  * interactor, as the mouse does. */
void
sendShiftClick (pcl::visualization::PCLVisualizer& viewer, int x, int y);

/** Sends a press and a release of \a key to \a viewer's interactor, as the keyboard does. */
void
sendKey (pcl::visualization::PCLVisualizer& viewer, char key);

} // namespace viewer
} // namespace pcl_symmetry
