#include "stl_reader.h"

#include "text_parsing.h"

#include <pcl_symmetry/common/errors.h>

#include <cstring>

namespace pcl_symmetry {
namespace detail {

namespace {

constexpr std::size_t binary_header_size = 84;
constexpr std::size_t binary_facet_size = 50;

std::uint32_t
readUint32Le (const char* p)
{
  const auto* u = reinterpret_cast<const unsigned char*> (p);
  return (static_cast<std::uint32_t> (u[0]) | (static_cast<std::uint32_t> (u[1]) << 8) |
          (static_cast<std::uint32_t> (u[2]) << 16) | (static_cast<std::uint32_t> (u[3]) << 24));
}

float
readFloatLe (const char* p)
{
  const std::uint32_t bits = readUint32Le (p);
  float value;
  std::memcpy (&value, &bits, sizeof (value));
  return (value);
}

bool
isUsableNormal (const Eigen::Vector3f& n)
{
  return (n.allFinite () && n.squaredNorm () > 1e-12f);
}

/** Keep the facet normals only when all of them are usable. */
void
assignFacetNormals (RawScan& raw, std::vector<Eigen::Vector3f>&& facet_normals)
{
  for (const Eigen::Vector3f& n : facet_normals)
    if (!isUsableNormal (n))
      return;
  raw.normals.reserve (3 * facet_normals.size ());
  for (const Eigen::Vector3f& n : facet_normals)
  {
    const Eigen::Vector3f unit = n.normalized ();
    raw.normals.insert (raw.normals.end (), 3, unit);
  }
}

void
addTrianglePolygon (RawScan& raw)
{
  const auto first = static_cast<pcl::index_t> (raw.points.size () - 3);
  pcl::Vertices triangle;
  triangle.vertices = {first, first + 1, first + 2};
  raw.polygons.push_back (std::move (triangle));
}

bool
startsWithSolid (std::string_view bytes)
{
  std::size_t i = 0;
  while (i < bytes.size () && (bytes[i] == ' ' || bytes[i] == '\t' || bytes[i] == '\r' ||
                               bytes[i] == '\n'))
    ++i;
  return (bytes.substr (i, 5) == "solid");
}

/** True when the beginning of the file reads as ASCII STL: printable text with a "facet". */
bool
looksLikeAsciiStl (std::string_view bytes)
{
  if (!startsWithSolid (bytes))
    return (false);
  const std::string_view head = bytes.substr (0, 1024);
  for (const char c : head)
  {
    const auto u = static_cast<unsigned char> (c);
    if (u < 0x20 && u != '\n' && u != '\r' && u != '\t')
      return (false);
  }
  return (head.find ("facet") != std::string_view::npos || head.find ("endsolid") != std::string_view::npos);
}

RawScan
readBinaryStl (std::string_view bytes, std::size_t facet_count, const std::string& source)
{
  RawScan raw;
  raw.points.reserve (3 * facet_count);
  raw.polygons.reserve (facet_count);
  std::vector<Eigen::Vector3f> facet_normals;
  facet_normals.reserve (facet_count);
  for (std::size_t f = 0; f < facet_count; ++f)
  {
    const char* facet = bytes.data () + binary_header_size + f * binary_facet_size;
    facet_normals.emplace_back (readFloatLe (facet), readFloatLe (facet + 4),
                                readFloatLe (facet + 8));
    for (int corner = 0; corner < 3; ++corner)
    {
      const char* v = facet + 12 + 12 * corner;
      const Eigen::Vector3d p (readFloatLe (v), readFloatLe (v + 4), readFloatLe (v + 8));
      if (!p.allFinite ())
        throw InputError (source + ": binary STL: triangle " + std::to_string (f) +
                          ": vertex " + std::to_string (corner) + " is not finite");
      raw.points.push_back (p);
    }
    addTrianglePolygon (raw);
  }
  assignFacetNormals (raw, std::move (facet_normals));
  return (raw);
}

/** Tokens of an ASCII STL, each with its line number. */
class StlTokens
{
public:
  StlTokens (std::string_view text, const std::string& source) : lines_ (text), source_ (source) {}

  /** The next token, or an empty view at the end of the file. */
  std::string_view
  next ()
  {
    while (index_ >= tokens_.size ())
    {
      std::string_view line;
      if (!lines_.next (line))
        return {};
      splitTokens (line, tokens_);
      index_ = 0;
    }
    return (tokens_[index_++]);
  }

  /** Skip the rest of the current line (a solid's name). */
  void
  skipLine ()
  {
    index_ = tokens_.size ();
  }

