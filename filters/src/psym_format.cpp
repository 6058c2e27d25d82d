/** \file psym_format.cpp  Byte-level writer and reader of .psym (docs/psym_format.md). Every
  * multi-byte value is little-endian, written and read byte by byte, whatever the host. */

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/common/symmetry_set.h>
#include <pcl_symmetry/filters/psym_coding.h>
#include <pcl_symmetry/filters/psym_format.h>
#include <pcl_symmetry/io/atomic_file.h>

#include <boost/crc.hpp>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <sys/stat.h>
#include <utility>
#include <vector>

namespace pcl_symmetry {

namespace {

constexpr std::size_t kHeaderSize = 96;
constexpr std::size_t kSectionOverhead = 16; // tag (4) + length (8) + CRC32 (4)
constexpr std::size_t kInstanceRecordSize = 4 + 4 + 8 + 16 * 8;
constexpr std::size_t kUrshapeRecordMinSize = 4 + 1 + 1 + 2 + 3 * 8 + 8 + 8;
constexpr std::uint32_t kFlagColor = 1u;

const char kTagUrshapes[4] = {'U', 'R', 'S', 'H'};
const char kTagTransforms[4] = {'X', 'F', 'R', 'M'};
const char kTagUncovered[4] = {'U', 'N', 'C', 'V'};
const char kTagUrshapeColors[4] = {'U', 'C', 'O', 'L'};
const char kTagUncoveredColors[4] = {'P', 'C', 'O', 'L'};
// 2.0: zero bytes a writer adds to respect kPsymDecodedBytesPerFileByte; readers skip it.
const char kTagPadding[4] = {'P', 'A', 'D', 'S'};
// 2.0: which urshape points each instance gets back, and its verbatim points.
const char kTagExtents[4] = {'E', 'X', 'T', 'N'};
/** An EXTN record without its restore bits and verbatim indices: id, flags, reserved, count. */
constexpr std::size_t kExtentRecordMinSize = 4 + 1 + 3 + 8;

std::uint32_t
crc32 (const char* data, std::size_t size)
{
  boost::crc_32_type crc;
  crc.process_bytes (data, size);
  return crc.checksum ();
}

std::size_t
encodingWidth (PsymEncoding encoding)
{
  switch (encoding) {
  case PsymEncoding::float32:
    return 4;
  case PsymEncoding::float64:
    return 8;
  case PsymEncoding::int16:
    return 2;
  case PsymEncoding::int32:
    return 4;
  }
  return 0;
}

bool
isIntegerEncoding (PsymEncoding encoding)
{
  return encoding == PsymEncoding::int16 || encoding == PsymEncoding::int32;
}

/** Appends little-endian values to a byte string. */
class ByteWriter
{
public:
  explicit ByteWriter (std::string& out) : out_ (out) {}

  void
  u8 (std::uint8_t v)
  {
    out_.push_back (static_cast<char> (v));
  }
  void
  u16 (std::uint16_t v)
  {
    for (int i = 0; i < 2; ++i)
      u8 (static_cast<std::uint8_t> (v >> (8 * i)));
  }
  void
  u32 (std::uint32_t v)
  {
    for (int i = 0; i < 4; ++i)
      u8 (static_cast<std::uint8_t> (v >> (8 * i)));
  }
  void
  u64 (std::uint64_t v)
  {
    for (int i = 0; i < 8; ++i)
      u8 (static_cast<std::uint8_t> (v >> (8 * i)));
  }
  void
  f32 (float v)
  {
    std::uint32_t bits;
    std::memcpy (&bits, &v, sizeof bits);
    u32 (bits);
  }
  void
  f64 (double v)
  {
    std::uint64_t bits;
    std::memcpy (&bits, &v, sizeof bits);
    u64 (bits);
  }
  void
  bytes (const char* data, std::size_t size)
  {
    out_.append (data, size);
  }

private:
  std::string& out_;
};

/** Reads little-endian values from a byte range whose bounds the caller has checked. */
class ByteReader
{
public:
  ByteReader (const char* data, std::size_t size) : data_ (data), size_ (size) {}

  std::size_t
  left () const
  {
    return size_ - at_;
  }
  std::size_t
  position () const
  {
    return at_;
  }
  std::uint8_t
  u8 ()
  {
    return static_cast<std::uint8_t> (data_[at_++]);
  }
  std::uint16_t
  u16 ()
  {
    std::uint16_t v = 0;
    for (int i = 0; i < 2; ++i)
      v = static_cast<std::uint16_t> (v | (static_cast<std::uint16_t> (u8 ()) << (8 * i)));
    return v;
  }
  std::uint32_t
  u32 ()
  {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i)
      v |= static_cast<std::uint32_t> (u8 ()) << (8 * i);
    return v;
  }
  std::uint64_t
  u64 ()
  {
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i)
      v |= static_cast<std::uint64_t> (u8 ()) << (8 * i);
    return v;
  }
  float
  f32 ()
  {
    const std::uint32_t bits = u32 ();
    float v;
    std::memcpy (&v, &bits, sizeof v);
    return v;
  }
  double
  f64 ()
  {
    const std::uint64_t bits = u64 ();
    double v;
    std::memcpy (&v, &bits, sizeof v);
    return v;
  }
  const char*
  take (std::size_t size)
  {
    const char* at = data_ + at_;
    at_ += size;
    return at;
  }

private:
  const char* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

/** \return count * size when it is at most \a budget, else false (no overflow). */
bool
fits (std::uint64_t count, std::uint64_t size, std::uint64_t budget, std::uint64_t& product)
{
  if (size != 0 && count > budget / size)
    return false;
  product = count * size;
  return product <= budget;
}

std::string
tagName (const char* tag)
{
  std::string name;
  for (int i = 0; i < 4; ++i) {
    const unsigned char c = static_cast<unsigned char> (tag[i]);
    if (c >= 0x20 && c < 0x7f)
      name += static_cast<char> (c);
    else {
      char hex[8];
      std::snprintf (hex, sizeof hex, "\\x%02x", c);
      name += hex;
    }
  }
  return name;
}

void
writeSection (ByteWriter& out, std::string& bytes, const char* tag, const std::string& payload)
{
  const std::size_t start = bytes.size ();
  out.bytes (tag, 4);
  out.u64 (payload.size ());
  out.bytes (payload.data (), payload.size ());
  out.u32 (crc32 (bytes.data () + start, bytes.size () - start));
}

std::string
fieldName (const char* what, std::size_t index)
{
  return std::string (what) + "[" + std::to_string (index) + "]";
}

/** The stored integer k of coordinate \a value: round ((value - origin) / step). */
double
quantisedIndex (double value, double origin, double step)
{
  return std::nearbyint ((value - origin) / step);
}

} // namespace

