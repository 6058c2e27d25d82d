#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/graph/feature_graph.h>
#include <pcl_symmetry/io/atomic_file.h>
#include <pcl_symmetry/io/feature_graph_file.h>

#include "text_document.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace pcl_symmetry {

namespace {

using Json = nlohmann::json;

/** The columns of a keypoint row, in order. */
const char* const kKeypointFields[] = {"x",        "y",        "z",     "normal_x",
                                       "normal_y", "normal_z", "scale", "measure"};
constexpr std::size_t kNumKeypointFields = 8;

std::string
keypointRow (const StoredKeypoint& k)
{
  Json row = Json::array ();
  for (int i = 0; i < 3; ++i)
    row.push_back (k.position[i]);
  for (int i = 0; i < 3; ++i)
    row.push_back (k.normal[i]);
  row.push_back (k.scale);
  row.push_back (k.measure);
  return row.dump ();
}

/** Checks of one parsed document, each error naming the source and the field. */
class FeaturesReader
{
public:
  explicit FeaturesReader (const std::string& source) : source_ (source) {}

  [[noreturn]] void
  fail (const std::string& field, const std::string& problem) const
  {
    throw InputError (source_ + ": " + field + ": " + problem);
  }

  const Json&
  array (const Json& object, const char* key) const
  {
    const auto found = object.find (key);
    if (found == object.end ())
      fail (key, "missing");
    if (!found->is_array ())
      fail (key, "expected a list");
    return *found;
  }

  double
  finite (const Json& value, const std::string& field) const
  {
    if (!value.is_number ())
      fail (field, "expected a number");
    const double number = value.get<double> ();
    if (!std::isfinite (number))
      fail (field, "expected a finite number");
    return number;
  }

  int
  index (const Json& value, const std::string& field, std::size_t count) const
  {
    if (!value.is_number_integer ())
      fail (field, "expected an integer keypoint index");
    const std::int64_t i = value.get<std::int64_t> ();
    if (i < 0 || static_cast<std::uint64_t> (i) >= count)
      fail (field, "keypoint " + std::to_string (i) + " is beyond the " +
                       std::to_string (count) + " keypoints");
    return static_cast<int> (i);
  }

private:
  const std::string& source_;
};

} // namespace

FeatureGraphFile
makeFeatureGraphFile (const pcl::PointCloud<PointKeypoint>& keypoints, const FeatureGraph& graph,
                      const Eigen::Vector3d& offset)
{
  FeatureGraphFile file;
  file.keypoints.reserve (keypoints.size ());
  for (const auto& k : keypoints) {
    StoredKeypoint stored;
    stored.position = k.getVector3fMap ().cast<double> () + offset;
    stored.normal = k.getNormalVector3fMap ();
    stored.scale = k.scale;
    stored.measure = k.measure;
    file.keypoints.push_back (stored);
  }
  const auto keypoint_of = [&] (int node) {
    const int source = graph.node (static_cast<std::size_t> (node)).source_index;
    return source >= 0 && static_cast<std::size_t> (source) < keypoints.size () ? source : -1;
  };
  for (const auto& [a, b] : graph.edges ()) {
    const int i = keypoint_of (a);
    const int j = keypoint_of (b);
    if (i >= 0 && j >= 0 && i != j)
      file.edges.emplace_back (std::min (i, j), std::max (i, j));
  }
  std::sort (file.edges.begin (), file.edges.end ());
  file.edges.erase (std::unique (file.edges.begin (), file.edges.end ()), file.edges.end ());
  return file;
}

std::string
featuresToJson (const FeatureGraphFile& features)
{
  const std::size_t count = features.keypoints.size ();
  std::string text = "{\n  \"format\": " + Json (kFeaturesFormat).dump () + ",\n";
  text += "  \"num_keypoints\": " + std::to_string (count) + ",\n";
  text += "  \"keypoint_fields\": [";
  for (std::size_t i = 0; i < kNumKeypointFields; ++i)
    text += std::string (i ? ", " : "") + "\"" + kKeypointFields[i] + "\"";
  text += "],\n  \"keypoints\": [";
  for (std::size_t i = 0; i < count; ++i)
    text += std::string (i ? ",\n    " : "\n    ") + keypointRow (features.keypoints[i]);
  text += count ? "\n  ],\n" : "],\n";
  text += "  \"edges\": [";
  for (std::size_t e = 0; e < features.edges.size (); ++e) {
    const auto [i, j] = features.edges[e];
    if (i < 0 || j < 0 || static_cast<std::size_t> (i) >= count ||
        static_cast<std::size_t> (j) >= count || i == j)
      throw std::invalid_argument ("features: edges[" + std::to_string (e) + "]: (" +
                                   std::to_string (i) + ", " + std::to_string (j) +
                                   ") is not an edge between two of the " +
                                   std::to_string (count) + " keypoints");
    text += std::string (e ? (e % 8 ? ", " : ",\n    ") : "\n    ") + "[" + std::to_string (i) +
            ", " + std::to_string (j) + "]";
  }
  text += features.edges.empty () ? "]\n}\n" : "\n  ]\n}\n";
  return text;
}

