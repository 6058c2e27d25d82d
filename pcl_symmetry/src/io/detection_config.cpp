#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/io/detection_config.h>

#include "text_document.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <functional>
#include <iomanip>
#include <limits>
#include <set>
#include <sstream>
#include <type_traits>
#include <utility>

namespace pcl_symmetry {

namespace {

using Json = nlohmann::ordered_json;

/** Thrown by a field's setter when the JSON value does not fit; the reader adds the source
  * and the key. */
struct BadValue
{
  std::string expected;
};

/** The JSON value as the error message quotes it, shortened when long. */
std::string
quote (const Json& value)
{
  std::string text = value.dump ();
  if (text.size () > 40)
    text = text.substr (0, 37) + "...";
  return text;
}

std::string
formatNumber (double value)
{
  std::ostringstream out;
  out << std::setprecision (15) << value;
  return out.str ();
}

/** An interval of allowed numbers; the text ("[0, 1)", ">= 0") goes into messages. */
struct Limits
{
  double min = 0.0;
  bool min_open = false;
  double max = std::numeric_limits<double>::infinity ();
  bool max_open = false;
  /** false when max is only the member type's bound, not worth stating in the range. */
  bool state_max = true;

  bool
  contains (double x) const
  {
    return (min_open ? x > min : x >= min) && (max_open ? x < max : x <= max);
  }

