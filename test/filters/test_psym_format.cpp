/** \file test_psym_format.cpp  The .psym writer and reader, formats 1.0 and 2.0: exact round
  * trips, the documented byte layouts, the 2.0 pre-filter and codec, and a clear InputError
  * (never a crash, never an allocation the file cannot back) for every kind of damaged file. */

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/filters/psym_coding.h>
#include <pcl_symmetry/filters/psym_format.h>

#include "support/temp_dir.h"

#include <gtest/gtest.h>

#include <boost/crc.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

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

float
floatFromBits (std::uint32_t bits)
{
  float v;
  std::memcpy (&v, &bits, sizeof v);
  return v;
}

/** Where a section of a .psym file is: its first byte (the tag) and its payload length. */
struct SectionAt
{
  std::string tag;
  std::size_t at = 0;
  std::uint64_t length = 0;
};

std::vector<SectionAt>
sectionsOf (const std::string& bytes)
{
  std::vector<SectionAt> sections;
  std::size_t at = getU32 (bytes, 12);
  while (at + 16 <= bytes.size ()) {
    const std::uint64_t length = getU64 (bytes, at + 4);
    sections.push_back ({bytes.substr (at, 4), at, length});
    at += 16 + static_cast<std::size_t> (length);
  }
  return sections;
}

SectionAt
sectionOf (const std::string& bytes, const std::string& tag)
{
  for (const SectionAt& section : sectionsOf (bytes))
    if (section.tag == tag)
      return section;
  ADD_FAILURE () << "no section " << tag;
  return {};
}

std::string
payloadOf (const std::string& bytes, const std::string& tag)
{
  const SectionAt section = sectionOf (bytes, tag);
  return bytes.substr (section.at + 12, static_cast<std::size_t> (section.length));
}

/** Re-sign a section after a patch of its payload. */
void
resignSection (std::string& bytes, const SectionAt& section)
{
  const std::size_t end = section.at + 12 + static_cast<std::size_t> (section.length);
  putU32 (bytes, end, crc32 (bytes, section.at, end));
}

/** \a bytes with the payload of section \a tag replaced by \a payload, length and CRC fixed. */
std::string
withPayload (const std::string& bytes, const std::string& tag, const std::string& payload)
{
  const SectionAt section = sectionOf (bytes, tag);
  std::string out = bytes.substr (0, section.at + 4);
  out += std::string (8, '\0');
  putU64 (out, section.at + 4, payload.size ());
  out += payload + std::string (4, '\0');
  resignSection (out, {tag, section.at, payload.size ()});
  return out + bytes.substr (section.at + 16 + static_cast<std::size_t> (section.length));
}

/** A 2.0 codec header: codec, raw length. */
std::string
codecHeader (pcl_symmetry::PsymCodec codec, std::uint64_t raw_length)
{
  std::string header (9, '\0');
  header[0] = static_cast<char> (codec);
  putU64 (header, 1, raw_length);
  return header;
}

/** As the fuzz harness does: every CRC made to match the bytes (fuzz/fuzz_psym.cpp). */
void
resignAll (std::string& bytes)
{
  if (bytes.size () < 96)
    return;
  resignHeader (bytes);
  std::size_t at = getU32 (bytes, 12);
  while (at <= bytes.size () && bytes.size () - at >= 16) {
    const std::uint64_t length = getU64 (bytes, at + 4);
    if (length > bytes.size () - at - 16)
      return;
    resignSection (bytes, {"", at, length});
    at += 16 + static_cast<std::size_t> (length);
  }
}

/** A scan-like cloud: \a uncovered points along scan lines with 3 mm noise (so that the coder
  * has something to find and something it cannot), special float values among them, and
  * urshapes of every encoding with a few hundred points each. */
