#include <pcl_symmetry/common/errors.h>
#include "parameter_checks.h"
#include <pcl_symmetry/generation/facade_generator.h>
#include <pcl_symmetry/generation/random_stream.h>
#include <pcl_symmetry/generation/ray_caster.h>

#include <pcl/console/print.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace pcl_symmetry {

namespace {

// Random streams (see makeRandomStream): one per kind of randomness.
constexpr std::uint32_t kStreamNoise = 1;
constexpr std::uint32_t kStreamTree = 2;

// Fixed details of the elements (metres), documented in docs/generators.md.
constexpr double kDoorWidth = 1.4;
constexpr double kDoorHeight = 2.6;
constexpr double kDoorDepth = 0.25;
constexpr double kMaxRange = 500.0;
constexpr std::size_t kPilotRays = 65536;

using generation_detail::kPi;
using generation_detail::text;
const generation_detail::ParameterFailure fail ("FacadeParameters");

/** Where an element's local frame sits: world = origin + (mirrored ? (-x, y, z) : (x, y, z)).
  * Local frame of a window or door: x across the opening (0 at its centre), y into the wall
  * (0 at the wall face), z up (0 at the bottom of the opening). */
struct Placement
{
  Eigen::Vector3d origin = Eigen::Vector3d::Zero ();
  bool mirrored = false;

  Eigen::Vector3d
  apply (const Eigen::Vector3d& local) const
  {
    return origin + Eigen::Vector3d (mirrored ? -local.x () : local.x (), local.y (), local.z ());
  }

  /** The 4x4 local -> world matrix. */
  Eigen::Matrix4d
  matrix () const
  {
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity ();
    if (mirrored)
      m (0, 0) = -1.0;
    m.block<3, 1> (0, 3) = origin;
    return m;
  }
};

/** Adds element geometry given in an element's local frame. */
class ElementBuilder
{
public:
  ElementBuilder (RayCaster& caster, const Placement& placement, int label)
    : caster_ (caster), placement_ (placement), label_ (label)
  {}

  void
  box (const Eigen::Vector3d& a, const Eigen::Vector3d& b) const
  {
    const Eigen::Vector3d p = placement_.apply (a);
    const Eigen::Vector3d q = placement_.apply (b);
    caster_.addBox (p.cwiseMin (q), p.cwiseMax (q), label_);
  }

  void
  rectangle (int axis, const Eigen::Vector3d& a, const Eigen::Vector3d& b) const
  {
    const Eigen::Vector3d p = placement_.apply (a);
    const Eigen::Vector3d q = placement_.apply (b);
    caster_.addRectangle (axis, p.cwiseMin (q), p.cwiseMax (q), label_);
  }

  /** The reveal of an opening w x h, depth d: left, right and top recess walls (the bottom is
    * covered by the sill or the ground). */
  void
  reveal (double w, double h, double d) const
  {
    rectangle (0, Eigen::Vector3d (-w / 2, 0, 0), Eigen::Vector3d (-w / 2, d, h));
    rectangle (0, Eigen::Vector3d (w / 2, 0, 0), Eigen::Vector3d (w / 2, d, h));
    rectangle (2, Eigen::Vector3d (-w / 2, 0, h), Eigen::Vector3d (w / 2, d, h));
  }