  std::string
  text () const
  {
    if (std::isinf (max) || !state_max)
      return (min_open ? "> " : ">= ") + formatNumber (min);
    return std::string ("in ") + (min_open ? "(" : "[") + formatNumber (min) + ", " +
           formatNumber (max) + (max_open ? ")" : "]");
  }
};

Limits
atLeast (double min)
{
  return Limits{min, false, std::numeric_limits<double>::infinity (), false, true};
}

Limits
above (double min)
{
  return Limits{min, true, std::numeric_limits<double>::infinity (), false, true};
}

Limits
between (double min, bool min_open, double max, bool max_open)
{
  return Limits{min, min_open, max, max_open, true};
}

/** One row of the table that drives reading, writing and listing the config. */
struct Field
{
  DetectionConfigKey key;
  std::function<Json (const DetectionParameters&)> get;
  /** Sets the field from \a value or throws BadValue. */
  std::function<void (DetectionParameters&, const Json&)> set;
};

// An Access is a generic lambda `[] (auto& p) -> auto& { return p.stage.field; }`: called on a
// const DetectionParameters it reads the field, on a mutable one it gives it to assign.

template <typename Access>
Field
numberField (const char* name, Access access, Limits limits, const char* description)
{
  Field field{{name, "number", limits.text (), description}, {}, {}};
  field.get = [access] (const DetectionParameters& p) { return Json (access (p)); };
  field.set = [access, limits] (DetectionParameters& p, const Json& value) {
    const std::string expected = "expected a number " + limits.text ();
    if (!value.is_number ())
      throw BadValue{expected};
    const double x = value.get<double> ();
    if (!limits.contains (x))
      throw BadValue{expected};
    access (p) = x;
  };
  return field;
}

/** Whole numbers of any integer member type; \a limits are clipped to the type's range. */
template <typename Access>
Field
wholeField (const char* name, Access access, Limits limits, const char* description)
{
  using T = std::decay_t<decltype (access (std::declval<DetectionParameters&> ()))>;
  static_assert (std::is_integral<T>::value, "wholeField needs an integer member");
  const double type_max = static_cast<double> (std::numeric_limits<T>::max ());
  if (limits.max > type_max) {
    limits.max = type_max;
    limits.state_max = false;
  }
  Field field{{name, "whole number", limits.text (), description}, {}, {}};
  field.get = [access] (const DetectionParameters& p) { return Json (access (p)); };
  field.set = [access, limits] (DetectionParameters& p, const Json& value) {
    std::string expected = "expected a whole number " + limits.text ();
    if (!limits.state_max && value.is_number () && value.get<double> () > limits.max)
      expected += " (at most " + formatNumber (limits.max) + ")";
    // Every limit is >= 0: a negative value is out of range whatever its type.
    std::uint64_t whole = 0;
    if (value.is_number_unsigned ())
      whole = value.get<std::uint64_t> ();
    else if (value.is_number_integer ()) {
      const std::int64_t signed_value = value.get<std::int64_t> ();
      if (signed_value < 0)
        throw BadValue{expected};
      whole = static_cast<std::uint64_t> (signed_value);
    }
    else if (value.is_number_float ()) {
      // 2e5 is a whole number written as a float; 2.5 is not.
      const double x = value.get<double> ();
      if (!(std::floor (x) == x) || !limits.contains (x))
        throw BadValue{expected};
      whole = static_cast<std::uint64_t> (x);
    }
    else
      throw BadValue{expected};
    if (!limits.contains (static_cast<double> (whole)))
      throw BadValue{expected};
    access (p) = static_cast<T> (whole);
  };
  return field;
}

template <typename Access>
Field
booleanField (const char* name, Access access, const char* description)
{
  Field field{{name, "true or false", "", description}, {}, {}};
  field.get = [access] (const DetectionParameters& p) { return Json (access (p)); };
  field.set = [access] (DetectionParameters& p, const Json& value) {
    if (!value.is_boolean ())
      throw BadValue{"expected true or false"};
    access (p) = value.get<bool> ();
  };
  return field;
}

Field
growingMethodField ()
{
  const std::string choices = "\"automatic\", \"point_wise\" or \"grid\"";
  Field field{{"growing.method", "string", choices,
               "How regions grow: point_wise (ch. 2.5), grid (ch. 2.6), or automatic (by "
               "growing.grid_threshold)"},
              {},
              {}};
  field.get = [] (const DetectionParameters& p) { return Json (toString (p.growing.method)); };
  field.set = [choices] (DetectionParameters& p, const Json& value) {
    const std::string expected = "expected one of " + choices;
    if (!value.is_string ())
      throw BadValue{expected};
    try {
      p.growing.method = growingMethodFromString (value.get<std::string> ());
    }
    catch (const ParameterError&) {
      throw BadValue{expected};
    }
  };
  return field;
}

/** The table: every field of DetectionParameters exactly once, in output order. */
const std::vector<Field>&
fields ()
{
  static const std::vector<Field> table = [] {
    const Limits non_negative = atLeast (0.0);
    const Limits positive_count = atLeast (1.0);
    const Limits share = between (0.0, false, 1.0, true);
    return std::vector<Field>{
        // normals
        wholeField ("normals.neighbours", [] (auto& p) -> auto& { return p.normals.neighbours; },
                    positive_count,
                    "k of the normal estimation when the input has no normals"),
        booleanField ("normals.use_input", [] (auto& p) -> auto& { return p.normals.use_input; },
                      "Use the input's normals when it has them"),
        // keypoints
        numberField ("keypoints.smallest_scale",
                     [] (auto& p) -> auto& { return p.keypoints.smallest_scale; }, non_negative,
                     "Smallest keypoint scale eps_1 (metres); 0 = spacing_factor x spacing"),
        numberField ("keypoints.spacing_factor",
                     [] (auto& p) -> auto& { return p.keypoints.spacing_factor; },
                     above (0.0), "eps_1 in point spacings when keypoints.smallest_scale is 0"),
        numberField ("keypoints.extent_factor",
                     [] (auto& p) -> auto& { return p.keypoints.extent_factor; },
                     non_negative,
                     "eps_1 at least this fraction of the bounding-box diagonal (0 = off)"),
        wholeField ("keypoints.number_of_scales",
                    [] (auto& p) -> auto& { return p.keypoints.number_of_scales; },
                    positive_count, "Number of keypoint scales eps_1 .. eps_k, doubling"),
        numberField ("keypoints.min_measure",
                     [] (auto& p) -> auto& { return p.keypoints.min_measure; }, non_negative,
                     "Smallest uniqueness measure of a keypoint"),
        // graph
        wholeField ("graph.neighbours", [] (auto& p) -> auto& { return p.graph.neighbours; },
                    positive_count, "k of the keypoint k-nearest-neighbour graph"),
        // matching
        numberField ("matching.epsilon", [] (auto& p) -> auto& { return p.matching.epsilon; },
                     non_negative, "Subgraph distance threshold of the matcher"),
        numberField ("matching.position_tolerance",
                     [] (auto& p) -> auto& { return p.matching.position_tolerance; },
                     non_negative, "Position tolerance, times the feature scale"),
        numberField ("matching.normal_tolerance",
                     [] (auto& p) -> auto& { return p.matching.normal_tolerance; },
                     between (0.0, false, 180.0, false), "Normal tolerance (degrees)"),
        numberField ("matching.descriptor_tolerance",
                     [] (auto& p) -> auto& { return p.matching.descriptor_tolerance; },
                     non_negative,
                     "Descriptor distance tolerance; 0 = derived from the descriptors"),
        numberField ("matching.scale_tolerance",
                     [] (auto& p) -> auto& { return p.matching.scale_tolerance; }, non_negative,
                     "Scale tolerance (octaves)"),
        booleanField ("matching.allow_reflections",
                      [] (auto& p) -> auto& { return p.matching.allow_reflections; },
                      "Find mirrored instances (det = -1)"),
        wholeField ("matching.iterations",
                    [] (auto& p) -> auto& { return p.matching.iterations; }, positive_count,
                    "RANSAC restarts"),
        wholeField ("matching.min_instances",
                    [] (auto& p) -> auto& { return p.matching.min_instances; }, positive_count,
                    "Fewest instances of an instance set"),
        wholeField ("matching.min_features",
                    [] (auto& p) -> auto& { return p.matching.min_features; }, positive_count,
                    "Fewest features of an instance"),
        wholeField ("matching.weak_min_features",
                    [] (auto& p) -> auto& { return p.matching.weak_min_features; }, non_negative,
                    "Second match over the free features with this many per instance; 0 = none"),
        booleanField ("matching.icp_verification",
                      [] (auto& p) -> auto& { return p.matching.icp_verification; },
                      "Verify candidate instances with ICP during pattern expansion"),
        // growing
        growingMethodField (),
        wholeField ("growing.grid_threshold",
                    [] (auto& p) -> auto& { return p.growing.grid_threshold; }, non_negative,
                    "Above this many points, the automatic method grows on the grid"),
        wholeField ("growing.neighbours", [] (auto& p) -> auto& { return p.growing.neighbours; },
                    positive_count, "k of the kNN graph of the data"),
        numberField ("growing.distance_tolerance",
                     [] (auto& p) -> auto& { return p.growing.distance_tolerance; },
                     non_negative,
                     "Largest point-to-surface distance at an image (metres); 0 = derived"),
        numberField ("growing.normal_tolerance_deg",
                     [] (auto& p) -> auto& { return p.growing.normal_tolerance_deg; },
                     between (0.0, true, 90.0, false),
                     "Grid growing: largest angle between fitted planes (degrees)"),
        numberField ("growing.point_normal_tolerance_deg",
                     [] (auto& p) -> auto& { return p.growing.point_normal_tolerance_deg; },
                     between (0.0, true, 90.0, false),
                     "Point-wise growing: largest angle between MLS normals (degrees)"),
        numberField ("growing.mls_sigma", [] (auto& p) -> auto& { return p.growing.mls_sigma; },
                     non_negative, "MLS Gaussian sigma, point-wise growing (metres); 0 = derived"),
        numberField ("growing.cell_size", [] (auto& p) -> auto& { return p.growing.cell_size; },
                     non_negative, "Grid cell edge, grid growing (metres); 0 = 3 x spacing"),
        numberField ("growing.outlier_share",
                     [] (auto& p) -> auto& { return p.growing.outlier_share; }, share,
                     "Share of the other instances that may disagree"),
        numberField ("growing.hole_share", [] (auto& p) -> auto& { return p.growing.hole_share; },
                     share, "Share of the other instances that may have a hole at the image"),
        numberField ("growing.min_seed_support",
                     [] (auto& p) -> auto& { return p.growing.min_seed_support; },
                     between (0.0, false, 1.0, false),
                     "Share of its features an instance's region must hold after the first pass"),
        wholeField ("growing.min_hole_points",
                    [] (auto& p) -> auto& { return p.growing.min_hole_points; }, non_negative,
                    "A neighbourhood with fewer points is a hole"),
        booleanField ("growing.align_seeds",
                      [] (auto& p) -> auto& { return p.growing.align_seeds; },
                      "Before growing, align each instance by ICP around its seeds (and try "
                      "the mirror image where the features leave the handedness open)"),
        wholeField ("growing.verify_below_seeds",
                    [] (auto& p) -> auto& { return p.growing.verify_below_seeds; }, non_negative,
                    "Check instances of fewer seeds on the data around them; 0 = none"),
        booleanField ("growing.remove_nested_sets",
                      [] (auto& p) -> auto& { return p.growing.remove_nested_sets; },
                      "After the first pass, remove each set that repeats a larger set's "
                      "symmetry inside the larger set's regions"),
        booleanField ("growing.complete_sets",
                      [] (auto& p) -> auto& { return p.growing.complete_sets; },
                      "After the first pass, add the instances a composition of a set's "
                      "transforms finds in free data"),
        booleanField ("growing.refine_transforms",
                      [] (auto& p) -> auto& { return p.growing.refine_transforms; },
                      "Refine each instance's transform with ICP, then grow again"),
        wholeField ("growing.refine_min_points",
                    [] (auto& p) -> auto& { return p.growing.refine_min_points; }, non_negative,
                    "ICP refinement needs at least this many points"),
        wholeField ("growing.min_instance_points",
                    [] (auto& p) -> auto& { return p.growing.min_instance_points; },
                    non_negative, "Instances that end with fewer points are removed; 0 keeps all"),
        // the whole run
        wholeField ("seed", [] (auto& p) -> auto& { return p.seed; },
                    between (0.0, false, 4294967295.0, false),
                    "Seed of every random choice"),
        wholeField ("threads", [] (auto& p) -> auto& { return p.threads; },
                    between (0.0, false, 256.0, false),
                    "OpenMP threads; 0 = all cores (results do not depend on it)"),
    };
  }();
  return table;
}

const Field*
findField (const std::string& name)
{
  for (const Field& field : fields ())
    if (field.key.name == name)
      return &field;
  return nullptr;
}

/** "matching" is a group when some field is called "matching.<something>". */
bool
isGroup (const std::string& name)
{
  const std::string prefix = name + ".";
  return std::any_of (fields ().begin (), fields ().end (), [&] (const Field& field) {
    return field.key.name.compare (0, prefix.size (), prefix) == 0;
  });
}

std::size_t
editDistance (const std::string& a, const std::string& b)
{
  std::vector<std::size_t> row (b.size () + 1);
  for (std::size_t j = 0; j <= b.size (); ++j)
    row[j] = j;
  for (std::size_t i = 1; i <= a.size (); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size (); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min ({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1] ? 1 : 0)});
      diagonal = above;
    }
  }
  return row[b.size ()];
}