const char*
toString (PsymEncoding encoding)
{
  switch (encoding) {
  case PsymEncoding::float32:
    return "float32";
  case PsymEncoding::float64:
    return "float64";
  case PsymEncoding::int16:
    return "int16";
  case PsymEncoding::int32:
    return "int32";
  }
  return "unknown";
}

void
snapToEncoding (PsymUrshape& urshape)
{
  const bool integer = isIntegerEncoding (urshape.encoding);
  if (integer && !(std::isfinite (urshape.step) && urshape.step > 0.0))
    throw std::invalid_argument ("urshape of set " + std::to_string (urshape.set_id) +
                                 ": step must be finite and > 0 for " +
                                 toString (urshape.encoding) + ", got " +
                                 std::to_string (urshape.step));
  const double limit = urshape.encoding == PsymEncoding::int16
                           ? 32767.0
                           : static_cast<double> (std::numeric_limits<std::int32_t>::max ());
  for (Eigen::Vector3d& p : urshape.points)
    for (int d = 0; d < 3; ++d) {
      const double origin = urshape.origin[d];
      switch (urshape.encoding) {
      case PsymEncoding::float32:
        p[d] = origin + static_cast<double> (static_cast<float> (p[d] - origin));
        break;
      case PsymEncoding::float64:
        p[d] = origin + (p[d] - origin);
        break;
      case PsymEncoding::int16:
      case PsymEncoding::int32: {
        const double k = quantisedIndex (p[d], origin, urshape.step);
        if (!(std::fabs (k) <= limit))
          throw std::invalid_argument ("urshape of set " + std::to_string (urshape.set_id) +
                                       ": coordinate " + std::to_string (p[d]) +
                                       " does not fit " + toString (urshape.encoding) +
                                       " with step " + std::to_string (urshape.step));
        p[d] = origin + urshape.step * k;
        break;
      }
      }
    }
}

