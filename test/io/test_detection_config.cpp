#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/io/detection_config.h>

#include "support/temp_dir.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

using pcl_symmetry::DetectionParameters;
using pcl_symmetry::InputError;
using pcl_symmetry::test::TempDir;
using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;

namespace {

DetectionParameters
fromText (const std::string& text, const DetectionParameters& base = {})
{
  return pcl_symmetry::detectionConfigFromJson (text, "config.json", base);
}

/** The InputError message of reading \a text, or "(no error)". */
std::string
errorOf (const std::string& text)
{
  try {
    fromText (text);
  }
  catch (const InputError& e) {
    return e.what ();
  }
  return "(no error)";
}

/** {"matching.epsilon": 1.0, ...} from the nested JSON the writer gives. */
Json
flatten (const Json& nested)
{
  Json flat = Json::object ();
  for (const auto& [key, value] : nested.items ()) {
    if (value.is_object ())
      for (const auto& [leaf, item] : value.items ())
        flat[key + "." + leaf] = item;
    else
      flat[key] = value;
  }
  return flat;
}

std::string
readText (const std::string& path)
{
  std::ifstream file (path, std::ios::binary);
  std::ostringstream contents;
  contents << file.rdbuf ();
  return contents.str ();
}

/** The data members of "struct PCL_SYMMETRY_EXPORT <name> { ... };" in header text: lines
  * "  <type> <member> [= <default>];" outside comments. */
std::vector<std::string>
structMembers (const std::string& header, const std::string& name)
{
  std::vector<std::string> members;
  const auto start = header.find ("struct PCL_SYMMETRY_EXPORT " + name + "\n{");
  if (start == std::string::npos) {
    ADD_FAILURE () << "struct " << name << " not found";
    return members;
  }
  const auto end = header.find ("\n};", start);
  std::istringstream body (header.substr (start, end - start));
  const std::regex member (R"(^\s*[A-Za-z_][A-Za-z_0-9:<>]*\s+([a-z_0-9]+)\s*(=[^;(]*)?;\s*$)");
  bool in_comment = false;
  std::string line;
  while (std::getline (body, line)) {
    const bool opens = line.find ("/*") != std::string::npos;
    const bool closes = line.find ("*/") != std::string::npos;
    if (in_comment || opens) {
      in_comment = !closes;
      continue;
    }
    std::smatch match;
    if (std::regex_match (line, match, member))
      members.push_back (match[1]);
  }
  return members;
}

void
writeFile (const std::string& path, const std::string& contents)
{
  std::ofstream file (path, std::ios::binary);
  file << contents;
}

} // namespace

TEST (DetectionConfig, ListsEveryFieldOnceInOutputOrder)
{
  const auto keys = pcl_symmetry::detectionConfigKeys ();
  std::set<std::string> names;
  for (const auto& key : keys) {
    EXPECT_TRUE (names.insert (key.name).second) << key.name << " listed twice";
    EXPECT_FALSE (key.description.empty ()) << key.name;
    EXPECT_FALSE (key.type.empty ()) << key.name;
  }
  for (const char* expected : {"normals.neighbours", "keypoints.smallest_scale", "graph.neighbours",
                               "matching.epsilon", "matching.allow_reflections",
                               "growing.method", "growing.cell_size", "growing.grid_threshold",
                               "seed", "threads"})
    EXPECT_EQ (names.count (expected), 1u) << expected;

  // The JSON holds exactly these keys, in the same order, nested by stage.
  const Json nested = Json::parse (pcl_symmetry::detectionConfigToJson (DetectionParameters ()));
  ASSERT_TRUE (nested.contains ("matching"));
  EXPECT_TRUE (nested["matching"].is_object ());
  const Json flat = flatten (nested);
  ASSERT_EQ (flat.size (), keys.size ());
  std::size_t i = 0;
  for (const auto& item : flat.items ())
    EXPECT_EQ (item.key (), keys[i++].name);
  EXPECT_EQ (flat["matching.epsilon"], 1.0);
  EXPECT_EQ (flat["growing.method"], "automatic");
  EXPECT_EQ (flat["seed"], 1);
}

