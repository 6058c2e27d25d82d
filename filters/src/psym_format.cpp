/** \file psym_format.cpp  Byte-level writer and reader of .psym (docs/psym_format.md). Every
  * multi-byte value is little-endian, written and read byte by byte, whatever the host. */

#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/common/symmetry_set.h>
#include <pcl_symmetry/filters/psym_format.h>
#include <pcl_symmetry/io/atomic_file.h>

#include <boost/crc.hpp>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>
#include <sys/stat.h>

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
encodePsym (const PsymData& data)
{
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

  std::string bytes;
  ByteWriter out (bytes);
  // Header.
  out.bytes (kPsymMagic, sizeof kPsymMagic);
  out.u16 (kPsymVersionMajor);
  out.u16 (kPsymVersionMinor);
  out.u32 (kHeaderSize);
  out.u32 (data.has_color ? kFlagColor : 0u);
  out.u32 (data.has_color ? 5u : 3u);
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

  // URSH: the urshapes.
  std::string payload;
  ByteWriter section (payload);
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
    for (const Eigen::Vector3d& p : urshape.points)
      for (int d = 0; d < 3; ++d) {
        const double relative = p[d] - urshape.origin[d];
        switch (urshape.encoding) {
        case PsymEncoding::float32:
          section.f32 (static_cast<float> (relative));
          break;
        case PsymEncoding::float64:
          section.f64 (relative);
          break;
        case PsymEncoding::int16:
        case PsymEncoding::int32: {
          const double k = quantisedIndex (p[d], urshape.origin[d], urshape.step);
          if (!(std::fabs (k) <= limit))
            throw std::invalid_argument (fieldName ("urshapes", s) + ": coordinate " +
                                         std::to_string (p[d]) + " does not fit " +
                                         toString (urshape.encoding));
          if (urshape.encoding == PsymEncoding::int16)
            section.u16 (static_cast<std::uint16_t> (static_cast<std::int16_t> (k)));
          else
            section.u32 (static_cast<std::uint32_t> (static_cast<std::int32_t> (k)));
          break;
        }
        }
      }
  }
  writeSection (out, bytes, kTagUrshapes, payload);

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
  writeSection (out, bytes, kTagTransforms, payload);

  // UNCV: the uncovered points, their float32 bits as they are.
  payload.clear ();
  for (const float v : data.uncovered_xyz)
    section.f32 (v);
  writeSection (out, bytes, kTagUncovered, payload);

  if (data.has_color) {
    payload.clear ();
    for (const PsymUrshape& urshape : data.urshapes)
      section.bytes (reinterpret_cast<const char*> (urshape.rgb.data ()), urshape.rgb.size ());
    writeSection (out, bytes, kTagUrshapeColors, payload);
    payload.assign (reinterpret_cast<const char*> (data.uncovered_rgb.data ()),
                    data.uncovered_rgb.size ());
    writeSection (out, bytes, kTagUncoveredColors, payload);
  }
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
    bool seen_urshape_colors = false, seen_uncovered_colors = false;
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
      ByteReader reader (payload, static_cast<std::size_t> (length));
      const auto is = [tag] (const char* known) { return std::memcmp (tag, known, 4) == 0; };
      const auto once = [this] (bool& seen) {
        if (seen)
          fail (section_ + ": appears twice");
        seen = true;
      };
      if (is (kTagUrshapes)) {
        once (seen_urshapes);
        parseUrshapes (reader);
      }
      else if (is (kTagTransforms)) {
        once (seen_transforms);
        parseTransforms (reader);
      }
      else if (is (kTagUncovered)) {
        once (seen_uncovered);
        parseUncovered (reader);
      }
      else if (is (kTagUrshapeColors)) {
        once (seen_urshape_colors);
        if (!seen_urshapes)
          fail (section_ + ": comes before the URSH section");
        parseUrshapeColors (reader);
      }
      else if (is (kTagUncoveredColors)) {
        once (seen_uncovered_colors);
        parseUncoveredColors (reader);
      }
      // Sections of later minor versions are skipped: their checksum was checked above.
      else
        continue;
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
    if (major != kPsymVersionMajor)
      fail ("unsupported format version " + std::to_string (major) + "." +
            std::to_string (minor) + " (this reader reads " +
            std::to_string (kPsymVersionMajor) + ".x)");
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

    // Counts against the file size, before anything is allocated: the least each needs.
    const std::uint64_t budget = bytes_.size () - header_size_;
    std::uint64_t need = 0, part = 0;
    const auto add = [&] (std::uint64_t count, std::uint64_t size) {
      if (!fits (count, size, budget, part) || part > budget - need)
        return false;
      need += part;
      return true;
    };
    const std::uint64_t color = data_.has_color ? 3 : 0;
    if (!add (num_sections_, kSectionOverhead) || !add (num_sets_, kUrshapeRecordMinSize) ||
        !add (num_urshape_points_, 3 * 2 + color) || !add (num_instances_, kInstanceRecordSize) ||
        !add (num_uncovered_, 3 * 4 + color))
      fail ("header counts do not fit the file size (" + std::to_string (num_sections_) +
            " sections, " + std::to_string (num_sets_) + " sets, " +
            std::to_string (num_urshape_points_) + " urshape points, " +
            std::to_string (num_instances_) + " instances, " + std::to_string (num_uncovered_) +
            " uncovered points in a file of " + std::to_string (bytes_.size ()) + " bytes)");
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
      urshape.points.resize (static_cast<std::size_t> (count));
      for (Eigen::Vector3d& p : urshape.points) {
        for (int d = 0; d < 3; ++d) {
          double relative = 0.0;
          switch (urshape.encoding) {
          case PsymEncoding::float32:
            relative = static_cast<double> (reader.f32 ());
            break;
          case PsymEncoding::float64:
            relative = reader.f64 ();
            break;
          case PsymEncoding::int16:
            relative = urshape.step * integerIndex (static_cast<std::int16_t> (reader.u16 ()), set);
            break;
          case PsymEncoding::int32:
            relative = urshape.step * integerIndex (static_cast<std::int32_t> (reader.u32 ()), set);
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
    data_.uncovered_xyz.resize (static_cast<std::size_t> (3 * num_uncovered_));
    for (float& v : data_.uncovered_xyz)
      v = reader.f32 ();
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