std::string
encodePsym (const PsymData& data, std::uint16_t version_major)
{
  if (version_major != 1 && version_major != 2)
    throw std::invalid_argument ("version_major: " + std::to_string (version_major) +
                                 ", expected 1 or 2");
  const bool coded = version_major >= 2;
  // Consistency first: nothing is written for data that would not read back.
  const std::size_t num_uncovered = data.numUncovered ();
  if (data.uncovered_xyz.size () % 3 != 0)
    throw std::invalid_argument ("uncovered_xyz: size " + std::to_string (data.uncovered_xyz.size ()) +
                                 " is not a multiple of 3");
  if (data.has_color && data.uncovered_rgb.size () != 3 * num_uncovered)
    throw std::invalid_argument ("uncovered_rgb: expected " + std::to_string (3 * num_uncovered) +
                                 " bytes, got " + std::to_string (data.uncovered_rgb.size ()));
  std::set<std::uint32_t> set_ids;
  std::uint64_t num_urshape_points = 0;
  for (std::size_t s = 0; s < data.urshapes.size (); ++s) {
    const PsymUrshape& urshape = data.urshapes[s];
    const std::string field = fieldName ("urshapes", s);
    if (urshape.set_id == 0 || !set_ids.insert (urshape.set_id).second)
      throw std::invalid_argument (field + ".set_id: " + std::to_string (urshape.set_id) +
                                   " is 0 or used twice");
    if (urshape.name.size () > 0xffff)
      throw std::invalid_argument (field + ".name: longer than 65535 bytes");
    if (encodingWidth (urshape.encoding) == 0)
      throw std::invalid_argument (field + ".encoding: unknown value");
    if (data.has_color && urshape.rgb.size () != 3 * urshape.points.size ())
      throw std::invalid_argument (field + ".rgb: expected " +
                                   std::to_string (3 * urshape.points.size ()) + " bytes, got " +
                                   std::to_string (urshape.rgb.size ()));
    num_urshape_points += urshape.points.size ();
  }
  std::set<std::uint32_t> instance_ids;
  for (std::size_t i = 0; i < data.instances.size (); ++i) {
    const PsymInstance& instance = data.instances[i];
    const std::string field = fieldName ("instances", i);
    if (set_ids.count (instance.set_id) == 0)
      throw std::invalid_argument (field + ".set_id: " + std::to_string (instance.set_id) +
                                   " has no urshape");
    if (instance.instance_id == 0 || !instance_ids.insert (instance.instance_id).second)
      throw std::invalid_argument (field + ".instance_id: " +
                                   std::to_string (instance.instance_id) + " is 0 or used twice");
  }
  // Instance extents (2.0): restore flags per urshape point, verbatim points ascending, each
  // uncovered point in at most one instance.
  std::map<std::uint32_t, std::size_t> urshape_size;
  for (const PsymUrshape& urshape : data.urshapes)
    urshape_size[urshape.set_id] = urshape.points.size ();
  bool has_extents = false;
  std::vector<char> verbatim_taken;
  for (std::size_t i = 0; i < data.instances.size (); ++i) {
    const PsymInstance& instance = data.instances[i];
    const std::string field = fieldName ("instances", i);
    if (!instance.restore.empty () && instance.restore.size () != urshape_size[instance.set_id])
      throw std::invalid_argument (field + ".restore: " + std::to_string (instance.restore.size ()) +
                                   " flags for an urshape of " +
                                   std::to_string (urshape_size[instance.set_id]) + " points");
    for (std::size_t k = 0; k < instance.verbatim.size (); ++k) {
      const std::uint64_t v = instance.verbatim[k];
      if (v >= num_uncovered || (k > 0 && v <= instance.verbatim[k - 1]))
        throw std::invalid_argument (field + ".verbatim[" + std::to_string (k) + "]: " +
                                     std::to_string (v) + " is not an uncovered point above the "
                                     "previous one (" + std::to_string (num_uncovered) +
                                     " uncovered points)");
      if (verbatim_taken.empty ())
        verbatim_taken.assign (num_uncovered, 0);
      if (verbatim_taken[static_cast<std::size_t> (v)])
        throw std::invalid_argument (field + ".verbatim[" + std::to_string (k) + "]: " +
                                     std::to_string (v) + " belongs to another instance too");
      verbatim_taken[static_cast<std::size_t> (v)] = 1;
    }
    has_extents = has_extents || !instance.restore.empty () || !instance.verbatim.empty ();
  }
  if (has_extents && !coded)
    throw std::invalid_argument ("instances: restore flags or verbatim points need format 2.0 "
                                 "(1.0 restores every urshape point into every instance)");

  // The sections' payloads first (the header counts them): URSH, the urshapes.
  std::vector<std::pair<const char*, std::string>> sections;
  std::string payload;
  ByteWriter section (payload);
  std::string points;
  ByteWriter point (points);
  for (std::size_t s = 0; s < data.urshapes.size (); ++s) {
    const PsymUrshape& urshape = data.urshapes[s];
    section.u32 (urshape.set_id);
    section.u8 (static_cast<std::uint8_t> (urshape.encoding));
    section.u8 (0);
    section.u16 (static_cast<std::uint16_t> (urshape.name.size ()));
    section.bytes (urshape.name.data (), urshape.name.size ());
    for (int d = 0; d < 3; ++d)
      section.f64 (urshape.origin[d]);
    const bool integer = isIntegerEncoding (urshape.encoding);
    section.f64 (integer ? urshape.step : 0.0);
    section.u64 (urshape.points.size ());
    if (integer && !(std::isfinite (urshape.step) && urshape.step > 0.0))
      throw std::invalid_argument (fieldName ("urshapes", s) + ".step: must be finite and > 0, got " +
                                   std::to_string (urshape.step));
    const double limit = urshape.encoding == PsymEncoding::int16
                             ? 32767.0
                             : static_cast<double> (std::numeric_limits<std::int32_t>::max ());
    points.clear ();
    for (const Eigen::Vector3d& p : urshape.points)
      for (int d = 0; d < 3; ++d) {
        const double relative = p[d] - urshape.origin[d];
        switch (urshape.encoding) {
        case PsymEncoding::float32:
          point.f32 (static_cast<float> (relative));
          break;
        case PsymEncoding::float64:
          point.f64 (relative);
          break;
        case PsymEncoding::int16:
        case PsymEncoding::int32: {
          const double k = quantisedIndex (p[d], urshape.origin[d], urshape.step);
          if (!(std::fabs (k) <= limit))
            throw std::invalid_argument (fieldName ("urshapes", s) + ": coordinate " +
                                         std::to_string (p[d]) + " does not fit " +
                                         toString (urshape.encoding));
          if (urshape.encoding == PsymEncoding::int16)
            point.u16 (static_cast<std::uint16_t> (static_cast<std::int16_t> (k)));
          else
            point.u32 (static_cast<std::uint32_t> (static_cast<std::int32_t> (k)));
          break;
        }
        }
      }
    // 2.0: the points go through the pre-filter (neighbours are close in an urshape too).
    payload += coded ? prefilterTriples (points.data (), urshape.points.size (),
                                         encodingWidth (urshape.encoding))
                     : points;
  }
  sections.emplace_back (kTagUrshapes, std::move (payload));

  // XFRM: the instances.
  payload.clear ();
  for (const PsymInstance& instance : data.instances) {
    section.u32 (instance.set_id);
    section.u32 (instance.instance_id);
    section.f64 (instance.score);
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c)
        section.f64 (instance.transform (r, c));
  }
  sections.emplace_back (kTagTransforms, std::move (payload));

  // UNCV: the uncovered points, their float32 bits as they are (2.0: pre-filtered, which
  // keeps every bit).
  payload.clear ();
  for (const float v : data.uncovered_xyz)
    section.f32 (v);
  if (coded)
    payload = prefilterTriples (payload.data (), num_uncovered, 4);
  sections.emplace_back (kTagUncovered, std::move (payload));

  if (data.has_color) {
    payload.clear ();
    for (const PsymUrshape& urshape : data.urshapes)
      section.bytes (reinterpret_cast<const char*> (urshape.rgb.data ()), urshape.rgb.size ());
    sections.emplace_back (kTagUrshapeColors, std::move (payload));
    sections.emplace_back (kTagUncoveredColors,
                           std::string (reinterpret_cast<const char*> (data.uncovered_rgb.data ()),
                                        data.uncovered_rgb.size ()));
  }

  if (has_extents) {
    // EXTN: per instance, in XFRM order: id, flags (bit 0: restore bits follow), 3 reserved
    // bytes, the number of verbatim points, the restore bits (LSB first, one per urshape
    // point), the verbatim indices as differences (the first from 0, then from the previous).
    payload.clear ();
    for (const PsymInstance& instance : data.instances) {
      section.u32 (instance.instance_id);
      section.u8 (instance.restore.empty () ? 0 : 1);
      section.u8 (0);
      section.u16 (0);
      section.u64 (instance.verbatim.size ());
      for (std::size_t j = 0; j < instance.restore.size (); j += 8) {
        std::uint8_t bits = 0;
        for (std::size_t b = 0; b < 8 && j + b < instance.restore.size (); ++b)
          bits |= static_cast<std::uint8_t> ((instance.restore[j + b] != 0 ? 1u : 0u) << b);
        section.u8 (bits);
      }
      std::uint64_t previous = 0;
      for (const std::uint64_t v : instance.verbatim) {
        section.u64 (v - previous);
        previous = v;
      }
    }
    sections.emplace_back (kTagExtents, std::move (payload));
  }

  if (coded) {
    // Every payload behind its codec header; a file must not decode to more than
    // kPsymDecodedBytesPerFileByte times its size after the header: pad it when it would.
    std::uint64_t decoded = 0, stored = 0;
    for (auto& [tag, content] : sections) {
      decoded += content.size ();
      content = encodePsymPayload (content);
      stored += kSectionOverhead + content.size ();
    }
    const std::uint64_t per_byte = kPsymDecodedBytesPerFileByte;
    const std::uint64_t least = (decoded + per_byte - 1) / per_byte;
    if (least > stored) {
      // The padding section's own tag, length and CRC count too.
      const std::uint64_t zeros =
          least - stored > kSectionOverhead ? least - stored - kSectionOverhead : 0;
      sections.emplace_back (kTagPadding, std::string (static_cast<std::size_t> (zeros), '\0'));
    }
  }

  std::string bytes;
  ByteWriter out (bytes);
  out.bytes (kPsymMagic, sizeof kPsymMagic);
  out.u16 (version_major);
  out.u16 (kPsymVersionMinor);
  out.u32 (kHeaderSize);
  out.u32 (data.has_color ? kFlagColor : 0u);
  out.u32 (static_cast<std::uint32_t> (sections.size ()));
  out.u32 (static_cast<std::uint32_t> (data.urshapes.size ()));
  out.u32 (static_cast<std::uint32_t> (data.instances.size ()));
  out.u64 (num_urshape_points);
  out.u64 (num_uncovered);
  out.u64 (data.num_input_points);
  for (int d = 0; d < 3; ++d)
    out.f64 (data.offset[d]);
  out.f64 (data.unit_in_metres);
  out.u32 (0u);
  out.u32 (crc32 (bytes.data (), bytes.size ()));
  for (const auto& [tag, content] : sections)
    writeSection (out, bytes, tag, content);
  return bytes;
}

