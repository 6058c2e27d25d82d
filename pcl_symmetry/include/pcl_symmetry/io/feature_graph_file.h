#pragma once

/** \file feature_graph_file.h  DIR/features.json of a detection run: the keypoints and the
  * edges of the feature graph the matcher searched (format: docs/features_json.md), so that a
  * viewer shows them without recomputing anything. */

#include <pcl_symmetry/exports.h>
#include <pcl_symmetry/point_types.h>

#include <pcl/point_cloud.h>

#include <Eigen/Core>

#include <string>
#include <utility>
#include <vector>

namespace pcl_symmetry {

/** The schema tag written to and required in every features.json. */
constexpr const char* kFeaturesFormat = "pcl_symmetry.features/1";

/** \brief A keypoint as features.json stores it. */
struct PCL_SYMMETRY_EXPORT StoredKeypoint
{
  /** Position in the input file's coordinates (metres). */
  Eigen::Vector3d position = Eigen::Vector3d::Zero ();
  /** Unit normal. */
  Eigen::Vector3f normal = Eigen::Vector3f::UnitZ ();
  /** Scale eps(k): the radius of the neighbourhood the keypoint describes (metres, > 0). */
  float scale = 0.0f;
  /** The slippage uniqueness measure it was detected with (>= 0). */
  float measure = 0.0f;
};

/** \brief The keypoints of a detection run and the edges of its feature graph. The feature
  * indices of symmetry.json ("features") index \a keypoints. */
struct PCL_SYMMETRY_EXPORT FeatureGraphFile
{
  std::vector<StoredKeypoint> keypoints;
  /** Each edge once, as (i, j), i < j, indices into \a keypoints. */
  std::vector<std::pair<int, int>> edges;
};

class FeatureGraph;

/** \brief The file contents of a detection run: \a keypoints (the cloud's local frame) moved
  * to file coordinates by \a offset, and the edges of \a graph, whose nodes name their
  * keypoint by FeatureNode::source_index. Keypoints the graph left out stay in the list
  * (symmetry.json indexes the keypoint cloud); edges of nodes without a valid source index
  * are dropped. */
PCL_SYMMETRY_EXPORT FeatureGraphFile
makeFeatureGraphFile (const pcl::PointCloud<PointKeypoint>& keypoints, const FeatureGraph& graph,
                      const Eigen::Vector3d& offset);

/** \brief Serialise \a features as features.json text. Deterministic (the same input gives
  * the same bytes). \throws std::invalid_argument when an edge names a keypoint outside the
  * list or joins a keypoint to itself. */
PCL_SYMMETRY_EXPORT std::string
featuresToJson (const FeatureGraphFile& features);

/** \brief Parse features.json text; every field is checked.
  * \param[in] source the file name used in error messages.
  * \throws InputError "<source>: <field>: <problem>", e.g.
  *   "out/features.json: edges[3]: keypoint 120 is beyond the 96 keypoints". */
PCL_SYMMETRY_EXPORT FeatureGraphFile
featuresFromJson (const std::string& text, const std::string& source = "features.json");

/** \brief Read and parse a features.json file. \throws InputError naming the file. */
PCL_SYMMETRY_EXPORT FeatureGraphFile
readFeaturesFile (const std::string& path);

/** \brief Write \a features to \a path atomically. \throws OutputError, or
  * std::invalid_argument as featuresToJson (). */
PCL_SYMMETRY_EXPORT void
writeFeaturesFile (const std::string& path, const FeatureGraphFile& features);

} // namespace pcl_symmetry