TEST (DetectionConfig, CoversEveryMemberDeclaredInTheHeaders)
{
  // The table is written by hand: read the parameter structs' declarations from the headers
  // so that a field added there without a config key fails here.
  const fs::path include = fs::path (__FILE__).parent_path () / ".." / ".." / "pcl_symmetry" /
                           "include" / "pcl_symmetry";
  const std::string detection =
      readText ((include / "detection" / "detection_parameters.h").string ());
  const std::string growing =
      readText ((include / "segmentation" / "region_growing_parameters.h").string ());
  if (detection.empty () || growing.empty ())
    GTEST_SKIP () << "headers not found next to the test source";

  std::set<std::string> keys;
  for (const auto& key : pcl_symmetry::detectionConfigKeys ())
    keys.insert (key.name);
  const std::pair<const char*, const char*> groups[] = {
      {"NormalParameters", "normals"}, {"KeypointParameters", "keypoints"},
      {"GraphParameters", "graph"},   {"MatchingParameters", "matching"}};
  std::set<std::string> declared;
  for (const auto& [type, group] : groups)
    for (const std::string& member : structMembers (detection, type))
      declared.insert (std::string (group) + "." + member);
  for (const std::string& member : structMembers (growing, "RegionGrowingParameters"))
    declared.insert ("growing." + member);
  const std::set<std::string> group_members = {"normals", "keypoints", "graph", "matching",
                                               "growing"};
  for (const std::string& member : structMembers (detection, "DetectionParameters"))
    if (group_members.count (member) == 0)
      declared.insert (member);
  ASSERT_GT (declared.size (), 20u) << "the header parser found too few members";
  for (const std::string& name : declared)
    EXPECT_EQ (keys.count (name), 1u) << name << " is declared but has no config key";
  for (const std::string& name : keys)
    EXPECT_EQ (declared.count (name), 1u) << name << " is a key but was not found declared";
}

TEST (DetectionConfig, RoundTripsDefaultsAndChangedValues)
{
  const DetectionParameters defaults;
  const std::string text = pcl_symmetry::detectionConfigToJson (defaults);
  EXPECT_EQ (text.back (), '\n');
  EXPECT_EQ (pcl_symmetry::detectionConfigToJson (fromText (text)), text);

  DetectionParameters changed;
  changed.matching.epsilon = 0.1 + 0.2; // not exactly representable in short decimal form
  changed.growing.method = pcl_symmetry::GrowingMethod::grid;
  changed.growing.cell_size = 1.0 / 3.0;
  changed.seed = 4294967295u;
  changed.threads = 2;
  changed.normals.use_input = false;
  const DetectionParameters read = fromText (pcl_symmetry::detectionConfigToJson (changed));
  EXPECT_EQ (read.matching.epsilon, changed.matching.epsilon);
  EXPECT_EQ (read.growing.method, pcl_symmetry::GrowingMethod::grid);
  EXPECT_EQ (read.growing.cell_size, changed.growing.cell_size);
  EXPECT_EQ (read.seed, 4294967295u);
  EXPECT_EQ (read.threads, 2);
  EXPECT_FALSE (read.normals.use_input);
  EXPECT_EQ (pcl_symmetry::detectionConfigToJson (read),
             pcl_symmetry::detectionConfigToJson (changed));
}

TEST (DetectionConfig, EveryKeySetsItsOwnField)
{
  // Change one key at a time: the written config must change at that key only, to the new
  // value. This catches a getter and setter of different fields, and two keys of one field.
  const Json defaults =
      flatten (Json::parse (pcl_symmetry::detectionConfigToJson (DetectionParameters ())));
  for (const auto& key : pcl_symmetry::detectionConfigKeys ()) {
    const Json& old_value = defaults[key.name];
    Json new_value;
    if (old_value.is_boolean ())
      new_value = !old_value.get<bool> ();
    else if (old_value.is_string ())
      new_value = old_value == "grid" ? "point_wise" : "grid";
    else if (old_value.is_number_float ())
      new_value = old_value.get<double> () * 1.25 + 0.05;
    else
      new_value = old_value.get<std::uint64_t> () + 1;
    Json config = Json::object ();
    config[key.name] = new_value;

    const Json written = flatten (Json::parse (pcl_symmetry::detectionConfigToJson (
        fromText (config.dump ()))));
    for (const auto& [name, value] : written.items ()) {
      if (name == key.name)
        EXPECT_EQ (value, new_value) << name;
      else
        EXPECT_EQ (value, defaults[name]) << "setting " << key.name << " changed " << name;
    }
  }
}