  /** A rectangular frame of profile width fw and depth fd, front face at depth r. */
  void
  frame (double w, double h, double r, double fw, double fd) const
  {
    box (Eigen::Vector3d (-w / 2, r, 0), Eigen::Vector3d (-w / 2 + fw, r + fd, h));
    box (Eigen::Vector3d (w / 2 - fw, r, 0), Eigen::Vector3d (w / 2, r + fd, h));
    box (Eigen::Vector3d (-w / 2 + fw, r, 0), Eigen::Vector3d (w / 2 - fw, r + fd, fw));
    box (Eigen::Vector3d (-w / 2 + fw, r, h - fw), Eigen::Vector3d (w / 2 - fw, r + fd, h));
  }

private:
  RayCaster& caster_;
  Placement placement_;
  int label_;
};

/** Type A: reveal, frame, central mullion, transom, sill, head moulding. Mirror symmetric. */
void
addWindowA (RayCaster& caster, const Placement& placement, int label,
            const FacadeParameters& p)
{
  const double w = p.window_a_width;
  const double h = p.window_a_height;
  const double r = p.reveal_depth;
  const double fw = 0.07;
  ElementBuilder element (caster, placement, label);
  element.reveal (w, h, r);
  element.frame (w, h, r, fw, 0.07);
  element.box (Eigen::Vector3d (-0.03, r, fw), Eigen::Vector3d (0.03, r + 0.05, h - fw));
  const double transom = 0.62 * h;
  element.box (Eigen::Vector3d (-w / 2 + fw, r, transom),
               Eigen::Vector3d (w / 2 - fw, r + 0.05, transom + 0.06));
  element.box (Eigen::Vector3d (-w / 2 - 0.05, -0.06, -0.06), Eigen::Vector3d (w / 2 + 0.05, r, 0));
  element.box (Eigen::Vector3d (-w / 2 - 0.12, -0.08, h + 0.08),
               Eigen::Vector3d (w / 2 + 0.12, 0, h + 0.22));
}

/** Type B: shop window with a narrow solid panel (and letter box) on its left (local -x)
  * side, a mullion, a transom over the glazed part, sill and lintel. Not mirror symmetric. */
void
addWindowB (RayCaster& caster, const Placement& placement, int label,
            const FacadeParameters& p)
{
  const double w = p.window_b_width;
  const double h = p.window_b_height;
  const double r = p.reveal_depth;
  const double fw = 0.08;
  const double panel = 0.7;
  const double left = -w / 2 + fw;
  ElementBuilder element (caster, placement, label);
  element.reveal (w, h, r);
  element.frame (w, h, r, fw, 0.08);
  element.box (Eigen::Vector3d (left, r + 0.03, fw), Eigen::Vector3d (left + panel, r + 0.08, h - fw));
  element.box (Eigen::Vector3d (left + 0.2, r, 1.0), Eigen::Vector3d (left + 0.5, r + 0.03, 1.06));
  element.box (Eigen::Vector3d (left + panel, r, fw),
               Eigen::Vector3d (left + panel + 0.08, r + 0.08, h - fw));
  element.box (Eigen::Vector3d (left + panel + 0.08, r, h - 0.55),
               Eigen::Vector3d (w / 2 - fw, r + 0.06, h - 0.49));
  element.box (Eigen::Vector3d (-w / 2 - 0.06, -0.07, -0.07), Eigen::Vector3d (w / 2 + 0.06, r, 0));
  element.box (Eigen::Vector3d (-w / 2 - 0.1, -0.05, h + 0.05),
               Eigen::Vector3d (w / 2 + 0.1, 0, h + 0.3));
}

/** The door (label 0): reveal, leaf with four panels and a handle, a step. */
void
addDoor (RayCaster& caster, const Placement& placement)
{
  const double w = kDoorWidth;
  const double h = kDoorHeight;
  const double d = kDoorDepth;
  ElementBuilder element (caster, placement, 0);
  element.reveal (w, h, d);
  element.rectangle (1, Eigen::Vector3d (-w / 2, d, 0), Eigen::Vector3d (w / 2, d, h));
  for (double side : {-1.0, 1.0}) {
    const double x0 = side < 0 ? -0.58 : 0.08;
    const double x1 = side < 0 ? -0.08 : 0.58;
    element.box (Eigen::Vector3d (x0, d - 0.03, 0.25), Eigen::Vector3d (x1, d, 1.2));
    element.box (Eigen::Vector3d (x0, d - 0.03, 1.4), Eigen::Vector3d (x1, d, 2.4));
  }
  element.box (Eigen::Vector3d (0.48, d - 0.07, 1.0), Eigen::Vector3d (0.54, d - 0.03, 1.06));
  element.box (Eigen::Vector3d (-w / 2 - 0.2, -0.35, 0), Eigen::Vector3d (w / 2 + 0.2, 0, 0.16));
}

struct Rect2
{
  double x0, x1, z0, z1;
  int label;