PsymData
scanLikeData (bool color, std::size_t uncovered = 3000)
{
  PsymData data = sampleData (color);
  std::mt19937 random (7);
  std::normal_distribution<float> noise (0.0f, 0.003f);
  data.uncovered_xyz.clear ();
  data.uncovered_rgb.clear ();
  for (std::size_t i = 0; i < uncovered; ++i) {
    const float t = 0.01f * static_cast<float> (i % 500);
    const float row = 0.05f * static_cast<float> (i / 500);
    data.uncovered_xyz.insert (data.uncovered_xyz.end (),
                               {3.0f + t + noise (random), -4.5f + row + noise (random),
                                noise (random)});
    if (color)
      data.uncovered_rgb.insert (data.uncovered_rgb.end (), {std::uint8_t (100 + i % 50),
                                                             std::uint8_t (90), std::uint8_t (i % 7)});
  }
  // NaN with payloads (quiet, negative, signalling), infinities, -0, a denormal.
  const std::uint32_t specials[] = {0x7fc00001u, 0xffc12345u, 0x7f800001u, 0x7f800000u,
                                    0xff800000u, 0x80000000u, 0x00000001u, 0x7fffffffu};
  for (std::size_t k = 0; k < sizeof specials / sizeof specials[0]; ++k)
    data.uncovered_xyz[37 * k + 5] = floatFromBits (specials[k]);
  for (PsymUrshape& urshape : data.urshapes)
    for (int i = 0; i < 400; ++i) {
      urshape.points.emplace_back (
          urshape.origin + Eigen::Vector3d (0.003 * i, 0.1 * std::sin (0.05 * i), 0.001 * (i % 17)));
      if (color)
        urshape.rgb.insert (urshape.rgb.end (),
                            {std::uint8_t (i), std::uint8_t (3), std::uint8_t (250)});
    }
  PsymUrshape wide;
  wide.set_id = 9;
  wide.name = "wide";
  wide.encoding = PsymEncoding::int32;
  wide.step = 1e-5;
  PsymUrshape precise = wide;
  precise.set_id = 10;
  precise.encoding = PsymEncoding::float64;
  precise.step = 0.0;
  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector3d p (0.01 * i, -0.02 * i, 1.0 / (1.0 + i));
    wide.points.push_back (p);
    precise.points.push_back (p);
    if (color) {
      wide.rgb.insert (wide.rgb.end (), {1, 2, 3});
      precise.rgb.insert (precise.rgb.end (), {4, 5, 6});
    }
  }
  data.urshapes.push_back (wide);
  data.urshapes.push_back (precise);
  for (PsymUrshape& urshape : data.urshapes)
    pcl_symmetry::snapToEncoding (urshape);
  return data;
}

/** The folder of the fuzz seeds: fuzz/ next to test/. */
std::filesystem::path
fuzzDir ()
{
#ifdef PCL_SYMMETRY_FUZZ_DIR
  return PCL_SYMMETRY_FUZZ_DIR;
#else
  return std::filesystem::path (__FILE__).parent_path ().parent_path ().parent_path () / "fuzz";
#endif
}

std::string
readFile (const std::filesystem::path& path)
{
  std::ifstream file (path, std::ios::binary);
  std::ostringstream contents;
  contents << file.rdbuf ();
  return contents.str ();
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
    EXPECT_EQ (a.instances[i].restore, b.instances[i].restore);
    EXPECT_EQ (a.instances[i].verbatim, b.instances[i].verbatim);
  }
  ASSERT_EQ (a.uncovered_xyz.size (), b.uncovered_xyz.size ());
  for (std::size_t i = 0; i < a.uncovered_xyz.size (); ++i)
    EXPECT_TRUE (sameBits (a.uncovered_xyz[i], b.uncovered_xyz[i])) << i;
  EXPECT_EQ (a.uncovered_rgb, b.uncovered_rgb);
}

} // namespace

TEST (PsymFormat, RoundTripIsExact)
{
  for (const std::uint16_t version : {1, 2})
    for (const bool color : {false, true}) {
      const PsymData data = sampleData (color);
      const std::string bytes = pcl_symmetry::encodePsym (data, version);
      EXPECT_EQ (bytes[8], static_cast<char> (version));
      expectEqual (pcl_symmetry::decodePsym (bytes), data);
      // Deterministic: the same data gives the same bytes.
      EXPECT_EQ (pcl_symmetry::encodePsym (data, version), bytes);
    }
  // 2.0 is the default.
  EXPECT_EQ (pcl_symmetry::encodePsym (sampleData (false)),
             pcl_symmetry::encodePsym (sampleData (false), 2));
  EXPECT_THROW (pcl_symmetry::encodePsym (sampleData (false), 3), std::invalid_argument);
  EXPECT_THROW (pcl_symmetry::encodePsym (sampleData (false), 0), std::invalid_argument);
}

