#include "vector_kdtree.h"

#include <nanoflann.hpp>

#include <algorithm>
#include <cmath>

namespace pcl_symmetry {
namespace matching_detail {

namespace {

struct FlatAdaptor
{
  const std::vector<float>* data = nullptr;
  std::size_t dimension = 1;

  std::size_t
  kdtree_get_point_count () const
  {
    return data->size () / dimension;
  }
  float
  kdtree_get_pt (std::size_t i, std::size_t dim) const
  {
    return (*data)[i * dimension + dim];
  }
  template <class Box>
  bool
  kdtree_get_bbox (Box&) const
  {
    return false;
  }
};

using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, FlatAdaptor>,
                                                 FlatAdaptor, -1, std::uint32_t>;

using Node = Tree::Node;

/** The rows under \a node inside the box. nanoflann's inner nodes keep, for their split
  * dimension, the largest value on the first side (divlow) and the smallest on the second
  * (divhigh), so a side is skipped when the box ends before it. The skip tests the same
  * rounded difference as the row test, and rounding is monotonic: no row the row test would
  * accept is skipped. */
void
collectInBox (const Tree& tree, const FlatAdaptor& data, const Node* node, const float* centre,
              const float* half_width, std::vector<std::uint32_t>& found)
{
  if (!node->child1 && !node->child2) {
    for (auto i = node->node_type.lr.left; i < node->node_type.lr.right; ++i) {
      const std::uint32_t index = tree.vAcc[i];
      const float* row = data.data->data () + static_cast<std::size_t> (index) * data.dimension;
      bool inside = true;
      for (std::size_t c = 0; c < data.dimension && inside; ++c)
        inside = std::abs (row[c] - centre[c]) <= half_width[c];
      if (inside)
        found.push_back (index);
    }
    return;
  }
  const auto split = node->node_type.sub.divfeat;
  if (centre[split] - node->node_type.sub.divlow <= half_width[split])
    collectInBox (tree, data, node->child1, centre, half_width, found);
  if (node->node_type.sub.divhigh - centre[split] <= half_width[split])
    collectInBox (tree, data, node->child2, centre, half_width, found);
}

} // namespace

struct VectorKdTree::Impl
{
  std::vector<float> data;
  FlatAdaptor adaptor;
  std::unique_ptr<Tree> tree;
};

VectorKdTree::VectorKdTree (std::vector<float> data, std::size_t dimension) : impl_ (new Impl)
{
  impl_->data = std::move (data);
  impl_->adaptor.data = &impl_->data;
  impl_->adaptor.dimension = std::max<std::size_t> (dimension, 1);
  if (!impl_->data.empty ())
    impl_->tree.reset (new Tree (static_cast<int> (impl_->adaptor.dimension), impl_->adaptor,
                                 nanoflann::KDTreeSingleIndexAdaptorParams (48)));
}

VectorKdTree::~VectorKdTree () = default;

std::size_t
VectorKdTree::rows () const
{
  return impl_->data.size () / impl_->adaptor.dimension;
}

const float*
VectorKdTree::row (std::size_t i) const
{
  return impl_->data.data () + i * impl_->adaptor.dimension;
}

void
VectorKdTree::nearestKSearch (const float* query, std::size_t k, std::vector<Match>& found) const
{
  found.clear ();
  k = std::min (k, rows ());
  if (k == 0 || !impl_->tree)
    return;
  std::vector<std::uint32_t> indices (k);
  std::vector<float> distances (k);
  k = impl_->tree->knnSearch (query, k, indices.data (), distances.data ());
  found.resize (k);
  for (std::size_t i = 0; i < k; ++i)
    found[i] = Match (indices[i], distances[i]);
  std::sort (found.begin (), found.end (), [] (const Match& a, const Match& b) {
    return a.second < b.second || (a.second == b.second && a.first < b.first);
  });
}

void
VectorKdTree::boxSearch (const float* centre, const float* half_width, std::vector<std::uint32_t>& found) const
{
  found.clear ();
  if (impl_->tree && impl_->tree->root_node)
    collectInBox (*impl_->tree, impl_->adaptor, impl_->tree->root_node, centre, half_width, found);
}

} // namespace matching_detail
} // namespace pcl_symmetry
