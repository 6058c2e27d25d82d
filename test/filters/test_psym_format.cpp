/** \file test_psym_format.cpp  The .psym writer and reader: exact round trips, the documented
  * byte layout, and a clear InputError (never a crash) for every kind of damaged file. */

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/filters/psym_format.h>

#include "support/temp_dir.h"

#include <gtest/gtest.h>

#include <boost/crc.hpp>

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <string>

using pcl_symmetry::InputError;
using pcl_symmetry::PsymData;
using pcl_symmetry::PsymEncoding;
using pcl_symmetry::PsymInstance;
using pcl_symmetry::PsymUrshape;

namespace {

/** Two sets (int16 and float32), three instances (one mirrored), four uncovered points (one
  * NaN), with or without colour. */
PsymData
sampleData (bool color)
{
  PsymData data;
  data.offset = Eigen::Vector3d (512345.125, 5403210.5, 123.25);
  data.unit_in_metres = 1.0;
  data.num_input_points = 1000;
  data.has_color = color;
  PsymUrshape a;
  a.set_id = 1;
  a.name = "window_a";
  a.encoding = PsymEncoding::int16;
  a.origin = Eigen::Vector3d (0.5, 0.25, 1.0);
  a.step = 0.001;
  PsymUrshape b;
  b.set_id = 4;
  b.encoding = PsymEncoding::float32;
  b.origin = Eigen::Vector3d (-3.0, 0.0, 2.0);
  for (int i = 0; i < 20; ++i) {
    a.points.emplace_back (0.5 + 0.01 * i, 0.25 - 0.003 * i, 1.0 + 0.0071 * i);
    b.points.emplace_back (-3.0 + 0.1 * std::sin (i), 0.02 * i, 2.0 + 0.05 * std::cos (i));
    if (color) {
      a.rgb.insert (a.rgb.end (), {std::uint8_t (i), std::uint8_t (2 * i), std::uint8_t (200)});
      b.rgb.insert (b.rgb.end (), {std::uint8_t (255 - i), std::uint8_t (7), std::uint8_t (i)});
    }
  }
  pcl_symmetry::snapToEncoding (a);
  pcl_symmetry::snapToEncoding (b);
  data.urshapes = {a, b};
  PsymInstance first;
  first.set_id = 1;
  first.instance_id = 1;
  first.score = 1.0;
  PsymInstance second = first;
  second.instance_id = 2;
  second.transform (0, 3) = 3.6;
  PsymInstance mirrored;
  mirrored.set_id = 4;
  mirrored.instance_id = 7;
  mirrored.score = 0.5;
  mirrored.transform (0, 0) = -1.0;
  mirrored.transform (0, 3) = 7.2;
  data.instances = {first, second, mirrored};
  data.uncovered_xyz = {1.0f, 2.0f, 3.0f, 0.1f, 0.2f, 0.3f,
                        std::numeric_limits<float>::quiet_NaN (), 0.0f, -0.0f,
                        1e-30f, -123456.7f, 3.4e38f};
  if (color)
    data.uncovered_rgb = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  return data;
}

std::uint32_t
crc32 (const std::string& bytes, std::size_t begin, std::size_t end)
{
  boost::crc_32_type crc;
  crc.process_bytes (bytes.data () + begin, end - begin);
  return crc.checksum ();
}

void
putU32 (std::string& bytes, std::size_t at, std::uint32_t v)
{
  for (int i = 0; i < 4; ++i)
    bytes[at + i] = static_cast<char> (v >> (8 * i));
}

void
putU64 (std::string& bytes, std::size_t at, std::uint64_t v)
{
  for (int i = 0; i < 8; ++i)
    bytes[at + i] = static_cast<char> (v >> (8 * i));
}

std::uint64_t
getU64 (const std::string& bytes, std::size_t at)
{
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i)
    v |= static_cast<std::uint64_t> (static_cast<unsigned char> (bytes[at + i])) << (8 * i);
  return v;
}