namespace {

/** The parser of decodePsym (): one object per file, failing with "<source>: ...". */
class PsymParser
{
public:
  PsymParser (const std::string& bytes, const std::string& source)
    : bytes_ (bytes), source_ (source)
  {}

  PsymData
  parse ()
  {
    parseHeader ();
    ByteReader file (bytes_.data (), bytes_.size ());
    file.take (header_size_);
    bool seen_urshapes = false, seen_transforms = false, seen_uncovered = false;
    bool seen_urshape_colors = false, seen_uncovered_colors = false, seen_extents = false;
    for (std::uint32_t n = 1; n <= num_sections_; ++n) {
      section_ = "section " + std::to_string (n);
      const std::size_t start = file.position ();
      if (file.left () < 12)
        fail (section_ + " truncated: its 12-byte header starts at byte " +
              std::to_string (start) + ", " + std::to_string (file.left ()) + " bytes left");
      const char* tag = file.take (4);
      const std::uint64_t length = file.u64 ();
      section_ += " (" + tagName (tag) + ")";
      if (length > file.left () || file.left () - length < 4)
        fail (section_ + " truncated: needs " + std::to_string (length) +
              " payload bytes and a 4-byte checksum at byte " + std::to_string (start + 12) +
              ", " + std::to_string (file.left ()) + " bytes left");
      const char* payload = file.take (static_cast<std::size_t> (length));
      const std::uint32_t stored = file.u32 ();
      if (crc32 (bytes_.data () + start, 12 + static_cast<std::size_t> (length)) != stored)
        fail ("checksum mismatch in " + section_);
      const auto is = [tag] (const char* known) { return std::memcmp (tag, known, 4) == 0; };
      bool* const seen = is (kTagUrshapes)          ? &seen_urshapes
                         : is (kTagTransforms)      ? &seen_transforms
                         : is (kTagUncovered)       ? &seen_uncovered
                         : is (kTagUrshapeColors)   ? &seen_urshape_colors
                         : is (kTagUncoveredColors) ? &seen_uncovered_colors
                         : is (kTagExtents) && coded_ ? &seen_extents
                                                    : nullptr;
      // Sections of later minor versions (and 2.0's padding) are skipped: their checksum was
      // checked above.
      if (seen == nullptr)
        continue;
      if (*seen)
        fail (section_ + ": appears twice");
      *seen = true;
      if (is (kTagUrshapeColors) && !seen_urshapes)
        fail (section_ + ": comes before the URSH section");
      if (is (kTagExtents) && !(seen_urshapes && seen_transforms && seen_uncovered))
        fail (section_ + ": comes before the URSH, XFRM and UNCV sections");
      ByteReader reader = sectionContent (tag, payload, static_cast<std::size_t> (length));
      if (is (kTagUrshapes))
        parseUrshapes (reader);
      else if (is (kTagTransforms))
        parseTransforms (reader);
      else if (is (kTagUncovered))
        parseUncovered (reader);
      else if (is (kTagUrshapeColors))
        parseUrshapeColors (reader);
      else if (is (kTagExtents))
        parseExtents (reader);
      else
        parseUncoveredColors (reader);
      if (reader.left () != 0)
        fail (section_ + ": " + std::to_string (reader.left ()) +
              " bytes left over after its content");
    }
    section_.clear ();
    if (file.left () != 0)
      fail (std::to_string (file.left ()) + " unexpected bytes after the last section (" +
            std::to_string (num_sections_) + " sections)");
    if (!seen_urshapes || !seen_transforms || !seen_uncovered)
      fail (std::string ("missing section ") +
            (!seen_urshapes ? "URSH" : !seen_transforms ? "XFRM" : "UNCV"));
    if (data_.has_color && (!seen_urshape_colors || !seen_uncovered_colors))
      fail (std::string ("header says the file has colour but section ") +
            (!seen_urshape_colors ? "UCOL" : "PCOL") + " is missing");
    if (!data_.has_color && (seen_urshape_colors || seen_uncovered_colors))
      fail ("colour sections in a file whose header says it has no colour");
    return std::move (data_);
  }

private:
  [[noreturn]] void
  fail (const std::string& what) const
  {
    throw InputError (source_ + ": " + what);
  }

