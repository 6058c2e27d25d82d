#include "off_reader.h"

#include "text_parsing.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl_symmetry {
namespace detail {

namespace {

/** What the header keyword announces for each vertex line. */
struct OffLayout
{
  bool texture = false;
  bool color = false;
  bool normals = false;
};

bool
parseKeyword (std::string_view keyword, OffLayout& layout)
{
  if (keyword.size () < 3 || keyword.substr (keyword.size () - 3) != "OFF")
    return (false);
  keyword.remove_suffix (3);
  if (keyword.substr (0, 2) == "ST")
  {
    layout.texture = true;
    keyword.remove_prefix (2);
  }
  if (!keyword.empty () && keyword.front () == 'C')
  {
    layout.color = true;
    keyword.remove_prefix (1);
  }
  if (!keyword.empty () && keyword.front () == 'N')
  {
    layout.normals = true;
    keyword.remove_prefix (1);
  }
  return (keyword.empty ());
}

/** Next line that is not blank once its comment is removed; false at the end. */
bool
nextDataLine (LineReader& lines, std::vector<std::string_view>& tokens)
{
  std::string_view line;
  while (lines.next (line))
  {
    splitTokens (stripComment (line, '#'), tokens);
    if (!tokens.empty ())
      return (true);
  }
  return (false);
}

std::uint8_t
colorByte (double value, bool is_unit_float)
{
  const double scaled = is_unit_float ? value * 255.0 : value;
  return (static_cast<std::uint8_t> (std::clamp (std::round (scaled), 0.0, 255.0)));
}

} // namespace

RawScan
readOff (std::string_view text, const std::string& source)
{
  LineReader lines (text);
  std::vector<std::string_view> tokens;
  if (!nextDataLine (lines, tokens))
    throwAtLine (source, lines.lineNumber (), "no OFF header (the file has only comments)");

  OffLayout layout;
  const std::string_view keyword = tokens[0];
  long long first_count = 0;
  if (keyword.find ("4OFF") != std::string_view::npos || keyword.find ("nOFF") != std::string_view::npos)
    throwAtLine (source, lines.lineNumber (),
                 "header " + quoteToken (keyword) + ": only 3D OFF files are supported");
  if (parseKeyword (keyword, layout))
  {
    tokens.erase (tokens.begin ());
    if (!tokens.empty () && tokens[0] == "BINARY")
      throwAtLine (source, lines.lineNumber (), "binary OFF is not supported");
  }
  else if (parseInteger (keyword, first_count) != NumberStatus::ok || tokens.size () < 2)
  {
    // The keyword is optional (Geomview): a first line of counts is accepted too.
    throwAtLine (source, lines.lineNumber (),
                 "expected an OFF header (OFF, COFF, NOFF, CNOFF, STOFF...), got " +
                   quoteToken (keyword));
  }

  // The counts are on the header line or on the next data line.
  if (tokens.empty () && !nextDataLine (lines, tokens))
    throwAtLine (source, lines.lineNumber (),
                 "file ends before the counts line \"vertices faces edges\"");
  const std::size_t counts_line = lines.lineNumber ();
  if (tokens.size () < 2 || tokens.size () > 3)
    throwAtLine (source, counts_line,
                 "expected the counts \"vertices faces [edges]\", got " +
                   std::to_string (tokens.size ()) + " values");
  // A vertex line takes at least 6 bytes ("0 0 0\n"), a face line 8: never reserve more than
  // the file can hold, whatever the header says.
  const long long max_count = std::numeric_limits<int>::max ();
  const auto vertex_count = static_cast<std::size_t> (
    requireInteger (tokens[0], source, counts_line, "vertex count", 0, max_count));
  const auto face_count = static_cast<std::size_t> (
    requireInteger (tokens[1], source, counts_line, "face count", 0, max_count));
  if (tokens.size () == 3)
    requireInteger (tokens[2], source, counts_line, "edge count", 0, max_count);

  RawScan raw;
  raw.points.reserve (std::min (vertex_count, text.size () / 6 + 1));
  if (layout.normals)
    raw.normals.reserve (raw.points.capacity ());
  if (layout.color)
    raw.colors.reserve (raw.points.capacity ());
  const std::size_t required = 3 + (layout.normals ? 3 : 0) + (layout.color ? 3 : 0) +
                               (layout.texture ? 2 : 0);

  for (std::size_t v = 0; v < vertex_count; ++v)
  {
    if (!nextDataLine (lines, tokens))
      throwAtLine (source, lines.lineNumber (),
                   "file ends after " + std::to_string (v) + " of " +
                     std::to_string (vertex_count) + " vertices");
    const std::size_t line = lines.lineNumber ();
    if (tokens.size () < required)
      throwAtLine (source, line,
                   "vertex " + std::to_string (v) + ": expected at least " +
                     std::to_string (required) + " numbers, got " +
                     std::to_string (tokens.size ()));
    raw.points.emplace_back (requireDouble (tokens[0], source, line, "x"),
                             requireDouble (tokens[1], source, line, "y"),
                             requireDouble (tokens[2], source, line, "z"));
    std::size_t next = 3;
    if (layout.normals)
    {
      raw.normals.emplace_back (static_cast<float> (requireDouble (tokens[3], source, line, "nx")),
                                static_cast<float> (requireDouble (tokens[4], source, line, "ny")),
                                static_cast<float> (requireDouble (tokens[5], source, line, "nz")));
      next = 6;
    }
    if (layout.color)
    {
      // r g b [a], then possibly s t: an alpha is present when the line is long enough.
      const bool has_alpha = tokens.size () >= required + 1;
      const std::size_t channels = has_alpha ? 4 : 3;
      bool is_unit_float = false;
      double c[4] = {0.0, 0.0, 0.0, 1.0};
      for (std::size_t k = 0; k < channels; ++k)
      {
        const std::string_view token = tokens[next + k];
        c[k] = requireDouble (token, source, line, "colour");
        if (token.find_first_of (".eE") != std::string_view::npos)
          is_unit_float = true;
      }
      if (!has_alpha)
        c[3] = is_unit_float ? 1.0 : 255.0;
      raw.colors.push_back (packRgba (colorByte (c[0], is_unit_float), colorByte (c[1], is_unit_float),
                                      colorByte (c[2], is_unit_float), colorByte (c[3], is_unit_float)));
    }
  }

  raw.polygons.reserve (std::min (face_count, text.size () / 8 + 1));
  const long long max_index = static_cast<long long> (vertex_count) - 1;
  for (std::size_t f = 0; f < face_count; ++f)
  {
    if (!nextDataLine (lines, tokens))
      throwAtLine (source, lines.lineNumber (),
                   "file ends after " + std::to_string (f) + " of " + std::to_string (face_count) +
                     " faces");
    const std::size_t line = lines.lineNumber ();
    const auto size = static_cast<std::size_t> (
      requireInteger (tokens[0], source, line, "face vertex count", 0, max_count));
    if (size < 3)
      throwAtLine (source, line,
                   "face " + std::to_string (f) + " has " + std::to_string (size) +
                     " vertices, at least 3 are needed");
    if (tokens.size () < size + 1)
      throwAtLine (source, line,
                   "face " + std::to_string (f) + ": expected " + std::to_string (size) +
                     " vertex indices, got " + std::to_string (tokens.size () - 1));
    pcl::Vertices face;
    face.vertices.resize (size);
    for (std::size_t k = 0; k < size; ++k)
      face.vertices[k] = static_cast<pcl::index_t> (
        requireInteger (tokens[k + 1], source, line, "vertex index", 0, max_index));
    raw.polygons.push_back (std::move (face));
  }

  if (nextDataLine (lines, tokens))
    throwAtLine (source, lines.lineNumber (),
                 "unexpected data after the last face (the header says " +
                   std::to_string (vertex_count) + " vertices and " + std::to_string (face_count) +
                   " faces)");
  return (raw);
}

} // namespace detail
} // namespace pcl_symmetry