  bool
  contains (double x, double z) const
  {
    return x > x0 && x < x1 && z > z0 && z < z1;
  }

  bool
  overlaps (const Rect2& other) const
  {
    return x0 < other.x1 && other.x0 < x1 && z0 < other.z1 && other.z0 < z1;
  }
};

/** The wall face y = 0 over [0, width] x [0, height] minus the openings, as rectangles; cells
  * inside a margin rectangle get its label. */
void
addWall (RayCaster& caster, double width, double height, const std::vector<Rect2>& openings,
         const std::vector<Rect2>& margins)
{
  std::vector<double> xs{0.0, width};
  std::vector<double> zs{0.0, height};
  for (const auto* list : {&openings, &margins})
    for (const Rect2& rect : *list) {
      xs.insert (xs.end (), {rect.x0, rect.x1});
      zs.insert (zs.end (), {rect.z0, rect.z1});
    }
  for (auto* coordinates : {&xs, &zs}) {
    std::sort (coordinates->begin (), coordinates->end ());
    coordinates->erase (std::unique (coordinates->begin (), coordinates->end ()),
                        coordinates->end ());
  }
  for (std::size_t j = 0; j + 1 < zs.size (); ++j) {
    const double zc = 0.5 * (zs[j] + zs[j + 1]);
    int run_label = -1;
    double run_start = 0.0;
    for (std::size_t i = 0; i + 1 <= xs.size (); ++i) {
      int label = -1; // -1: opening, or past the end
      if (i + 1 < xs.size ()) {
        const double xc = 0.5 * (xs[i] + xs[i + 1]);
        bool open = false;
        for (const Rect2& rect : openings)
          open = open || rect.contains (xc, zc);
        if (!open) {
          label = 0;
          for (const Rect2& rect : margins)
            if (rect.contains (xc, zc))
              label = rect.label;
        }
      }
      if (label != run_label) {
        if (run_label >= 0)
          caster.addRectangle (1, Eigen::Vector3d (run_start, 0, zs[j]),
                               Eigen::Vector3d (xs[i], 0, zs[j + 1]), run_label);
        run_label = label;
        run_start = i < xs.size () ? xs[i] : 0.0;
      }
    }
  }
}

/** One scan line's returns. */
struct ScanLine
{
  std::vector<float> data; // x y z nx ny nz per return
  std::vector<std::uint32_t> labels;
};

Eigen::Vector3d
rayDirection (double azimuth, double elevation)
{
  return Eigen::Vector3d (std::cos (elevation) * std::sin (azimuth),
                          std::cos (elevation) * std::cos (azimuth), std::sin (elevation));
}

Eigen::Vector3d
scannerPosition (const FacadeParameters& p, double width)
{
  return Eigen::Vector3d (width / 2 + p.scanner_offset, -p.scanner_distance, p.scanner_height);
}

/** The tree crown's centre: on the line from the scanner to the point a quarter of the way
  * from the lower left corner of the opening of the lowest type-A window of bay tree_column
  * to its centre, tree_distance in front of the wall (so that the crown's shadow covers most
  * of that window, but not all of it). */
Eigen::Vector3d
crownCentre (const FacadeParameters& p, double width)
{
  const Eigen::Vector3d scanner = scannerPosition (p, width);
  const Eigen::Vector3d window (
      p.side_margin + (p.tree_column + 0.5) * p.bay_width - 0.375 * p.window_a_width, 0.0,
      p.ground_floor_height + p.window_a_sill + 0.125 * p.window_a_height);
  const double s = (p.scanner_distance - p.tree_distance) / p.scanner_distance;
  return scanner + s * (window - scanner);
}

} // namespace