  /** Read the keyword \a expected or throw, naming \a context. */
  void
  expect (const char* expected, const char* context)
  {
    const std::string_view token = next ();
    if (token.empty ())
      throwAtLine (source_, lines_.lineNumber (), std::string ("file ends inside ") + context +
                                                    ", expected '" + expected + "'");
    if (token != expected)
      throwAtLine (source_, lines_.lineNumber (), std::string ("expected '") + expected +
                                                    "' in " + context + ", got " +
                                                    quoteToken (token));
  }

  double
  number (const char* what, const char* context)
  {
    const std::string_view token = next ();
    if (token.empty ())
      throwAtLine (source_, lines_.lineNumber (),
                   std::string ("file ends inside ") + context + ", expected " + what);
    return (requireDouble (token, source_, lines_.lineNumber (), what));
  }

  std::size_t
  lineNumber () const
  {
    return (lines_.lineNumber ());
  }

private:
  LineReader lines_;
  const std::string& source_;
  std::vector<std::string_view> tokens_;
  std::size_t index_ = 0;
};

RawScan
readAsciiStl (std::string_view text, const std::string& source)
{
  RawScan raw;
  // An ASCII facet takes well over 100 bytes: reserve no more than the file can hold.
  raw.points.reserve (3 * (text.size () / 100 + 1));
  std::vector<Eigen::Vector3f> facet_normals;
  StlTokens tokens (text, source);

  std::string_view token = tokens.next ();
  if (token != "solid")
    throwAtLine (source, tokens.lineNumber (), "expected 'solid' at the start of an ASCII STL");
  while (!token.empty ())
  {
    if (token != "solid")
      throwAtLine (source, tokens.lineNumber (),
                   "expected 'solid' or the end of the file, got " + quoteToken (token));
    tokens.skipLine ();
    for (;;)
    {
      token = tokens.next ();
      if (token.empty ())
        throwAtLine (source, tokens.lineNumber (), "file ends before 'endsolid'");
      if (token == "endsolid")
      {
        tokens.skipLine ();
        break;
      }
      if (token != "facet")
        throwAtLine (source, tokens.lineNumber (),
                     "expected 'facet' or 'endsolid', got " + quoteToken (token));
      tokens.expect ("normal", "a facet");
      const double nx = tokens.number ("normal x", "a facet");
      const double ny = tokens.number ("normal y", "a facet");
      const double nz = tokens.number ("normal z", "a facet");
      facet_normals.emplace_back (static_cast<float> (nx), static_cast<float> (ny),
                                  static_cast<float> (nz));
      tokens.expect ("outer", "a facet");
      tokens.expect ("loop", "a facet");
      for (int corner = 0; corner < 3; ++corner)
      {
        tokens.expect ("vertex", "a facet");
        const double x = tokens.number ("vertex x", "a facet");
        const double y = tokens.number ("vertex y", "a facet");
        const double z = tokens.number ("vertex z", "a facet");
        raw.points.emplace_back (x, y, z);
      }
      tokens.expect ("endloop", "a facet (a facet has 3 vertices)");
      tokens.expect ("endfacet", "a facet");
      addTrianglePolygon (raw);
    }
    token = tokens.next ();
  }
  assignFacetNormals (raw, std::move (facet_normals));
  return (raw);
}

} // namespace

RawScan
readStl (std::string_view bytes, const std::string& source)
{
  if (bytes.size () >= binary_header_size)
  {
    const std::size_t facet_count = readUint32Le (bytes.data () + 80);
    const bool size_matches =
      (bytes.size () - binary_header_size) / binary_facet_size == facet_count &&
      (bytes.size () - binary_header_size) % binary_facet_size == 0;
    if (size_matches && !looksLikeAsciiStl (bytes))
      return (readBinaryStl (bytes, facet_count, source));
    // Not a binary STL of the right size: it has to be ASCII text. A file that begins with
    // "solid" but holds binary bytes is a binary STL of the wrong size.
    if (!looksLikeAsciiStl (bytes))
      throw InputError (source + ": binary STL: the header says " + std::to_string (facet_count) +
                        " triangles, which take " +
                        std::to_string (binary_header_size + binary_facet_size * facet_count) +
                        " bytes, but the file has " + std::to_string (bytes.size ()) + " bytes");
  }
  else if (!startsWithSolid (bytes))
  {
    throw InputError (source + ": not an STL file: too short for binary STL (" +
                      std::to_string (bytes.size ()) + " bytes) and no ASCII 'solid' header");
  }
  return (readAsciiStl (bytes, source));
}

} // namespace detail
} // namespace pcl_symmetry