  void
  parseHeader ()
  {
    if (bytes_.size () < sizeof kPsymMagic ||
        std::memcmp (bytes_.data (), kPsymMagic, sizeof kPsymMagic) != 0)
      fail (bytes_.empty () ? "empty file (not a .psym file)" : "bad magic (not a .psym file)");
    if (bytes_.size () < 16)
      fail ("truncated header: " + std::to_string (bytes_.size ()) + " of " +
            std::to_string (kHeaderSize) + " bytes");
    ByteReader header (bytes_.data (), bytes_.size ());
    header.take (sizeof kPsymMagic);
    const std::uint16_t major = header.u16 ();
    const std::uint16_t minor = header.u16 ();
    if (major != 1 && major != 2)
      fail ("unsupported format version " + std::to_string (major) + "." +
            std::to_string (minor) + " (this reader reads 1.x and 2.x)");
    coded_ = major == 2;
    header_size_ = header.u32 ();
    if (header_size_ < kHeaderSize)
      fail ("header size " + std::to_string (header_size_) + " is below the " +
            std::to_string (kHeaderSize) + " bytes of version 1.0");
    if (bytes_.size () < header_size_)
      fail ("truncated header: " + std::to_string (bytes_.size ()) + " of " +
            std::to_string (header_size_) + " bytes");
    const std::uint32_t flags = header.u32 ();
    num_sections_ = header.u32 ();
    num_sets_ = header.u32 ();
    num_instances_ = header.u32 ();
    num_urshape_points_ = header.u64 ();
    num_uncovered_ = header.u64 ();
    data_.num_input_points = header.u64 ();
    for (int d = 0; d < 3; ++d)
      data_.offset[d] = header.f64 ();
    data_.unit_in_metres = header.f64 ();
    header.u32 (); // reserved
    const std::size_t crc_at = header.position ();
    const std::uint32_t stored = header.u32 ();
    if (crc32 (bytes_.data (), crc_at) != stored)
      fail ("checksum mismatch in the header");
    data_.has_color = (flags & kFlagColor) != 0;
    if (!data_.offset.allFinite ())
      fail ("header: offset is not finite");
    if (!(std::isfinite (data_.unit_in_metres) && data_.unit_in_metres >= 0.0))
      fail ("header: unit_in_metres must be finite and >= 0");

    // Counts against the file size, before anything is allocated: the least each needs. 1.x
    // stores the content as it is; 2.x codes it, and decodes at most
    // kPsymDecodedBytesPerFileByte bytes a byte of file.
    const std::uint64_t budget = bytes_.size () - header_size_;
    const std::uint64_t max = std::numeric_limits<std::uint64_t>::max ();
    decoding_budget_ = !coded_ ? budget
                       : budget > max / kPsymDecodedBytesPerFileByte
                           ? max
                           : budget * kPsymDecodedBytesPerFileByte;
    std::uint64_t framing = 0, least_content = 0, part = 0;
    const auto add = [&part] (std::uint64_t& total, std::uint64_t count, std::uint64_t size,
                              std::uint64_t budget) {
      if (!fits (count, size, budget, part) || part > budget - total)
        return false;
      total += part;
      return true;
    };
    const std::uint64_t color = data_.has_color ? 3 : 0;
    if (!add (framing, num_sections_, kSectionOverhead, budget) ||
        !add (least_content, num_sets_, kUrshapeRecordMinSize, decoding_budget_) ||
        !add (least_content, num_urshape_points_, 3 * 2 + color, decoding_budget_) ||
        !add (least_content, num_instances_, kInstanceRecordSize, decoding_budget_) ||
        !add (least_content, num_uncovered_, 3 * 4 + color, decoding_budget_) ||
        (!coded_ && framing > budget - least_content))
      fail ("header counts do not fit the file size (" + std::to_string (num_sections_) +
            " sections, " + std::to_string (num_sets_) + " sets, " +
            std::to_string (num_urshape_points_) + " urshape points, " +
            std::to_string (num_instances_) + " instances, " + std::to_string (num_uncovered_) +
            " uncovered points in a file of " + std::to_string (bytes_.size ()) + " bytes)");
  }

