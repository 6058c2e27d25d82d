#pragma once

/** \file region_growing_parameters.h  The parameters of SymmetricRegionGrowing (thesis ch. 2.5,
  * 2.6) and what the growing derived from the data. A value of 0 means "derive from the data";
  * the derived values are reported in GrowingStatistics. In the detector's JSON config each
  * field is "growing.<field>" ("growing.cell_size"). */

#include <pcl_symmetry/exports.h>

#include <cstddef>
#include <string>

namespace pcl_symmetry {

/** How the regions are grown. */
enum class GrowingMethod
{
  /** point_wise for clouds of at most RegionGrowingParameters::grid_threshold points, grid
    * above. */
  automatic,
  /** Ch. 2.5: one decision per point, on an MLS projection of the point and of its images. */
  point_wise,
  /** Ch. 2.6: one decision per cell of a regular grid on the urshape, on planes fitted in
    * spheres of radius r_comp = 2 x the cell diagonal. */
  grid
};

/** "automatic", "point_wise", "grid". */
PCL_SYMMETRY_EXPORT std::string
toString (GrowingMethod method);

/** The inverse of toString(GrowingMethod).
  * \throws ParameterError naming the value when it is none of the three. */
PCL_SYMMETRY_EXPORT GrowingMethod
growingMethodFromString (const std::string& name);

/** \brief Parameters of SymmetricRegionGrowing. Lengths are in the cloud's units (metres). */
struct PCL_SYMMETRY_EXPORT RegionGrowingParameters
{
  GrowingMethod method = GrowingMethod::automatic;

  /** Above this many (finite) points, GrowingMethod::automatic grows on the grid. Measured on
    * the generated facade and relief at 100k points: point-wise growing takes 4-5x as long as
    * grid growing for the same recall (test_symmetric_region_growing prints both). */
  std::size_t grid_threshold = 50000;

  /** Neighbours of the precomputed kNN graph of the data (ch. 2.5: typically 12). */
  int neighbours = 12;

  /** Distance tolerance: the largest distance between a point and the surface of another
    * instance at its image. 0 = max (2 x spacing, 4 x noise). */
  double distance_tolerance = 0.0;

  /** Grid growing: largest angle between the planes fitted in two instances' comparison
    * spheres (degrees, in (0, 90]). Ch. 2.6 uses 25 degrees; a sphere that straddles a window's
    * reveal is shadowed differently in each instance of a street scan, and at 25 degrees the
    * generated 1M-point facade leaves 25-45 % of every window frame ungrown (a window then
    * is found or not by a few points around half); 40 degrees raises the facade rows of
    * bench_detect_quality from mean recall 0.50 to 0.74 and changes no other row. */
  double normal_tolerance_deg = 40.0;

  /** Point-wise growing: largest angle between the MLS normals of a point and of its image
    * (degrees, in (0, 90]). Single-point normals vary more than sphere-plane normals near
    * edges; on the generated facade 25 degrees stops growing at every window frame, 45 does
    * not (test_symmetric_region_growing). */
  double point_normal_tolerance_deg = 45.0;

  /** Gaussian window sigma of the MLS projection (point-wise growing). 0 = 2 x spacing + 2 x
    * noise. */
  double mls_sigma = 0.0;

  /** Grid cell edge (grid growing). 0 = 3 x spacing (2 x took 3x as long on the 1M-point
    * facade for the same regions). r_comp is 2 x its diagonal. */
  double cell_size = 0.0;

  /** Share of the other instances with data there that may disagree (a mismatch; on the grid
    * also a cell taken by another instance) and the point or cell is still accepted (ch. 2.6:
    * 20 %), in [0, 1). */
  double outlier_share = 0.2;

  /** Share of the other instances that may have no data at the image (a hole: an occlusion
    * shadow or acquisition hole) and the point or cell is still accepted, in [0, 1). At least
    * one other instance must always agree. */
  double hole_share = 0.5;

  /** A comparison sphere (grid) or MLS neighbourhood (point-wise) with fewer points is a
    * hole (in [3, 100]; the fits use the max (32, this) and max (24, this) nearest points). */
  int min_hole_points = 6;

  /** Verification of the discrete matches (ch. 2.5: the growing checks that the data supports
    * the feature pattern): after the first pass an instance keeps its region only when at
    * least this share of its seed points (its features) joined it, in [0, 1]. The features sit
    * where instances are distinctive, so an accidental feature match whose instances share
    * only a plane or wall around them fails here. 0 disables the check. */
  double min_seed_support = 0.5;

  /** Seed alignment (ch. 2.4.5, "Robustness to noise": a piece of geometry is copied to the
    * other instance and ICP must converge there): before growing, each instance's transform is
    * refined by ICP of the data around the reference's seeds (within their feature scale) onto
    * the data around its own. When its seeds do not fix the handedness (two features, or
    * features on a line, whose normals lie in a plane through it), the mirror image of the
    * transform is aligned too, and it replaces the transform when it explains clearly more
    * (a mirrored glyph matched by two features). */
  bool align_seeds = true;

