#include "script.h"

#include "window_input.h"

#include <pcl_symmetry/common/errors.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <sstream>

namespace pcl_symmetry {
namespace viewer {

namespace {

/** The commands and their number of arguments. */
const std::map<std::string, std::size_t> kArity{
    {"layer", 1},      {"overlay", 1},     {"reconstructed", 1}, {"camera", 1},
    {"pick", 2},       {"pick-point", 1},  {"paint", 2},         {"paint-point", 1},
    {"brush", 1},      {"colour", 1},      {"undo", 0},          {"save", 1},
    {"screenshot", 1}, {"key", 1}};

[[noreturn]] void
fail (const std::string& source, int line, const std::string& problem)
{
  throw InputError (source + ": line " + std::to_string (line) + ": " + problem);
}

bool
isIn (const std::string& word, std::initializer_list<const char*> choices)
{
  for (const char* choice : choices)
    if (word == choice)
      return true;
  return false;
}

/** A non-negative integer, whole word. */
bool
parseIndex (const std::string& word, long long& value)
{
  char rest = 0;
  return std::sscanf (word.c_str (), "%lld%c", &value, &rest) == 1 && value >= 0;
}

void
checkArguments (const ScriptCommand& c, const std::string& source)
{
  const std::string& name = c.words[0];
  const auto arg = [&] (std::size_t i) { return c.words[i]; };
  long long index = 0;
  if (name == "layer" && layerByName (arg (1)) == kNumLayers)
    fail (source, c.line, "layer: expected raw, instances, residuals or paint, got " + arg (1));
  if (name == "overlay" && !isIn (arg (1), {"keypoints", "graph", "matches"}))
    fail (source, c.line, "overlay: expected keypoints, graph or matches, got " + arg (1));
  if (name == "reconstructed" && !isIn (arg (1), {"off", "over", "beside"}))
    fail (source, c.line, "reconstructed: expected off, over or beside, got " + arg (1));
  if (name == "camera" && !isIn (arg (1), {"front", "top", "iso"}))
    fail (source, c.line, "camera: expected front, top or iso, got " + arg (1));
  if ((name == "pick" || name == "paint") &&
      !(parseIndex (arg (1), index) && parseIndex (arg (2), index)))
    fail (source, c.line, name + ": expected two pixel coordinates X Y >= 0");
  if ((name == "pick-point" || name == "paint-point") && !parseIndex (arg (1), index))
    fail (source, c.line, name + ": expected a point index >= 0, got " + arg (1));
  if (name == "brush") {
    char rest = 0;
    double radius = 0.0;
    if (std::sscanf (arg (1).c_str (), "%lf%c", &radius, &rest) != 1 ||
        !(std::isfinite (radius) && radius > 0.0))
      fail (source, c.line, "brush: expected a radius > 0 (metres), got " + arg (1));
  }
  if (name == "colour") {
    int r = -1, g = -1, b = -1;
    char rest = 0;
    if (std::sscanf (arg (1).c_str (), "%d,%d,%d%c", &r, &g, &b, &rest) != 3 || r < 0 ||
        r > 255 || g < 0 || g > 255 || b < 0 || b > 255)
      fail (source, c.line, "colour: expected R,G,B, each in 0..255, got " + arg (1));
  }
  if (name == "key" && arg (1).size () != 1)
    fail (source, c.line, "key: expected one character, got " + arg (1));
}

/** A shift + click at the pixel a pick or paint command names, through the interactor, in
  * pick or paint mode as the command says. */
void
click (const ScriptCommand& c, const std::string& source, Session& session,
       pcl::visualization::PCLVisualizer& viewer)
{
  const std::string& name = c.words[0];
  long long x = 0, y = 0;
  if (name == "pick-point" || name == "paint-point") {
    long long index = 0;
    parseIndex (c.words[1], index);
    const auto pixel = session.pixelOf (static_cast<std::size_t> (index));
    if (!pixel)
      fail (source, c.line, name + " " + c.words[1] +
                                ": the point is not shown in the picture (beyond the scan, "
                                "not finite, or outside the view)");
    x = (*pixel)[0];
    y = (*pixel)[1];
  }
  else {
    parseIndex (c.words[1], x);
    parseIndex (c.words[2], y);
  }
  const bool paint_mode = session.paint_mode;
  session.paint_mode = name.rfind ("paint", 0) == 0;
  const std::size_t before = session.clicksHandled ();
  sendShiftClick (viewer, static_cast<int> (x), static_cast<int> (y));
  session.paint_mode = paint_mode;
  if (session.clicksHandled () == before)
    fail (source, c.line, name + ": no point under pixel (" + std::to_string (x) + ", " +
                              std::to_string (y) + ")");
}

} // namespace

std::vector<ScriptCommand>
parseScript (const std::string& text, const std::string& source)
{
  std::vector<ScriptCommand> commands;
  std::istringstream lines (text);
  std::string line;
  int number = 0;
  while (std::getline (lines, line)) {
    ++number;
    std::istringstream words (line);
    ScriptCommand command;
    command.line = number;
    for (std::string word; words >> word;)
      command.words.push_back (word);
    if (command.words.empty () || command.words[0][0] == '#')
      continue;
    const auto arity = kArity.find (command.words[0]);
    if (arity == kArity.end ())
      fail (source, number, "unknown command " + command.words[0]);
    if (command.words.size () != arity->second + 1)
      fail (source, number, command.words[0] + ": expected " + std::to_string (arity->second) +
                                " argument" + (arity->second == 1 ? "" : "s") + ", got " +
                                std::to_string (command.words.size () - 1));
    checkArguments (command, source);
    commands.push_back (std::move (command));
  }
  return commands;
}

void
runScript (const std::vector<ScriptCommand>& commands, const std::string& source,
           Session& session, pcl::visualization::PCLVisualizer& viewer)
{
  for (const ScriptCommand& c : commands) {
    const std::string& name = c.words[0];
    // The clicks and keys print what their callbacks print, after the command line.
    std::cout << "> " << name << (c.words.size () > 1 ? " " + c.words[1] : "")
              << (c.words.size () > 2 ? " " + c.words[2] : "") << std::endl;
    std::string message;
    if (name == "layer")
      message = session.showLayer (layerByName (c.words[1]));
    else if (name == "overlay")
      message = session.toggleOverlay (c.words[1]);
    else if (name == "reconstructed")
      message = session.showReconstructed (c.words[1]);
    else if (name == "camera") {
      session.placeCamera (c.words[1]);
      message = "Camera " + c.words[1];
    }
    else if (name == "pick" || name == "pick-point" || name == "paint" || name == "paint-point")
      click (c, source, session, viewer);
    else if (name == "brush") {
      session.brush_radius = std::stof (c.words[1]);
      message = "Brush radius " + c.words[1] + " m";
    }
    else if (name == "colour") {
      int r = 0, g = 0, b = 0;
      std::sscanf (c.words[1].c_str (), "%d,%d,%d", &r, &g, &b);
      session.paint_colour = Rgb{{static_cast<std::uint8_t> (r), static_cast<std::uint8_t> (g),
                                  static_cast<std::uint8_t> (b)}};
      message = "Paint colour " + c.words[1];
    }
    else if (name == "undo")
      message = session.undo ();
    else if (name == "save")
      message = session.savePainted (c.words[1]);
    else if (name == "screenshot") {
      session.screenshot (c.words[1]);
      message = "Wrote " + c.words[1];
    }
    else if (name == "key")
      sendKey (viewer, c.words[1][0]);
    if (!message.empty ())
      std::cout << message << std::endl;
  }
}

} // namespace viewer
} // namespace pcl_symmetry