void
FacadeParameters::validate () const
{
  if (num_points < 1000 || num_points > 50000000)
    fail ("num_points", "must be in 1000 .. 50000000, got " + text (num_points));
  if (!(range_noise >= 0.0) || !(range_noise < 0.5))
    fail ("range_noise", "must be in [0, 0.5) m, got " + text (range_noise));
  if (floors < 1 || floors > 50)
    fail ("floors", "must be in 1 .. 50, got " + text (floors));
  if (columns < 3 || columns > 50)
    fail ("columns", "must be in 3 .. 50 (the middle bay holds the door), got " + text (columns));
  if (!(reveal_depth >= 0.02 && reveal_depth <= 0.5))
    fail ("reveal_depth", "must be in [0.02, 0.5] m, got " + text (reveal_depth));
  if (!(window_a_width >= 0.5))
    fail ("window_a_width", "must be >= 0.5 m, got " + text (window_a_width));
  if (!(window_a_height >= 0.5))
    fail ("window_a_height", "must be >= 0.5 m, got " + text (window_a_height));
  if (!(window_b_width >= 1.6))
    fail ("window_b_width", "must be >= 1.6 m (it holds a 0.7 m panel), got " +
                                text (window_b_width));
  if (!(window_b_height >= 1.3))
    fail ("window_b_height", "must be >= 1.3 m, got " + text (window_b_height));
  if (!(window_a_sill >= 0.1))
    fail ("window_a_sill", "must be >= 0.1 m, got " + text (window_a_sill));
  if (!(window_b_sill >= 0.1))
    fail ("window_b_sill", "must be >= 0.1 m, got " + text (window_b_sill));
  const double widest = std::max ({window_a_width + 0.24, window_b_width + 0.2, kDoorWidth + 0.4});
  if (!(bay_width > widest + 0.2))
    fail ("bay_width", "must exceed the widest element plus 0.2 m (" + text (widest + 0.2) +
                           "), got " + text (bay_width));
  if (!(side_margin >= 0.2))
    fail ("side_margin", "must be >= 0.2 m, got " + text (side_margin));
  if (!(floor_height >= window_a_sill + window_a_height + 0.3))
    fail ("floor_height", "must be >= window_a_sill + window_a_height + 0.3 m, got " +
                              text (floor_height));
  if (!(ground_floor_height >=
        std::max (window_b_sill + window_b_height + 0.5, kDoorHeight + 0.3)))
    fail ("ground_floor_height",
          "must leave 0.5 m above the shop windows and 0.3 m above the door, got " +
              text (ground_floor_height));
  if (!(parapet_height >= 0.7))
    fail ("parapet_height", "must be >= 0.7 m (it carries the cornice), got " +
                                text (parapet_height));
  if (!(wall_margin >= 0.0))
    fail ("wall_margin", "must be >= 0, got " + text (wall_margin));
  if (!(scanner_distance >= 3.0 && scanner_distance <= 200.0))
    fail ("scanner_distance", "must be in [3, 200] m, got " + text (scanner_distance));
  if (!(scanner_height > 0.2 && scanner_height < 50.0))
    fail ("scanner_height", "must be in (0.2, 50) m, got " + text (scanner_height));
  const double width = 2.0 * side_margin + columns * bay_width;
  if (!(std::abs (scanner_offset) < width / 2))
    fail ("scanner_offset", "must put the scanner in front of the facade (|offset| < " +
                                text (width / 2) + "), got " + text (scanner_offset));
  if (tree) {
    if (tree_column < 0 || tree_column >= columns)
      fail ("tree_column", "must be in 0 .. columns - 1, got " + text (tree_column));
    if (!(tree_distance >= 2.5 && tree_distance <= scanner_distance - 2.5))
      fail ("tree_distance", "must be in [2.5, scanner_distance - 2.5] m, got " +
                                 text (tree_distance));
    if (!(crown_radius > 0.1))
      fail ("crown_radius", "must be > 0.1 m, got " + text (crown_radius));
    const double bottom = crownCentre (*this, width).z () - 1.65 * crown_radius;
    if (!(bottom > 0.3))
      fail ("crown_radius", text (crown_radius) + " m puts the crown " + text (bottom) +
                                " m above the street (it must clear 0.3 m)");
    if (crown_spheres < 1 || crown_spheres > 100)
      fail ("crown_spheres", "must be in 1 .. 100, got " + text (crown_spheres));
  }
  if (car && !(car_distance >= 1.2 && car_distance <= scanner_distance - 1.5))
    fail ("car_distance", "must be in [1.2, scanner_distance - 1.5] m, got " + text (car_distance));
}