/** " (did you mean "matching.epsilon"?)" for a near miss, else "". A bare field name
  * ("epsilon") is compared with the last part of every key too. */
std::string
suggestion (const std::string& unknown)
{
  const bool bare = unknown.find ('.') == std::string::npos;
  std::size_t best = std::numeric_limits<std::size_t>::max ();
  std::vector<std::string> nearest;
  for (const Field& field : fields ()) {
    const std::string& name = field.key.name;
    std::size_t distance = editDistance (unknown, name);
    if (bare)
      distance = std::min (distance, editDistance (unknown, name.substr (name.rfind ('.') + 1)));
    // A truncated name ("growing.cell") is a near miss however much is missing.
    if (name.size () > unknown.size () && name.compare (0, unknown.size (), unknown) == 0)
      distance = std::min<std::size_t> (distance, 1);
    if (distance < best) {
      best = distance;
      nearest.clear ();
    }
    if (distance == best)
      nearest.push_back (name);
  }
  if (best > std::max<std::size_t> (2, unknown.size () / 4) || nearest.size () > 3)
    return "";
  std::string text = " (did you mean ";
  for (std::size_t i = 0; i < nearest.size (); ++i)
    text += (i == 0 ? "" : (i + 1 == nearest.size () ? " or " : ", ")) + ("\"" + nearest[i] + "\"");
  return text + "?)";
}

