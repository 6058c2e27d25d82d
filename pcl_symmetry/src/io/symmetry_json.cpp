#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/io/atomic_file.h>
#include <pcl_symmetry/io/symmetry_json.h>
#include <pcl_symmetry/version.h>

#include "text_document.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

namespace pcl_symmetry {

namespace {

using Json = nlohmann::ordered_json;

// ---------------------------------------------------------------------------------------------
// Writing

Json
matrixToJson (const Eigen::Matrix4d& matrix)
{
  Json rows = Json::array ();
  for (int r = 0; r < 4; ++r) {
    Json row = Json::array ();
    for (int c = 0; c < 4; ++c)
      row.push_back (matrix (r, c));
    rows.push_back (std::move (row));
  }
  return rows;
}

/** Pretty-prints like dump (2), but keeps a list of scalars on one line, so that a 4x4
  * transform reads as four rows. Numbers are formatted by nlohmann (round-trip exact). */
void
writeCompact (const Json& value, int indent, std::string& out)
{
  const auto scalar_list = [] (const Json& list) {
    return std::all_of (list.begin (), list.end (),
                        [] (const Json& item) { return !item.is_structured (); });
  };
  const std::string pad (static_cast<std::size_t> (indent) + 2, ' ');
  if (value.is_object () && !value.empty ()) {
    out += "{\n";
    std::size_t i = 0;
    for (const auto& [key, item] : value.items ()) {
      out += pad + Json (key).dump () + ": ";
      writeCompact (item, indent + 2, out);
      out += (++i < value.size () ? ",\n" : "\n");
    }
    out += std::string (static_cast<std::size_t> (indent), ' ') + "}";
  }
  else if (value.is_array () && !value.empty () && !scalar_list (value)) {
    out += "[\n";
    for (std::size_t i = 0; i < value.size (); ++i) {
      out += pad;
      writeCompact (value[i], indent + 2, out);
      out += (i + 1 < value.size () ? ",\n" : "\n");
    }
    out += std::string (static_cast<std::size_t> (indent), ' ') + "]";
  }
  else if (value.is_array ()) {
    out += "[";
    for (std::size_t i = 0; i < value.size (); ++i)
      out += (i ? ", " : "") + value[i].dump ();
    out += "]";
  }
  else
    out += value.dump ();
}

Json
parameterToJson (const ParameterValue& value)
{
  return std::visit ([] (const auto& v) { return Json (v); }, value);
}

// ---------------------------------------------------------------------------------------------
// Reading: every accessor names the field path in its error.

class Reader
{
public:
  explicit Reader (std::string source) : source_ (std::move (source)) {}

  [[noreturn]] void
  fail (const std::string& path, const std::string& problem) const
  {
    throw InputError (source_ + ": " + path + ": " + problem);
  }

  const Json&
  required (const Json& object, const std::string& path, const char* key) const
  {
    const auto found = object.find (key);
    if (found == object.end ())
      fail (join (path, key), "missing");
    return *found;
  }

  static std::string
  join (const std::string& path, const char* key)
  {
    return path.empty () ? std::string (key) : path + "." + key;
  }

  /** \a key of the file as it may appear in a one-line message: as it is, or JSON-quoted
    * when it holds a control character (a newline would break the line). */
  static std::string
  printable (const std::string& key)
  {
    const bool plain = std::none_of (key.begin (), key.end (), [] (char c) {
      return static_cast<unsigned char> (c) < 0x20 || c == 0x7f;
    });
    return plain ? key : Json (key).dump (-1, ' ', false, Json::error_handler_t::replace);
  }

  static std::string
  index (const std::string& path, std::size_t i)
  {
    return path + "[" + std::to_string (i) + "]";
  }

  static const char*
  typeName (const Json& value)
  {
    return value.type_name ();
  }

  void
  expectObject (const Json& value, const std::string& path) const
  {
    if (!value.is_object ())
      fail (path, std::string ("expected an object, got ") + typeName (value));
  }

