#include "pcd_check.h"

#include "file_bytes.h"
#include "text_parsing.h"

#include <pcl_symmetry/common/errors.h>

#include <algorithm>
#include <cstring>
#include <iterator>
#include <limits>
#include <string_view>
#include <vector>

namespace pcl_symmetry {
namespace detail {

namespace {

constexpr std::uintmax_t max_header_bytes = std::uintmax_t (1) << 20;
/** LZF cannot expand data by more than about 88 times (a 3-byte back reference copies at most
  * 264 bytes); anything claiming more is a lying header. */
constexpr std::uintmax_t max_lzf_ratio = 100;

enum class PcdData
{
  ascii,
  binary,
  binary_compressed
};

struct PcdHeader
{
  std::vector<std::string> fields;
  std::vector<long long> sizes;
  std::vector<char> types;
  std::vector<long long> counts;
  long long width = -1;
  long long height = -1;
  long long points = -1;
  PcdData data = PcdData::ascii;
  std::size_t size = 0;       // bytes, DATA line included
  std::size_t line_count = 0; // lines, DATA line included
};

bool
startsWith (std::string_view text, std::string_view prefix)
{
  return (text.substr (0, prefix.size ()) == prefix);
}

/** The header entry \a keyword is, by PCL's rule of matching entries by their prefix
  * ("FIELDSX" and "COLUMNS" are FIELDS, "SIZES" is SIZE), or \a keyword itself when it is
  * none of them. */
constexpr const char* kEntries[] = {"VERSION", "FIELDS", "SIZE",      "TYPE",   "COUNT",
                                    "WIDTH",   "HEIGHT", "VIEWPOINT", "POINTS", "DATA"};

std::string
entryName (std::string_view keyword)
{
  if (startsWith (keyword, "COLUMNS"))
    return ("FIELDS");
  for (const char* entry : kEntries)
    if (startsWith (keyword, entry))
      return (entry);
  return (std::string (keyword));
}

/** PCL's PCD reader goes on reading header entries after DATA, skipping empty and comment
  * lines, until a line does not begin with an entry name (found by fuzz/fuzz_pcd: binary data
  * that began with "COLUMNS" was read as a second FIELDS line, and the reader then used freed
  * memory). Refuses data that begins so; \a pos is where the data starts. PCL trims each line
  * of white space as std::isspace has it (vertical tab and form feed too) before it looks at
  * it: data that began with vertical tabs and a '#' was a comment to it, and the next lines
  * were header lines again (found by fuzz/fuzz_pcd). */
void
checkDataStart (std::string_view head, std::size_t pos, const std::string& path)
{
  std::string_view line;
  for (std::size_t line_start = pos; nextLfLine (head, pos, line); line_start = pos)
  {
    if (head[line_start] == '\n')
      continue; // PCL skips an empty line and a comment, and reads the next line
    if (line.empty ())
      return;
    const std::size_t first_kept = line.find_first_not_of (" \t\n\v\f\r");
    if (first_kept == std::string_view::npos)
      continue; // all white space: nothing PCL could stop at; look at the next line
    line.remove_prefix (first_kept);
    if (line[0] == '#')
      continue;
    const std::size_t end = line.find_first_of (" \t\r");
    const std::string_view first = line.substr (0, end);
    const std::string entry = entryName (first);
    if (!first.empty () && std::find (std::begin (kEntries), std::end (kEntries), entry) != std::end (kEntries))
      throw InputError (path + ": PCD data begins with \"" + entry +
                        "\", which PCL's PCD reader would take for another header line");
    return;
  }
}

PcdHeader
parseHeader (std::string_view head, std::uintmax_t file_size, const std::string& path)
{
  const auto fail = [&path] (std::size_t line, const std::string& what) {
    throw InputError (path + ": PCD header line " + std::to_string (line) + ": " + what);
  };
  const auto count = [&] (std::size_t line, std::string_view token, const char* what) {
    long long value = 0;
    if (parseInteger (token, value) != NumberStatus::ok || value < 0 ||
        value > std::numeric_limits<std::int32_t>::max ())
      fail (line, std::string (what) + " " + quoteToken (token) + " is not a valid count");
    return (value);
  };

  PcdHeader header;
  std::size_t pos = 0;
  std::size_t line_number = 0;
  std::string_view line;
  std::vector<std::string_view> tokens;
  bool has_data = false;
  std::vector<std::string> seen;
  for (std::size_t line_start = pos; !has_data && nextLfLine (head, pos, line); line_start = pos)
  {
    ++line_number;
    splitTokens (line, tokens);
    // PCL skips empty lines only: on a line of spaces, tabs or a lone CR its reader
    // dereferences a null pointer before FIELDS (found by fuzz/fuzz_pcd) and reads no points
    // after it.
    const bool raw_empty = head[line_start] == '\n'; // nextLfLine drops a CR, PCL does not
    if (tokens.empty () && !raw_empty)
      fail (line_number, "a line of only white space (PCL's PCD reader cannot read it)");
    if (tokens.empty () || tokens[0][0] == '#')
      continue;
    const std::string_view keyword = tokens[0];
    const std::size_t values = tokens.size () - 1;
    const auto checkLength = [&] (const char* what) {
      if (header.fields.empty ())
        fail (line_number, std::string (what) + " before FIELDS");
      if (values != header.fields.size ())
        fail (line_number, std::string (what) + " has " + std::to_string (values) +
                             " entries for " + std::to_string (header.fields.size ()) + " fields");
    };
    if (startsWith (keyword, "VERSION"))
      continue;
    // PCL acts on every entry as it comes (it allocates at each POINTS line): one of each,
    // however spelt, or a second FIELDS ("FIELDS" then "FIELDSX") would change the number of
    // fields after SIZE, TYPE and COUNT were checked against the first (found by
    // fuzz/fuzz_pcd: COUNT was then read past its end).
    const std::string key = entryName (keyword);
    if (std::find (seen.begin (), seen.end (), key) != seen.end ())
      fail (line_number, quoteToken (keyword) + " is given twice" +
                           (key == keyword ? std::string () : " (as " + key + ")"));
    seen.push_back (key);
    if (startsWith (keyword, "FIELDS") || startsWith (keyword, "COLUMNS"))
    {
      if (values == 0)
        fail (line_number, "FIELDS lists no field");
      header.fields.assign (tokens.begin () + 1, tokens.end ());
    }
    else if (startsWith (keyword, "SIZE"))
    {
      checkLength ("SIZE");
      header.sizes.clear ();
      for (std::size_t i = 1; i < tokens.size (); ++i)
      {
        const long long size = count (line_number, tokens[i], "SIZE");
        if (size != 1 && size != 2 && size != 4 && size != 8)
          fail (line_number, "SIZE " + quoteToken (tokens[i]) + " is not 1, 2, 4 or 8");
        header.sizes.push_back (size);
      }
    }
    else if (startsWith (keyword, "TYPE"))
    {
      checkLength ("TYPE");
      header.types.clear ();
      for (std::size_t i = 1; i < tokens.size (); ++i)
      {
        if (tokens[i].size () != 1 || std::strchr ("IUF", tokens[i][0]) == nullptr)
          fail (line_number, "TYPE " + quoteToken (tokens[i]) + " is not I, U or F");
        header.types.push_back (tokens[i][0]);
      }
    }
    else if (startsWith (keyword, "COUNT"))
    {
      checkLength ("COUNT");
      header.counts.clear ();
      for (std::size_t i = 1; i < tokens.size (); ++i)
      {
        const long long c = count (line_number, tokens[i], "COUNT");
        if (c < 1)
          fail (line_number, "COUNT must be at least 1");
        header.counts.push_back (c);
      }
    }
    else if (startsWith (keyword, "WIDTH"))
    {
      if (values != 1)
        fail (line_number, "expected \"WIDTH <count>\"");
      header.width = count (line_number, tokens[1], "WIDTH");
    }
    else if (startsWith (keyword, "HEIGHT"))
    {
      if (values != 1)
        fail (line_number, "expected \"HEIGHT <count>\"");
      header.height = count (line_number, tokens[1], "HEIGHT");
    }
    else if (startsWith (keyword, "VIEWPOINT"))
    {
      if (values != 7)
        fail (line_number, "VIEWPOINT needs 7 numbers (tx ty tz qw qx qy qz)");
      for (std::size_t i = 1; i < tokens.size (); ++i)
      {
        double value = 0.0;
        if (parseDouble (tokens[i], value) != NumberStatus::ok)
          fail (line_number, "VIEWPOINT value " + quoteToken (tokens[i]) + " is not a finite number");
      }
    }
    else if (startsWith (keyword, "POINTS"))
    {
      if (values != 1)
        fail (line_number, "expected \"POINTS <count>\"");
      header.points = count (line_number, tokens[1], "POINTS");
    }
    else if (startsWith (keyword, "DATA"))
    {
      if (values != 1)
        fail (line_number, "expected \"DATA ascii|binary|binary_compressed\"");
      if (tokens[1] == "ascii")
        header.data = PcdData::ascii;
      else if (tokens[1] == "binary")
        header.data = PcdData::binary;
      else if (tokens[1] == "binary_compressed")
        header.data = PcdData::binary_compressed;
      else
        fail (line_number, "unknown DATA kind " + quoteToken (tokens[1]));
      has_data = true;
    }
    else
    {
      fail (line_number, "unknown header entry " + quoteToken (keyword));
    }
  }
  if (!has_data)
  {
    if (head.size () < file_size)
      throw InputError (path + ": PCD header: no DATA line in the first " +
                        std::to_string (head.size ()) + " bytes");
    throw InputError (path + ": PCD header: the file ends before the DATA line");
  }
  if (header.fields.empty ())
    throw InputError (path + ": PCD header: no FIELDS line");
  checkDataStart (head, pos, path);
  if (header.sizes.empty ())
    header.sizes.assign (header.fields.size (), 4);
  if (header.types.empty ())
    header.types.assign (header.fields.size (), 'F');
  if (header.counts.empty ())
    header.counts.assign (header.fields.size (), 1);
  for (std::size_t i = 0; i < header.fields.size (); ++i)
    if (header.types[i] == 'F' && header.sizes[i] != 4 && header.sizes[i] != 8)
      throw InputError (path + ": PCD header: field '" + header.fields[i] + "' is F with SIZE " +
                        std::to_string (header.sizes[i]) + " (only 4 and 8 are floats)");

  // PCL's rules: no WIDTH/HEIGHT means POINTS x 1; HEIGHT defaults to 1.
  if (header.points < 0)
  {
    if (header.width < 0)
      throw InputError (path + ": PCD header: neither POINTS nor WIDTH is given");
    header.points = header.width * std::max (header.height, 1LL);
  }
  if (header.width <= 0 && header.height <= 0)
  {
    header.width = header.points;
    header.height = 1;
  }
  if (header.height < 0)
    header.height = 1;
  if (header.width < 0)
    throw InputError (path + ": PCD header: HEIGHT given but no WIDTH");
  if (header.width * header.height != header.points)
    throw InputError (path + ": PCD header: WIDTH " + std::to_string (header.width) + " x HEIGHT " +
                      std::to_string (header.height) + " is not POINTS " +
                      std::to_string (header.points));
  header.size = pos;
  header.line_count = line_number;
  return (header);
}

std::uint32_t
readUint32 (std::string_view bytes)
{
  std::uint32_t value = 0;
  std::memcpy (&value, bytes.data (), sizeof (value));
  return (value);
}

void
checkBinarySizes (const PcdHeader& header, std::uintmax_t file_size, std::string_view head,
                  const std::string& path)
{
  std::uintmax_t point_step = 0;
  for (std::size_t i = 0; i < header.fields.size (); ++i)
    point_step += static_cast<std::uintmax_t> (header.sizes[i] * header.counts[i]);
  const std::uintmax_t data_bytes = file_size - header.size;
  const auto points = static_cast<std::uintmax_t> (header.points);
  if (header.data == PcdData::binary)
  {
    if (point_step > 0 && points > data_bytes / point_step)
      throw InputError (path + ": PCD header says " + std::to_string (points) + " points of " +
                        std::to_string (point_step) + " bytes, but the file has only " +
                        std::to_string (data_bytes) + " bytes of data (truncated file?)");
    return;
  }
  // binary_compressed: two uint32 (compressed and uncompressed sizes), then LZF data.
  if (data_bytes < 8 || head.size () < header.size + 8)
    throw InputError (path + ": binary_compressed PCD: the file ends before the compressed sizes");
  const std::uintmax_t compressed = readUint32 (head.substr (header.size, 4));
  const std::uintmax_t uncompressed = readUint32 (head.substr (header.size + 4, 4));
  if (compressed > data_bytes - 8)
    throw InputError (path + ": binary_compressed PCD: " + std::to_string (compressed) +
                      " compressed bytes announced, the file has " +
                      std::to_string (data_bytes - 8) + " (truncated file?)");
  if (point_step > 0 && points > 0 &&
      (uncompressed / point_step != points || uncompressed % point_step != 0))
    throw InputError (path + ": binary_compressed PCD: " + std::to_string (uncompressed) +
                      " uncompressed bytes, but " + std::to_string (points) + " points of " +
                      std::to_string (point_step) + " bytes are announced");
  if (uncompressed > max_lzf_ratio * compressed + 1024)
    throw InputError (path + ": binary_compressed PCD: " + std::to_string (uncompressed) +
                      " uncompressed bytes cannot come from " + std::to_string (compressed) +
                      " compressed bytes");
}

void
checkAsciiBody (std::string_view body, const PcdHeader& header, const std::string& path)
{
  std::size_t values_per_point = 0;
  std::vector<char> value_types;
  for (std::size_t i = 0; i < header.fields.size (); ++i)
  {
    values_per_point += static_cast<std::size_t> (header.counts[i]);
    value_types.insert (value_types.end (), static_cast<std::size_t> (header.counts[i]), header.types[i]);
  }
  const auto points = static_cast<std::uint64_t> (header.points);
  std::uint64_t point = 0;
  std::size_t pos = 0;
  std::size_t line_number = header.line_count;
  std::string_view line;
  std::vector<std::string_view> tokens;
  while (nextLfLine (body, pos, line))
  {
    ++line_number;
    splitTokens (line, tokens);
    if (tokens.empty ())
      continue; // PCL skips blank lines
    if (point == points)
      throwAtLine (path, line_number, "more points than the " + std::to_string (points) +
                                        " the header declares");
    if (tokens.size () != values_per_point)
      throwAtLine (path, line_number,
                   "point " + std::to_string (point) + ": expected " +
                     std::to_string (values_per_point) + " values, got " +
                     std::to_string (tokens.size ()));
    for (std::size_t k = 0; k < tokens.size (); ++k)
    {
      const std::string_view token = tokens[k];
      if (token == "nan" || token == "NaN" || token == "NAN")
        continue;
      bool valid = false;
      if (value_types[k] == 'F')
      {
        double value = 0.0;
        const NumberStatus status = parseDouble (token, value);
        valid = status == NumberStatus::ok || status == NumberStatus::not_finite;
      }
      else
      {
        long long value = 0;
        valid = parseInteger (token, value) == NumberStatus::ok && (value_types[k] == 'I' || value >= 0);
      }
      if (!valid)
        throwAtLine (path, line_number,
                     "point " + std::to_string (point) + ": value " + std::to_string (k + 1) + " " +
                       quoteToken (token) + " is not " +
                       (value_types[k] == 'F' ? "a number"
                                              : (value_types[k] == 'I' ? "an integer"
                                                                       : "a non-negative integer")));
    }
    ++point;
  }
  if (point != points)
    throw InputError (path + ": the file ends after " + std::to_string (point) + " of " +
                      std::to_string (points) + " points (truncated file?)");
}

} // namespace

void
checkPcdFile (const std::string& path, std::uintmax_t file_size)
{
  const std::string head = readFileBytes (path, std::min (file_size, max_header_bytes));
  const PcdHeader header = parseHeader (head, file_size, path);
  if (header.data == PcdData::ascii)
  {
    const std::string text = readFileBytes (path);
    checkAsciiBody (std::string_view (text).substr (std::min (header.size, text.size ())), header, path);
  }
  else
  {
    checkBinarySizes (header, file_size, head, path);
  }
}

} // namespace detail
} // namespace pcl_symmetry
