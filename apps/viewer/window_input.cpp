#include "window_input.h"

#include <vtkCommand.h>
#include <vtkPointPicker.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>

#include <iostream>
#include <string>

namespace pcl_symmetry {
namespace viewer {

void
connectWindowInput (pcl::visualization::PCLVisualizer& viewer, Session& session,
                    const Scene& scene)
{
  // PCLVisualizer's picker takes the point nearest the ray within 5 % of the window's
  // diagonal, which on a sparse scan may be a point beside the one under the cursor: a few
  // pixels (0.4 %) pick what is drawn there.
  vtkRenderWindowInteractor* interactor = viewer.getRenderWindow ()->GetInteractor ();
  if (auto* picker = vtkPointPicker::SafeDownCast (interactor->GetPicker ()))
    picker->SetTolerance (0.004);
  // PCLVisualizer reports every key twice (down and up): act on the release only.
  viewer.registerKeyboardCallback ([&session] (const pcl::visualization::KeyboardEvent& e) {
    if (!e.keyUp () || e.isCtrlPressed () || e.isAltPressed ())
      return;
    const char key = e.getKeyCode () ? static_cast<char> (e.getKeyCode ())
                                     : (e.getKeySym ().size () == 1 ? e.getKeySym ()[0] : 0);
    const std::string message = session.handleKey (key);
    if (!message.empty ())
      std::cout << message << std::endl;
  });
  viewer.registerPointPickingCallback (
      [&session, &scene] (const pcl::visualization::PointPickingEvent& e) {
        const pcl::index_t index = e.getPointIndex ();
        if (index < 0 || static_cast<std::size_t> (index) >= scene.points->size ())
          return;
        std::cout << session.handleClick (static_cast<std::size_t> (index)) << std::endl;
      });
}

void
sendShiftClick (pcl::visualization::PCLVisualizer& viewer, int x, int y)
{
  vtkRenderWindow* window = viewer.getRenderWindow ();
  vtkRenderWindowInteractor* interactor = window->GetInteractor ();
  window->Render ();
  // The interactor of a window that never ran its event loop does not know the window's
  // size: flip y with the window's own.
  const int* size = window->GetSize ();
  interactor->SetSize (size[0], size[1]);
  interactor->SetEventInformation (x, size[1] - 1 - y, 0, 1);
  interactor->InvokeEvent (vtkCommand::LeftButtonPressEvent);
  interactor->InvokeEvent (vtkCommand::LeftButtonReleaseEvent);
  interactor->SetShiftKey (0);
}

void
sendKey (pcl::visualization::PCLVisualizer& viewer, char key)
{
  vtkRenderWindowInteractor* interactor = viewer.getRenderWindow ()->GetInteractor ();
  const char keysym[2] = {key, '\0'};
  interactor->SetKeyEventInformation (0, 0, key, 1, keysym);
  // No CharEvent: VTK's character keys (e, q: exit) are not what a script means.
  interactor->InvokeEvent (vtkCommand::KeyPressEvent);
  interactor->InvokeEvent (vtkCommand::KeyReleaseEvent);
}

} // namespace viewer
} // namespace pcl_symmetry