std::uint32_t
getU32 (const std::string& bytes, std::size_t at)
{
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i)
    v |= static_cast<std::uint32_t> (static_cast<unsigned char> (bytes[at + i])) << (8 * i);
  return v;
}

/** Re-sign the header after a patch, so that the check behind the CRC is what is tested. */
void
resignHeader (std::string& bytes)
{
  putU32 (bytes, 92, crc32 (bytes, 0, 92));
}

/** The message of the InputError decodePsym throws for \a bytes; fails when none. */
std::string
decodeError (const std::string& bytes)
{
  try {
    pcl_symmetry::decodePsym (bytes, "bad.psym");
  }
  catch (const InputError& e) {
    return e.what ();
  }
  catch (const std::exception& e) {
    ADD_FAILURE () << "not an InputError: " << e.what ();
    return "";
  }
  ADD_FAILURE () << "no error for " << bytes.size () << " bytes";
  return "";
}

bool
sameBits (float a, float b)
{
  return std::memcmp (&a, &b, sizeof a) == 0;
}

void
expectEqual (const PsymData& a, const PsymData& b)
{
  EXPECT_EQ (a.offset, b.offset);
  EXPECT_EQ (a.unit_in_metres, b.unit_in_metres);
  EXPECT_EQ (a.num_input_points, b.num_input_points);
  EXPECT_EQ (a.has_color, b.has_color);
  ASSERT_EQ (a.urshapes.size (), b.urshapes.size ());
  for (std::size_t s = 0; s < a.urshapes.size (); ++s) {
    EXPECT_EQ (a.urshapes[s].set_id, b.urshapes[s].set_id);
    EXPECT_EQ (a.urshapes[s].name, b.urshapes[s].name);
    EXPECT_EQ (a.urshapes[s].encoding, b.urshapes[s].encoding);
    EXPECT_EQ (a.urshapes[s].origin, b.urshapes[s].origin);
    EXPECT_EQ (a.urshapes[s].step, b.urshapes[s].step);
    EXPECT_EQ (a.urshapes[s].points, b.urshapes[s].points); // exact doubles
    EXPECT_EQ (a.urshapes[s].rgb, b.urshapes[s].rgb);
  }
  ASSERT_EQ (a.instances.size (), b.instances.size ());
  for (std::size_t i = 0; i < a.instances.size (); ++i) {
    EXPECT_EQ (a.instances[i].set_id, b.instances[i].set_id);
    EXPECT_EQ (a.instances[i].instance_id, b.instances[i].instance_id);
    EXPECT_EQ (a.instances[i].score, b.instances[i].score);
    EXPECT_EQ (a.instances[i].transform, b.instances[i].transform);
  }
  ASSERT_EQ (a.uncovered_xyz.size (), b.uncovered_xyz.size ());
  for (std::size_t i = 0; i < a.uncovered_xyz.size (); ++i)
    EXPECT_TRUE (sameBits (a.uncovered_xyz[i], b.uncovered_xyz[i])) << i;
  EXPECT_EQ (a.uncovered_rgb, b.uncovered_rgb);
}

} // namespace

TEST (PsymFormat, RoundTripIsExact)
{
  for (const bool color : {false, true}) {
    const PsymData data = sampleData (color);
    const std::string bytes = pcl_symmetry::encodePsym (data);
    expectEqual (pcl_symmetry::decodePsym (bytes), data);
    // Deterministic: the same data gives the same bytes.
    EXPECT_EQ (pcl_symmetry::encodePsym (data), bytes);
  }
}

