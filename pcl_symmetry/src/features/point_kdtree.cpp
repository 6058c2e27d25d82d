#include <pcl_symmetry/features/point_kdtree.h>

#include <nanoflann.hpp>

#include <algorithm>

namespace pcl_symmetry {

namespace {

/** nanoflann's dataset interface over a vector of points. */
struct VectorAdaptor
{
  const std::vector<Eigen::Vector3f>* points = nullptr;

  std::size_t
  kdtree_get_point_count () const
  {
    return points->size ();
  }
  float
  kdtree_get_pt (std::size_t i, std::size_t dim) const
  {
    return (*points)[i][static_cast<Eigen::Index> (dim)];
  }
  template <class Box>
  bool
  kdtree_get_bbox (Box&) const
  {
    return false;
  }
};

using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, VectorAdaptor>,
                                                 VectorAdaptor, 3, std::uint32_t>;

bool
matchLess (const PointKdTree::Match& a, const PointKdTree::Match& b)
{
  return a.second < b.second || (a.second == b.second && a.first < b.first);
}

} // namespace

struct PointKdTree::Impl
{
  std::vector<Eigen::Vector3f> points;
  VectorAdaptor adaptor;
  std::unique_ptr<Tree> tree;
};

PointKdTree::PointKdTree () : PointKdTree (std::vector<Eigen::Vector3f> ()) {}

PointKdTree::PointKdTree (std::vector<Eigen::Vector3f> points) : impl_ (new Impl)
{
  impl_->points = std::move (points);
  impl_->adaptor.points = &impl_->points;
  impl_->tree.reset (
      new Tree (3, impl_->adaptor, nanoflann::KDTreeSingleIndexAdaptorParams (16)));
}

PointKdTree::~PointKdTree () = default;
PointKdTree::PointKdTree (PointKdTree&&) noexcept = default;
PointKdTree&
PointKdTree::operator= (PointKdTree&&) noexcept = default;

const std::vector<Eigen::Vector3f>&
PointKdTree::points () const
{
  return impl_->points;
}

std::size_t
PointKdTree::size () const
{
  return impl_->points.size ();
}

std::size_t
PointKdTree::radiusSearch (const Eigen::Vector3f& query, float radius,
                           std::vector<Match>& found) const
{
  found.clear ();
  if (impl_->points.empty ())
    return 0;
  nanoflann::RadiusResultSet<float, std::uint32_t> result (radius * radius, found);
  impl_->tree->findNeighbors (result, query.data (), nanoflann::SearchParams (32, 0.0f, false));
  return found.size ();
}

std::size_t
PointKdTree::nearestKSearch (const Eigen::Vector3f& query, std::size_t k,
                             std::vector<Match>& found) const
{
  found.clear ();
  k = std::min (k, impl_->points.size ());
  if (k == 0)
    return 0;
  std::vector<std::uint32_t> indices (k);
  std::vector<float> distances (k);
  k = impl_->tree->knnSearch (query.data (), k, indices.data (), distances.data ());
  found.resize (k);
  for (std::size_t i = 0; i < k; ++i)
    found[i] = Match (indices[i], distances[i]);
  std::sort (found.begin (), found.end (), matchLess);
  return k;
}

} // namespace pcl_symmetry
