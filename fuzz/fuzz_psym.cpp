/* libFuzzer harness: decodePsym (), the .psym reader of formats 1.0 and 2.0 (readPsymFile ()
 * reads the file and calls it), with 2.0's codec headers, xz decoder and pre-filter. Every
 * section carries a CRC32, so random mutations would almost never get past the checksums: the
 * harness first rewrites the header's and each section's CRC to match the mutated bytes, so
 * that the fuzzer explores what follows (the checksum checks themselves are unit-tested in
 * test/filters/test_psym_format.cpp). A file the reader accepts must survive a round trip:
 * encodePsym () of it (2.0) decodes to data that encodes to the same bytes, and so does its
 * 1.0 encoding when it has no instance extents (EXTN, 2.0 only). Seeds: fuzz/corpus/psym/
 * (1.0 and 2.0 files, the 2.0 ones named *_v2). */

#include "fuzz_support.h"

#include <pcl_symmetry/filters/psym_format.h>

#include <boost/crc.hpp>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace {

std::uint64_t
readLe (const std::string& bytes, std::size_t at, int size)
{
  std::uint64_t value = 0;
  for (int i = size - 1; i >= 0; --i)
    value = (value << 8) | static_cast<unsigned char> (bytes[at + i]);
  return (value);
}

void
writeCrc (std::string& bytes, std::size_t start, std::size_t length)
{
  boost::crc_32_type crc;
  crc.process_bytes (bytes.data () + start, length);
  std::uint32_t value = crc.checksum ();
  for (int i = 0; i < 4; ++i, value >>= 8)
    bytes[start + length + i] = static_cast<char> (value & 0xFF);
}

/** Make the header CRC (bytes 92..95, of bytes 0..91) and the CRC after each complete section
  * match the bytes, following docs/psym_format.md's layout as far as the lengths allow. */
void
fixChecksums (std::string& bytes)
{
  constexpr std::size_t header_crc_at = 92;
  if (bytes.size () < header_crc_at + 4)
    return;
  writeCrc (bytes, 0, header_crc_at);
  std::size_t at = static_cast<std::size_t> (readLe (bytes, 12, 4));
  while (at <= bytes.size () && bytes.size () - at >= 16) {
    const std::uint64_t length = readLe (bytes, at + 4, 8);
    if (length > bytes.size () - at - 16)
      return;
    writeCrc (bytes, at, 12 + static_cast<std::size_t> (length));
    at += 16 + static_cast<std::size_t> (length);
  }
}

} // namespace

extern "C" int
LLVMFuzzerTestOneInput (const std::uint8_t* data, std::size_t size)
{
  const std::string source = "fuzz.psym";
  std::string bytes (reinterpret_cast<const char*> (data), size);
  fixChecksums (bytes);
  pcl_symmetry::PsymData decoded;
  try
  {
    decoded = pcl_symmetry::decodePsym (bytes, source);
  }
  catch (const pcl_symmetry::InputError& e)
  {
    pcl_symmetry::fuzz::checkInputError (e, source);
    return (0);
  }
  try
  {
    const std::string written = pcl_symmetry::encodePsym (decoded);
    const std::string again =
        pcl_symmetry::encodePsym (pcl_symmetry::decodePsym (written, "written"));
    if (again != written)
      pcl_symmetry::fuzz::fail (".psym round trip changes the bytes");
    // 1.0 has no instance extents (EXTN): only files without them have a 1.0 encoding.
    const bool extents = std::any_of (decoded.instances.begin (), decoded.instances.end (),
                                      [] (const pcl_symmetry::PsymInstance& instance) {
                                        return !instance.restore.empty () || !instance.verbatim.empty ();
                                      });
    if (!extents) {
      const std::string plain = pcl_symmetry::encodePsym (decoded, 1);
      if (pcl_symmetry::encodePsym (pcl_symmetry::decodePsym (plain, "written as 1.0")) != written)
        pcl_symmetry::fuzz::fail (".psym 1.0 and 2.0 encodings of one file differ in content");
    }
  }
  catch (const std::exception& e)
  {
    pcl_symmetry::fuzz::fail (std::string ("a decoded .psym does not round-trip: ") + e.what ());
  }
  return (0);
}
