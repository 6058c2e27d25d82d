#include "ply_check.h"

#include "file_bytes.h"
#include "text_parsing.h"

#include <pcl_symmetry/common/errors.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <limits>
#include <string_view>
#include <vector>

namespace pcl_symmetry {
namespace detail {

namespace {

/** Longest header we accept: real headers are a few hundred bytes, comments included. */
constexpr std::uintmax_t max_header_bytes = std::uintmax_t (1) << 20;

/** Split \a line at any of \a separators, runs of them counting as one, the way
  * boost::split with token_compress_on does (an empty first piece when the line starts with
  * a separator). */
void
splitAt (std::string_view line, std::string_view separators, std::vector<std::string_view>& pieces)
{
  pieces.clear ();
  std::size_t begin = 0;
  while (true)
  {
    const std::size_t end = line.find_first_of (separators, begin);
    pieces.push_back (line.substr (begin, end == std::string_view::npos ? std::string_view::npos : end - begin));
    if (end == std::string_view::npos)
      return;
    begin = line.find_first_not_of (separators, end);
    if (begin == std::string_view::npos)
    {
      pieces.emplace_back ();
      return;
    }
  }
}

/** The value std::atoi () reads from \a text: leading white space, a sign, then digits. */
long long
atoiValue (std::string_view text)
{
  while (!text.empty () && std::isspace (static_cast<unsigned char> (text.front ())))
    text.remove_prefix (1);
  if (!text.empty () && text.front () == '+')
    text.remove_prefix (1);
  long long value = 0;
  std::from_chars (text.data (), text.data () + text.size (), value);
  return (value);
}

struct PlyType
{
  std::size_t size = 0;
  bool floating = false;
  long long min = 0;
  long long max = 0;
};

bool
plyType (std::string_view name, PlyType& type)
{
  struct Entry
  {
    const char* name;
    const char* old_name;
    PlyType type;
  };
  static const Entry entries[] = {
    {"int8", "char", {1, false, -128, 127}},
    {"uint8", "uchar", {1, false, 0, 255}},
    {"int16", "short", {2, false, -32768, 32767}},
    {"uint16", "ushort", {2, false, 0, 65535}},
    {"int32", "int", {4, false, std::numeric_limits<std::int32_t>::min (), std::numeric_limits<std::int32_t>::max ()}},
    {"uint32", "uint", {4, false, 0, std::numeric_limits<std::uint32_t>::max ()}},
    {"float32", "float", {4, true, 0, 0}},
    {"float64", "double", {8, true, 0, 0}},
  };
  for (const Entry& entry : entries)
    if (name == entry.name || name == entry.old_name)
    {
      type = entry.type;
      return (true);
    }
  return (false);
}

struct PlyProperty
{
  std::string name;
  bool is_list = false;
  PlyType count_type;
  PlyType type;
};

struct PlyElement
{
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

struct PlyHeader
{
  bool ascii = false;
  bool big_endian = false;
  /** The cloud size PCL allocates: obj_info num_cols x num_rows, or the vertex count. */
  std::uint64_t pcl_width = 0;
  std::uint64_t pcl_height = 0;
  std::size_t size = 0;       // bytes, end_header line included
  std::size_t line_count = 0; // lines, end_header line included
  std::vector<PlyElement> elements;
};

PlyHeader
parseHeader (std::string_view head, std::uintmax_t file_size, const std::string& path)
{
  const auto fail = [&path] (std::size_t line, const std::string& what) {
    throw InputError (path + ": PLY header line " + std::to_string (line) + ": " + what);
  };

  PlyHeader header;
  std::size_t pos = 0;
  std::size_t line_number = 0;
  std::string_view line;
  std::vector<std::string_view> tokens;
  std::vector<std::string_view> pcl_tokens;
  bool has_format = false;
  bool ended = false;
  while (!ended && nextLfLine (head, pos, line))
  {
    ++line_number;
    splitTokens (line, tokens);
    if (line_number == 1)
    {
      if (tokens.size () != 1 || tokens[0] != "ply")
        fail (1, "not a PLY file (the first line is not \"ply\")");
      continue;
    }
    if (tokens.empty ())
      continue;
    const std::string_view keyword = tokens[0];
    if (keyword == "format")
    {
      if (tokens.size () != 3)
        fail (line_number, "expected \"format <ascii|binary_little_endian|binary_big_endian> 1.0\"");
      if (tokens[1] == "ascii")
        header.ascii = true;
      else if (tokens[1] == "binary_big_endian")
        header.big_endian = true;
      else if (tokens[1] != "binary_little_endian")
        fail (line_number, "unknown format " + quoteToken (tokens[1]));
      if (tokens[2] != "1.0")
        fail (line_number, "unsupported version " + quoteToken (tokens[2]));
      has_format = true;
    }
    else if (keyword == "element")
    {
      if (tokens.size () != 3)
        fail (line_number, "expected \"element <name> <count>\"");
      long long count = 0;
      if (parseInteger (tokens[2], count) != NumberStatus::ok || count < 0)
        fail (line_number, "element count " + quoteToken (tokens[2]) + " is not a count");
      if (count > std::numeric_limits<std::int32_t>::max ())
        fail (line_number, "element count " + std::to_string (count) + " is too large");
      for (const PlyElement& element : header.elements)
        if (element.name == tokens[1])
          fail (line_number, "element " + quoteToken (tokens[1]) + " is declared twice");
      header.elements.push_back (PlyElement{std::string (tokens[1]), static_cast<std::uint64_t> (count), {}});
      if (tokens[1] == "vertex" && (header.pcl_width == 0 || header.pcl_height == 0))
      {
        header.pcl_width = static_cast<std::uint64_t> (count);
        header.pcl_height = 1;
      }
    }
    else if (keyword == "property")
    {
      if (header.elements.empty ())
        fail (line_number, "property before any element");
      PlyProperty property;
      if (tokens.size () == 5 && tokens[1] == "list")
      {
        property.is_list = true;
        if (!plyType (tokens[2], property.count_type) || property.count_type.floating ||
            property.count_type.min < 0)
          fail (line_number, "list count type " + quoteToken (tokens[2]) +
                               " is not supported (uchar, ushort or uint)");
        if (!plyType (tokens[3], property.type))
          fail (line_number, "unknown list item type " + quoteToken (tokens[3]));
        property.name = std::string (tokens[4]);
      }
      else if (tokens.size () == 3 && tokens[1] != "list")
      {
        if (!plyType (tokens[1], property.type))
          fail (line_number, "unknown property type " + quoteToken (tokens[1]));
        property.name = std::string (tokens[2]);
      }
      else
      {
        fail (line_number, "expected \"property <type> <name>\" or \"property list <count type> "
                           "<item type> <name>\"");
      }
      auto& properties = header.elements.back ().properties;
      for (const PlyProperty& other : properties)
        if (other.name == property.name)
          fail (line_number, "property " + quoteToken (property.name) + " is declared twice");
      properties.push_back (std::move (property));
    }
    else if (keyword == "end_header")
    {
      ended = true;
    }
    else if (keyword == "obj_info")
    {
      // PCL's reader hands the whole line to a callback that splits it at spaces and tabs only
      // and asserts that the first piece is "obj_info": it aborts on white space before it.
      if (line.substr (0, 8) != "obj_info")
        fail (line_number, "white space before obj_info (PCL's PLY reader aborts on it)");
      splitAt (line, " \t", pcl_tokens);
      if (pcl_tokens.size () >= 3 && (pcl_tokens[1] == "num_cols" || pcl_tokens[1] == "num_rows"))
      {
        // PCL sets the cloud size from these with atoi () (a negative value wraps around).
        const auto size = static_cast<std::uint32_t> (atoiValue (pcl_tokens[2]));
        (pcl_tokens[1] == "num_cols" ? header.pcl_width : header.pcl_height) = size;
      }
    }
    // comment, other obj_info lines and unknown keywords are ignored, as PCL does.
  }
  if (!ended)
  {
    if (head.size () < file_size)
      throw InputError (path + ": PLY header: no end_header in the first " +
                        std::to_string (head.size ()) + " bytes");
    throw InputError (path + ": PLY header: the file ends before end_header");
  }
  if (!has_format)
    throw InputError (path + ": PLY header: no format line");
  header.size = pos;
  header.line_count = line_number;
  return (header);
}

/** Bytes a binary element takes at least (lists may be empty). */
std::uintmax_t
minimumBinarySize (const PlyElement& element)
{
  std::uintmax_t size = 0;
  for (const PlyProperty& property : element.properties)
    size += property.is_list ? property.count_type.size : property.type.size;
  return (size);
}

bool
isUchar (const PlyProperty& property)
{
  return (!property.is_list && !property.type.floating && property.type.size == 1 &&
          property.type.min == 0);
}

/** Refuse the layouts PCL 1.13's PLYReader gets wrong: it aborts on an assert(), writes
  * fields at the wrong offsets or drops the faces without an error. */
void
checkPclLimitations (const PlyHeader& header, std::uintmax_t file_size, const std::string& path)
{
  const auto fail = [&path] (const std::string& what) {
    throw InputError (path + ": PLY layout not supported by PCL's PLY reader: " + what);
  };
  for (const PlyElement& element : header.elements)
  {
    if (element.name == "vertex")
    {
      // PCL allocates num_cols x num_rows points; vertices beyond that abort on an assert ().
      // A range grid may have more cells than vertices, but not more than the data can hold.
      const std::uintmax_t vertex_bytes = std::max<std::uintmax_t> (
        header.ascii ? 2 * element.properties.size () : minimumBinarySize (element), 1);
      const std::uintmax_t max_cells = element.count + (file_size - header.size) / vertex_bytes;
      if (header.pcl_width * header.pcl_height < element.count ||
          header.pcl_width * header.pcl_height > max_cells)
        fail ("obj_info num_cols x num_rows (" + std::to_string (header.pcl_width) + " x " +
              std::to_string (header.pcl_height) + ") does not match the " +
              std::to_string (element.count) + " vertices");
      const auto& properties = element.properties;
      for (std::size_t i = 0; i < properties.size (); ++i)
      {
        const PlyProperty& property = properties[i];
        if (property.is_list)
          fail ("list property '" + property.name + "' on vertices");
        // uchar colours are packed into one rgb field: red, green, blue must be consecutive.
        for (const char* prefix : {"", "diffuse_"})
        {
          const std::string red = std::string (prefix) + "red";
          const std::string green = std::string (prefix) + "green";
          const std::string blue = std::string (prefix) + "blue";
          if ((property.name == green || property.name == blue) && isUchar (property) &&
              !(i >= 1 && isUchar (properties[i - 1]) &&
                properties[i - 1].name == (property.name == green ? red : green)))
            fail ("uchar " + red + ", " + green + " and " + blue + " must be consecutive, in this order");
          if (property.name == red && isUchar (property) &&
              !(i + 2 < properties.size () && properties[i + 1].name == green &&
                isUchar (properties[i + 1]) && properties[i + 2].name == blue &&
                isUchar (properties[i + 2])))
            fail ("uchar " + red + ", " + green + " and " + blue + " must be consecutive, in this order");
        }
        if (property.name == "alpha" && isUchar (property))
        {
          bool after_red = false;
          for (std::size_t k = 0; k < i; ++k)
            after_red = after_red || ((properties[k].name == "red" || properties[k].name == "diffuse_red") &&
                                      isUchar (properties[k]));
          if (!after_red)
            fail ("uchar alpha without uchar red, green, blue before it");
        }
      }
    }
    if (element.name == "face")
    {
      for (const PlyProperty& property : element.properties)
      {
        if (!property.is_list || (property.name != "vertex_indices" && property.name != "vertex_index"))
          continue;
        const bool count_uchar = property.count_type.size == 1;
        const bool count_uint = property.count_type.size == 4;
        const bool item_int = !property.type.floating && property.type.size == 4;
        if (!(count_uint || (count_uchar && item_int)))
          fail ("face list '" + property.name + "' must be 'list uchar int', 'list uchar uint' or "
                "'list uint <type>'");
      }
    }
  }
}

void
checkBinarySizes (const PlyHeader& header, std::uintmax_t file_size, const std::string& path)
{
  const std::uintmax_t data_bytes = file_size - header.size;
  std::uintmax_t required = 0;
  for (const PlyElement& element : header.elements)
  {
    // An element without properties takes no bytes, but PCL still loops over it: count it as
    // one byte so that no lying count makes the reader spin.
    const std::uintmax_t size = std::max<std::uintmax_t> (minimumBinarySize (element), 1);
    if (element.count > (data_bytes - std::min (required, data_bytes)) / size)
      throw InputError (path + ": PLY header declares " + std::to_string (element.count) + " " +
                        element.name + " elements of at least " + std::to_string (size) +
                        " bytes each, but the file has only " + std::to_string (data_bytes) +
                        " bytes of data (truncated file?)");
    required += element.count * size;
  }
}

/** A list's length: the unsigned or two's complement integer of \a type's size at \a at, in
  * the file's byte order; -1 for a negative one. */
long long
listLength (const char* at, const PlyType& type, bool big_endian)
{
  std::uint64_t value = 0;
  for (std::size_t b = 0; b < type.size; ++b)
  {
    const std::size_t byte = big_endian ? b : type.size - 1 - b;
    value = (value << 8) | static_cast<unsigned char> (at[byte]);
  }
  if (type.min < 0 && (value >> (8 * type.size - 1)) != 0)
    return (-1);
  return (static_cast<long long> (value));
}

/** Walk the elements of a binary body with lists (faces), list by list: a body cut inside a
  * list, or a negative list length, is an error here instead of PCL's reader's console lines
  * and generic failure. */
void
checkBinaryLists (std::string_view body, const PlyHeader& header, const std::string& path)
{
  std::size_t at = 0;
  for (const PlyElement& element : header.elements)
  {
    bool has_list = false;
    for (const PlyProperty& property : element.properties)
      has_list = has_list || property.is_list;
    if (!has_list)
    {
      at += static_cast<std::size_t> (element.count) * minimumBinarySize (element);
      continue;
    }
    for (std::uint64_t index = 0; index < element.count; ++index)
      for (const PlyProperty& property : element.properties)
      {
        const auto truncated = [&] {
          throw InputError (path + ": PLY data ends inside " + element.name + " " +
                            std::to_string (index) + " of " + std::to_string (element.count) +
                            " (truncated file?)");
        };
        if (!property.is_list)
        {
          if (body.size () - std::min (at, body.size ()) < property.type.size)
            truncated ();
          at += property.type.size;
          continue;
        }
        if (body.size () - std::min (at, body.size ()) < property.count_type.size)
          truncated ();
        const long long length = listLength (body.data () + at, property.count_type, header.big_endian);
        if (length < 0)
          throw InputError (path + ": PLY " + element.name + " " + std::to_string (index) +
                            ": negative length of list '" + property.name + "'");
        at += property.count_type.size;
        const std::uint64_t bytes = static_cast<std::uint64_t> (length) * property.type.size;
        if (body.size () - std::min (at, body.size ()) < bytes)
          truncated ();
        at += static_cast<std::size_t> (bytes);
      }
  }
}

bool
isValidValue (std::string_view token, const PlyType& type)
{
  if (type.floating)
  {
    double value = 0.0;
    const NumberStatus status = parseDouble (token, value);
    // NaN and infinite values are data in PLY (PCL keeps them).
    return (status == NumberStatus::ok || status == NumberStatus::not_finite);
  }
  long long value = 0;
  return (parseInteger (token, value) == NumberStatus::ok && value >= type.min && value <= type.max);
}

std::string
typeDescription (const PlyType& type)
{
  if (type.floating)
    return ("a number");
  return ("an integer in [" + std::to_string (type.min) + ", " + std::to_string (type.max) + "]");
}

void
checkAsciiBody (std::string_view body, const PlyHeader& header, const std::string& path)
{
  std::size_t pos = 0;
  std::size_t line_number = header.line_count;
  std::string_view line;
  std::vector<std::string_view> tokens;
  for (const PlyElement& element : header.elements)
  {
    for (std::uint64_t index = 0; index < element.count; ++index)
    {
      if (!nextLfLine (body, pos, line))
        throw InputError (path + ": the file ends after " + std::to_string (index) + " of " +
                          std::to_string (element.count) + " " + element.name +
                          " elements (truncated file?)");
      ++line_number;
      splitTokens (line, tokens);
      const auto fail = [&] (const std::string& what) {
        throwAtLine (path, line_number, element.name + " " + std::to_string (index) + ": " + what);
      };
      std::size_t t = 0;
      for (const PlyProperty& property : element.properties)
      {
        std::size_t items = 1;
        if (property.is_list)
        {
          if (t >= tokens.size ())
            fail ("missing the length of list '" + property.name + "'");
          long long length = 0;
          if (parseInteger (tokens[t], length) != NumberStatus::ok || length < 0 ||
              length > property.count_type.max)
            fail ("list length " + quoteToken (tokens[t]) + " of '" + property.name +
                  "' is not " + typeDescription (property.count_type));
          items = static_cast<std::size_t> (length);
          ++t;
        }
        if (items > tokens.size () - t)
          fail ("expected " + std::to_string (items) + " more value(s) for '" + property.name +
                "', the line has " + std::to_string (tokens.size () - t));
        for (std::size_t k = 0; k < items; ++k, ++t)
          if (!isValidValue (tokens[t], property.type))
            fail ("'" + property.name + "' value " + quoteToken (tokens[t]) + " is not " +
                  typeDescription (property.type));
      }
      if (t != tokens.size ())
        fail ("expected " + std::to_string (t) + " values, the line has " +
              std::to_string (tokens.size ()));
    }
  }
  while (nextLfLine (body, pos, line))
  {
    ++line_number;
    splitTokens (line, tokens);
    if (!tokens.empty ())
      throwAtLine (path, line_number, "unexpected data after the last element declared in the header");
  }
}

} // namespace

void
checkPlyFile (const std::string& path, std::uintmax_t file_size)
{
  const std::string head = readFileBytes (path, std::min (file_size, max_header_bytes));
  const PlyHeader header = parseHeader (head, file_size, path);
  checkPclLimitations (header, file_size, path);
  if (header.ascii)
  {
    const std::string text = readFileBytes (path);
    checkAsciiBody (std::string_view (text).substr (std::min (header.size, text.size ())), header, path);
  }
  else
  {
    checkBinarySizes (header, file_size, path);
    bool has_list = false;
    for (const PlyElement& element : header.elements)
      for (const PlyProperty& property : element.properties)
        has_list = has_list || property.is_list;
    if (has_list) // lists have no fixed size: walk them (meshes, small next to clouds)
    {
      const std::string bytes = readFileBytes (path);
      checkBinaryLists (std::string_view (bytes).substr (std::min (header.size, bytes.size ())),
                        header, path);
    }
  }
}

} // namespace detail
} // namespace pcl_symmetry