  const Json&
  array (const Json& value, const std::string& path) const
  {
    if (!value.is_array ())
      fail (path, std::string ("expected a list, got ") + typeName (value));
    return value;
  }

  double
  number (const Json& value, const std::string& path) const
  {
    if (!value.is_number ())
      fail (path, std::string ("expected a number, got ") + typeName (value));
    const double result = value.get<double> ();
    if (!std::isfinite (result))
      fail (path, "expected a finite number");
    return result;
  }

  long long
  integer (const Json& value, const std::string& path, long long min_value,
           long long max_value = std::numeric_limits<int>::max ()) const
  {
    if (!value.is_number_integer ())
      fail (path, std::string ("expected an integer, got ") + typeName (value));
    long long result = 0;
    if (value.is_number_unsigned ()) {
      const auto u = value.get<unsigned long long> ();
      if (u > static_cast<unsigned long long> (max_value))
        fail (path, std::to_string (u) + " is larger than " + std::to_string (max_value));
      result = static_cast<long long> (u);
    }
    else
      result = value.get<long long> ();
    if (result < min_value)
      fail (path, std::to_string (result) + " is not >= " + std::to_string (min_value));
    if (result > max_value)
      fail (path, std::to_string (result) + " is larger than " + std::to_string (max_value));
    return result;
  }

  bool
  boolean (const Json& value, const std::string& path) const
  {
    if (!value.is_boolean ())
      fail (path, std::string ("expected true or false, got ") + typeName (value));
    return value.get<bool> ();
  }

  std::string
  string (const Json& value, const std::string& path) const
  {
    if (!value.is_string ())
      fail (path, std::string ("expected a string, got ") + typeName (value));
    return value.get<std::string> ();
  }

  /** 4x4 row-major: nested [[4],[4],[4],[4]] or a flat list of 16 numbers. */
  Eigen::Matrix4d
  matrix (const Json& value, const std::string& path) const
  {
    array (value, path);
    Eigen::Matrix4d result;
    if (value.size () == 16) {
      for (std::size_t i = 0; i < 16; ++i)
        result (i / 4, i % 4) = number (value[i], index (path, i));
      return result;
    }
    if (value.size () != 4)
      fail (path, "expected 4 rows of 4 numbers or 16 numbers, got a list of " +
                      std::to_string (value.size ()));
    for (std::size_t r = 0; r < 4; ++r) {
      const Json& row = array (value[r], index (path, r));
      if (row.size () != 4)
        fail (index (path, r), "expected 4 numbers, got " + std::to_string (row.size ()));
      for (std::size_t c = 0; c < 4; ++c)
        result (r, c) = number (row[c], index (index (path, r), c));
    }
    return result;
  }

  std::vector<int>
  indexList (const Json& value, const std::string& path, std::int64_t lowest = 0) const
  {
    array (value, path);
    std::vector<int> result;
    result.reserve (value.size ());
    for (std::size_t i = 0; i < value.size (); ++i)
      result.push_back (static_cast<int> (integer (value[i], index (path, i), lowest)));
    return result;
  }

