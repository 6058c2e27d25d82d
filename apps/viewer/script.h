#pragma once

/** \file script.h  The commands of pcl_symmetry_viewer --script: what a user does with keys
  * and the mouse, one command per line. Clicks and keys are sent through the window's VTK
  * interactor (window_input.h) to the same callbacks a user's reach, so that tests and
  * scripts drive the viewer as a user does.
  *
  *   layer raw|instances|residuals|paint     overlay keypoints|graph|matches
  *   reconstructed off|over|beside           camera front|top|iso
  *   pick X Y          shift-click at pixel (X, Y), origin top left, as in the screenshot
  *   pick-point I      shift-click where scan point I is drawn
  *   paint X Y         a paint stroke at pixel (X, Y)  (paint mode and a shift-click)
  *   paint-point I     a paint stroke where scan point I is drawn
  *   brush R           brush radius R metres (> 0)    colour R,G,B   paint colour 0..255
  *   undo              save FILE.pcd|FILE.ply        screenshot FILE.png
  *   key C             the key C, as pressed in the window
  *
  * Blank lines and lines starting with # are skipped. */

#include "session.h"

#include <pcl/visualization/pcl_visualizer.h>

#include <string>
#include <vector>

namespace pcl_symmetry {
namespace viewer {

/** One command: its line number in the script, its words. */
struct ScriptCommand
{
  int line = 0;
  std::vector<std::string> words;
};

/** Parses a script (the file's text; \a source names it in errors) and checks every command
  * and its arguments before anything runs.
  * \throws InputError "<source>: line N: <problem>". */
std::vector<ScriptCommand>
parseScript (const std::string& text, const std::string& source);

/** Runs \a commands in order on \a session, shown in \a viewer (with an interactor whose
  * callbacks connectWindowInput () set), printing one line (or paragraph) per command to
  * stdout. \throws InputError when a command cannot be carried out (a click beside every
  * point, a point index beyond the scan), OutputError when a file cannot be written. */
void
runScript (const std::vector<ScriptCommand>& commands, const std::string& source,
           Session& session, pcl::visualization::PCLVisualizer& viewer);

} // namespace viewer
} // namespace pcl_symmetry