namespace {

/** The scene generateFacade() scans: every surface, built, labelled with its instance id (0:
  * no instance); appends the sets "window_a" and "window_b" (ids and transforms, no points)
  * to \a sets. \a p must be valid. */
RayCaster
buildFacade (const FacadeParameters& p, std::vector<InstanceSet>& sets)
{
  const double width = 2.0 * p.side_margin + p.columns * p.bay_width;
  const double height = p.ground_floor_height + p.floors * p.floor_height + p.parapet_height;
  const int door_column = p.columns / 2;
  auto bayCentre = [&] (int column) { return p.side_margin + (column + 0.5) * p.bay_width; };

  RayCaster caster;
  std::vector<Rect2> openings;
  std::vector<Rect2> margins;
  int next_id = 1;

  InstanceSet set_a;
  set_a.id = 1;
  set_a.name = "window_a";
  Placement reference_a;
  for (int floor = 0; floor < p.floors; ++floor)
    for (int column = 0; column < p.columns; ++column) {
      Placement placement;
      placement.origin = Eigen::Vector3d (
          bayCentre (column), 0.0,
          p.ground_floor_height + floor * p.floor_height + p.window_a_sill);
      if (set_a.instances.empty ())
        reference_a = placement;
      Instance instance;
      instance.id = next_id++;
      instance.transform = placement.matrix () * reference_a.matrix ().inverse ();
      instance.score = 1.0;
      set_a.instances.push_back (instance);
      addWindowA (caster, placement, instance.id, p);
      const double x = placement.origin.x ();
      const double z = placement.origin.z ();
      openings.push_back ({x - p.window_a_width / 2, x + p.window_a_width / 2, z,
                           z + p.window_a_height, instance.id});
    }

  InstanceSet set_b;
  set_b.id = 2;
  set_b.name = "window_b";
  Placement reference_b;
  for (int column = 0; column < p.columns; ++column) {
    if (column == door_column)
      continue;
    Placement placement;
    placement.origin = Eigen::Vector3d (bayCentre (column), 0.0, p.window_b_sill);
    placement.mirrored = column > door_column;
    if (set_b.instances.empty ())
      reference_b = placement;
    Instance instance;
    instance.id = next_id++;
    instance.transform = placement.matrix () * reference_b.matrix ().inverse ();
    instance.score = 1.0;
    set_b.instances.push_back (instance);
    addWindowB (caster, placement, instance.id, p);
    const double x = placement.origin.x ();
    const double z = placement.origin.z ();
    openings.push_back ({x - p.window_b_width / 2, x + p.window_b_width / 2, z,
                         z + p.window_b_height, instance.id});
  }

  if (p.wall_margin > 0.0) {
    for (const Rect2& opening : openings)
      margins.push_back ({opening.x0 - p.wall_margin, opening.x1 + p.wall_margin,
                          opening.z0 - p.wall_margin, opening.z1 + p.wall_margin,
                          opening.label});
  }

  Placement door;
  door.origin = Eigen::Vector3d (bayCentre (door_column), 0.0, 0.0);
  addDoor (caster, door);
  const Rect2 door_opening{door.origin.x () - kDoorWidth / 2, door.origin.x () + kDoorWidth / 2,
                           0.0, kDoorHeight, 0};

  // The margin bands must stay on plain wall and apart from each other.
  for (std::size_t i = 0; i < margins.size (); ++i) {
    const Rect2& m = margins[i];
    if (m.x0 < 0.0 || m.x1 > width || m.z0 < 0.0 || m.z1 > height - 0.7 ||
        m.overlaps (door_opening))
      fail ("wall_margin", text (p.wall_margin) + " m reaches beyond the plain wall");
    for (std::size_t j = i + 1; j < margins.size (); ++j)
      if (m.overlaps (margins[j]))
        fail ("wall_margin", text (p.wall_margin) + " m makes the bands of two windows overlap");
  }
  openings.push_back (door_opening);

  addWall (caster, width, height, openings, margins);
  // Cornice along the top and the street in front of the building.
  caster.addBox (Eigen::Vector3d (-0.15, -0.35, height - 0.6),
                 Eigen::Vector3d (width + 0.15, 0.0, height - 0.35), 0);
  caster.addRectangle (2, Eigen::Vector3d (-50.0, -60.0, 0.0), Eigen::Vector3d (width + 50.0, 0.0, 0.0),
                       0);

  if (p.tree) {
    const Eigen::Vector3d crown = crownCentre (p, width);
    caster.addVerticalCylinder (Eigen::Vector3d (crown.x (), crown.y (), 0.0), 0.18, crown.z (), 0);
    caster.addSphere (crown, p.crown_radius, 0);
    std::mt19937 rng = makeRandomStream (p.seed, kStreamTree);
    std::uniform_real_distribution<double> unit (-1.0, 1.0);
    std::uniform_real_distribution<double> radius (0.55 * p.crown_radius, 0.85 * p.crown_radius);
    for (int k = 1; k < p.crown_spheres; ++k) {
      Eigen::Vector3d offset;
      do {
        // Draw in sequence: the order of evaluation of function arguments is unspecified.
        offset.x () = unit (rng);
        offset.y () = unit (rng);
        offset.z () = unit (rng);
      } while (offset.squaredNorm () > 1.0);
      const double r = radius (rng);
      caster.addSphere (crown + 0.8 * p.crown_radius * offset, r, 0);
    }
  }
  if (p.car) {
    const double x = bayCentre (p.columns - 1);
    const double y = -p.car_distance;
    caster.addBox (Eigen::Vector3d (x - 2.2, y - 0.9, 0.3), Eigen::Vector3d (x + 2.2, y + 0.9, 1.0), 0);
    caster.addBox (Eigen::Vector3d (x - 1.3, y - 0.8, 1.0), Eigen::Vector3d (x + 0.9, y + 0.8, 1.45), 0);
    for (double wx : {-1.45, 1.45})
      for (double wy : {-0.8, 0.58})
        caster.addBox (Eigen::Vector3d (x + wx - 0.32, y + wy, 0.0),
                       Eigen::Vector3d (x + wx + 0.32, y + wy + 0.22, 0.64), 0);
  }
  caster.build ();
  sets.push_back (std::move (set_a));
  sets.push_back (std::move (set_b));
  return caster;
}

} // namespace

