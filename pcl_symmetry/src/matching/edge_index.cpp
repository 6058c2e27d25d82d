#include "edge_index.h"
#include "matching_context.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace pcl_symmetry {
namespace matching_detail {

namespace {

/** Components of the projected descriptors in the key. */
constexpr Eigen::Index kDescriptorComponents = 3;

/** How far (in units of the tolerances) a true match's invariants may move: the fitted
  * transform spreads its error over both ends, and the edge direction errs as well. */
constexpr float kAngleSlack = 2.0f;

} // namespace

EdgeIndex::EdgeIndex (const FeatureGraph& graph, const std::vector<char>& has_descriptor,
                      const Tolerances& tolerances)
  : graph_ (graph)
{
  // PCA of the descriptors: the projection onto the first components is a contraction, so
  // descriptors within tolerance stay within tolerance in the key.
  std::vector<int> described;
  for (std::size_t i = 0; i < graph.numNodes (); ++i)
    if (has_descriptor[i])
      described.push_back (static_cast<int> (i));
  const Eigen::Index length =
      described.empty () ? 0 : static_cast<Eigen::Index> (graph.node (static_cast<std::size_t> (described[0])).descriptor.size ());
  const Eigen::Index components = std::min (kDescriptorComponents, length);
  mean_ = Eigen::VectorXf::Zero (length);
  projection_ = Eigen::MatrixXf::Zero (components, length);
  if (components > 0) {
    Eigen::MatrixXd covariance = Eigen::MatrixXd::Zero (length, length);
    Eigen::VectorXd mean = Eigen::VectorXd::Zero (length);
    for (const int i : described)
      mean += Eigen::Map<const Eigen::VectorXf> (graph.node (static_cast<std::size_t> (i)).descriptor.data (), length).cast<double> ();
    mean /= static_cast<double> (described.size ());
    for (const int i : described) {
      const Eigen::VectorXd d =
          Eigen::Map<const Eigen::VectorXf> (graph.node (static_cast<std::size_t> (i)).descriptor.data (), length).cast<double> () - mean;
      covariance.noalias () += d * d.transpose ();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver (covariance);
    for (Eigen::Index c = 0; c < components; ++c)
      projection_.row (c) = solver.eigenvectors ().col (length - 1 - c).transpose ().cast<float> ();
    mean_ = mean.cast<float> ();
  }

  median_scale_ = std::max (graph.medianScale (), 1e-12f);
  length_unit_ = static_cast<float> (tolerances.position * tolerances.epsilon) * median_scale_;
  angle_unit_ = static_cast<float> (tolerances.normal * tolerances.epsilon);
  descriptor_unit_ = static_cast<float> (tolerances.descriptor * tolerances.epsilon);
  dimension_ = 5 + 2 * static_cast<std::size_t> (components);

  // Each node's projected descriptor, once (the keys of its ~2k directed edges share it).
  projected_.assign (graph.numNodes () * static_cast<std::size_t> (components), 0.0f);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t k = 0; k < static_cast<std::ptrdiff_t> (described.size ()); ++k) {
    const FeatureNode& node = graph.node (static_cast<std::size_t> (described[static_cast<std::size_t> (k)]));
    const Eigen::VectorXf q =
        projection_ * (Eigen::Map<const Eigen::VectorXf> (node.descriptor.data (), length) - mean_) / descriptor_unit_;
    std::copy (q.data (), q.data () + components,
               projected_.data () + static_cast<std::size_t> (described[static_cast<std::size_t> (k)]) * static_cast<std::size_t> (components));
  }

  for (const auto& [a, b] : graph.edges ())
    if (has_descriptor[static_cast<std::size_t> (a)] && has_descriptor[static_cast<std::size_t> (b)]) {
      entries_.emplace_back (a, b);
      entries_.emplace_back (b, a);
    }
  std::vector<float> keys (entries_.size () * dimension_);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t e = 0; e < static_cast<std::ptrdiff_t> (entries_.size ()); ++e)
    key (entries_[static_cast<std::size_t> (e)].first, entries_[static_cast<std::size_t> (e)].second, false,
         keys.data () + static_cast<std::size_t> (e) * dimension_);
  tree_.reset (new VectorKdTree (std::move (keys), dimension_));
}