TEST (PsymFormat, EveryEncodingRoundTrips)
{
  for (const PsymEncoding encoding : {PsymEncoding::float32, PsymEncoding::float64,
                                      PsymEncoding::int16, PsymEncoding::int32}) {
    PsymData data = sampleData (false);
    PsymUrshape& urshape = data.urshapes[0];
    urshape.encoding = encoding;
    urshape.step = (encoding == PsymEncoding::int16 || encoding == PsymEncoding::int32) ? 0.0005 : 0.0;
    urshape.points = {{0.123456789, -1.5, 2.0}, {0.5, 0.25, 1.0}};
    const std::vector<Eigen::Vector3d> original = urshape.points;
    pcl_symmetry::snapToEncoding (urshape);
    for (std::size_t i = 0; i < original.size (); ++i) {
      const double bound = urshape.step > 0.0 ? urshape.step / 2.0 + 1e-12 : 1e-6;
      EXPECT_LE ((urshape.points[i] - original[i]).cwiseAbs ().maxCoeff (), bound)
          << pcl_symmetry::toString (encoding);
    }
    const PsymData back = pcl_symmetry::decodePsym (pcl_symmetry::encodePsym (data));
    EXPECT_EQ (back.urshapes[0].points, urshape.points) << pcl_symmetry::toString (encoding);
    // Snapping again changes nothing.
    PsymUrshape again = urshape;
    pcl_symmetry::snapToEncoding (again);
    EXPECT_EQ (again.points, urshape.points);
  }
}

TEST (PsymFormat, ByteLayoutIsTheDocumentedOne)
{
  const PsymData data = sampleData (false);
  const std::string bytes = pcl_symmetry::encodePsym (data);
  ASSERT_GE (bytes.size (), 96u + 3 * 16u);
  EXPECT_EQ (bytes.substr (0, 8), std::string ("PSYM\r\n\x1a\n", 8));
  EXPECT_EQ (bytes.substr (8, 4), std::string ("\x01\x00\x00\x00", 4));  // version 1.0, LE
  EXPECT_EQ (bytes.substr (12, 4), std::string ("\x60\x00\x00\x00", 4)); // header size 96
  EXPECT_EQ (bytes[20], '\x03');                                          // 3 sections
  EXPECT_EQ (bytes[24], '\x02');                                          // 2 sets
  EXPECT_EQ (bytes[28], '\x03');                                          // 3 instances
  EXPECT_EQ (getU64 (bytes, 32), 40u);                                    // urshape points
  EXPECT_EQ (getU64 (bytes, 40), 4u);                                     // uncovered
  EXPECT_EQ (getU64 (bytes, 48), 1000u);
  double offset_x;
  const std::uint64_t bits = getU64 (bytes, 56);
  std::memcpy (&offset_x, &bits, sizeof offset_x);
  EXPECT_EQ (offset_x, 512345.125);
  EXPECT_EQ (crc32 (bytes, 0, 92), getU32 (bytes, 92));
  // Sections: URSH, XFRM, UNCV, each tag, u64 length, payload, CRC32 of tag..payload.
  std::size_t at = 96;
  for (const char* tag : {"URSH", "XFRM", "UNCV"}) {
    ASSERT_LE (at + 12, bytes.size ());
    EXPECT_EQ (bytes.substr (at, 4), tag);
    const std::uint64_t length = getU64 (bytes, at + 4);
    ASSERT_LE (at + 16 + length, bytes.size ());
    const std::uint32_t crc = getU32 (bytes, at + 12 + length);
    EXPECT_EQ (crc, crc32 (bytes, at, at + 12 + length)) << tag;
    if (std::string (tag) == "XFRM") {
      EXPECT_EQ (length, 3u * 144u);
    }
    if (std::string (tag) == "UNCV") {
      EXPECT_EQ (length, 4u * 12u);
      EXPECT_EQ (bytes.substr (at + 12, 4), std::string ("\x00\x00\x80\x3f", 4)); // 1.0f LE
    }
    at += 16 + length;
  }
  EXPECT_EQ (at, bytes.size ());
}