TEST (DetectionConfig, ReadsNestedAndDottedKeysOverTheBase)
{
  DetectionParameters base;
  base.matching.iterations = 33;
  base.growing.hole_share = 0.25;
  const DetectionParameters read = fromText (R"({
      "matching": {"epsilon": 0.8, "allow_reflections": false},
      "growing.cell_size": 0.25,
      "growing": {"method": "point_wise", "grid_threshold": 2e5},
      "keypoints": {},
      "seed": 7,
      "threads": 1
    })",
                                             base);
  EXPECT_EQ (read.matching.epsilon, 0.8);
  EXPECT_FALSE (read.matching.allow_reflections);
  EXPECT_EQ (read.growing.cell_size, 0.25);
  EXPECT_EQ (read.growing.method, pcl_symmetry::GrowingMethod::point_wise);
  EXPECT_EQ (read.growing.grid_threshold, 200000u); // a whole number written as a float
  EXPECT_EQ (read.seed, 7u);
  EXPECT_EQ (read.threads, 1);
  // Not named: kept from the base.
  EXPECT_EQ (read.matching.iterations, 33);
  EXPECT_EQ (read.growing.hole_share, 0.25);
  EXPECT_EQ (read.normals.neighbours, DetectionParameters ().normals.neighbours);
  // An empty object changes nothing.
  EXPECT_EQ (pcl_symmetry::detectionConfigToJson (fromText ("{}", base)),
             pcl_symmetry::detectionConfigToJson (base));
}

TEST (DetectionConfig, WrongTypesNameTheKeyAndTheValue)
{
  EXPECT_EQ (errorOf (R"({"matching.epsilon": "abc"})"),
             R"(config.json: "matching.epsilon": expected a number >= 0, got "abc")");
  EXPECT_EQ (errorOf (R"({"matching": {"epsilon": "0.8"}})"),
             R"(config.json: "matching.epsilon": expected a number >= 0, got "0.8")");
  EXPECT_EQ (errorOf (R"({"graph.neighbours": 2.5})"),
             R"(config.json: "graph.neighbours": expected a whole number >= 1, got 2.5)");
  EXPECT_EQ (errorOf (R"({"matching.allow_reflections": 1})"),
             R"(config.json: "matching.allow_reflections": expected true or false, got 1)");
  EXPECT_EQ (errorOf (R"({"growing.method": "fast"})"),
             "config.json: \"growing.method\": expected one of \"automatic\", \"point_wise\" or "
             "\"grid\", got \"fast\"");
  EXPECT_EQ (errorOf (R"({"growing.method": 2})"),
             "config.json: \"growing.method\": expected one of \"automatic\", \"point_wise\" or "
             "\"grid\", got 2");
  EXPECT_EQ (errorOf (R"({"matching": 3})"),
             R"(config.json: "matching": expected an object of "matching.*" keys, got 3)");
  EXPECT_EQ (errorOf (R"({"seed": null})"),
             R"(config.json: "seed": expected a whole number in [0, 4294967295], got null)");
  // Long values are shortened.
  const std::string message = errorOf (R"({"seed": ")" + std::string (200, 'x') + "\"}");
  EXPECT_LT (message.size (), 120u) << message;
}

TEST (DetectionConfig, ImpossibleValuesAreRefused)
{
  EXPECT_EQ (errorOf (R"({"growing.cell_size": -1})"),
             R"(config.json: "growing.cell_size": expected a number >= 0, got -1)");
  EXPECT_EQ (errorOf (R"({"growing.min_hole_points": -3})"),
             R"(config.json: "growing.min_hole_points": expected a whole number >= 0, got -3)");
  EXPECT_EQ (errorOf (R"({"normals.neighbours": 0})"),
             R"(config.json: "normals.neighbours": expected a whole number >= 1, got 0)");
  EXPECT_EQ (errorOf (R"({"growing.hole_share": 1})"),
             R"(config.json: "growing.hole_share": expected a number in [0, 1), got 1)");
  EXPECT_EQ (errorOf (R"({"growing.normal_tolerance_deg": 0})"),
             R"(config.json: "growing.normal_tolerance_deg": expected a number in (0, 90], got 0)");
  EXPECT_EQ (errorOf (R"({"seed": 4294967296})"),
             R"(config.json: "seed": expected a whole number in [0, 4294967295], got 4294967296)");
  EXPECT_EQ (errorOf (R"({"seed": -1})"),
             R"(config.json: "seed": expected a whole number in [0, 4294967295], got -1)");
  EXPECT_EQ (errorOf (R"({"threads": 1000})"),
             R"(config.json: "threads": expected a whole number in [0, 256], got 1000)");
  EXPECT_EQ (errorOf (R"({"growing.grid_threshold": 1e300})"),
             "config.json: \"growing.grid_threshold\": expected a whole number >= 0 (at most "
             "1.84467440737096e+19), got 1e+300");
  EXPECT_EQ (errorOf (R"({"graph.neighbours": 3000000000})"),
             "config.json: \"graph.neighbours\": expected a whole number >= 1 (at most "
             "2147483647), got 3000000000");
}