class ConfigReader
{
public:
  explicit ConfigReader (std::string source) : source_ (std::move (source)) {}

  [[noreturn]] void
  fail (const std::string& problem) const
  {
    throw InputError (source_ + ": " + problem);
  }

  /** Apply every key of \a object (nested groups and dotted keys) to \a parameters. */
  void
  apply (const Json& object, const std::string& prefix, DetectionParameters& parameters)
  {
    for (const auto& [key, value] : object.items ()) {
      const std::string name = prefix + key;
      if (const Field* field = findField (name)) {
        if (!seen_.insert (name).second)
          fail ("\"" + name + "\": given twice");
        try {
          field->set (parameters, value);
        }
        catch (const BadValue& bad) {
          fail ("\"" + name + "\": " + bad.expected + ", got " + quote (value));
        }
      }
      else if (isGroup (name)) {
        if (!value.is_object ())
          fail ("\"" + name + "\": expected an object of \"" + name + ".*\" keys, got " +
                quote (value));
        apply (value, name + ".", parameters);
      }
      else
        // Quoted as JSON: a key may hold a newline or other control characters.
        fail ("unknown key " + Json (name).dump (-1, ' ', false, Json::error_handler_t::replace) +
              suggestion (name));
    }
  }

private:
  std::string source_;
  std::set<std::string> seen_;
};

} // namespace

