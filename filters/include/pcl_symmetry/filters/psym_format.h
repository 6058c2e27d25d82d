#pragma once

/** \file psym_format.h  The .psym file format (docs/psym_format.md): a point cloud compressed
  * by its symmetry, as plain data, and its byte-level writer and reader. */

#include <pcl_symmetry/filters/exports.h>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace pcl_symmetry {

/** The 8 bytes every .psym file starts with: "PSYM", CR, LF, 0x1A, LF (as PNG's signature, it
  * catches text-mode transfers and truncated first lines). */
constexpr char kPsymMagic[8] = {'P', 'S', 'Y', 'M', '\r', '\n', '\x1a', '\n'};
/** Format version written by default: 2.0, every section payload entropy coded
  * (psym_coding.h). The reader reads major versions 1 (plain payloads) and 2, any minor
  * version; encodePsym () still writes 1.0 on request. */
constexpr std::uint16_t kPsymVersionMajor = 2;
constexpr std::uint16_t kPsymVersionMinor = 0;
/** 2.0: a file decodes to at most this many payload bytes per byte it has after its header
  * (decompression bombs: the reader refuses more before allocating it; the writer pads the
  * rare file of nearly identical points that would compress better). */
constexpr std::uint64_t kPsymDecodedBytesPerFileByte = 1024;

/** \brief How the points of an urshape are stored. */
enum class PsymEncoding : std::uint8_t
{
  /** float32 offsets from the set's origin (about 7 significant digits). */
  float32 = 0,
  /** float64 offsets from the set's origin. */
  float64 = 1,
  /** int16 multiples of the set's step, from the origin (|k| <= 32767). */
  int16 = 2,
  /** int32 multiples of the set's step, from the origin. */
  int32 = 3
};

/** \return "float32", "float64", "int16" or "int32". */
PCL_SYMMETRY_FILTERS_EXPORT const char*
toString (PsymEncoding encoding);

/** \brief One instance set's urshape: its points in the set's reference (urshape) frame, local
  * coordinates (file coordinates - PsymData::offset). */
struct PCL_SYMMETRY_FILTERS_EXPORT PsymUrshape
{
  /** The instance set id (>= 1, unique in the file). */
  std::uint32_t set_id = 0;
  /** The set's name, may be empty (at most 65535 bytes). */
  std::string name;
  PsymEncoding encoding = PsymEncoding::float32;
  /** Origin the points are stored relative to (local frame, metres / file units). */
  Eigen::Vector3d origin = Eigen::Vector3d::Zero ();
  /** Quantisation step for int16 / int32 (> 0); 0 for the float encodings. */
  double step = 0.0;
  /** The points, urshape frame. Only values the encoding can represent exactly are written
    * exactly (see snapToEncoding ()); the writer rounds the others. */
  std::vector<Eigen::Vector3d> points;
  /** One colour per point (r g b), or empty when the file has no colour. */
  std::vector<std::uint8_t> rgb;
};

/** \brief One instance: which set, its global id, and urshape frame -> instance (local). */
struct PCL_SYMMETRY_FILTERS_EXPORT PsymInstance
{
  std::uint32_t set_id = 0;
  std::uint32_t instance_id = 0;
  double score = 0.0;
  Eigen::Matrix4d transform = Eigen::Matrix4d::Identity ();
  /** Per point of its set's urshape, 1 when the point is restored into this instance (the
    * urshape's surface that the instance had); empty: every point is. */
  std::vector<std::uint8_t> restore;
  /** The instance's own points that are stored verbatim (those the urshape does not
    * represent): indices into the uncovered points, ascending. */
  std::vector<std::uint64_t> verbatim;
};

/** \brief The content of a .psym file. */
struct PCL_SYMMETRY_FILTERS_EXPORT PsymData
{
  /** File coordinates = local + offset (SymmetrySet::offset of the compressed cloud). */
  Eigen::Vector3d offset = Eigen::Vector3d::Zero ();
  /** Size of one coordinate unit in metres (1 = metres; 0 = unknown). */
  double unit_in_metres = 1.0;
  /** Points of the cloud that was compressed (informative). */
  std::uint64_t num_input_points = 0;
  /** True when the urshapes and uncovered points carry colour (rgb filled everywhere). */
  bool has_color = false;
  /** One urshape per instance set, in set order. */
  std::vector<PsymUrshape> urshapes;
  /** All instances, grouped by set, in set order. */
  std::vector<PsymInstance> instances;
  /** Points no instance covers, local frame, exactly the input's float values (NaN kept). */
  std::vector<float> uncovered_xyz;
  /** Their colours (3 bytes a point) when has_color, else empty. */
  std::vector<std::uint8_t> uncovered_rgb;

  /** \return the number of uncovered points (uncovered_xyz.size () / 3). */
  std::size_t
  numUncovered () const
  {
    return uncovered_xyz.size () / 3;
  }
};

/** \brief Replace every point of \a urshape by the value its encoding stores, so that writing
  * and reading give back the same doubles, bit for bit. For int16/int32 the point becomes
  * origin + step * k with k = round ((p - origin) / step).
  * \throws std::invalid_argument when a quantised coordinate does not fit the integer type,
  *         or the step is not finite and positive for an integer encoding. */
PCL_SYMMETRY_FILTERS_EXPORT void
snapToEncoding (PsymUrshape& urshape);

/** \brief Serialise \a data as the bytes of a .psym file (docs/psym_format.md).
  * \param[in] data what to write
  * \param[in] version_major 2 (default: coded payloads) or 1 (the plain 1.0 layout, for
  *            readers of 1.x)
  * \throws std::invalid_argument when \a data is inconsistent (colour sizes, instance set ids
  *         without an urshape, a coordinate that does not fit its encoding; the message names
  *         the field) or \a version_major is neither 1 nor 2; std::runtime_error when the
  *         entropy coder fails (out of memory). */
PCL_SYMMETRY_FILTERS_EXPORT std::string
encodePsym (const PsymData& data, std::uint16_t version_major = kPsymVersionMajor);

/** \brief Parse the bytes of a .psym file, version 1.x or 2.x. Every length and count is
  * checked against the bytes left (1.x) or the decoding budget (2.x: the header's counts and
  * kPsymDecodedBytesPerFileByte) before anything is allocated; every section's CRC32 is checked,
  * and every 2.x payload must decode to exactly the length its codec header declares.
  * \param[in] bytes the whole file
  * \param[in] source the name that starts error messages (the path)
  * \throws InputError "<source>: <what is wrong>", e.g. "a.psym: bad magic (not a .psym
  *         file)", "a.psym: unsupported format version 3.0 (this reader reads 1.x and 2.x)",
  *         "a.psym: section 2 (XFRM) truncated: needs 1096 bytes, 17 left",
  *         "a.psym: checksum mismatch in section 1 (URSH)",
  *         "a.psym: section 3 (UNCV): damaged or truncated .xz stream". */
PCL_SYMMETRY_FILTERS_EXPORT PsymData
decodePsym (const std::string& bytes, const std::string& source = "data.psym");

/** \brief Write \a data to \a path atomically (writeFileAtomically).
  * \throws OutputError naming \a path; std::invalid_argument as encodePsym (). */
PCL_SYMMETRY_FILTERS_EXPORT void
writePsymFile (const std::string& path, const PsymData& data);

/** \brief Read a .psym file. \throws InputError naming \a path (missing, unreadable, or any
  * problem decodePsym () reports). */
PCL_SYMMETRY_FILTERS_EXPORT PsymData
readPsymFile (const std::string& path);

} // namespace pcl_symmetry
