#include "obj_reader.h"

#include "text_parsing.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl_symmetry {
namespace detail {

namespace {

/** Resolve a 1-based or negative OBJ index against the \a count elements defined so far.
  * \return the 0-based index. */
std::size_t
resolveIndex (std::string_view token, std::size_t count, const std::string& source,
              std::size_t line, const char* what, const char* plural)
{
  long long index = 0;
  const NumberStatus status = parseInteger (token, index);
  if (status == NumberStatus::not_a_number)
    throwAtLine (source, line, std::string (what) + " index " + quoteToken (token) +
                                 " is not an integer");
  const auto n = static_cast<long long> (count);
  if (status != NumberStatus::ok || index == 0 || index > n || index < -n)
    throwAtLine (source, line,
                 std::string (what) + " index " + quoteToken (token) + " is out of range (" +
                   std::to_string (count) + " " + plural + " so far)");
  return (static_cast<std::size_t> (index > 0 ? index - 1 : n + index));
}

std::uint8_t
colorByte (double value, double scale)
{
  return (static_cast<std::uint8_t> (std::clamp (std::round (value * scale), 0.0, 255.0)));
}

} // namespace

RawScan
readObj (std::string_view text, const std::string& source)
{
  RawScan raw;
  std::vector<Eigen::Vector3d> colors;
  std::vector<Eigen::Vector3f> normals;
  // For each vertex, the normal its face corners name (-1: none yet).
  std::vector<long long> vertex_normal;
  bool any_corner_normal = false;
  bool normals_ambiguous = false;

  LineReader lines (text);
  std::vector<std::string_view> tokens;
  std::string_view line;
  while (lines.next (line))
  {
    splitTokens (stripComment (line, '#'), tokens);
    if (tokens.empty ())
      continue;
    const std::size_t line_number = lines.lineNumber ();
    const std::string_view keyword = tokens[0];
    const std::size_t values = tokens.size () - 1;

    if (keyword == "v")
    {
      if (values < 3 || values == 5 || values > 7)
        throwAtLine (source, line_number,
                     "vertex: expected 3, 4, 6 or 7 numbers (x y z [w] or x y z r g b [a]), got " +
                       std::to_string (values));
      raw.points.emplace_back (requireDouble (tokens[1], source, line_number, "x"),
                               requireDouble (tokens[2], source, line_number, "y"),
                               requireDouble (tokens[3], source, line_number, "z"));
      if (values >= 6)
      {
        colors.emplace_back (requireDouble (tokens[4], source, line_number, "red"),
                             requireDouble (tokens[5], source, line_number, "green"),
                             requireDouble (tokens[6], source, line_number, "blue"));
      }
      if (values == 4 || values == 7)
        requireDouble (tokens[values], source, line_number, values == 4 ? "w" : "alpha");
    }
    else if (keyword == "vn")
    {
      if (values != 3)
        throwAtLine (source, line_number,
                     "normal: expected 3 numbers, got " + std::to_string (values));
      normals.emplace_back (static_cast<float> (requireDouble (tokens[1], source, line_number, "nx")),
                            static_cast<float> (requireDouble (tokens[2], source, line_number, "ny")),
                            static_cast<float> (requireDouble (tokens[3], source, line_number, "nz")));
    }
    else if (keyword == "f")
    {
      if (values < 3)
        throwAtLine (source, line_number,
                     "face has " + std::to_string (values) + " vertices, at least 3 are needed");
      vertex_normal.resize (raw.points.size (), -1);
      pcl::Vertices face;
      face.vertices.reserve (values);
      for (std::size_t k = 1; k <= values; ++k)
      {
        // v, v/vt, v//vn or v/vt/vn
        const std::string_view corner = tokens[k];
        std::string_view texture_part;
        std::string_view normal_part;
        const std::size_t slash1 = corner.find ('/');
        const std::string_view vertex_part = corner.substr (0, slash1);
        if (slash1 != std::string_view::npos)
        {
          const std::size_t slash2 = corner.find ('/', slash1 + 1);
          texture_part = corner.substr (slash1 + 1, slash2 == std::string_view::npos
                                                      ? std::string_view::npos
                                                      : slash2 - slash1 - 1);
          if (slash2 != std::string_view::npos)
          {
            normal_part = corner.substr (slash2 + 1);
            if (normal_part.find ('/') != std::string_view::npos)
              throwAtLine (source, line_number, "face corner " + quoteToken (corner) +
                                                  " is not v, v/vt, v//vn or v/vt/vn");
          }
        }
        const std::size_t v =
          resolveIndex (vertex_part, raw.points.size (), source, line_number, "vertex", "vertices");
        face.vertices.push_back (static_cast<pcl::index_t> (v));
        // Texture coordinates are not read; their index only has to be an integer.
        long long texture_index = 0;
        if (!texture_part.empty () && parseInteger (texture_part, texture_index) != NumberStatus::ok)
          throwAtLine (source, line_number, "texture index " + quoteToken (texture_part) +
                                              " is not an integer");
        if (!normal_part.empty ())
        {
          const auto n = static_cast<long long> (
            resolveIndex (normal_part, normals.size (), source, line_number, "normal", "normals"));
          any_corner_normal = true;
          long long& current = vertex_normal[v];
          if (current < 0)
            current = n;
          else if (current != n && normals[static_cast<std::size_t> (current)] !=
                                     normals[static_cast<std::size_t> (n)])
            normals_ambiguous = true;
        }
        else
        {
          normals_ambiguous = true;
        }
      }
      raw.polygons.push_back (std::move (face));
    }
    // Everything else (vt, vp, o, g, s, usemtl, mtllib, l, p, curves...) is ignored.
  }

  const std::size_t n = raw.points.size ();
  vertex_normal.resize (n, -1);
  if (any_corner_normal && !normals_ambiguous &&
      std::none_of (vertex_normal.begin (), vertex_normal.end (), [] (long long k) { return (k < 0); }))
  {
    raw.normals.reserve (n);
    for (const long long k : vertex_normal)
      raw.normals.push_back (normals[static_cast<std::size_t> (k)]);
  }
  else if (!any_corner_normal && n > 0 && normals.size () == n)
  {
    raw.normals = std::move (normals);
  }

  if (n > 0 && colors.size () == n)
  {
    double max_value = 0.0;
    for (const Eigen::Vector3d& c : colors)
      max_value = std::max (max_value, c.maxCoeff ());
    const double scale = max_value <= 1.0 ? 255.0 : 1.0;
    raw.colors.reserve (n);
    for (const Eigen::Vector3d& c : colors)
      raw.colors.push_back (packRgba (colorByte (c[0], scale), colorByte (c[1], scale),
                                      colorByte (c[2], scale)));
  }
  return (raw);
}

} // namespace detail
} // namespace pcl_symmetry