EdgeIndex::~EdgeIndex () = default;

void
EdgeIndex::key (int a, int b, bool mirrored, float* out) const
{
  const FeatureNode& na = graph_.node (static_cast<std::size_t> (a));
  const FeatureNode& nb = graph_.node (static_cast<std::size_t> (b));
  const Eigen::Vector3f d = nb.position - na.position;
  const float length = d.norm ();
  const Eigen::Vector3f u = length > 0.0f ? Eigen::Vector3f (d / length) : Eigen::Vector3f::UnitX ();
  const float ca = na.normal.dot (u);
  const float cb = nb.normal.dot (u);
  const Eigen::Vector3f pa = na.normal - ca * u;
  const Eigen::Vector3f pb = nb.normal - cb * u;
  // The dihedral angle between the normals around the edge, as a 2D vector scaled by the
  // projections' lengths (continuous where a normal is parallel to the edge); a mirror
  // flips its second component.
  const float dihedral_cos = pa.dot (pb);
  const float dihedral_sin = (mirrored ? -1.0f : 1.0f) * pa.cross (pb).dot (u);
  out[0] = length / length_unit_;
  out[1] = ca / (kAngleSlack * angle_unit_);
  out[2] = cb / (kAngleSlack * angle_unit_);
  out[3] = dihedral_cos / (kAngleSlack * angle_unit_);
  out[4] = dihedral_sin / (kAngleSlack * angle_unit_);
  const std::size_t components = static_cast<std::size_t> (projection_.rows ());
  const float* qa = projected_.data () + static_cast<std::size_t> (a) * components;
  const float* qb = projected_.data () + static_cast<std::size_t> (b) * components;
  for (std::size_t c = 0; c < components; ++c) {
    out[5 + c] = qa[c];
    out[5 + components + c] = qb[c];
  }
}

bool
EdgeIndex::inBox (std::size_t e, const float* query, float length_bound) const
{
  const float* entry = tree_->row (e);
  if (std::abs (entry[0] - query[0]) > length_bound)
    return false;
  for (std::size_t c = 1; c < dimension_; ++c)
    if (std::abs (entry[c] - query[c]) > 1.0f)
      return false;
  return true;
}

void
EdgeIndex::candidates (int a, int b, bool mirrored, std::vector<std::pair<int, int>>& found) const
{
  found.clear ();
  std::vector<float> query (dimension_), half_width (dimension_, 1.0f);
  thread_local std::vector<std::uint32_t> inside;
  // Every component is scaled so that a true match moves it by at most 1 (the length by the
  // edge's own scale relative to the median one).
  const float scale = 0.5f * (graph_.node (static_cast<std::size_t> (a)).scale +
                              graph_.node (static_cast<std::size_t> (b)).scale) / median_scale_;
  for (int pass = 0; pass < (mirrored ? 2 : 1); ++pass) {
    key (a, b, pass == 1, query.data ());
    half_width[0] = scale;
    tree_->boxSearch (query.data (), half_width.data (), inside);
    for (const std::uint32_t e : inside)
      found.push_back (entries_[e]);
  }
  if (mirrored) { // both passes may find an edge
    std::sort (found.begin (), found.end ());
    found.erase (std::unique (found.begin (), found.end ()), found.end ());
  }
}

void
EdgeIndex::nearest (int a, int b, bool mirrored, std::size_t k,
                    std::vector<std::pair<int, int>>& found) const
{
  found.clear ();
  std::vector<float> query (dimension_);
  thread_local std::vector<VectorKdTree::Match> matches;
  const float scale = 0.5f * (graph_.node (static_cast<std::size_t> (a)).scale +
                              graph_.node (static_cast<std::size_t> (b)).scale) / median_scale_;
  for (int pass = 0; pass < (mirrored ? 2 : 1); ++pass) {
    key (a, b, pass == 1, query.data ());
    tree_->nearestKSearch (query.data (), k, matches);
    for (const VectorKdTree::Match& match : matches)
      if (inBox (match.first, query.data (), scale))
        found.push_back (entries_[match.first]);
  }
  if (mirrored) { // both passes may find an edge
    std::sort (found.begin (), found.end ());
    found.erase (std::unique (found.begin (), found.end ()), found.end ());
  }
}

} // namespace matching_detail
} // namespace pcl_symmetry