FeatureGraphFile
featuresFromJson (const std::string& text, const std::string& source)
{
  const FeaturesReader reader (source);
  Json root;
  try {
    root = Json::parse (text);
  }
  catch (const Json::parse_error& e) {
    const std::string what = e.what ();
    const auto colon = what.find (": ");
    throw InputError (source + ": not valid JSON (" +
                      (colon == std::string::npos ? what : what.substr (colon + 2)) + ")");
  }
  if (!root.is_object ())
    reader.fail ("(top level)", "expected an object");
  const auto format = root.find ("format");
  if (format == root.end ())
    reader.fail ("format", "missing");
  if (!format->is_string () || format->get<std::string> () != kFeaturesFormat)
    reader.fail ("format", format->dump () + " is not supported (expected \"" +
                               kFeaturesFormat + "\")");

  FeatureGraphFile features;
  const Json& rows = reader.array (root, "keypoints");
  features.keypoints.reserve (rows.size ());
  for (std::size_t i = 0; i < rows.size (); ++i) {
    const std::string field = "keypoints[" + std::to_string (i) + "]";
    const Json& row = rows[i];
    if (!row.is_array () || row.size () != kNumKeypointFields)
      reader.fail (field, "expected a list of " + std::to_string (kNumKeypointFields) +
                              " numbers (x y z normal_x normal_y normal_z scale measure)");
    double values[kNumKeypointFields];
    for (std::size_t c = 0; c < kNumKeypointFields; ++c)
      values[c] = reader.finite (row[c], field + "." + kKeypointFields[c]);
    StoredKeypoint k;
    k.position = Eigen::Vector3d (values[0], values[1], values[2]);
    k.normal = Eigen::Vector3d (values[3], values[4], values[5]).cast<float> ();
    k.scale = static_cast<float> (values[6]);
    k.measure = static_cast<float> (values[7]);
    if (!(k.scale > 0.0f))
      reader.fail (field + ".scale", "expected a number > 0");
    features.keypoints.push_back (k);
  }
  if (const auto count = root.find ("num_keypoints");
      count != root.end () &&
      !(count->is_number_integer () && count->get<std::int64_t> () >= 0 &&
        static_cast<std::uint64_t> (count->get<std::int64_t> ()) == rows.size ()))
    reader.fail ("num_keypoints", count->dump () + " does not match the " +
                                      std::to_string (rows.size ()) + " keypoints listed");

  const Json& edges = reader.array (root, "edges");
  features.edges.reserve (edges.size ());
  const std::size_t count = features.keypoints.size ();
  for (std::size_t e = 0; e < edges.size (); ++e) {
    const std::string field = "edges[" + std::to_string (e) + "]";
    const Json& edge = edges[e];
    if (!edge.is_array () || edge.size () != 2)
      reader.fail (field, "expected two keypoint indices [i, j]");
    const int i = reader.index (edge[0], field, count);
    const int j = reader.index (edge[1], field, count);
    if (i == j)
      reader.fail (field, "joins keypoint " + std::to_string (i) + " to itself");
    features.edges.emplace_back (std::min (i, j), std::max (i, j));
  }
  return features;
}

FeatureGraphFile
readFeaturesFile (const std::string& path)
{
  return featuresFromJson (
      detail::readTextDocument (path, "a features.json file", "a JSON object of keypoints"),
      path);
}

void
writeFeaturesFile (const std::string& path, const FeatureGraphFile& features)
{
  writeTextFileAtomically (path, featuresToJson (features));
}

} // namespace pcl_symmetry