  /** Instances with fewer seeds (matched features) than this are checked on the data after
    * the seed alignment and dropped when the reference's surface around its seeds, carried
    * over by the transform, does not lie on the data there or fits as well when shifted (two
    * features match between many pieces that are not repetitions). 0 checks none. */
  int verify_below_seeds = 4;

  /** Re-estimate every instance's transform with ICP once its region has grown (ch. 2.5,
    * "Improving the accuracy"), grow again with the refined transforms, and refine once more
    * on the final regions. A mirrored instance first takes the proper motion with its set's
    * most common linear part when that explains its region at least 90 % as well (a
    * mirror-symmetric window matches both ways; the keypoints cannot tell which is meant).
    * The ICP aligns each region (on the final regions, with the data within twice the
    * distance tolerance around it) onto the set's reference and its 4 nearest instances, and
    * a pose graph (solveInstancePoseGraph ()) solves all pairs of a set together: a window
    * far from the reference, seen from another angle, shares nothing with it that fixes the
    * slide along the wall, but its neighbours do. */
  bool refine_transforms = true;

  /** After the first pass, remove every set that repeats a larger set's symmetry where the
    * larger set's pattern lies (its instances inside the larger set's regions, its motions
    * T_k T_0^-1 among the larger set's): "multiple classes of the same geometry" (ch. 2.4.5).
    * Growing first in its places, such a set stops the larger one there. */
  bool remove_nested_sets = true;

  /** Set completion (ch. 2.4.5, second stage: search the found pattern in the remaining data):
    * after the first pass, wherever a composition T_a T_b^-1 T_c of a set's transforms maps
    * the reference's region onto data no instance holds, and explains it as well as the
    * set's own instances do, a new instance joins the set and grows in the second pass (the
    * window the keypoints missed in a row of windows). A member whose own transform explains
    * the reference region clearly worse (a wrong rotation) gives its place up to such a
    * composition that explains clearly more of it: the member keeps its id with the new
    * transform. A set whose reference has fewer than 4 seeds is also carried onto every free
    * feature (a keypoint no instance took, on free data, of a similar scale), turned about
    * its normal in 16 steps and mirrored: the glyph whose single keypoint had no partner to
    * be matched with. */
  bool complete_sets = true;

  /** ICP runs when an instance has at least this many points. */
  std::size_t refine_min_points = 50;

  /** Instances that end with fewer points are removed (the default 1 removes instances that
    * did not grow at all); sets left with fewer than two instances are removed. 0 keeps
    * everything. */
  std::size_t min_instance_points = 1;
};

/** \throws ParameterError naming the first impossible field of \a parameters
  * ("growing.outlier_share: must be in [0, 1), got 1.5"). */
PCL_SYMMETRY_EXPORT void
checkParameters (const RegionGrowingParameters& parameters);

/** \brief What the growing derived and did (getStatistics ()). */
struct PCL_SYMMETRY_EXPORT GrowingStatistics
{
  /** Median nearest-neighbour distance of the cloud (metres). */
  double spacing = 0.0;
  /** Noise estimate: median distance of a point to its neighbourhood's fitted plane. */
  double noise = 0.0;
  /** The values used (derived where the parameter was 0). */
  double distance_tolerance = 0.0;
  double mls_sigma = 0.0;
  double cell_size = 0.0;
  GrowingMethod method = GrowingMethod::automatic;
  /** Decisions over all passes: points or cells accepted and rejected (a mismatch, a
    * collision with another instance, or, on the grid, a cell empty in every instance);
    * holes counts the accepted ones at which some other instance had no data. */
  std::size_t accepted = 0;
  std::size_t rejected = 0;
  std::size_t holes = 0;
  /** Points labelled with an instance. */
  std::size_t points_covered = 0;
  /** Growing passes run (2 with transform refinement or dropped instances). */
  int passes = 0;
  /** Instances dropped by the seed-support check. */
  std::size_t unsupported_instances = 0;
  /** Instances the seed alignment refined, and those of them it gave the mirror image of
    * their transform. */
  std::size_t seed_aligned = 0;
  std::size_t seed_mirrored = 0;
  /** Instances of few seeds dropped because the data around them does not confirm them
    * (RegionGrowingParameters::verify_below_seeds). */
  std::size_t unverified_instances = 0;
  /** Sets the check split off a set of few-seed instances: copies its reference does not
    * confirm, which confirm each other (each a set of its own in the result). */
  std::size_t split_sets = 0;
  /** Instances the set completion added. */
  std::size_t completed_instances = 0;
  /** Instances whose transform the set completion replaced: a composition of the set's
    * transforms explained their place as well as the members do, theirs clearly worse. */
  std::size_t replaced_transforms = 0;
  /** Instances the set completion dropped: where their transform puts the reference region,
    * data lies that disagrees with it, and no composition replaced the transform. */
  std::size_t contradicted_instances = 0;
  /** Sets removed as a larger set's symmetry seen again (remove_nested_sets). */
  std::size_t nested_sets = 0;
};

} // namespace pcl_symmetry
