#pragma once

#include <pcl_symmetry/exports.h>
#include <pcl_symmetry/generation/ray_caster.h>
#include <pcl_symmetry/generation/scene.h>

#include <cstddef>
#include <cstdint>

namespace pcl_symmetry {

/** \brief The parameters of generateFacade(). Lengths in metres, angles in degrees.
  *
  * The world frame: x along the facade (0 at its left end), z up (0 at street level), the
  * wall's front face is the plane y = 0 and the street is y < 0 (the building interior y > 0).
  */
struct PCL_SYMMETRY_EXPORT FacadeParameters
{
  /** Seed of the range noise and of the tree crown's shape. */
  std::uint32_t seed = 1;
  /** Number of returns wanted; the scanner's angular step is chosen from a coarse pilot scan
    * so that the result is within a few percent of it. 1000 .. 50 000 000. */
  std::size_t num_points = 200000;
  /** Standard deviation of the Gaussian range noise along each ray (3 mm). >= 0. */
  double range_noise = 0.003;

  /** Upper floors, each with a row of type-A windows (3). >= 1. */
  int floors = 3;
  /** Bays (window columns) (5). >= 3; the middle bay holds the door on the ground floor. */
  int columns = 5;
  /** Width of one bay (3.6). */
  double bay_width = 3.6;
  /** Plain wall left and right of the outer bays (1.0). */
  double side_margin = 1.0;
  /** Height of the ground floor (3.5) and of each upper floor (3.0). */
  double ground_floor_height = 3.5;
  double floor_height = 3.0;
  /** Plain wall above the top floor, with the cornice (1.0). */
  double parapet_height = 1.0;

  /** Type-A window opening (1.2 x 1.6), its sill 0.9 above the floor. */
  double window_a_width = 1.2;
  double window_a_height = 1.6;
  double window_a_sill = 0.9;
  /** Type-B (shop) window opening (2.4 x 2.0), sill 0.7 above the street. */
  double window_b_width = 2.4;
  double window_b_height = 2.0;
  double window_b_sill = 0.7;
  /** Depth from the wall face to the window frames (0.12). */
  double reveal_depth = 0.12;
  /** Band of wall around each window opening that counts as part of the window instance (0:
    * the instance is the window's own geometry only). < half the wall between windows. */
  double wall_margin = 0.0;

  /** Scanner: this far in front of the wall (10), this high (1.6), and this far right of the
    * facade's centre (-2: in front of the second bay). */
  double scanner_distance = 10.0;
  double scanner_height = 1.6;
  double scanner_offset = -2.0;

  /** A tree between scanner and wall, \a tree_distance (3) in front of the wall, on the line
    * from the scanner to a point a quarter of the way from the lower left corner to the centre
    * of the lowest type-A window of bay \a tree_column (3), so that it hides most of that
    * window: a trunk (radius 0.18) and a crown of \a crown_spheres
    * (7) spheres, a central one of radius \a crown_radius (0.7) and others of 0.55 .. 0.85
    * crown_radius within 0.8 crown_radius of it, drawn from the seed. */
  bool tree = true;
  int tree_column = 3;
  double tree_distance = 3.0;
  double crown_radius = 0.7;
  int crown_spheres = 7;
  /** A car parked \a car_distance (2.5) in front of the wall before the last bay. */
  bool car = true;
  double car_distance = 2.5;

  /** \brief Check every value. \throws ParameterError "FacadeParameters::<name>: <why>". */
  void
  validate () const;
};

/** \brief A building front scanned by a simulated terrestrial laser scanner.
  *
  * The scene (all surfaces analytic, see docs/generators.md):
  *  - a wall (plane y = 0) with a cornice along the top and rectangular openings;
  *  - type-A windows on every upper floor and bay: reveal (recess walls), a frame 0.12 deep,
  *    a central mullion and a transom, a protruding sill and a head moulding. Glass does not
  *    return (rays through a pane are lost), as in most real scans;
  *  - type-B shop windows on the ground floor: frame, a narrow solid panel on one side, a
  *    transom over the glazed part, sill and lintel. This element is not mirror symmetric;
  *    the bays right of the door hold mirrored copies (det = -1 transforms);
  *  - a door in the middle ground-floor bay, a street (z = 0, y < 0), a tree and a car: these
  *    are one-offs, label 0.
  * A scanner at (facade centre + scanner_offset, -scanner_distance, scanner_height) casts rays
  * over a regular azimuth/elevation grid, so the point density falls off with range and
  * incidence angle, and the occluders cast shadows. Each return is perturbed along its ray by
  * N(0, range_noise); normals are the true surface normals, facing the scanner.
  *
  * Ground truth: set "window_a" (floors x columns instances, bottom floor first, left to
  * right) and set "window_b" (columns - 1). An instance's points are those on its window's
  * geometry (reveal, frame, bars, panel, sill, head) plus the wall_margin band; wall, street,
  * cornice, door, tree and car points are 0. Transforms are the exact placements relative to
  * the first instance of the set (a translation, or a translation times the mirror x -> -x).
  *
  * Ray casting runs in parallel over scan lines (OpenMP); each line has its own random stream
  * (makeRandomStream), so the output is bit-identical for any number of threads.
  *
  * \code
  * pcl_symmetry::FacadeParameters parameters;
  * parameters.num_points = 1000000;
  * parameters.seed = 7;
  * pcl_symmetry::GeneratedScene scene = pcl_symmetry::generateFacade (parameters);
  * \endcode
  *
  * \throws ParameterError for invalid parameters (see FacadeParameters::validate()). */
PCL_SYMMETRY_EXPORT GeneratedScene
generateFacade (const FacadeParameters& parameters);

/** \brief The surfaces generateFacade() scans for \a parameters, built (ready for
  * RayCaster::intersect() and RayCaster::closest()), each labelled with the id of the
  * ground-truth instance it belongs to (0: wall, street, cornice, door, tree and car).
  *
  * This is the exact geometry behind the points, for measuring against: a point that
  * generateFacade (parameters) returns with instance id k lies on the surfaces labelled k
  * (within its range noise and float rounding). num_points and range_noise do not change the
  * surfaces; seed changes the tree's crown only.
  *
  * \code
  * pcl_symmetry::FacadeParameters parameters;
  * const pcl_symmetry::RayCaster surfaces = pcl_symmetry::facadeSurfaces (parameters);
  * const pcl_symmetry::GeneratedScene scene = pcl_symmetry::generateFacade (parameters);
  * const pcl_symmetry::Instance& window = scene.truth.instance_sets[0].instances[0];
  * pcl_symmetry::RayCaster::Closest nearest;
  * surfaces.closest ((*scene.cloud)[window.point_indices[0]].getVector3fMap ().cast<double> (),
  *                   nearest, window.id); // nearest.distance: this point's error
  * \endcode
  *
  * \throws ParameterError for invalid parameters (see FacadeParameters::validate()). */
PCL_SYMMETRY_EXPORT RayCaster
facadeSurfaces (const FacadeParameters& parameters);

} // namespace pcl_symmetry
