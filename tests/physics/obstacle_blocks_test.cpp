#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "fleet/physics/physics_world.hpp"
#include "fleet/world/movingai.hpp"

namespace fleet {
namespace {

// Checks that the blocks cover exactly the blocked cells, once each, in row-major order.
void expectExactCover(const Grid<std::uint8_t>& blocked, const std::vector<ObstacleBlock>& blocks) {
  Grid<int> count(blocked.width(), blocked.height(), 0);
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    const ObstacleBlock& b = blocks[i];
    ASSERT_LE(b.lo.x, b.hi.x);
    ASSERT_LE(b.lo.y, b.hi.y);
    ASSERT_TRUE(blocked.contains(b.lo));
    ASSERT_TRUE(blocked.contains(b.hi));
    if (i > 0) {
      EXPECT_TRUE(blocks[i - 1].lo < b.lo) << "blocks are not row-major at " << i;
    }
    for (int y = b.lo.y; y <= b.hi.y; ++y)
      for (int x = b.lo.x; x <= b.hi.x; ++x) ++count.at(x, y);
  }
  for (int y = 0; y < blocked.height(); ++y)
    for (int x = 0; x < blocked.width(); ++x)
      ASSERT_EQ(count.at(x, y), blocked.at(x, y) != 0 ? 1 : 0) << "cell " << x << "," << y;
}

bool sameBlocks(const std::vector<ObstacleBlock>& a, const std::vector<ObstacleBlock>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!(a[i].lo == b[i].lo && a[i].hi == b[i].hi && a[i].source == b[i].source &&
          a[i].eventIndex == b[i].eventIndex))
      return false;
  return true;
}

TEST(MergeIntoBlocks, EmptyGridGivesNoBlocks) {
  EXPECT_TRUE(mergeIntoBlocks(Grid<std::uint8_t>(5, 4, 0), 0).empty());
  EXPECT_TRUE(mergeIntoBlocks(Grid<std::uint8_t>(), 0).empty());
}

TEST(MergeIntoBlocks, RectangleIsOneBlockWithSourceAndEvent) {
  Grid<std::uint8_t> g(10, 8, 0);
  for (int y = 2; y <= 5; ++y)
    for (int x = 3; x <= 7; ++x) g.at(x, y) = 1;
  const auto blocks = mergeIntoBlocks(g, 2, 4);
  ASSERT_EQ(blocks.size(), 1u);
  EXPECT_EQ(blocks[0].lo, (Cell{3, 2}));
  EXPECT_EQ(blocks[0].hi, (Cell{7, 5}));
  EXPECT_EQ(blocks[0].source, 2);
  EXPECT_EQ(blocks[0].eventIndex, 4);
}

TEST(MergeIntoBlocks, RunsAreMaximalThenGrownUpward) {
  // Row 0: ###.  Row 1: ###.  Row 2: .##.  -> [0..2]x[0..1], then [1..2]x[2].
  Grid<std::uint8_t> g(4, 3, 0);
  for (int x = 0; x <= 2; ++x) g.at(x, 0) = g.at(x, 1) = 1;
  g.at(1, 2) = g.at(2, 2) = 1;
  const auto blocks = mergeIntoBlocks(g, 0);
  ASSERT_EQ(blocks.size(), 2u);
  EXPECT_EQ(blocks[0].lo, (Cell{0, 0}));
  EXPECT_EQ(blocks[0].hi, (Cell{2, 1}));
  EXPECT_EQ(blocks[1].lo, (Cell{1, 2}));
  EXPECT_EQ(blocks[1].hi, (Cell{2, 2}));
  expectExactCover(g, blocks);
}

TEST(MergeIntoBlocks, RandomGridsAreCoveredExactlyAndDeterministically) {
  std::mt19937 rng(12345);
  for (int trial = 0; trial < 40; ++trial) {
    const int w = 1 + static_cast<int>(rng() % 40);
    const int h = 1 + static_cast<int>(rng() % 40);
    const double density = static_cast<double>(trial % 10) / 9.0;
    std::bernoulli_distribution blockedDist(density);
    Grid<std::uint8_t> g(w, h, 0);
    for (std::size_t i = 0; i < g.size(); ++i) g[i] = blockedDist(rng) ? 1 : 0;
    const auto blocks = mergeIntoBlocks(g, 0);
    SCOPED_TRACE("trial " + std::to_string(trial));
    expectExactCover(g, blocks);
    EXPECT_TRUE(sameBlocks(blocks, mergeIntoBlocks(g, 0)));
  }
}

TEST(MergeIntoBlocks, BerlinStaysFarBelowTheCellCount) {
  const MovingAiMap map = loadMovingAiMap(FLEET_TEST_DATA_DIR "/movingai/Berlin_1_256.map");
  std::size_t cells = 0;
  for (const auto v : map.blocked.data()) cells += v != 0 ? 1 : 0;
  const auto blocks = mergeIntoBlocks(map.blocked, 0);
  expectExactCover(map.blocked, blocks);
  std::cout << "[ Berlin_1_256 ] " << cells << " blocked cells -> " << blocks.size() << " blocks\n";
  EXPECT_GT(cells, 15000u);
  EXPECT_LT(blocks.size(), 3000u);
}

}  // namespace
}  // namespace fleet
