#pragma once

/** \file psym_coding.h  How a .psym 2.0 section payload is coded (docs/psym_format.md, "Format
  * 2.0"): a reversible pre-filter for arrays of x y z values, and the codec header + xz (LZMA2)
  * entropy coder every 2.0 payload goes through. Lossless: decoding gives back the same bytes.
  *
  * \code
  * // Writer: UNCV payload of n float32 triples.
  * const std::string filtered = pcl_symmetry::prefilterTriples (raw.data (), n, 4);
  * const std::string stored = pcl_symmetry::encodePsymPayload (filtered);
  * // Reader: check the declared length before decoding anything.
  * const pcl_symmetry::PsymCodedPayload coded =
  *     pcl_symmetry::readPsymPayloadHeader (stored.data (), stored.size ());
  * if (coded.raw_length != 12 * n)
  *   throw std::runtime_error ("wrong raw length");
  * const std::string filtered_again = pcl_symmetry::decodePsymPayload (coded);
  * const std::string raw_again = pcl_symmetry::unprefilterTriples (filtered_again.data (), n, 4);
  * \endcode */

#include <pcl_symmetry/filters/exports.h>

#include <cstddef>
#include <cstdint>
#include <string>

namespace pcl_symmetry {

/** \brief How the bytes of a 2.0 payload are stored after its codec header. */
enum class PsymCodec : std::uint8_t
{
  /** The raw bytes as they are (what the writer picks when xz would not make them smaller). */
  stored = 0,
  /** A single .xz stream (LZMA2 only, integrity check "none": the section's CRC32 covers it). */
  xz = 1
};

/** Bytes of the codec header at the start of every 2.0 payload: u8 codec, u64 raw length. */
constexpr std::size_t kPsymCodecHeaderSize = 9;

/** Memory the reader gives the xz decoder (bytes): enough for the writer's dictionaries
  * (at most 8 MiB, xz's preset 6), refused beyond. */
constexpr std::uint64_t kPsymXzMemoryLimit = std::uint64_t (16) << 20;

/** \brief A 2.0 payload split into its codec header and its coded bytes (which stay in the
  * caller's buffer). */
struct PCL_SYMMETRY_FILTERS_EXPORT PsymCodedPayload
{
  PsymCodec codec = PsymCodec::stored;
  /** Length of the payload once decoded, as the codec header declares it (unchecked). */
  std::uint64_t raw_length = 0;
  /** The coded bytes, after the codec header. */
  const char* coded = nullptr;
  std::size_t coded_size = 0;
};

/** \brief The pre-filter of the point arrays (URSH points, UNCV): reorders \a count triples
  * (x y z interleaved) of \a width-byte little-endian words so that an entropy coder finds
  * their redundancy. Three steps, each a bijection: (1) split into three planes, all x, then all
  * y, then all z; (2) replace each word by its difference from the previous word of its plane
  * (modulo 2^(8 width); the first word from 0), which is small for neighbouring points and,
  * for float32, for neighbouring bit patterns; (3) zigzag each difference (0, -1, 1, -2, ...
  * -> 0, 1, 2, 3, ..., so that small negative differences have zero high bytes too) and group
  * the bytes by significance: the lowest byte of every word, then the next byte, ... Any byte
  * string is a valid input, NaN payloads included.
  * \param[in] data 3 \a count \a width bytes
  * \param[in] count number of triples
  * \param[in] width bytes of one value: 1, 2, 4 or 8
  * \return 3 \a count \a width bytes
  * \throws std::invalid_argument for another width. */
PCL_SYMMETRY_FILTERS_EXPORT std::string
prefilterTriples (const char* data, std::size_t count, std::size_t width);

/** \brief The inverse of prefilterTriples (): unprefilterTriples (prefilterTriples (d, n, w),
  * n, w) gives \a d back, bit for bit (and the other way round). Same parameters. */
PCL_SYMMETRY_FILTERS_EXPORT std::string
unprefilterTriples (const char* data, std::size_t count, std::size_t width);

/** \brief Codes \a raw as a 2.0 payload: codec header, then the .xz stream of \a raw when
  * that is shorter than \a raw, else \a raw itself (PsymCodec::stored). Deterministic: the
  * same bytes give the same payload.
  * \throws std::runtime_error when liblzma fails (out of memory). */
PCL_SYMMETRY_FILTERS_EXPORT std::string
encodePsymPayload (const std::string& raw);

/** \brief Reads the codec header of the 2.0 payload \a payload (\a size bytes). Allocates
  * nothing: the caller checks raw_length against what the file can hold before
  * decodePsymPayload ().
  * \throws std::runtime_error "codec header truncated: 5 of 9 bytes", "unknown codec 7". */
PCL_SYMMETRY_FILTERS_EXPORT PsymCodedPayload
readPsymPayloadHeader (const char* payload, std::size_t size);

/** \brief Decodes \a payload into exactly payload.raw_length bytes (allocated here, once).
  * \throws std::runtime_error when the stored bytes are not exactly raw_length long, or the
  *         .xz stream is damaged, truncated, decodes to fewer or more than raw_length bytes,
  *         has bytes after its end, or needs more than kPsymXzMemoryLimit to decode. */
PCL_SYMMETRY_FILTERS_EXPORT std::string
decodePsymPayload (const PsymCodedPayload& payload);

} // namespace pcl_symmetry