TEST (PsymFormat, BadMagic)
{
  std::string bytes = pcl_symmetry::encodePsym (sampleData (false));
  bytes[1] = 'X';
  EXPECT_EQ (decodeError (bytes), "bad.psym: bad magic (not a .psym file)");
  EXPECT_EQ (decodeError ("ply\nformat ascii 1.0\n"), "bad.psym: bad magic (not a .psym file)");
  EXPECT_EQ (decodeError (""), "bad.psym: empty file (not a .psym file)");
}

TEST (PsymFormat, UnsupportedVersion)
{
  std::string bytes = pcl_symmetry::encodePsym (sampleData (false));
  bytes[8] = 2;
  EXPECT_EQ (decodeError (bytes),
             "bad.psym: unsupported format version 2.0 (this reader reads 1.x)");
  // A later minor version of 1 is read (its header re-signed).
  std::string minor = pcl_symmetry::encodePsym (sampleData (false));
  minor[10] = 3;
  resignHeader (minor);
  EXPECT_EQ (pcl_symmetry::decodePsym (minor).instances.size (), 3u);
}

TEST (PsymFormat, TruncatedAnywhereIsAnError)
{
  for (const bool color : {false, true}) {
    const std::string bytes = pcl_symmetry::encodePsym (sampleData (color));
    for (std::size_t size = 0; size < bytes.size (); ++size) {
      const std::string message = decodeError (bytes.substr (0, size));
      EXPECT_EQ (message.rfind ("bad.psym: ", 0), 0u) << message;
      if (size >= 8 && size < 96) {
        EXPECT_NE (message.find ("truncated header"), std::string::npos) << size << ": " << message;
      }
      if (size >= 96) {
        EXPECT_TRUE (message.find ("truncated") != std::string::npos ||
                     message.find ("do not fit the file size") != std::string::npos)
            << size << ": " << message;
      }
    }
  }
  // Cut inside the last section: that section is named.
  const std::string bytes = pcl_symmetry::encodePsym (sampleData (false));
  EXPECT_NE (decodeError (bytes.substr (0, bytes.size () - 2)).find ("section 3 (UNCV) truncated"),
             std::string::npos);
}

TEST (PsymFormat, FlippedByteIsDetected)
{
  const std::string bytes = pcl_symmetry::encodePsym (sampleData (true));
  for (std::size_t at = 0; at < bytes.size (); ++at) {
    std::string damaged = bytes;
    damaged[at] = static_cast<char> (damaged[at] ^ 0x10);
    const std::string message = decodeError (damaged);
    EXPECT_EQ (message.rfind ("bad.psym: ", 0), 0u) << at << ": " << message;
  }
  // A flipped bit inside a payload is a checksum mismatch of that section.
  std::string damaged = bytes;
  damaged[96 + 12 + 30] ^= 0x01;
  EXPECT_EQ (decodeError (damaged), "bad.psym: checksum mismatch in section 1 (URSH)");
  damaged = bytes;
  damaged[60] ^= 0x01; // the offset, in the header
  EXPECT_EQ (decodeError (damaged), "bad.psym: checksum mismatch in the header");
  damaged = bytes;
  damaged[bytes.size () - 5] ^= 0x40; // the last colour byte
  EXPECT_EQ (decodeError (damaged), "bad.psym: checksum mismatch in section 5 (PCOL)");
}

