// The matcher's private kd-tree over float vectors (src/matching/vector_kdtree.h): its box
// and k-nearest queries against brute force, in the dimension of the edge index (11).
#include "vector_kdtree.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

using pcl_symmetry::matching_detail::VectorKdTree;

namespace {

constexpr std::size_t kDimension = 11;

std::vector<float>
randomRows (std::size_t rows, std::uint32_t seed)
{
  std::mt19937 rng (seed);
  std::normal_distribution<float> value (0.0f, 2.0f);
  std::vector<float> data (rows * kDimension);
  for (float& v : data)
    v = value (rng);
  // Repeated values in one component and repeated rows, as quantised keys have.
  for (std::size_t r = 0; r < rows; r += 5)
    data[r * kDimension + 3] = 0.5f;
  for (std::size_t r = 0; r + 1 < rows; r += 97)
    std::copy_n (data.begin () + static_cast<std::ptrdiff_t> (r * kDimension), kDimension,
                 data.begin () + static_cast<std::ptrdiff_t> ((r + 1) * kDimension));
  return data;
}

float
squaredDistance (const float* a, const float* b)
{
  float sum = 0.0f;
  for (std::size_t c = 0; c < kDimension; ++c)
    sum += (a[c] - b[c]) * (a[c] - b[c]);
  return sum;
}

} // namespace

TEST (VectorKdTree, BoxSearchFindsExactlyTheRowsInTheBox)
{
  const std::vector<float> data = randomRows (20000, 1);
  const VectorKdTree tree (data, kDimension);
  std::mt19937 rng (2);
  std::uniform_int_distribution<std::size_t> pick (0, 19999);
  std::uniform_real_distribution<float> width (0.5f, 3.0f);
  std::vector<std::uint32_t> found;
  for (int query = 0; query < 200; ++query) {
    const float* centre = data.data () + pick (rng) * kDimension;
    std::vector<float> half_width (kDimension);
    for (float& w : half_width)
      w = width (rng);
    tree.boxSearch (centre, half_width.data (), found);
    std::vector<std::uint32_t> expected;
    for (std::uint32_t r = 0; r < 20000; ++r) {
      bool inside = true;
      for (std::size_t c = 0; c < kDimension && inside; ++c)
        inside = std::abs (data[r * kDimension + c] - centre[c]) <= half_width[c];
      if (inside)
        expected.push_back (r);
    }
    std::vector<std::uint32_t> sorted = found;
    std::sort (sorted.begin (), sorted.end ());
    EXPECT_EQ (sorted.size (), found.size ());
    EXPECT_TRUE (std::adjacent_find (sorted.begin (), sorted.end ()) == sorted.end ()) << "no row twice";
    EXPECT_EQ (sorted, expected) << "query " << query;
    EXPECT_FALSE (expected.empty ()) << "the centre is a row";
  }
  // A zero-width box around a repeated row finds both copies.
  const std::vector<float> zero (kDimension, 0.0f);
  tree.boxSearch (data.data (), zero.data (), found);
  std::sort (found.begin (), found.end ());
  EXPECT_EQ (found, (std::vector<std::uint32_t>{0, 1}));
}

TEST (VectorKdTree, NearestSearchAgreesWithBruteForce)
{
  const std::vector<float> data = randomRows (5000, 3);
  const VectorKdTree tree (data, kDimension);
  std::vector<VectorKdTree::Match> found;
  for (std::size_t q = 0; q < 5000; q += 50) {
    const float* query = data.data () + q * kDimension;
    std::vector<std::pair<float, std::uint32_t>> all;
    for (std::uint32_t r = 0; r < 5000; ++r)
      all.emplace_back (squaredDistance (query, data.data () + r * kDimension), r);
    std::sort (all.begin (), all.end ());

    tree.nearestKSearch (query, 10, found);
    ASSERT_EQ (found.size (), 10u);
    for (std::size_t k = 0; k < 10; ++k)
      EXPECT_NEAR (found[k].second, all[k].first, 1e-4f * (1.0f + all[k].first)) << "query " << q << ", rank " << k;
  }
}

TEST (VectorKdTree, EmptyTreeFindsNothing)
{
  const VectorKdTree tree (std::vector<float> (), kDimension);
  EXPECT_EQ (tree.rows (), 0u);
  const std::vector<float> query (kDimension, 0.0f), width (kDimension, 1.0f);
  std::vector<std::uint32_t> box;
  tree.boxSearch (query.data (), width.data (), box);
  EXPECT_TRUE (box.empty ());
  std::vector<VectorKdTree::Match> found;
  tree.nearestKSearch (query.data (), 3, found);
  EXPECT_TRUE (found.empty ());
}