  /** The content of the section \a tag whose payload is \a payload (\a length bytes): the
    * payload itself in 1.x; in 2.x, its decoding, once the length its codec header declares
    * has been checked against the header's counts and the file's decoding budget. */
  ByteReader
  sectionContent (const char* tag, const char* payload, std::size_t length)
  {
    if (!coded_)
      return ByteReader (payload, length);
    PsymCodedPayload coded;
    try {
      coded = readPsymPayloadHeader (payload, length);
    }
    catch (const std::runtime_error& e) {
      fail (section_ + ": " + e.what ());
    }
    std::uint64_t least = 0, most = 0;
    rawLengths (tag, least, most);
    if (coded.raw_length < least || coded.raw_length > most)
      fail (section_ + ": the codec header says " + std::to_string (coded.raw_length) +
            " raw bytes, the header's counts give " +
            (least == most ? std::to_string (least)
                           : std::to_string (least) + " to " + std::to_string (most)));
    if (coded.raw_length > decoding_budget_ - decoded_)
      fail (section_ + ": the codec header says " + std::to_string (coded.raw_length) +
            " raw bytes, more than the " + std::to_string (decoding_budget_ - decoded_) +
            " left of the file's decoding budget (" +
            std::to_string (kPsymDecodedBytesPerFileByte) + " bytes a byte of file)");
    decoded_ += coded.raw_length;
    try {
      decoded_content_ = decodePsymPayload (coded);
    }
    catch (const std::runtime_error& e) {
      fail (section_ + ": " + e.what ());
    }
    return ByteReader (decoded_content_.data (), decoded_content_.size ());
  }

  /** 2.x: the least and most raw bytes of the section \a tag, from the header's counts
    * (parseHeader () has bounded the point counts by the decoding budget, below 2^57 for any
    * file that fits in memory, and num_sets_ is 32-bit: nothing overflows). */
  void
  rawLengths (const char* tag, std::uint64_t& least, std::uint64_t& most) const
  {
    const auto is = [tag] (const char* known) { return std::memcmp (tag, known, 4) == 0; };
    if (is (kTagUrshapes)) {
      // A record takes 56 bytes + its name (< 65536) + 3 values of 2 to 8 bytes a point.
      const std::uint64_t sets = num_sets_;
      least = sets * kUrshapeRecordMinSize + num_urshape_points_ * 3 * 2;
      most = sets * (kUrshapeRecordMinSize + 0xffff) + num_urshape_points_ * 3 * 8;
    }
    else if (is (kTagTransforms))
      least = most = num_instances_ * std::uint64_t (kInstanceRecordSize);
    else if (is (kTagUncovered))
      least = most = num_uncovered_ * 12;
    else if (is (kTagUrshapeColors))
      least = most = num_urshape_points_ * 3;
    else if (is (kTagExtents)) {
      // A record per instance; restore bits of at most the largest urshape (at most all
      // urshape points) each; at most every uncovered point as a verbatim index, 8 bytes each.
      const std::uint64_t max = std::numeric_limits<std::uint64_t>::max ();
      const std::uint64_t instances = num_instances_;
      const std::uint64_t bits = num_urshape_points_ / 8 + 1;
      least = instances * kExtentRecordMinSize;
      most = bits > max / std::max<std::uint64_t> (1, instances) ? max : instances * bits;
      most = most > max - least ? max : most + least;
      most = num_uncovered_ > (max - most) / 8 ? max : most + 8 * num_uncovered_;
    }
    else
      least = most = num_uncovered_ * 3;
  }

  /** \return the 3 \a count \a width bytes of point values \a reader is at (which the caller
    * has checked are there), as 1.0 stores them, x y z interleaved: 2.x undoes the pre-filter
    * into \a plain. */
  const char*
  pointValues (ByteReader& reader, std::size_t count, std::size_t width, std::string& plain) const
  {
    const char* at = reader.take (3 * count * width);
    if (!coded_)
      return at;
    plain = unprefilterTriples (at, count, width);
    return plain.data ();
  }

  /** \return the stored integer \a k of an int16 / int32 urshape as a double. The writer
    * stores |k| <= 32767 (int16) or 2147483647 (int32): the most negative value of the type
    * could not be written back (found by fuzz/fuzz_psym's round trip), so it is refused. */
  template <typename Integer>
  double
  integerIndex (Integer k, const std::string& set) const
  {
    if (k == std::numeric_limits<Integer>::min ())
      fail (section_ + ": " + set + ": stored index " + std::to_string (k) +
            " is outside the format's range (|k| <= " +
            std::to_string (std::numeric_limits<Integer>::max ()) + ")");
    return static_cast<double> (k);
  }

  /** Fails unless \a reader has \a count * \a size bytes left. */
  void
  need (const ByteReader& reader, std::uint64_t count, std::uint64_t size,
        const std::string& what) const
  {
    std::uint64_t product = 0;
    if (!fits (count, size, reader.left (), product))
      fail (section_ + " truncated: " + what + " needs " +
            (size != 0 && count > std::numeric_limits<std::uint64_t>::max () / size
                 ? std::string ("more")
                 : std::to_string (count * size)) +
            " bytes, " + std::to_string (reader.left ()) + " left");
  }