TEST (PsymFormat, Version2RoundTripIsBitExactAndSmaller)
{
  for (const bool color : {false, true}) {
    const PsymData data = scanLikeData (color);
    const std::string plain = pcl_symmetry::encodePsym (data, 1);
    const std::string coded = pcl_symmetry::encodePsym (data, 2);
    const PsymData back = pcl_symmetry::decodePsym (coded);
    expectEqual (back, data); // uncovered points compared bit for bit: NaN payloads, -0
    expectEqual (pcl_symmetry::decodePsym (plain), data);
    std::cout << (color ? "colour" : "no colour") << ": 1.0 " << plain.size () << " B, 2.0 "
              << coded.size () << " B" << std::endl;
    EXPECT_LT (coded.size (), plain.size ());
    // The point sections went through xz; the 1.0 payload is the decoded, un-pre-filtered one.
    for (const char* tag : {"URSH", "UNCV"}) {
      const std::string payload = payloadOf (coded, tag);
      EXPECT_EQ (payload[0], static_cast<char> (pcl_symmetry::PsymCodec::xz)) << tag;
      EXPECT_LT (payload.size (), payloadOf (plain, tag).size ()) << tag;
    }
    const std::string uncovered = payloadOf (coded, "UNCV");
    const pcl_symmetry::PsymCodedPayload header =
        pcl_symmetry::readPsymPayloadHeader (uncovered.data (), uncovered.size ());
    EXPECT_EQ (header.raw_length, 12u * data.numUncovered ());
    const std::string filtered = pcl_symmetry::decodePsymPayload (header);
    EXPECT_EQ (pcl_symmetry::unprefilterTriples (filtered.data (), data.numUncovered (), 4),
               payloadOf (plain, "UNCV"));
    // The same content through either version, both ways.
    EXPECT_EQ (pcl_symmetry::encodePsym (pcl_symmetry::decodePsym (plain), 2), coded);
    EXPECT_EQ (pcl_symmetry::encodePsym (back, 1), plain);
  }
}