TEST (PsymFormat, AbsurdCountsAreRefusedBeforeAllocating)
{
  const std::string bytes = pcl_symmetry::encodePsym (sampleData (false));
  struct Patch
  {
    std::size_t at;
    std::uint64_t value;
    bool wide;
  };
  for (const Patch& patch : {Patch{40, std::uint64_t (1) << 60, true},   // uncovered
                             Patch{40, ~std::uint64_t (0), true},
                             Patch{32, std::uint64_t (1) << 62, true},   // urshape points
                             Patch{28, 0xffffffffu, false},              // instances
                             Patch{24, 0x7fffffffu, false},              // sets
                             Patch{20, 0xffffffffu, false}}) {           // sections
    std::string damaged = bytes;
    if (patch.wide)
      putU64 (damaged, patch.at, patch.value);
    else
      putU32 (damaged, patch.at, static_cast<std::uint32_t> (patch.value));
    resignHeader (damaged);
    const std::string message = decodeError (damaged);
    EXPECT_NE (message.find ("header counts do not fit the file size"), std::string::npos)
        << patch.at << ": " << message;
  }
  // A section length beyond the file.
  std::string damaged = bytes;
  putU64 (damaged, 100, std::uint64_t (1) << 62);
  EXPECT_NE (decodeError (damaged).find ("section 1 (URSH) truncated"), std::string::npos);
  // Counts that fit the file but disagree with the sections.
  damaged = bytes;
  putU64 (damaged, 40, 3);
  resignHeader (damaged);
  EXPECT_NE (decodeError (damaged).find ("section 3 (UNCV): 48 bytes for 3 points"),
             std::string::npos)
      << decodeError (damaged);
  // Trailing garbage.
  EXPECT_NE (decodeError (bytes + "xyz").find ("3 unexpected bytes after the last section"),
             std::string::npos);
}

TEST (PsymFormat, UnknownSectionsAreSkipped)
{
  std::string bytes = pcl_symmetry::encodePsym (sampleData (false));
  std::string section = std::string ("NOTE", 4) + std::string ("\x05\0\0\0\0\0\0\0", 8) + "hello";
  boost::crc_32_type crc;
  crc.process_bytes (section.data (), section.size ());
  section += std::string (4, '\0');
  putU32 (section, section.size () - 4, crc.checksum ());
  bytes += section;
  putU32 (bytes, 20, 4);
  resignHeader (bytes);
  expectEqual (pcl_symmetry::decodePsym (bytes), sampleData (false));
}

TEST (PsymFormat, FilesAreWrittenAndReadByPath)
{
  pcl_symmetry::test::TempDir dir;
  const std::string path = dir.path ("data.psym");
  const PsymData data = sampleData (true);
  pcl_symmetry::writePsymFile (path, data);
  expectEqual (pcl_symmetry::readPsymFile (path), data);
  try {
    pcl_symmetry::readPsymFile (dir.path ("missing.psym"));
    FAIL () << "no error";
  }
  catch (const InputError& e) {
    EXPECT_EQ (std::string (e.what ()).rfind (dir.path ("missing.psym") + ": cannot open", 0), 0u)
        << e.what ();
  }
  EXPECT_THROW (pcl_symmetry::readPsymFile (dir.path ()), InputError);
  // A damaged file names its path.
  std::string bytes = pcl_symmetry::encodePsym (data);
  bytes[200] ^= 0x01;
  std::ofstream (dir.path ("damaged.psym"), std::ios::binary) << bytes;
  try {
    pcl_symmetry::readPsymFile (dir.path ("damaged.psym"));
    FAIL () << "no error";
  }
  catch (const InputError& e) {
    EXPECT_EQ (std::string (e.what ()), dir.path ("damaged.psym") +
                                            ": checksum mismatch in section 1 (URSH)");
  }
}

TEST (PsymFormat, InconsistentDataIsNotWritten)
{
  PsymData data = sampleData (true);
  data.uncovered_rgb.pop_back ();
  EXPECT_THROW (pcl_symmetry::encodePsym (data), std::invalid_argument);
  data = sampleData (false);
  data.instances[0].set_id = 99;
  EXPECT_THROW (pcl_symmetry::encodePsym (data), std::invalid_argument);
  data = sampleData (false);
  data.instances[1].instance_id = 1;
  EXPECT_THROW (pcl_symmetry::encodePsym (data), std::invalid_argument);
  data = sampleData (false);
  data.urshapes[0].points.emplace_back (1000.0, 0.0, 0.0); // beyond int16 at 1 mm
  EXPECT_THROW (pcl_symmetry::encodePsym (data), std::invalid_argument);
  EXPECT_THROW (pcl_symmetry::snapToEncoding (data.urshapes[0]), std::invalid_argument);
}
