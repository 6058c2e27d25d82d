#pragma once

#include <pcl_symmetry/common/symmetry_set.h>
#include <pcl_symmetry/exports.h>

#include <string>

namespace pcl_symmetry {

/** The schema tag written to and required in every symmetry.json. */
constexpr const char* kSymmetryFormat = "pcl_symmetry/1";

/** \brief Serialise \a symmetry as symmetry.json text (schema in docs/symmetry_json.md).
  * Transforms are written in file coordinates. Deterministic: the same set gives the same
  * bytes, timings aside.
  * \param[in] with_point_indices also write each instance's point indices ("points"), for
  *            files that travel without labels.pcd. */
PCL_SYMMETRY_EXPORT std::string
symmetryToJson (const SymmetrySet& symmetry, bool with_point_indices = false);

/** \brief Parse symmetry.json text. Every field is checked.
  * \param[in] source name used in error messages (the file path).
  * \throws InputError "<source>: <field path>: <problem>", e.g.
  *         "out/symmetry.json: instance_sets[0].instances[2].transform: expected 4x4 numbers". */
PCL_SYMMETRY_EXPORT SymmetrySet
symmetryFromJson (const std::string& text, const std::string& source = "symmetry.json");

/** \brief Read and parse a symmetry.json file. \throws InputError. */
PCL_SYMMETRY_EXPORT SymmetrySet
readSymmetryFile (const std::string& path);

/** \brief Write \a symmetry to \a path atomically. \throws OutputError. */
PCL_SYMMETRY_EXPORT void
writeSymmetryFile (const std::string& path, const SymmetrySet& symmetry,
                   bool with_point_indices = false);

} // namespace pcl_symmetry
