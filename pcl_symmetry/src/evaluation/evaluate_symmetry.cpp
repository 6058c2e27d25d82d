#include <pcl_symmetry/common/errors.h>
#include <pcl_symmetry/evaluation/evaluate_symmetry.h>
#include <pcl_symmetry/io/detection_output.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace pcl_symmetry {

namespace {

/** One instance of a symmetry set, flattened, with the position and id of its set. */
struct FlatInstance
{
  const Instance* instance = nullptr;
  std::size_t set_index = 0;
  int set_id = 0;
};

/** A possible (true, predicted) match and where its two instances are in the flat lists. */
struct Candidate
{
  InstanceMatch match;
  std::size_t true_index = 0;
  std::size_t predicted_index = 0;
};

std::string
formatVector (const Eigen::Vector3d& v)
{
  std::ostringstream out;
  out.precision (17);
  out << v.x () << " " << v.y () << " " << v.z ();
  return out.str ();
}

/** Flatten \a symmetry and fill \a owner (one entry per point: index into the returned vector
  * of the instance holding the point, -1 for none), checking indices and disjointness.
  * \a which is "truth" or "predicted", for messages. */
std::vector<FlatInstance>
flattenAndOwn (const SymmetrySet& symmetry, std::size_t num_points, const char* which,
               std::vector<int>& owner)
{
  std::vector<FlatInstance> flat;
  flat.reserve (symmetry.numInstances ());
  owner.assign (num_points, -1);
  std::set<int> ids;
  for (std::size_t s = 0; s < symmetry.instance_sets.size (); ++s) {
    const InstanceSet& set = symmetry.instance_sets[s];
    for (const Instance& instance : set.instances) {
      const std::string name = std::string ("evaluateSymmetry: ") + which + " instance " +
                               std::to_string (instance.id) + " (set " +
                               std::to_string (set.id) + ")";
      if (instance.point_indices.empty () && instance.num_points > 0)
        throw std::invalid_argument (name + " has num_points = " +
                                     std::to_string (instance.num_points) +
                                     " but no point_indices; fill them from the labels first");
      if (!ids.insert (instance.id).second)
        throw std::invalid_argument (name + ": the instance id is used twice");
      const int self = static_cast<int> (flat.size ());
      for (const int index : instance.point_indices) {
        if (index < 0 || static_cast<std::size_t> (index) >= num_points)
          throw std::invalid_argument (name + ": point index " + std::to_string (index) +
                                       " is outside the cloud of " +
                                       std::to_string (num_points) + " points");
        int& slot = owner[static_cast<std::size_t> (index)];
        if (slot == self)
          throw std::invalid_argument (name + ": point " + std::to_string (index) +
                                       " is listed twice");
        if (slot >= 0) {
          const int other = flat[static_cast<std::size_t> (slot)].instance->id;
          throw std::invalid_argument (name + ": point " + std::to_string (index) +
                                       " also belongs to instance " + std::to_string (other));
        }
        slot = self;
      }
      flat.push_back ({&instance, s, set.id});
    }
  }
  return flat;
}

/** Mean over the finite points of \a indices of |A x - B x|, for the affine maps A and B.
  * \return NaN when no point is finite. */
double
meanDisplacement (const Eigen::Matrix4d& a, const Eigen::Matrix4d& b,
                  const pcl::PointCloud<pcl::PointXYZ>& points, const std::vector<int>& indices)
{
  const Eigen::Matrix4d difference = a - b;
  const Eigen::Matrix3d linear = difference.topLeftCorner<3, 3> ();
  const Eigen::Vector3d translation = difference.topRightCorner<3, 1> ();
  double sum = 0.0;
  std::size_t count = 0;
  for (const int index : indices) {
    const pcl::PointXYZ& p = points[static_cast<std::size_t> (index)];
    if (!std::isfinite (p.x) || !std::isfinite (p.y) || !std::isfinite (p.z))
      continue;
    const Eigen::Vector3d x (p.x, p.y, p.z);
    sum += (linear * x + translation).norm ();
    ++count;
  }
  return count > 0 ? sum / static_cast<double> (count)
                   : std::numeric_limits<double>::quiet_NaN ();
}

double
median (std::vector<double> values)
{
  std::sort (values.begin (), values.end ());
  const std::size_t n = values.size ();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

bool
sameCoordinate (float a, float b)
{
  if (std::isnan (a) || std::isnan (b))
    return std::isnan (a) && std::isnan (b);
  const double scale = std::max ({1.0, std::abs (static_cast<double> (a)),
                                  std::abs (static_cast<double> (b))});
  return std::abs (static_cast<double> (a) - static_cast<double> (b)) <= 1e-3 * scale;
}

void
checkOptions (const EvaluationOptions& options)
{
  if (!(options.min_coverage > 0.0 && options.min_coverage <= 1.0)) {
    std::ostringstream message;
    message << "[pcl_symmetry::evaluateSymmetry] min_coverage must be in (0, 1], got "
            << options.min_coverage;
    throw ParameterError (message.str ());
  }
}

} // namespace

EvaluationResult
evaluateSymmetry (const SymmetrySet& truth, const SymmetrySet& predicted,
                  const pcl::PointCloud<pcl::PointXYZ>& points_local,
                  const EvaluationOptions& options)
{
  checkOptions (options);

  const double offset_scale = std::max (
      {1.0, truth.offset.cwiseAbs ().maxCoeff (), predicted.offset.cwiseAbs ().maxCoeff ()});
  if ((truth.offset - predicted.offset).cwiseAbs ().maxCoeff () > 1e-9 * offset_scale)
    throw std::invalid_argument ("evaluateSymmetry: the truth's offset (" +
                                 formatVector (truth.offset) +
                                 ") differs from the prediction's (" +
                                 formatVector (predicted.offset) +
                                 "); express both in the same local frame");
  const std::size_t num_points = points_local.size ();
  if (truth.num_input_points != 0 && truth.num_input_points != num_points)
    throw std::invalid_argument ("evaluateSymmetry: the truth refers to a cloud of " +
                                 std::to_string (truth.num_input_points) +
                                 " points but the cloud given has " +
                                 std::to_string (num_points));
  if (predicted.num_input_points != 0 && predicted.num_input_points != num_points)
    throw std::invalid_argument ("evaluateSymmetry: the prediction refers to a cloud of " +
                                 std::to_string (predicted.num_input_points) +
                                 " points but the cloud given has " +
                                 std::to_string (num_points));

  std::vector<int> true_owner, predicted_owner;
  const std::vector<FlatInstance> true_flat =
      flattenAndOwn (truth, num_points, "truth", true_owner);
  const std::vector<FlatInstance> predicted_flat =
      flattenAndOwn (predicted, num_points, "predicted", predicted_owner);

  EvaluationResult result;
  result.options = options;
  result.true_sets = truth.instance_sets.size ();
  result.predicted_sets = predicted.instance_sets.size ();
  result.predicted_instances = predicted_flat.size ();
  for (const FlatInstance& t : true_flat) {
    if (t.instance->point_indices.empty ())
      ++result.true_instances_ignored;
    else
      ++result.true_instances;
  }
  for (const FlatInstance& p : predicted_flat)
    if (p.instance->point_indices.size () >= options.min_predicted_points)
      ++result.predicted_instances_counted;

  // Shared points of every (true, predicted) pair that shares any.
  std::map<std::pair<int, int>, std::size_t> overlaps;
  for (std::size_t i = 0; i < num_points; ++i)
    if (true_owner[i] >= 0 && predicted_owner[i] >= 0)
      ++overlaps[{true_owner[i], predicted_owner[i]}];

  // Candidates, then the greedy one-to-one assignment.
  std::vector<Candidate> candidates;
  for (const auto& [pair, overlap] : overlaps) {
    const FlatInstance& t = true_flat[static_cast<std::size_t> (pair.first)];
    const FlatInstance& p = predicted_flat[static_cast<std::size_t> (pair.second)];
    const double size = static_cast<double> (t.instance->point_indices.size ());
    // The relative slack keeps "exactly half" a match despite rounding of min_coverage * size.
    if (static_cast<double> (overlap) < options.min_coverage * size * (1.0 - 1e-12))
      continue;
    Candidate candidate;
    candidate.match.true_id = t.instance->id;
    candidate.match.predicted_id = p.instance->id;
    candidate.match.true_set_id = t.set_id;
    candidate.match.predicted_set_id = p.set_id;
    candidate.match.overlap = overlap;
    candidate.match.coverage = std::min (static_cast<double> (overlap) / size, 1.0);
    candidate.true_index = static_cast<std::size_t> (pair.first);
    candidate.predicted_index = static_cast<std::size_t> (pair.second);
    candidates.push_back (candidate);
  }
  std::sort (candidates.begin (), candidates.end (), [] (const Candidate& a, const Candidate& b) {
    if (a.match.overlap != b.match.overlap)
      return a.match.overlap > b.match.overlap;
    if (a.match.coverage != b.match.coverage)
      return a.match.coverage > b.match.coverage;
    if (a.match.true_id != b.match.true_id)
      return a.match.true_id < b.match.true_id;
    return a.match.predicted_id < b.match.predicted_id;
  });
  std::vector<bool> true_taken (true_flat.size (), false);
  std::vector<bool> predicted_taken (predicted_flat.size (), false);
  std::vector<Candidate> assigned;
  for (const Candidate& candidate : candidates) {
    if (true_taken[candidate.true_index] || predicted_taken[candidate.predicted_index])
      continue;
    true_taken[candidate.true_index] = true;
    predicted_taken[candidate.predicted_index] = true;
    assigned.push_back (candidate);
  }
  std::sort (assigned.begin (), assigned.end (), [] (const Candidate& a, const Candidate& b) {
    return a.match.true_id < b.match.true_id;
  });
  for (const Candidate& candidate : assigned)
    result.matches.push_back (candidate.match);
  result.found = result.matches.size ();

  // Recall and precision.
  const bool empty_truth = result.true_instances == 0;
  result.instance_recall = empty_truth ? 1.0
                                       : static_cast<double> (result.found) /
                                             static_cast<double> (result.true_instances);
  std::size_t matched_counted = 0;
  for (const Candidate& candidate : assigned)
    if (predicted_flat[candidate.predicted_index].instance->point_indices.size () >=
        options.min_predicted_points)
      ++matched_counted;
  if (result.predicted_instances_counted == 0)
    result.precision = empty_truth ? 1.0 : 0.0;
  else
    result.precision = static_cast<double> (matched_counted) /
                       static_cast<double> (result.predicted_instances_counted);

  // Set purity: per true set, the largest group of its found instances sharing a predicted set.
  // (Sets are told apart by position, not id, so that duplicate ids cannot merge them.)
  std::map<std::size_t, std::map<std::size_t, std::size_t>> set_votes; // true -> predicted -> n
  for (const Candidate& candidate : assigned)
    ++set_votes[true_flat[candidate.true_index].set_index]
               [predicted_flat[candidate.predicted_index].set_index];
  std::size_t consistent = 0;
  for (const auto& [true_set, votes] : set_votes) {
    std::size_t best = 0;
    for (const auto& [predicted_set, n] : votes)
      best = std::max (best, n);
    consistent += best;
  }
  if (result.found == 0)
    result.set_purity = empty_truth ? 1.0 : 0.0;
  else
    result.set_purity = static_cast<double> (consistent) / static_cast<double> (result.found);

  // Transform error: ordered pairs (a, b) of found instances of one true set whose predicted
  // instances share a predicted set.
  std::map<std::pair<std::size_t, std::size_t>, std::vector<const Candidate*>> groups;
  for (const Candidate& candidate : assigned)
    groups[{true_flat[candidate.true_index].set_index,
            predicted_flat[candidate.predicted_index].set_index}]
        .push_back (&candidate);
  std::vector<std::pair<const Candidate*, const Candidate*>> pairs;
  for (const auto& [key, members] : groups)
    for (const Candidate* a : members)
      for (const Candidate* b : members)
        if (a != b)
          pairs.emplace_back (a, b);
  std::vector<double> errors (pairs.size ());
#pragma omp parallel for schedule(dynamic, 16)
  for (std::ptrdiff_t k = 0; k < static_cast<std::ptrdiff_t> (pairs.size ()); ++k) {
    const Candidate& a = *pairs[static_cast<std::size_t> (k)].first;
    const Candidate& b = *pairs[static_cast<std::size_t> (k)].second;
    const Instance& true_a = *true_flat[a.true_index].instance;
    const Instance& true_b = *true_flat[b.true_index].instance;
    const Instance& predicted_a = *predicted_flat[a.predicted_index].instance;
    const Instance& predicted_b = *predicted_flat[b.predicted_index].instance;
    const Eigen::Matrix4d true_relative = true_b.transform * true_a.transform.inverse ();
    const Eigen::Matrix4d predicted_relative =
        predicted_b.transform * predicted_a.transform.inverse ();
    errors[static_cast<std::size_t> (k)] =
        meanDisplacement (true_relative, predicted_relative, points_local, true_a.point_indices);
  }
  errors.erase (std::remove_if (errors.begin (), errors.end (),
                                [] (double e) { return !std::isfinite (e); }),
                errors.end ());
  result.transform_pairs = errors.size ();
  result.has_transform_error = !errors.empty ();
  if (result.has_transform_error)
    result.median_transform_error = median (errors);
  return result;
}

EvaluationResult
evaluateDirectories (const std::string& gt_dir, const std::string& result_dir,
                     const EvaluationOptions& options)
{
  checkOptions (options);
  DetectionOutput truth = readDetectionOutput (gt_dir);
  DetectionOutput result = readDetectionOutput (result_dir);
  const std::string truth_file = (std::filesystem::path (gt_dir) / "labels.pcd").string ();
  const std::string result_file = (std::filesystem::path (result_dir) / "labels.pcd").string ();

  if (truth.labels.size () != result.labels.size ())
    throw InputError (truth_file + " has " + std::to_string (truth.labels.size ()) +
                      " points but " + result_file + " has " +
                      std::to_string (result.labels.size ()) +
                      "; both must hold the same input cloud");
  for (std::size_t i = 0; i < truth.labels.size (); ++i) {
    const pcl::PointXYZL& a = truth.labels[i];
    const pcl::PointXYZL& b = result.labels[i];
    if (!sameCoordinate (a.x, b.x) || !sameCoordinate (a.y, b.y) || !sameCoordinate (a.z, b.z)) {
      std::ostringstream message;
      message.precision (9);
      message << truth_file << " and " << result_file << " differ at point " << i << ": ("
              << a.x << " " << a.y << " " << a.z << ") vs (" << b.x << " " << b.y << " " << b.z
              << "); both must hold the same input cloud";
      throw InputError (message.str ());
    }
  }

  // The prediction, re-expressed in the truth's local frame.
  SymmetrySet predicted = std::move (result.symmetry);
  if (predicted.offset != truth.symmetry.offset) {
    for (InstanceSet& set : predicted.instance_sets)
      for (Instance& instance : set.instances)
        instance.transform =
            truth.symmetry.toLocalFrame (predicted.toFileFrame (instance.transform));
    predicted.offset = truth.symmetry.offset;
  }

  pcl::PointCloud<pcl::PointXYZ> points_local;
  points_local.resize (truth.labels.size ());
  const Eigen::Vector3d& offset = truth.symmetry.offset;
  for (std::size_t i = 0; i < truth.labels.size (); ++i) {
    const pcl::PointXYZL& p = truth.labels[i];
    points_local[i].x = static_cast<float> (static_cast<double> (p.x) - offset.x ());
    points_local[i].y = static_cast<float> (static_cast<double> (p.y) - offset.y ());
    points_local[i].z = static_cast<float> (static_cast<double> (p.z) - offset.z ());
  }
  points_local.is_dense = truth.labels.is_dense;
  return evaluateSymmetry (truth.symmetry, predicted, points_local, options);
}

std::string
toJson (const EvaluationResult& result)
{
  nlohmann::ordered_json json;
  json["instance_recall"] = result.instance_recall;
  json["precision"] = result.precision;
  json["set_purity"] = result.set_purity;
  if (result.has_transform_error)
    json["median_transform_error"] = result.median_transform_error;
  else
    json["median_transform_error"] = nullptr;
  json["transform_pairs"] = result.transform_pairs;
  json["true_instances"] = result.true_instances;
  json["true_instances_ignored"] = result.true_instances_ignored;
  json["true_sets"] = result.true_sets;
  json["predicted_instances"] = result.predicted_instances;
  json["predicted_instances_counted"] = result.predicted_instances_counted;
  json["predicted_sets"] = result.predicted_sets;
  json["found"] = result.found;
  json["min_coverage"] = result.options.min_coverage;
  json["min_predicted_points"] = result.options.min_predicted_points;
  nlohmann::ordered_json matches = nlohmann::ordered_json::array ();
  for (const InstanceMatch& match : result.matches)
    matches.push_back ({match.true_id, match.predicted_id});
  json["matches"] = std::move (matches);
  return json.dump ();
}

} // namespace pcl_symmetry