RayCaster
facadeSurfaces (const FacadeParameters& parameters)
{
  parameters.validate ();
  std::vector<InstanceSet> sets;
  return buildFacade (parameters, sets);
}

GeneratedScene
generateFacade (const FacadeParameters& p)
{
  p.validate ();
  const double width = 2.0 * p.side_margin + p.columns * p.bay_width;
  const double height = p.ground_floor_height + p.floors * p.floor_height + p.parapet_height;

  GeneratedScene scene;
  scene.kind = "facade";
  SymmetrySet& truth = scene.truth;
  truth.producer = "pcl_symmetry_generate facade";
  // The elements and their ground truth.
  const RayCaster caster = buildFacade (p, truth.instance_sets);

  using Clock = std::chrono::steady_clock;
  auto milliseconds = [] (Clock::time_point since) {
    return std::chrono::duration<double, std::milli> (Clock::now () - since).count ();
  };
  Clock::time_point stage = Clock::now ();

  // --- The scanner's angular grid -----------------------------------------------------------
  const Eigen::Vector3d scanner = scannerPosition (p, width);
  const double azimuth_min = std::atan2 (-0.5 - scanner.x (), p.scanner_distance);
  const double azimuth_max = std::atan2 (width + 0.5 - scanner.x (), p.scanner_distance);
  const double elevation_min = std::atan2 (-p.scanner_height, 0.7 * p.scanner_distance);
  const double elevation_max = std::atan2 (height + 0.5 - p.scanner_height, p.scanner_distance);
  const double azimuth_span = azimuth_max - azimuth_min;
  const double elevation_span = elevation_max - elevation_min;

  auto gridSize = [&] (double step, long& rows, long& columns_of_rays) {
    rows = std::max (1L, std::lround (elevation_span / step));
    columns_of_rays = std::max (1L, std::lround (azimuth_span / step));
  };

  // Pilot: the fraction of rays that return decides the step for num_points returns.
  long pilot_rows, pilot_columns;
  gridSize (std::sqrt (azimuth_span * elevation_span / kPilotRays), pilot_rows, pilot_columns);
  long pilot_hits = 0;
#pragma omp parallel for schedule(dynamic, 8) reduction(+ : pilot_hits)
  for (long row = 0; row < pilot_rows; ++row) {
    const double elevation = elevation_min + (row + 0.5) * elevation_span / pilot_rows;
    RayCaster::Hit hit;
    for (long column = 0; column < pilot_columns; ++column) {
      const double azimuth = azimuth_min + (column + 0.5) * azimuth_span / pilot_columns;
      if (caster.intersect (scanner, rayDirection (azimuth, elevation), hit, kMaxRange))
        ++pilot_hits;
    }
  }
  if (pilot_hits == 0)
    throw std::logic_error ("generateFacade: the pilot scan hit nothing");
  const double return_fraction =
      static_cast<double> (pilot_hits) / static_cast<double> (pilot_rows * pilot_columns);
  const double step =
      std::sqrt (azimuth_span * elevation_span * return_fraction / static_cast<double> (p.num_points));
  long rows, ray_columns;
  gridSize (step, rows, ray_columns);
  PCL_DEBUG ("[pcl_symmetry::generateFacade] pilot scan: %ld x %ld rays, %.1f %% return, %.1f ms\n",
             pilot_rows, pilot_columns, 100.0 * return_fraction, milliseconds (stage));
  stage = Clock::now ();

  // --- The scan ----------------------------------------------------------------------------
  std::vector<ScanLine> lines (static_cast<std::size_t> (rows));
#pragma omp parallel for schedule(dynamic, 4)
  for (long row = 0; row < rows; ++row) {
    std::mt19937 rng = makeRandomStream (p.seed, kStreamNoise, static_cast<std::uint64_t> (row));
    std::normal_distribution<double> noise (0.0, p.range_noise > 0.0 ? p.range_noise : 1.0);
    const double elevation = elevation_min + (row + 0.5) * elevation_span / rows;
    ScanLine& line = lines[static_cast<std::size_t> (row)];
    RayCaster::Hit hit;
    for (long column = 0; column < ray_columns; ++column) {
      const double azimuth = azimuth_min + (column + 0.5) * azimuth_span / ray_columns;
      const Eigen::Vector3d direction = rayDirection (azimuth, elevation);
      if (!caster.intersect (scanner, direction, hit, kMaxRange))
        continue;
      const double range = hit.distance + (p.range_noise > 0.0 ? noise (rng) : 0.0);
      const Eigen::Vector3d point = scanner + range * direction;
      line.data.insert (line.data.end (),
                        {static_cast<float> (point.x ()), static_cast<float> (point.y ()),
                         static_cast<float> (point.z ()), static_cast<float> (hit.normal.x ()),
                         static_cast<float> (hit.normal.y ()),
                         static_cast<float> (hit.normal.z ())});
      line.labels.push_back (static_cast<std::uint32_t> (hit.label));
    }
  }

  PCL_DEBUG ("[pcl_symmetry::generateFacade] scan: %ld x %ld rays, %.1f ms\n", rows, ray_columns,
             milliseconds (stage));
  stage = Clock::now ();

  std::vector<std::size_t> offsets (lines.size () + 1, 0);
  for (std::size_t row = 0; row < lines.size (); ++row)
    offsets[row + 1] = offsets[row] + lines[row].labels.size ();
  const std::size_t total = offsets.back ();
  GeneratedScene::Cloud& cloud = *scene.cloud;
  cloud.resize (total);
  std::vector<std::uint32_t> labels (total);
#pragma omp parallel for schedule(dynamic, 16)
  for (long row = 0; row < rows; ++row) {
    ScanLine& line = lines[static_cast<std::size_t> (row)];
    const std::size_t offset = offsets[static_cast<std::size_t> (row)];
    for (std::size_t i = 0; i < line.labels.size (); ++i) {
      pcl::PointNormal& point = cloud[offset + i];
      const float* d = &line.data[6 * i];
      point.x = d[0];
      point.y = d[1];
      point.z = d[2];
      point.normal_x = d[3];
      point.normal_y = d[4];
      point.normal_z = d[5];
      point.curvature = 0.0f;
      labels[offset + i] = line.labels[i];
    }
    std::vector<float> ().swap (line.data);
    std::vector<std::uint32_t> ().swap (line.labels);
  }

  auto& parameters = truth.parameters;
  parameters["kind"] = std::string ("facade");
  parameters["seed"] = static_cast<std::int64_t> (p.seed);
  parameters["num_points"] = static_cast<std::int64_t> (p.num_points);
  parameters["range_noise"] = p.range_noise;
  parameters["floors"] = static_cast<std::int64_t> (p.floors);
  parameters["columns"] = static_cast<std::int64_t> (p.columns);
  parameters["bay_width"] = p.bay_width;
  parameters["side_margin"] = p.side_margin;
  parameters["ground_floor_height"] = p.ground_floor_height;
  parameters["floor_height"] = p.floor_height;
  parameters["parapet_height"] = p.parapet_height;
  parameters["window_a_width"] = p.window_a_width;
  parameters["window_a_height"] = p.window_a_height;
  parameters["window_a_sill"] = p.window_a_sill;
  parameters["window_b_width"] = p.window_b_width;
  parameters["window_b_height"] = p.window_b_height;
  parameters["window_b_sill"] = p.window_b_sill;
  parameters["reveal_depth"] = p.reveal_depth;
  parameters["wall_margin"] = p.wall_margin;
  parameters["scanner_distance"] = p.scanner_distance;
  parameters["scanner_height"] = p.scanner_height;
  parameters["scanner_offset"] = p.scanner_offset;
  parameters["tree"] = p.tree;
  parameters["tree_column"] = static_cast<std::int64_t> (p.tree_column);
  parameters["tree_distance"] = p.tree_distance;
  parameters["crown_radius"] = p.crown_radius;
  parameters["crown_spheres"] = static_cast<std::int64_t> (p.crown_spheres);
  parameters["car"] = p.car;
  parameters["car_distance"] = p.car_distance;
  parameters["derived_facade_width"] = width;
  parameters["derived_facade_height"] = height;
  parameters["derived_scanner_x"] = scanner.x ();
  parameters["derived_scanner_y"] = scanner.y ();
  parameters["derived_scanner_z"] = scanner.z ();
  parameters["derived_angular_step_deg"] = step * 180.0 / kPi;
  parameters["derived_scan_lines"] = static_cast<std::int64_t> (rows);
  parameters["derived_rays_per_line"] = static_cast<std::int64_t> (ray_columns);
  parameters["derived_surfaces"] = static_cast<std::int64_t> (caster.size ());

  PCL_DEBUG ("[pcl_symmetry::generateFacade] assembly: %zu points, %.1f ms\n", total,
             milliseconds (stage));
  stage = Clock::now ();
  finalizeGeneratedScene (scene, labels);
  PCL_DEBUG ("[pcl_symmetry::generateFacade] ground truth: %.1f ms\n", milliseconds (stage));
  return scene;
}

} // namespace pcl_symmetry