TEST (DetectionConfig, UnknownKeysAreRefusedWithASuggestion)
{
  EXPECT_EQ (errorOf (R"({"matching.epsilonn": 0.8})"),
             R"(config.json: unknown key "matching.epsilonn" (did you mean "matching.epsilon"?))");
  EXPECT_EQ (errorOf (R"({"matching": {"epsilonn": 0.8}})"),
             R"(config.json: unknown key "matching.epsilonn" (did you mean "matching.epsilon"?))");
  EXPECT_EQ (errorOf (R"({"epsilon": 0.8})"),
             R"(config.json: unknown key "epsilon" (did you mean "matching.epsilon"?))");
  EXPECT_EQ (errorOf (R"({"neighbours": 8})"),
             "config.json: unknown key \"neighbours\" (did you mean \"normals.neighbours\", "
             "\"graph.neighbours\" or \"growing.neighbours\"?)");
  // Far from every key: no suggestion.
  EXPECT_EQ (errorOf (R"({"colour_scheme": 1})"), R"(config.json: unknown key "colour_scheme")");
  EXPECT_EQ (errorOf (R"({"growing": {"cell": {"size": 1}}})"),
             R"(config.json: unknown key "growing.cell" (did you mean "growing.cell_size"?))");
}

TEST (DetectionConfig, MalformedDocumentsAreRefused)
{
  const std::string bad_json = errorOf (R"({"matching": )");
  EXPECT_EQ (bad_json.rfind ("config.json: not valid JSON (", 0), 0u) << bad_json;
  EXPECT_EQ (bad_json.find ('\n'), std::string::npos) << bad_json;
  EXPECT_EQ (errorOf ("[1, 2]"),
             "config.json: expected a JSON object of parameters at the top level, got array");
  EXPECT_EQ (errorOf (R"({"matching.epsilon": 0.5, "matching": {"epsilon": 0.6}})"),
             R"(config.json: "matching.epsilon": given twice)");
}

TEST (DetectionConfig, ParameterErrorsBecomeInputErrorsNamingTheFile)
{
  // Values the reader accepts but checkParameters () may refuse; at least one must be refused
  // by it (a pipeline needs two instances and more than one feature) and then the error names
  // the file.
  const char* candidates[] = {R"({"matching.min_instances": 1})",
                              R"({"matching.min_features": 1})",
                              R"({"matching.epsilon": 0})",
                              R"({"normals.neighbours": 1})",
                              R"({"growing.neighbours": 1})"};
  int refused = 0;
  for (const char* text : candidates) {
    const std::string message = errorOf (text);
    if (message == "(no error)")
      continue;
    ++refused;
    EXPECT_EQ (message.rfind ("config.json: ", 0), 0u) << message;
    EXPECT_EQ (message.find ('\n'), std::string::npos) << message;
  }
  EXPECT_GT (refused, 0);
  // The key is quoted, as in the reader's own messages.
  const std::string message = errorOf (R"({"matching.min_instances": 1})");
  if (message != "(no error)") {
    EXPECT_EQ (message.rfind ("config.json: \"matching.min_instances\": ", 0), 0u) << message;
  }
}

TEST (DetectionConfig, ReadsFilesAndNamesThemInErrors)
{
  TempDir dir;
  const std::string path = dir.path ("config.json");
  writeFile (path, R"({"matching": {"epsilon": 0.5}})");
  EXPECT_EQ (pcl_symmetry::readDetectionConfig (path).matching.epsilon, 0.5);

  writeFile (path, R"({"matching": {"epsilon": "abc"}})");
  try {
    pcl_symmetry::readDetectionConfig (path);
    ADD_FAILURE () << "no error";
  }
  catch (const InputError& e) {
    EXPECT_EQ (std::string (e.what ()),
               path + R"(: "matching.epsilon": expected a number >= 0, got "abc")");
  }

  const auto messageOf = [] (const std::string& file) {
    try {
      pcl_symmetry::readDetectionConfig (file);
    }
    catch (const InputError& e) {
      return std::string (e.what ());
    }
    return std::string ("(no error)");
  };
  const std::string missing = messageOf (dir.path ("missing.json"));
  EXPECT_EQ (missing.rfind (dir.path ("missing.json") + ": cannot open", 0), 0u) << missing;
  EXPECT_EQ (messageOf (dir.path ()),
             dir.path () + ": is a directory, expected a JSON config file");
  writeFile (path, "");
  EXPECT_EQ (messageOf (path), path + ": file is empty, expected a JSON object of parameters");
}