std::vector<DetectionConfigKey>
detectionConfigKeys ()
{
  std::vector<DetectionConfigKey> keys;
  for (const Field& field : fields ())
    keys.push_back (field.key);
  return keys;
}

DetectionParameters
detectionConfigFromJson (const std::string& text, const std::string& source,
                         const DetectionParameters& base)
{
  ConfigReader reader (source);
  Json root;
  try {
    root = Json::parse (text);
  }
  catch (const Json::exception& e) {
    // parse_error, or out_of_range for a number too large for a double ("1e400", found by
    // fuzz/fuzz_detection_config). nlohmann's message carries the byte position or the
    // number; keep it, without its own prefix.
    const std::string what = e.what ();
    const auto colon = what.find (": ");
    const std::string detail = colon == std::string::npos ? what : what.substr (colon + 2);
    reader.fail ("not valid JSON (" + detail + ")");
  }
  if (!root.is_object ())
    reader.fail (std::string ("expected a JSON object of parameters at the top level, got ") +
                 root.type_name ());

  DetectionParameters parameters = base;
  reader.apply (root, "", parameters);
  try {
    checkParameters (parameters);
  }
  catch (const ParameterError& e) {
    // "matching.epsilon: must be > 0, got 0": quote the key as the reader's own errors do.
    std::string message = e.what ();
    const auto colon = message.find (": ");
    if (colon != std::string::npos && findField (message.substr (0, colon)))
      message = "\"" + message.substr (0, colon) + "\"" + message.substr (colon);
    reader.fail (message);
  }
  return parameters;
}

DetectionParameters
readDetectionConfig (const std::string& path, const DetectionParameters& base)
{
  return detectionConfigFromJson (
      detail::readTextDocument (path, "a JSON config file", "a JSON object of parameters"), path,
      base);
}

std::string
detectionConfigToJson (const DetectionParameters& parameters)
{
  Json root = Json::object ();
  for (const Field& field : fields ()) {
    const std::string& name = field.key.name;
    const auto dot = name.find ('.');
    if (dot == std::string::npos)
      root[name] = field.get (parameters);
    else
      root[name.substr (0, dot)][name.substr (dot + 1)] = field.get (parameters);
  }
  return root.dump (2) + "\n";
}

} // namespace pcl_symmetry