  void
  parseUrshapes (ByteReader& reader)
  {
    std::set<std::uint32_t> ids;
    std::uint64_t total = 0;
    data_.urshapes.reserve (num_sets_);
    for (std::uint32_t s = 0; s < num_sets_; ++s) {
      const std::string what = "urshape " + std::to_string (s);
      need (reader, 1, 8, what);
      PsymUrshape urshape;
      urshape.set_id = reader.u32 ();
      const std::uint8_t encoding = reader.u8 ();
      reader.u8 ();
      const std::uint16_t name_length = reader.u16 ();
      if (urshape.set_id == 0 || !ids.insert (urshape.set_id).second)
        fail (section_ + ": " + what + ": set id " + std::to_string (urshape.set_id) +
              " is 0 or used twice");
      if (encoding > static_cast<std::uint8_t> (PsymEncoding::int32))
        fail (section_ + ": " + what + " (set " + std::to_string (urshape.set_id) +
              "): unknown encoding " + std::to_string (encoding));
      urshape.encoding = static_cast<PsymEncoding> (encoding);
      need (reader, 1, name_length + 5 * 8, what);
      urshape.name.assign (reader.take (name_length), name_length);
      for (int d = 0; d < 3; ++d)
        urshape.origin[d] = reader.f64 ();
      urshape.step = reader.f64 ();
      const std::uint64_t count = reader.u64 ();
      const std::string set = what + " (set " + std::to_string (urshape.set_id) + ")";
      if (!urshape.origin.allFinite ())
        fail (section_ + ": " + set + ": origin is not finite");
      const bool integer = isIntegerEncoding (urshape.encoding);
      if (integer && !(std::isfinite (urshape.step) && urshape.step > 0.0))
        fail (section_ + ": " + set + ": step must be finite and > 0, got " +
              std::to_string (urshape.step));
      total += count;
      if (count > num_urshape_points_ || total > num_urshape_points_)
        fail (section_ + ": " + set + ": " + std::to_string (count) +
              " points, more than the header's total of " + std::to_string (num_urshape_points_));
      const std::size_t width = encodingWidth (urshape.encoding);
      need (reader, count, 3 * width, set + " points");
      std::string plain;
      ByteReader values (pointValues (reader, static_cast<std::size_t> (count), width, plain),
                         static_cast<std::size_t> (3 * count * width));
      urshape.points.resize (static_cast<std::size_t> (count));
      for (Eigen::Vector3d& p : urshape.points) {
        for (int d = 0; d < 3; ++d) {
          double relative = 0.0;
          switch (urshape.encoding) {
          case PsymEncoding::float32:
            relative = static_cast<double> (values.f32 ());
            break;
          case PsymEncoding::float64:
            relative = values.f64 ();
            break;
          case PsymEncoding::int16:
            relative = urshape.step * integerIndex (static_cast<std::int16_t> (values.u16 ()), set);
            break;
          case PsymEncoding::int32:
            relative = urshape.step * integerIndex (static_cast<std::int32_t> (values.u32 ()), set);
            break;
          }
          p[d] = urshape.origin[d] + relative;
        }
        if (!p.allFinite ())
          fail (section_ + ": " + set + ": a point is not finite");
      }
      if (!integer)
        urshape.step = 0.0;
      data_.urshapes.push_back (std::move (urshape));
    }
    if (total != num_urshape_points_)
      fail (section_ + ": " + std::to_string (total) + " urshape points, the header says " +
            std::to_string (num_urshape_points_));
  }

  void
  parseTransforms (ByteReader& reader)
  {
    if (reader.left () != num_instances_ * kInstanceRecordSize)
      fail (section_ + ": " + std::to_string (reader.left ()) + " bytes for " +
            std::to_string (num_instances_) + " instances of " +
            std::to_string (kInstanceRecordSize) + " bytes");
    std::set<std::uint32_t> ids;
    data_.instances.resize (num_instances_);
    for (std::uint32_t i = 0; i < num_instances_; ++i) {
      PsymInstance& instance = data_.instances[i];
      instance.set_id = reader.u32 ();
      instance.instance_id = reader.u32 ();
      instance.score = reader.f64 ();
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
          instance.transform (r, c) = reader.f64 ();
      const std::string what = section_ + ": instance " + std::to_string (i) + " (id " +
                               std::to_string (instance.instance_id) + ")";
      if (instance.instance_id == 0 || !ids.insert (instance.instance_id).second)
        fail (what + ": id is 0 or used twice");
      std::string why;
      if (!instance.transform.allFinite ())
        fail (what + ": transform is not finite");
      if (!isSimilarityTransform (instance.transform, kTransformTolerance, &why))
        fail (what + ": transform is not a similarity (" + why + ")");
    }
  }

  void
  parseUncovered (ByteReader& reader)
  {
    if (reader.left () / 12 != num_uncovered_ || reader.left () % 12 != 0)
      fail (section_ + ": " + std::to_string (reader.left ()) + " bytes for " +
            std::to_string (num_uncovered_) + " points of 12 bytes");
    const std::size_t count = static_cast<std::size_t> (num_uncovered_);
    std::string plain;
    ByteReader values (pointValues (reader, count, 4, plain), 12 * count);
    data_.uncovered_xyz.resize (3 * count);
    for (float& v : data_.uncovered_xyz)
      v = values.f32 ();
  }

  void
  parseUrshapeColors (ByteReader& reader)
  {
    if (reader.left () / 3 != num_urshape_points_ || reader.left () % 3 != 0)
      fail (section_ + ": " + std::to_string (reader.left ()) + " bytes for the colours of " +
            std::to_string (num_urshape_points_) + " urshape points");
    for (PsymUrshape& urshape : data_.urshapes) {
      const std::size_t size = 3 * urshape.points.size ();
      const char* at = reader.take (size);
      urshape.rgb.assign (reinterpret_cast<const std::uint8_t*> (at),
                          reinterpret_cast<const std::uint8_t*> (at) + size);
    }
  }

