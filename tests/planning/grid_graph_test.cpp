#include "fleet/planning/grid_graph.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace fleet {
namespace {

Grid<std::uint8_t> openGrid(int w, int h) {
  return Grid<std::uint8_t>(w, h, 0);
}

TEST(GridGraph, EightNeighboursInsideAndFewerAtTheBorder) {
  const GridGraph g(openGrid(3, 3), {}, 1.0, GridWeights{});
  int inner = 0;
  g.forEachSuccessor(g.stateOf({1, 1}), [&](GridGraph::State, double) { ++inner; });
  int corner = 0;
  g.forEachSuccessor(g.stateOf({0, 0}), [&](GridGraph::State, double) { ++corner; });
  EXPECT_EQ(inner, 8);
  EXPECT_EQ(corner, 3);
}

TEST(GridGraph, StraightAndDiagonalLengths) {
  const GridGraph g(openGrid(3, 3), {}, 1.0, GridWeights{});
  EXPECT_DOUBLE_EQ(g.cost(g.stateOf({0, 0}), g.stateOf({1, 0})), 1.0);
  EXPECT_DOUBLE_EQ(g.cost(g.stateOf({0, 0}), g.stateOf({1, 1})), std::sqrt(2.0));
  EXPECT_EQ(g.cost(g.stateOf({0, 0}), g.stateOf({2, 2})), GridGraph::kInfinity);
}

TEST(GridGraph, NoCornerCutting) {
  auto blocked = openGrid(3, 3);
  blocked.at(1, 0) = 1;  // one orthogonal neighbour of the diagonal (0,0)->(1,1) is blocked
  const GridGraph g(blocked, {}, 1.0, GridWeights{});
  EXPECT_EQ(g.cost(g.stateOf({0, 0}), g.stateOf({1, 1})), GridGraph::kInfinity);
  EXPECT_EQ(g.cost(g.stateOf({1, 1}), g.stateOf({0, 0})), GridGraph::kInfinity);
  EXPECT_EQ(g.cost(g.stateOf({0, 0}), g.stateOf({1, 0})), GridGraph::kInfinity);
  EXPECT_DOUBLE_EQ(g.cost(g.stateOf({0, 0}), g.stateOf({0, 1})), 1.0);
}

TEST(GridGraph, PredecessorsMirrorSuccessors) {
  GridWeights w;
  w.turn = 0.5;
  w.obstacle = 1.0;
  auto blocked = openGrid(5, 4);
  blocked.at(2, 2) = 1;
  const GridGraph g(blocked, {}, 1.0, w);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 5; ++x)
      for (int h = 0; h <= GridGraph::kNoHeading; ++h) {
        const auto s = g.stateOf({x, y}, h);
        g.forEachPredecessor(s, [&](GridGraph::State p, double c) { EXPECT_EQ(g.cost(p, s), c); });
      }
}

TEST(GridGraph, SlopeTermIsRiseOverRun) {
  GridWeights w;
  w.slope = 2.0;
  Grid<double> elevation(2, 2, 0.0);
  elevation.at(1, 0) = 0.5;
  elevation.at(1, 1) = 1.0;
  const GridGraph g(openGrid(2, 2), elevation, 0.5, w);
  // length 1, slope 0.5 / (1 * 0.5) = 1 -> 1 * (1 + 2 * 1) = 3
  EXPECT_DOUBLE_EQ(g.cost(g.stateOf({0, 0}), g.stateOf({1, 0})), 3.0);
  // diagonal: sqrt2 * (1 + 2 * 1 / (sqrt2 * 0.5))
  EXPECT_DOUBLE_EQ(g.cost(g.stateOf({0, 0}), g.stateOf({1, 1})),
                   std::sqrt(2.0) * (1.0 + 2.0 * (1.0 / (std::sqrt(2.0) * 0.5))));
}

TEST(GridGraph, ClearancePenaltyDecaysToZeroAtTheRadius) {
  GridWeights w;
  w.obstacle = 1.0;
  w.obstacleRadius = 3.0;
  auto blocked = openGrid(8, 1);
  blocked.at(0, 0) = 1;
  const GridGraph g(blocked, {}, 1.0, w);
  EXPECT_DOUBLE_EQ(g.clearancePenalty({1, 0}), 1.0 - 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(g.clearancePenalty({2, 0}), 1.0 - 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(g.clearancePenalty({3, 0}), 0.0);
  EXPECT_DOUBLE_EQ(g.cost(g.stateOf({2, 0}), g.stateOf({1, 0})), 1.0 + (1.0 - 1.0 / 3.0));
}

TEST(GridGraph, TurningCostIsPer45Degrees) {
  GridWeights w;
  w.turn = 10.0;
  const GridGraph g(openGrid(3, 3), {}, 1.0, w);
  const auto eastbound = g.stateOf({1, 1}, 0);
  EXPECT_DOUBLE_EQ(g.cost(eastbound, g.stateOf({2, 1}, 0)), 1.0);
  EXPECT_DOUBLE_EQ(g.cost(eastbound, g.stateOf({1, 2}, 2)), 1.0 + 20.0);
  EXPECT_DOUBLE_EQ(g.cost(eastbound, g.stateOf({0, 1}, 4)), 1.0 + 40.0);
  EXPECT_DOUBLE_EQ(g.cost(g.stateOf({1, 1}), g.stateOf({0, 1}, 4)), 1.0);  // no heading yet
}

TEST(GridGraph, SetBlockedReportsTheCellItsNeighboursAndPenaltyChanges) {
  GridWeights w;
  w.obstacle = 1.0;
  w.obstacleRadius = 2.5;
  GridGraph g(openGrid(9, 9), {}, 1.0, w);
  const Cell c{4, 4};
  const auto affected = g.setBlocked(std::span(&c, 1), true);
  EXPECT_TRUE(g.isBlocked(c));
  EXPECT_TRUE(std::binary_search(affected.begin(), affected.end(), g.stateOf(c)));
  EXPECT_TRUE(std::binary_search(affected.begin(), affected.end(), g.stateOf({5, 5})));
  // (6,4) is two cells away: only its clearance penalty changed
  EXPECT_TRUE(std::binary_search(affected.begin(), affected.end(), g.stateOf({6, 4})));
  EXPECT_FALSE(std::binary_search(affected.begin(), affected.end(), g.stateOf({8, 8})));
  EXPECT_GT(g.clearancePenalty({6, 4}), 0.0);
  EXPECT_TRUE(g.setBlocked(std::span(&c, 1), true).empty());  // no change, nothing to do
}

}  // namespace
}  // namespace fleet
