#include "transfer_lib/broadphase/broad_phase.hpp"
#include "transfer_lib/mesh/tests/test_meshes.hpp"

#include <gtest/gtest.h>
#include <random>

using namespace fsci::transfer;

namespace
{
  BoxSet
  random_boxes(int dim, int n, double largest_side, unsigned seed)
  {
    std::mt19937                           generator(seed);
    std::uniform_real_distribution<double> corner(0.0, 1.0);
    std::uniform_real_distribution<double> side(0.0, largest_side);
    BoxSet                                 boxes;
    boxes.dim = dim;
    for (int b = 0; b < n; ++b)
      for (int d = 0; d < dim; ++d)
        {
          const double lower = corner(generator);
          boxes.lower.push_back(lower);
          boxes.upper.push_back(lower + side(generator));
        }
    // Boxes are stored dimension-interleaved per box.
    return boxes;
  }

  // The oracle: all pairs of closed boxes that overlap, by brute force.
  std::vector<CandidatePair>
  brute_force(const BoxSet &targets, const BoxSet &sources)
  {
    std::vector<CandidatePair> pairs;
    for (Index t = 0; t < targets.size(); ++t)
      for (Index s = 0; s < sources.size(); ++s)
        {
          bool overlap = true;
          for (int d = 0; d < targets.dim; ++d)
            overlap = overlap &&
                      targets.lower[t * targets.dim + d] <=
                        sources.upper[s * sources.dim + d] &&
                      sources.lower[s * sources.dim + d] <=
                        targets.upper[t * targets.dim + d];
          if (overlap)
            pairs.push_back({t, s});
        }
    return pairs;
  }

  void
  expect_same_pairs(const std::vector<CandidatePair> &a,
                    const std::vector<CandidatePair> &b)
  {
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i)
      {
        EXPECT_EQ(a[i].target, b[i].target) << i;
        EXPECT_EQ(a[i].source, b[i].source) << i;
      }
  }
} // namespace

TEST(BroadPhase, MatchesBruteForceInTwoAndThreeDimensions)
{
  for (int dim : {2, 3})
    {
      const BoxSet targets  = random_boxes(dim, 700, 0.08, 1 + dim);
      const BoxSet sources  = random_boxes(dim, 900, 0.08, 11 + dim);
      const auto   expected = brute_force(targets, sources);
      EXPECT_GT(expected.size(), 100u);
      for (int threads : {1, 2, 3})
        expect_same_pairs(overlapping_boxes(targets, sources, threads),
                          expected);
    }
}

TEST(BroadPhase, ReportsBoxesThatOnlyTouch)
{
  // Two unit squares sharing the edge x = 1 and one at a corner.
  BoxSet     targets{2, {0, 0}, {1, 1}};
  BoxSet     sources{2, {1, 0, 1, 1, 1.5, 0}, {2, 1, 2, 2, 2, 1}};
  const auto pairs = overlapping_boxes(targets, sources, 2);
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_EQ(pairs[0].source, 0);
  EXPECT_EQ(pairs[1].source, 1);
}

TEST(BroadPhase, BoundingBoxesOfMeshesAreEnlarged)
{
  const auto mesh  = fsci::transfer::testing::tensor_grid(3, {2, 1, 1});
  const auto boxes = bounding_boxes(mesh, 1e-3, 2);
  ASSERT_EQ(boxes.size(), 2);
  // Cell 1 spans [0.5, 1] x [0, 1] x [0, 1]; largest extent 1.
  EXPECT_DOUBLE_EQ(boxes.lower[3], 0.5 - 1e-3);
  EXPECT_DOUBLE_EQ(boxes.upper[3], 1.0 + 1e-3);
  EXPECT_DOUBLE_EQ(boxes.lower[5], -1e-3);
  const auto polyhedral = bounding_boxes(to_polyhedral(mesh), 1e-3, 1);
  EXPECT_EQ(polyhedral.lower, boxes.lower);
  EXPECT_EQ(polyhedral.upper, boxes.upper);

  const auto fine = fsci::transfer::testing::simplex_grid(3, {4, 4, 4});
  const auto pairs =
    overlapping_boxes(polyhedral, bounding_boxes(fine, 1e-8, 2), 2);
  // Every tetrahedron of the fine grid lies in one of the two halves or
  // touches the plane x = 0.5: those of the layer next to it meet both.
  std::vector<int> hits(fine.n_cells(), 0);
  for (const auto &pair : pairs)
    ++hits[pair.source];
  int both = 0;
  for (int h : hits)
    {
      EXPECT_GE(h, 1);
      both += h == 2;
    }
  EXPECT_EQ(both, 2 * 4 * 4 * 6); // two layers of 16 cubes of 6 tets
}

TEST(BroadPhase, RejectsMixedDimensions)
{
  BoxSet two{2, {0, 0}, {1, 1}};
  BoxSet three{3, {0, 0, 0}, {1, 1, 1}};
  EXPECT_THROW(overlapping_boxes(two, three, 1), InputError);
  EXPECT_TRUE(overlapping_boxes(two, BoxSet{2, {}, {}}, 1).empty());
}