  void
  parseExtents (ByteReader& reader)
  {
    std::map<std::uint32_t, std::size_t> urshape_size;
    for (const PsymUrshape& urshape : data_.urshapes)
      urshape_size[urshape.set_id] = urshape.points.size ();
    std::vector<char> taken;
    for (std::size_t i = 0; i < data_.instances.size (); ++i) {
      PsymInstance& instance = data_.instances[i];
      const std::string label = "instance " + std::to_string (i) + " (id " +
                                std::to_string (instance.instance_id) + ")";
      const std::string what = section_ + ": " + label;
      need (reader, 1, kExtentRecordMinSize, label);
      const std::uint32_t id = reader.u32 ();
      const std::uint8_t flags = reader.u8 ();
      reader.take (3);
      const std::uint64_t num_verbatim = reader.u64 ();
      if (id != instance.instance_id)
        fail (what + ": record names instance " + std::to_string (id) +
              " (records follow the XFRM order)");
      if (flags > 1)
        fail (what + ": unknown flags " + std::to_string (flags));
      if (flags & 1) {
        const auto found = urshape_size.find (instance.set_id);
        const std::size_t n = found == urshape_size.end () ? 0 : found->second;
        // A writer gives restore bits only for points: none would read back as "all".
        if (n == 0)
          fail (what + ": restore bits for an urshape without points");
        need (reader, (n + 7) / 8, 1, label + " restore bits");
        const char* bits = reader.take ((n + 7) / 8);
        instance.restore.resize (n);
        for (std::size_t j = 0; j < n; ++j)
          instance.restore[j] = (static_cast<std::uint8_t> (bits[j / 8]) >> (j % 8)) & 1u;
        if (n % 8 != 0 && (static_cast<std::uint8_t> (bits[n / 8]) >> (n % 8)) != 0)
          fail (what + ": restore bits beyond its urshape's " + std::to_string (n) + " points");
      }
      if (num_verbatim > num_uncovered_)
        fail (what + ": " + std::to_string (num_verbatim) + " verbatim points, more than the " +
              std::to_string (num_uncovered_) + " uncovered points");
      need (reader, num_verbatim, 8, label + " verbatim points");
      instance.verbatim.resize (static_cast<std::size_t> (num_verbatim));
      std::uint64_t previous = 0;
      for (std::size_t k = 0; k < instance.verbatim.size (); ++k) {
        const std::uint64_t step = reader.u64 ();
        // previous < num_uncovered_ here (0 for the first, which may be point 0).
        if ((k > 0 && step == 0) || step >= num_uncovered_ - previous)
          fail (what + ": verbatim point " + std::to_string (k) + " is not an uncovered point "
                "above the previous one");
        previous += step;
        if (taken.empty ())
          taken.assign (static_cast<std::size_t> (num_uncovered_), 0);
        if (taken[static_cast<std::size_t> (previous)])
          fail (what + ": verbatim point " + std::to_string (previous) +
                " belongs to another instance too");
        taken[static_cast<std::size_t> (previous)] = 1;
        instance.verbatim[k] = previous;
      }
    }
  }

  void
  parseUncoveredColors (ByteReader& reader)
  {
    if (reader.left () / 3 != num_uncovered_ || reader.left () % 3 != 0)
      fail (section_ + ": " + std::to_string (reader.left ()) + " bytes for the colours of " +
            std::to_string (num_uncovered_) + " uncovered points");
    const std::size_t size = reader.left ();
    const char* at = reader.take (size);
    data_.uncovered_rgb.assign (reinterpret_cast<const std::uint8_t*> (at),
                                reinterpret_cast<const std::uint8_t*> (at) + size);
  }

  const std::string& bytes_;
  const std::string& source_;
  PsymData data_;
  std::string section_;
  /** Version 2.x: the payloads are coded. */
  bool coded_ = false;
  /** Payload bytes the file may decode to (2.x), and those decoded so far. */
  std::uint64_t decoding_budget_ = 0;
  std::uint64_t decoded_ = 0;
  /** The decoded payload of the current section (2.x). */
  std::string decoded_content_;
  std::uint32_t header_size_ = 0;
  std::uint32_t num_sections_ = 0;
  std::uint32_t num_sets_ = 0;
  std::uint32_t num_instances_ = 0;
  std::uint64_t num_urshape_points_ = 0;
  std::uint64_t num_uncovered_ = 0;
};

} // namespace

PsymData
decodePsym (const std::string& bytes, const std::string& source)
{
  PsymData data = PsymParser (bytes, source).parse ();
  // Instances must name a set that has an urshape.
  std::set<std::uint32_t> set_ids;
  for (const PsymUrshape& urshape : data.urshapes)
    set_ids.insert (urshape.set_id);
  for (const PsymInstance& instance : data.instances)
    if (set_ids.count (instance.set_id) == 0)
      throw InputError (source + ": section XFRM: instance " +
                        std::to_string (instance.instance_id) + " names set " +
                        std::to_string (instance.set_id) + ", which has no urshape");
  return data;
}

void
writePsymFile (const std::string& path, const PsymData& data)
{
  const std::string bytes = encodePsym (data);
  writeTextFileAtomically (path, bytes);
}

PsymData
readPsymFile (const std::string& path)
{
  struct stat info;
  if (::stat (path.c_str (), &info) != 0)
    throw InputError (path + ": cannot open (" + std::strerror (errno) + ")");
  if (S_ISDIR (info.st_mode))
    throw InputError (path + ": is a directory, expected a .psym file");
  std::ifstream file (path, std::ios::binary);
  if (!file)
    throw InputError (path + ": cannot open (" + std::strerror (errno) + ")");
  std::ostringstream contents;
  contents << file.rdbuf ();
  if (file.bad ())
    throw InputError (path + ": read error");
  return decodePsym (contents.str (), path);
}

} // namespace pcl_symmetry
