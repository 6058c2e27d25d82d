#include "xyz_reader.h"

#include "text_parsing.h"

#include <pcl_symmetry/common/errors.h>

#include <algorithm>

namespace pcl_symmetry {
namespace detail {

RawScan
readXyz (std::string_view text, const std::string& source)
{
  RawScan raw;
  LineReader lines (text);
  std::vector<std::string_view> tokens;
  std::string_view line;
  std::size_t columns = 0;
  std::size_t first_data_line = 0;
  bool count_line_allowed = true;

  while (lines.next (line))
  {
    line = stripComment (line, '#');
    if (line.empty () || line.substr (0, 2) == "//")
      continue;
    splitTokens (line, tokens, true);
    if (tokens.empty ())
      continue;
    const std::size_t line_number = lines.lineNumber ();

    long long count = 0;
    if (count_line_allowed && tokens.size () == 1 &&
        parseInteger (tokens[0], count) == NumberStatus::ok && count >= 0)
    {
      count_line_allowed = false;
      continue;
    }
    count_line_allowed = false;

    if (tokens.size () < 3)
      throwAtLine (source, line_number,
                   "expected at least 3 numbers, got " + std::to_string (tokens.size ()));
    if (columns == 0)
    {
      columns = tokens.size ();
      first_data_line = line_number;
      // A guess that is never larger than the file can hold: it only saves re-allocations.
      const std::size_t estimate = text.size () / std::max<std::size_t> (line.size () + 1, 6) + 1;
      raw.points.reserve (estimate);
      for (std::size_t c = 3; c < columns; ++c)
      {
        raw.scalar_fields.emplace_back ("column_" + std::to_string (c), std::vector<double> ());
        raw.scalar_fields.back ().second.reserve (estimate);
      }
    }
    else if (tokens.size () != columns)
    {
      throwAtLine (source, line_number,
                   "expected " + std::to_string (columns) + " numbers (as on line " +
                     std::to_string (first_data_line) + "), got " +
                     std::to_string (tokens.size ()));
    }

    Eigen::Vector3d p;
    for (std::size_t c = 0; c < columns; ++c)
    {
      double value = 0.0;
      const NumberStatus status = parseDouble (tokens[c], value);
      if (status != NumberStatus::ok)
        throwBadNumber (status, tokens[c], source, line_number,
                        "value " + std::to_string (c + 1));
      if (c < 3)
        p[static_cast<Eigen::Index> (c)] = value;
      else
        raw.scalar_fields[c - 3].second.push_back (value);
    }
    raw.points.push_back (p);
  }
  if (columns == 0)
    throw InputError (source + ": no points (only comments, blank lines or a point count)");
  return (raw);
}

} // namespace detail
} // namespace pcl_symmetry