  ParameterValue
  parameter (const Json& value, const std::string& path) const
  {
    if (value.is_boolean ())
      return value.get<bool> ();
    if (value.is_number_integer ())
      return static_cast<std::int64_t> (
          integer (value, path, std::numeric_limits<std::int64_t>::min (),
                   std::numeric_limits<std::int64_t>::max ()));
    if (value.is_number ())
      return number (value, path);
    if (value.is_string ())
      return value.get<std::string> ();
    fail (path, std::string ("expected a boolean, number or string, got ") + typeName (value));
  }

private:
  std::string source_;
};

Instance
readInstance (const Reader& reader, const Json& value, const std::string& path,
              const SymmetrySet& symmetry)
{
  reader.expectObject (value, path);
  Instance instance;
  instance.id = static_cast<int> (
      reader.integer (reader.required (value, path, "id"), Reader::join (path, "id"), 1));

  const std::string transform_path = Reader::join (path, "transform");
  const Eigen::Matrix4d file_transform =
      reader.matrix (reader.required (value, path, "transform"), transform_path);
  std::string why;
  if (!isSimilarityTransform (file_transform, kTransformTolerance, &why))
    reader.fail (transform_path, why);
  instance.transform = symmetry.toLocalFrame (file_transform);

  const bool reflection = reader.boolean (reader.required (value, path, "reflection"),
                                          Reader::join (path, "reflection"));
  if (reflection != instance.isReflection ())
    reader.fail (Reader::join (path, "reflection"),
                 std::string (reflection ? "true" : "false") + " but the transform's determinant is " +
                     (instance.isReflection () ? "negative" : "positive"));

  instance.score =
      reader.number (reader.required (value, path, "score"), Reader::join (path, "score"));
  instance.num_points = static_cast<std::size_t> (
      reader.integer (reader.required (value, path, "num_points"),
                      Reader::join (path, "num_points"), 0));

  if (const auto points = value.find ("points"); points != value.end ()) {
    instance.point_indices = reader.indexList (*points, Reader::join (path, "points"));
    if (instance.point_indices.size () != instance.num_points)
      reader.fail (Reader::join (path, "num_points"),
                   std::to_string (instance.num_points) + " but \"points\" lists " +
                       std::to_string (instance.point_indices.size ()));
  }
  if (const auto features = value.find ("features"); features != value.end ())
    instance.feature_indices = reader.indexList (*features, Reader::join (path, "features"), -1);
  return instance;
}

} // namespace

std::string
symmetryToJson (const SymmetrySet& symmetry, bool with_point_indices)
{
  Json root;
  root["format"] = kSymmetryFormat;
  root["library_version"] = PCL_SYMMETRY_VERSION_STRING;
  root["producer"] = symmetry.producer;
  root["offset"] = {symmetry.offset.x (), symmetry.offset.y (), symmetry.offset.z ()};
  root["num_input_points"] = symmetry.num_input_points;
  Json sets = Json::array ();
  for (const InstanceSet& set : symmetry.instance_sets) {
    Json set_json;
    set_json["id"] = set.id;
    if (!set.name.empty ())
      set_json["name"] = set.name;
    Json instances = Json::array ();
    for (const Instance& instance : set.instances) {
      Json instance_json;
      instance_json["id"] = instance.id;
      instance_json["transform"] = matrixToJson (symmetry.toFileFrame (instance.transform));
      instance_json["reflection"] = instance.isReflection ();
      instance_json["score"] = std::isfinite (instance.score) ? instance.score : 0.0;
      instance_json["num_points"] =
          instance.point_indices.empty () ? instance.num_points : instance.point_indices.size ();
      if (!instance.feature_indices.empty ())
        instance_json["features"] = instance.feature_indices;
      if (with_point_indices)
        instance_json["points"] = instance.point_indices;
      instances.push_back (std::move (instance_json));
    }
    set_json["instances"] = std::move (instances);
    sets.push_back (std::move (set_json));
  }
  root["instance_sets"] = std::move (sets);
  Json parameters = Json::object ();
  for (const auto& [name, value] : symmetry.parameters)
    parameters[name] = parameterToJson (value);
  root["parameters"] = std::move (parameters);
  Json timings = Json::object ();
  for (const auto& [stage, ms] : symmetry.timings_ms)
    timings[stage] = ms;
  root["timings_ms"] = std::move (timings);
  std::string text;
  writeCompact (root, 0, text);
  return text + "\n";
}

SymmetrySet
symmetryFromJson (const std::string& text, const std::string& source)
{
  const Reader reader (source);
  Json root;
  try {
    root = Json::parse (text);
  }
  catch (const Json::exception& e) {
    // parse_error, or out_of_range for a number too large for a double ("1e400", found by
    // fuzz/fuzz_detection_config). nlohmann's message carries the byte position or the
    // number; keep it, without its own prefix.
    std::string what = e.what ();
    const auto colon = what.find (": ");
    throw InputError (source + ": not valid JSON (" +
                      (colon == std::string::npos ? what : what.substr (colon + 2)) + ")");
  }
  reader.expectObject (root, "(top level)");

  const std::string format = reader.string (reader.required (root, "", "format"), "format");
  if (format != kSymmetryFormat)
    reader.fail ("format", Json (format).dump (-1, ' ', false, Json::error_handler_t::replace) +
                               " is not supported (expected \"" +
                               kSymmetryFormat + "\")");

  SymmetrySet symmetry;
  if (const auto offset = root.find ("offset"); offset != root.end ()) {
    reader.array (*offset, "offset");
    if (offset->size () != 3)
      reader.fail ("offset", "expected 3 numbers, got " + std::to_string (offset->size ()));
    for (int i = 0; i < 3; ++i)
      symmetry.offset[i] = reader.number ((*offset)[i], Reader::index ("offset", i));
  }
  if (const auto producer = root.find ("producer"); producer != root.end ())
    symmetry.producer = reader.string (*producer, "producer");
  if (const auto count = root.find ("num_input_points"); count != root.end ())
    symmetry.num_input_points = static_cast<std::size_t> (reader.integer (
        *count, "num_input_points", 0, std::numeric_limits<std::int64_t>::max ()));
  if (const auto parameters = root.find ("parameters"); parameters != root.end ()) {
    reader.expectObject (*parameters, "parameters");
    for (const auto& [name, value] : parameters->items ())
      symmetry.parameters[name] =
          reader.parameter (value, "parameters." + Reader::printable (name));
  }
  if (const auto timings = root.find ("timings_ms"); timings != root.end ()) {
    reader.expectObject (*timings, "timings_ms");
    for (const auto& [stage, value] : timings->items ())
      symmetry.timings_ms[stage] =
          reader.number (value, "timings_ms." + Reader::printable (stage));
  }

  const Json& sets = reader.array (reader.required (root, "", "instance_sets"), "instance_sets");
  std::set<int> set_ids, instance_ids;
  for (std::size_t s = 0; s < sets.size (); ++s) {
    const std::string set_path = Reader::index ("instance_sets", s);
    reader.expectObject (sets[s], set_path);
    InstanceSet set;
    set.id = static_cast<int> (reader.integer (reader.required (sets[s], set_path, "id"),
                                               Reader::join (set_path, "id"), 1));
    if (!set_ids.insert (set.id).second)
      reader.fail (Reader::join (set_path, "id"), std::to_string (set.id) + " is used twice");
    if (const auto name = sets[s].find ("name"); name != sets[s].end ())
      set.name = reader.string (*name, Reader::join (set_path, "name"));
    const std::string instances_path = Reader::join (set_path, "instances");
    const Json& instances =
        reader.array (reader.required (sets[s], set_path, "instances"), instances_path);
    for (std::size_t i = 0; i < instances.size (); ++i) {
      const std::string instance_path = Reader::index (instances_path, i);
      Instance instance = readInstance (reader, instances[i], instance_path, symmetry);
      if (!instance_ids.insert (instance.id).second)
        reader.fail (Reader::join (instance_path, "id"),
                     std::to_string (instance.id) + " is used twice");
      set.instances.push_back (std::move (instance));
    }
    symmetry.instance_sets.push_back (std::move (set));
  }

  // Cross-field invariants (disjoint indices, ranges) reported with their field path.
  const std::string problem = symmetry.validate (symmetry.num_input_points);
  if (!problem.empty ())
    throw InputError (source + ": " + problem);
  return symmetry;
}

SymmetrySet
readSymmetryFile (const std::string& path)
{
  return symmetryFromJson (
      detail::readTextDocument (path, "a symmetry.json file", "a symmetry.json document"), path);
}

void
writeSymmetryFile (const std::string& path, const SymmetrySet& symmetry, bool with_point_indices)
{
  writeTextFileAtomically (path, symmetryToJson (symmetry, with_point_indices));
}

} // namespace pcl_symmetry
