#pragma once

#include <pcl_symmetry/exports.h>
#include <pcl_symmetry/generation/composite_solid.h>
#include <pcl_symmetry/generation/scene.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace pcl_symmetry {

/** \brief The parameters of generateParts(). Lengths in metres. */
struct PCL_SYMMETRY_EXPORT PartsParameters
{
  /** Seed of the placement, rotations, distractor shapes, sampling and noise. */
  std::uint32_t seed = 1;
  /** Points wanted, shared among all objects in proportion to their surface area. The result
    * is within (number of objects) / 2 of it. 100 .. 50 000 000. */
  std::size_t num_points = 200000;
  /** Standard deviation of isotropic Gaussian noise on the points (0). 0 .. 0.1. */
  double noise = 0.0;
  /** Copies of each object type, in the order of partsObject(): chair, l_bracket, mug,
    * hammer ({5, 4, 4, 3}). 1 to 4 entries, each 1 .. 100. */
  std::vector<int> copies{5, 4, 4, 3};
  /** How many of the chairs (type 0, which is chiral) are mirrored copies (2). They are the
    * last ones of the set; 0 .. copies[0] - 1. */
  int mirrored_copies = 2;
  /** One-off random objects (unions of 2-3 boxes), label 0 (2). 0 .. 100. */
  int num_distractors = 2;
  /** Side of the cube [0, volume_size]^3 the objects are placed in (3). */
  double volume_size = 3.0;
  /** Minimum distance between the objects' bounding spheres (0.05). */
  double gap = 0.05;

  /** \throws ParameterError "PartsParameters::<name>: <why>". */
  void
  validate () const;
};

/** \return the number of built-in part types (4). */
PCL_SYMMETRY_EXPORT int
numPartTypes ();

/** \brief A built-in part, centred on its bounding box: 0 "chair" (four legs, seat, backrest
  * and one armrest: chiral), 1 "l_bracket" (two plates, a gusset and an off-centre boss:
  * chiral), 2 "mug" (cylinder and handle), 3 "hammer" (handle, head, claw). None has a
  * rotational self-symmetry, so the true rotations are well defined.
  * \throws ParameterError for another \a type. */
PCL_SYMMETRY_EXPORT CompositeSolid
partsObject (int type);

/** \brief A few rigid 3D objects repeated under random 3D rotations and translations in a
  * volume, one of them (the chair) also mirrored, plus one-off distractors.
  *
  * Each object is placed with a uniformly random rotation and a random position in the cube
  * so that bounding spheres do not overlap, and sampled uniformly on its outer surface with
  * true outward normals (each copy independently). Gaussian noise of std \a noise is added.
  *
  * Ground truth: a set per type ("chair", "l_bracket", "mug", "hammer"), one instance per
  * copy with all its points; transforms map the first copy onto each (det = -1 for the
  * mirrored chairs). Distractor points are 0.
  *
  * \code
  * pcl_symmetry::PartsParameters parameters;
  * parameters.copies = {6, 3};  // six chairs, three brackets
  * pcl_symmetry::GeneratedScene scene = pcl_symmetry::generateParts (parameters);
  * \endcode
  * \throws ParameterError for invalid parameters or when the objects do not fit the volume. */
PCL_SYMMETRY_EXPORT GeneratedScene
generateParts (const PartsParameters& parameters);

} // namespace pcl_symmetry