TEST (PsymFormat, Version1FilesStillRead)
{
  // The seeds of fuzz/corpus/psym/ include 1.0 files written before 2.0 existed: they read,
  // and the 1.0 writer gives back exactly their bytes (as the 2.0 writer does for the 2.0
  // seeds).
  const std::filesystem::path dir = fuzzDir () / "corpus" / "psym";
  if (!std::filesystem::is_directory (dir))
    GTEST_SKIP () << "no " << dir;
  int version1 = 0;
  for (const auto& entry : std::filesystem::directory_iterator (dir)) {
    const std::string bytes = readFile (entry.path ());
    ASSERT_GE (bytes.size (), 96u) << entry.path ();
    const std::uint16_t version = static_cast<std::uint16_t> (bytes[8]);
    const PsymData data = pcl_symmetry::decodePsym (bytes, entry.path ().string ());
    EXPECT_EQ (pcl_symmetry::encodePsym (data, version), bytes) << entry.path ();
    expectEqual (pcl_symmetry::decodePsym (pcl_symmetry::encodePsym (data, 2)), data);
    version1 += version == 1;
  }
  EXPECT_GE (version1, 4);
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
  const std::string bytes = pcl_symmetry::encodePsym (data, 1);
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

TEST (PsymFormat, ByteLayout2IsTheDocumentedOne)
{
  const PsymData data = sampleData (false);
  const std::string plain = pcl_symmetry::encodePsym (data, 1);
  const std::string bytes = pcl_symmetry::encodePsym (data, 2);
  EXPECT_EQ (bytes.substr (0, 8), std::string ("PSYM\r\n\x1a\n", 8));
  EXPECT_EQ (bytes.substr (8, 4), std::string ("\x02\x00\x00\x00", 4)); // version 2.0, LE
  // Same header as 1.0 but for the version (and its CRC).
  EXPECT_EQ (bytes.substr (12, 80), plain.substr (12, 80));
  EXPECT_EQ (crc32 (bytes, 0, 92), getU32 (bytes, 92));
  const std::vector<SectionAt> sections = sectionsOf (bytes);
  ASSERT_EQ (sections.size (), 3u);
  std::size_t end = 96;
  for (const SectionAt& section : sections) {
    EXPECT_EQ (section.at, end);
    const std::size_t payload_end = section.at + 12 + static_cast<std::size_t> (section.length);
    EXPECT_EQ (getU32 (bytes, payload_end), crc32 (bytes, section.at, payload_end)) << section.tag;
    // Codec header: u8 codec, u64 raw length = the 1.0 payload's length.
    const std::string payload = payloadOf (bytes, section.tag);
    ASSERT_GE (payload.size (), 9u);
    EXPECT_EQ (getU64 (payload, 1), payloadOf (plain, section.tag).size ()) << section.tag;
    end = payload_end + 4;
  }
  EXPECT_EQ (end, bytes.size ());
  EXPECT_EQ (sections[0].tag, "URSH");
  EXPECT_EQ (sections[1].tag, "XFRM");
  EXPECT_EQ (sections[2].tag, "UNCV");
  // Four points do not compress: UNCV is stored, pre-filtered (1.0f, then 0.1f - 1.0f ...).
  const std::string uncovered = payloadOf (bytes, "UNCV");
  EXPECT_EQ (uncovered[0], static_cast<char> (pcl_symmetry::PsymCodec::stored));
  const std::string raw = payloadOf (plain, "UNCV");
  EXPECT_EQ (uncovered.substr (9), pcl_symmetry::prefilterTriples (raw.data (), 4, 4));
}

TEST (PsymCoding, PrefilterIsTheDocumentedOne)
{
  // int16 triples (1, 2, 3), (2, 2, 1): planes x 1 2, y 2 2, z 3 1; differences x 1 1, y 2 0,
  // z 3 -2; zigzag 2 2, 4 0, 6 3; low bytes, then high bytes.
  const std::string triples ("\x01\x00\x02\x00\x03\x00\x02\x00\x02\x00\x01\x00", 12);
  const std::string filtered = pcl_symmetry::prefilterTriples (triples.data (), 2, 2);
  EXPECT_EQ (filtered, std::string ("\x02\x02\x04\x00\x06\x03\x00\x00\x00\x00\x00\x00", 12));
  EXPECT_EQ (pcl_symmetry::unprefilterTriples (filtered.data (), 2, 2), triples);
  // float32 -0.0f after 0.0f: the difference 0x80000000 zigzags to 0xffffffff.
  const std::string signs ("\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x80\0\0\0\0\0\0\0\0", 24);
  EXPECT_EQ (pcl_symmetry::prefilterTriples (signs.data (), 2, 4),
             std::string ("\0\xff\0\0\0\0\0\xff\0\0\0\0\0\xff\0\0\0\0\0\xff\0\0\0\0", 24));
  EXPECT_THROW (pcl_symmetry::prefilterTriples (triples.data (), 1, 3), std::invalid_argument);
}

TEST (PsymCoding, PrefilterIsABijection)
{
  std::mt19937 random (3);
  for (const std::size_t width : {1u, 2u, 4u, 8u})
    for (const std::size_t count : {0u, 1u, 2u, 7u, 1000u}) {
      std::string bytes (3 * count * width, '\0');
      for (char& c : bytes)
        c = static_cast<char> (random ());
      const std::string filtered = pcl_symmetry::prefilterTriples (bytes.data (), count, width);
      EXPECT_EQ (filtered.size (), bytes.size ());
      EXPECT_EQ (pcl_symmetry::unprefilterTriples (filtered.data (), count, width), bytes)
          << width << " x " << count;
      // Any byte string is a valid pre-filtered one.
      const std::string unfiltered = pcl_symmetry::unprefilterTriples (bytes.data (), count, width);
      EXPECT_EQ (pcl_symmetry::prefilterTriples (unfiltered.data (), count, width), bytes);
    }
}

TEST (PsymCoding, PayloadRoundTripAndCodecChoice)
{
  for (const std::string& raw : {std::string (), std::string ("abc"), std::string (5000, 'x'),
                                 std::string (70000, '\0')}) {
    const std::string payload = pcl_symmetry::encodePsymPayload (raw);
    const pcl_symmetry::PsymCodedPayload coded =
        pcl_symmetry::readPsymPayloadHeader (payload.data (), payload.size ());
    EXPECT_EQ (coded.raw_length, raw.size ());
    // xz only when it is smaller than the raw bytes.
    EXPECT_EQ (coded.codec, raw.size () > 100 ? pcl_symmetry::PsymCodec::xz
                                              : pcl_symmetry::PsymCodec::stored);
    EXPECT_LE (payload.size (), 9 + raw.size ());
    EXPECT_EQ (pcl_symmetry::decodePsymPayload (coded), raw);
  }
}

/** The message of the std::runtime_error decodePsymPayload (or the header read) throws. */
std::string
payloadError (const std::string& payload)
{
  try {
    pcl_symmetry::decodePsymPayload (
        pcl_symmetry::readPsymPayloadHeader (payload.data (), payload.size ()));
  }
  catch (const std::runtime_error& e) {
    return e.what ();
  }
  ADD_FAILURE () << "no error";
  return "";
}

TEST (PsymCoding, BadPayloadsAreRefused)
{
  using pcl_symmetry::PsymCodec;
  std::string raw (3000, '\0');
  for (std::size_t i = 0; i < raw.size (); ++i)
    raw[i] = static_cast<char> ((i * i) % 251);
  const std::string good = pcl_symmetry::encodePsymPayload (raw);
  ASSERT_EQ (good[0], static_cast<char> (PsymCodec::xz));
  const std::string stream = good.substr (9);
  EXPECT_EQ (payloadError (good.substr (0, 5)), "codec header truncated: 5 of 9 bytes");
  EXPECT_EQ (payloadError ("\x07" + good.substr (1)), "unknown codec 7 (0 stored, 1 xz)");
  // The stream decodes to more, or fewer, bytes than declared.
  EXPECT_EQ (payloadError (codecHeader (PsymCodec::xz, raw.size () - 1) + stream),
             "the .xz stream decodes to more than the 2999 bytes the codec header says");
  EXPECT_EQ (payloadError (codecHeader (PsymCodec::xz, raw.size () + 1) + stream),
             "the .xz stream decodes to 3000 bytes, the codec header says 3001");
  // Bytes after the stream, a truncated stream, garbage, a stream cut to nothing.
  EXPECT_EQ (payloadError (good + "xyz"), "3 bytes after the end of the .xz stream");
  EXPECT_EQ (payloadError (good.substr (0, good.size () - 10)), "damaged or truncated .xz stream");
  std::string garbage = good;
  for (std::size_t i = 40; i < 80; ++i)
    garbage[i] = '\x5a';
  EXPECT_FALSE (payloadError (garbage).empty ());
  EXPECT_EQ (payloadError (codecHeader (PsymCodec::xz, 10) + std::string (50, '\x5a')),
             "not an .xz stream");
  EXPECT_EQ (payloadError (codecHeader (PsymCodec::xz, 0)), "damaged or truncated .xz stream");
  // Stored bytes that are not as long as declared.
  EXPECT_EQ (payloadError (codecHeader (PsymCodec::stored, 4) + "abc"),
             "stored payload: the codec header says 4 bytes, 3 follow");
}

TEST (PsymFormat, Version2CorruptPayloadsNameTheSection)
{
  const PsymData data = scanLikeData (true);
  const std::string bytes = pcl_symmetry::encodePsym (data);
  const std::string uncovered = payloadOf (bytes, "UNCV");
  ASSERT_EQ (uncovered[0], static_cast<char> (pcl_symmetry::PsymCodec::xz));
  const std::string stream = uncovered.substr (9);
  const std::uint64_t raw = 12u * data.numUncovered ();

  // A huge declared raw length: refused from the counts, nothing allocated (allocating 2^60
  // bytes would throw std::bad_alloc, not InputError).
  using pcl_symmetry::PsymCodec;
  EXPECT_EQ (decodeError (withPayload (
                 bytes, "UNCV", codecHeader (PsymCodec::xz, std::uint64_t (1) << 60) + stream)),
             "bad.psym: section 3 (UNCV): the codec header says 1152921504606846976 raw bytes, "
             "the header's counts give " + std::to_string (raw));
  // A coded payload that decodes to fewer bytes than the counts say: the stream of one point
  // less, declared as the right length.
  const std::string xyz = payloadOf (pcl_symmetry::encodePsym (data, 1), "UNCV");
  const std::string fewer = pcl_symmetry::encodePsymPayload (
      pcl_symmetry::prefilterTriples (xyz.data (), data.numUncovered () - 1, 4));
  EXPECT_EQ (decodeError (withPayload (bytes, "UNCV",
                                       codecHeader (PsymCodec::xz, raw) + fewer.substr (9))),
             "bad.psym: section 3 (UNCV): the .xz stream decodes to " + std::to_string (raw - 12) +
                 " bytes, the codec header says " + std::to_string (raw));
  // ... or to more.
  std::string longer = xyz + xyz.substr (0, 12);
  const std::string more = pcl_symmetry::encodePsymPayload (
      pcl_symmetry::prefilterTriples (longer.data (), data.numUncovered () + 1, 4));
  EXPECT_EQ (decodeError (withPayload (bytes, "UNCV",
                                       codecHeader (PsymCodec::xz, raw) + more.substr (9))),
             "bad.psym: section 3 (UNCV): the .xz stream decodes to more than the " +
                 std::to_string (raw) + " bytes the codec header says");
  // Garbage coded bytes behind a correct CRC.
  std::string garbage = uncovered;
  for (std::size_t i = 30; i < garbage.size () - 30; i += 7)
    garbage[i] = static_cast<char> (garbage[i] ^ 0x5a);
  const std::string message = decodeError (withPayload (bytes, "UNCV", garbage));
  EXPECT_EQ (message.rfind ("bad.psym: section 3 (UNCV): ", 0), 0u) << message;
  garbage = std::string (uncovered.substr (0, 9)) + std::string (stream.size (), '\x33');
  EXPECT_EQ (decodeError (withPayload (bytes, "UNCV", garbage)),
             "bad.psym: section 3 (UNCV): not an .xz stream");
  // A payload without a codec header; an unknown codec.
  EXPECT_EQ (decodeError (withPayload (bytes, "PCOL", "ab")),
             "bad.psym: section 5 (PCOL): codec header truncated: 2 of 9 bytes");
  const std::string transforms = payloadOf (bytes, "XFRM");
  EXPECT_EQ (decodeError (withPayload (bytes, "XFRM", "\x02" + transforms.substr (1))),
             "bad.psym: section 2 (XFRM): unknown codec 2 (0 stored, 1 xz)");
}

TEST (PsymFormat, Version2DecodingBudgetIsCheckedBeforeAllocating)
{
  // 100 urshapes of no points: the header's counts allow an URSH of up to 100 x 65591 bytes,
  // far more than 1024 x this small file.
  PsymData data;
  for (std::uint32_t s = 1; s <= 100; ++s) {
    PsymUrshape urshape;
    urshape.set_id = s;
    data.urshapes.push_back (urshape);
  }
  const std::string bytes = pcl_symmetry::encodePsym (data);
  const std::uint64_t budget = pcl_symmetry::kPsymDecodedBytesPerFileByte * (bytes.size () - 96);
  ASSERT_LT (budget, 100u * 65591u);
  const std::string urshapes = payloadOf (bytes, "URSH");
  const std::string message = decodeError (
      withPayload (bytes, "URSH",
                   codecHeader (static_cast<pcl_symmetry::PsymCodec> (urshapes[0]), budget + 1) +
                       urshapes.substr (9)));
  EXPECT_EQ (message, "bad.psym: section 1 (URSH): the codec header says " +
                          std::to_string (budget + 1) + " raw bytes, more than the " +
                          std::to_string (budget) +
                          " left of the file's decoding budget (1024 bytes a byte of file)");
  // Counts beyond the budget are refused from the header, as in 1.0.
  std::string damaged = bytes;
  putU64 (damaged, 40, std::uint64_t (1) << 40); // uncovered points
  resignHeader (damaged);
  EXPECT_NE (decodeError (damaged).find ("header counts do not fit the file size"),
             std::string::npos);
}

TEST (PsymFormat, Version2PadsNearlyConstantClouds)
{
  // 200 000 identical points code to far less than 1 / 1024 of their 2.4 MB: the writer pads
  // the file so that the reader's budget admits it.
  PsymData data;
  data.uncovered_xyz.assign (3 * 200000, 1.5f);
  const std::string bytes = pcl_symmetry::encodePsym (data);
  const std::vector<SectionAt> sections = sectionsOf (bytes);
  ASSERT_EQ (sections.size (), 4u);
  EXPECT_EQ (sections[3].tag, "PADS");
  const std::size_t least = (12u * 200000u + 1023u) / 1024u;
  EXPECT_GE (bytes.size () - 96, least);
  EXPECT_LE (bytes.size () - 96, least + 16);
  expectEqual (pcl_symmetry::decodePsym (bytes), data);
}

TEST (PsymFormat, Version2EveryDamageGivesResultOrInputError)
{
  // What fuzz/fuzz_psym does, exhaustively on one small file: each byte changed, every CRC
  // made to match, must read or throw InputError, never anything else.
  PsymData data = scanLikeData (true, 120);
  data.urshapes.resize (2);
  for (PsymUrshape& urshape : data.urshapes) {
    urshape.points.resize (30);
    urshape.rgb.resize (90);
  }
  data.instances.resize (2);
  const std::string bytes = pcl_symmetry::encodePsym (data);
  ASSERT_EQ (payloadOf (bytes, "UNCV")[0], static_cast<char> (pcl_symmetry::PsymCodec::xz));
  int accepted = 0;
  for (std::size_t at = 0; at < bytes.size (); ++at)
    for (const int flip : {0x01, 0x80, 0xff}) {
      std::string damaged = bytes;
      damaged[at] = static_cast<char> (damaged[at] ^ flip);
      resignAll (damaged);
      try {
        pcl_symmetry::decodePsym (damaged, "bad.psym");
        ++accepted;
      }
      catch (const InputError& e) {
        EXPECT_EQ (std::string (e.what ()).rfind ("bad.psym: ", 0), 0u) << e.what ();
      }
      catch (const std::exception& e) {
        ADD_FAILURE () << "byte " << at << " ^ " << flip << ": not an InputError: " << e.what ();
      }
    }
  std::cout << accepted << " of " << 3 * bytes.size () << " damaged files read" << std::endl;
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
  bytes[8] = 3;
  EXPECT_EQ (decodeError (bytes),
             "bad.psym: unsupported format version 3.0 (this reader reads 1.x and 2.x)");
  bytes[8] = 0;
  EXPECT_EQ (decodeError (bytes),
             "bad.psym: unsupported format version 0.0 (this reader reads 1.x and 2.x)");
  // A later minor version of 1 or 2 is read (its header re-signed).
  for (const std::uint16_t version : {1, 2}) {
    std::string minor = pcl_symmetry::encodePsym (sampleData (false), version);
    minor[10] = 3;
    resignHeader (minor);
    EXPECT_EQ (pcl_symmetry::decodePsym (minor).instances.size (), 3u);
  }
  // A 1.0 file labelled 2.0 (or the other way round): its payloads are not what the
  // version says, which the reader finds (2.0 as 1.0: its sections are too small for the
  // counts).
  std::string relabelled = pcl_symmetry::encodePsym (sampleData (false), 1);
  relabelled[8] = 2;
  resignHeader (relabelled);
  EXPECT_EQ (decodeError (relabelled).rfind ("bad.psym: section 1 (URSH): ", 0), 0u);
  relabelled = pcl_symmetry::encodePsym (sampleData (false), 2);
  relabelled[8] = 1;
  resignHeader (relabelled);
  EXPECT_EQ (decodeError (relabelled).rfind ("bad.psym: header counts do not fit", 0), 0u)
      << decodeError (relabelled);
}

TEST (PsymFormat, TruncatedAnywhereIsAnError)
{
  for (const std::uint16_t version : {1, 2}) {
    for (const bool color : {false, true}) {
      const std::string bytes = pcl_symmetry::encodePsym (sampleData (color), version);
      for (std::size_t size = 0; size < bytes.size (); ++size) {
        const std::string message = decodeError (bytes.substr (0, size));
        EXPECT_EQ (message.rfind ("bad.psym: ", 0), 0u) << message;
        if (size >= 8 && size < 96) {
          EXPECT_NE (message.find ("truncated header"), std::string::npos)
              << size << ": " << message;
        }
        if (size >= 96) {
          EXPECT_TRUE (message.find ("truncated") != std::string::npos ||
                       message.find ("do not fit the file size") != std::string::npos)
              << size << ": " << message;
        }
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
  for (const std::uint16_t version : {1, 2}) {
    const std::string bytes = pcl_symmetry::encodePsym (scanLikeData (true, 200), version);
    for (std::size_t at = 0; at < bytes.size (); ++at) {
      std::string damaged = bytes;
      damaged[at] = static_cast<char> (damaged[at] ^ 0x10);
      const std::string message = decodeError (damaged);
      EXPECT_EQ (message.rfind ("bad.psym: ", 0), 0u) << at << ": " << message;
    }
  }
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
  // Counts that fit the file but disagree with the sections (1.0: the payload; 2.0: the
  // codec header).
  damaged = pcl_symmetry::encodePsym (sampleData (false), 1);
  putU64 (damaged, 40, 3);
  resignHeader (damaged);
  EXPECT_NE (decodeError (damaged).find ("section 3 (UNCV): 48 bytes for 3 points"),
             std::string::npos)
      << decodeError (damaged);
  damaged = bytes;
  putU64 (damaged, 40, 3);
  resignHeader (damaged);
  EXPECT_EQ (decodeError (damaged),
             "bad.psym: section 3 (UNCV): the codec header says 48 raw bytes, the header's "
             "counts give 36");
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

namespace {

/** sampleData () with instance extents: instance 1 gets back every third point of its 20,
  * instance 7 owns the uncovered points 1 and 3. */
PsymData
extentData ()
{
  PsymData data = sampleData (false);
  data.instances[0].restore.resize (20);
  for (std::size_t j = 0; j < 20; ++j)
    data.instances[0].restore[j] = j % 3 == 0 ? 1 : 0;
  data.instances[2].verbatim = {1, 3};
  return data;
}

/** A raw EXTN payload of extentData ()'s layout (docs/psym_format.md), with the given fields. */
std::string
extentPayload (std::uint32_t first_id, std::uint8_t first_flags, std::uint8_t last_bits,
               std::uint64_t first_verbatim, std::uint64_t second_step)
{
  std::string raw;
  const auto u8 = [&raw] (std::uint8_t v) { raw.push_back (static_cast<char> (v)); };
  const auto u32 = [&raw] (std::uint32_t v) {
    for (int i = 0; i < 4; ++i)
      raw.push_back (static_cast<char> ((v >> (8 * i)) & 0xff));
  };
  const auto u64 = [&raw] (std::uint64_t v) {
    for (int i = 0; i < 8; ++i)
      raw.push_back (static_cast<char> ((v >> (8 * i)) & 0xff));
  };
  // Instance 1: restore bits of 20 points (3 bytes), no verbatim point.
  u32 (first_id);
  u8 (first_flags);
  u8 (0);
  u8 (0);
  u8 (0);
  u64 (0);
  u8 (0x49); // points 0, 3, 6
  u8 (0x92); // 9, 12, 15
  u8 (last_bits); // 18 (0x04); bits 20 .. 23 must be 0
  // Instance 2: nothing.
  u32 (2);
  for (int i = 0; i < 4; ++i)
    u8 (0);
  u64 (0);
  // Instance 7: two verbatim points.
  u32 (7);
  for (int i = 0; i < 4; ++i)
    u8 (0);
  u64 (2);
  u64 (first_verbatim);
  u64 (second_step);
  return raw;
}

} // namespace

TEST (PsymFormat, InstanceExtentsRoundTripAndBadOnesAreRefused)
{
  const PsymData data = extentData ();
  const std::string bytes = pcl_symmetry::encodePsym (data);
  expectEqual (pcl_symmetry::decodePsym (bytes), data);
  // The documented layout, which the crafted payloads below change one field at a time.
  EXPECT_EQ (pcl_symmetry::decodePsymPayload (pcl_symmetry::readPsymPayloadHeader (
                 payloadOf (bytes, "EXTN").data (), payloadOf (bytes, "EXTN").size ())),
             extentPayload (1, 1, 0x04, 1, 2));
  // 1.0 has no place for them; a file without them has no EXTN section.
  EXPECT_THROW (pcl_symmetry::encodePsym (data, 1), std::invalid_argument);
  for (const SectionAt& section : sectionsOf (pcl_symmetry::encodePsym (sampleData (false))))
    EXPECT_NE (section.tag, "EXTN");

  // The writer refuses inconsistent extents.
  PsymData bad = extentData ();
  bad.instances[0].restore.pop_back ();
  EXPECT_THROW (pcl_symmetry::encodePsym (bad), std::invalid_argument);
  bad = extentData ();
  bad.instances[2].verbatim = {3, 1};
  EXPECT_THROW (pcl_symmetry::encodePsym (bad), std::invalid_argument);
  bad = extentData ();
  bad.instances[2].verbatim = {1, 4};
  EXPECT_THROW (pcl_symmetry::encodePsym (bad), std::invalid_argument);
  bad = extentData ();
  bad.instances[1].verbatim = {3};
  EXPECT_THROW (pcl_symmetry::encodePsym (bad), std::invalid_argument);

  // The reader names what is wrong.
  const auto with = [&bytes] (const std::string& raw) {
    return withPayload (bytes, "EXTN", pcl_symmetry::encodePsymPayload (raw));
  };
  const std::string extn = "bad.psym: section 4 (EXTN): ";
  EXPECT_EQ (decodeError (with (extentPayload (2, 1, 0x04, 1, 2))),
             extn + "instance 0 (id 1): record names instance 2 (records follow the XFRM order)");
  EXPECT_EQ (decodeError (with (extentPayload (1, 3, 0x04, 1, 2))),
             extn + "instance 0 (id 1): unknown flags 3");
  EXPECT_EQ (decodeError (with (extentPayload (1, 1, 0x14, 1, 2))),
             extn + "instance 0 (id 1): restore bits beyond its urshape's 20 points");
  EXPECT_EQ (decodeError (with (extentPayload (1, 1, 0x04, 4, 2))),
             extn + "instance 2 (id 7): verbatim point 0 is not an uncovered point above the "
                    "previous one");
  EXPECT_EQ (decodeError (with (extentPayload (1, 1, 0x04, 1, 0))),
             extn + "instance 2 (id 7): verbatim point 1 is not an uncovered point above the "
                    "previous one");
  EXPECT_EQ (decodeError (with (extentPayload (1, 1, 0x04, 1, std::uint64_t (1) << 63))),
             extn + "instance 2 (id 7): verbatim point 1 is not an uncovered point above the "
                    "previous one");
  // Restore bits for an urshape without points: never written (no flags would mean "all").
  PsymData empty_urshape = extentData ();
  empty_urshape.urshapes[1].points.clear ();
  const std::string empty_bytes = pcl_symmetry::encodePsym (empty_urshape);
  std::string raw = pcl_symmetry::decodePsymPayload (pcl_symmetry::readPsymPayloadHeader (
      payloadOf (empty_bytes, "EXTN").data (), payloadOf (empty_bytes, "EXTN").size ()));
  raw[16 + 3 + 16 + 4] = 1; // instance 7's flags: after records of 16 + 3 and 16 bytes, and its id
  EXPECT_EQ (decodeError (withPayload (empty_bytes, "EXTN", pcl_symmetry::encodePsymPayload (raw))),
             extn + "instance 2 (id 7): restore bits for an urshape without points");
  // A record cut short.
  std::string cut = extentPayload (1, 1, 0x04, 1, 2);
  cut.resize (cut.size () - 8);
  EXPECT_EQ (decodeError (with (cut)),
             "bad.psym: section 4 (EXTN) truncated: instance 2 (id 7) verbatim points needs 16 "
             "bytes, 8 left");
}
