#include "fleet/planning/grid_graph.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <random>
#include <vector>

#include "fleet/planning/grid_planner.hpp"
#include "support/reference_dijkstra.hpp"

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

TEST(GridGraph, ACopySharesItsArraysUntilOneSideChanges) {
  // robots' graphs are copies of one prior graph: a change to one must not reach the others
  GridWeights w;
  w.obstacle = 1.0;
  w.obstacleRadius = 2.5;
  const GridGraph prior(openGrid(9, 9), {}, 1.0, w);
  GridGraph mine = prior;
  GridGraph theirs = prior;
  const Cell c{4, 4};
  mine.setBlocked(std::span(&c, 1), true);
  mine.setExtraCost(std::span(&c, 1), 5.0);
  EXPECT_TRUE(mine.isBlocked(c));
  EXPECT_FALSE(prior.isBlocked(c));
  EXPECT_FALSE(theirs.isBlocked(c));
  EXPECT_GT(mine.clearancePenalty({6, 4}), 0.0);
  EXPECT_EQ(prior.clearancePenalty({6, 4}), 0.0);
  EXPECT_EQ(theirs.extraCost(c), 0.0);
  EXPECT_EQ(mine.extraCost(c), 5.0);
  // the other copy changes independently, and the prior stays as it was
  const Cell d{1, 1};
  theirs.setBlocked(std::span(&d, 1), true);
  EXPECT_FALSE(mine.isBlocked(d));
  EXPECT_FALSE(prior.isBlocked(d));
  EXPECT_EQ(prior.cost(prior.stateOf({3, 4}), prior.stateOf(c)), 1.0);
}

// ---- terrain.max_slope ------------------------------------------------------------------------

TEST(GridGraph, MaxSlopeMakesArcsInfiniteExactlyAboveTheThreshold) {
  GridWeights w;
  w.maxSlope = 0.5;
  // along x: rises of 0.5 (exactly the limit), 0.25 and 0.5 + 1e-9 (just above) per metre
  Grid<double> elevation(4, 2, 0.0);
  elevation.at(1, 0) = 0.5;
  elevation.at(2, 0) = 0.75;
  elevation.at(3, 0) = 1.25 + 1e-9;
  const GridGraph g(openGrid(4, 2), elevation, 1.0, w);  // slope weight 0: only the limit
  EXPECT_DOUBLE_EQ(g.cost(g.stateOf({0, 0}), g.stateOf({1, 0})), 1.0);
  EXPECT_DOUBLE_EQ(g.cost(g.stateOf({1, 0}), g.stateOf({2, 0})), 1.0);
  EXPECT_EQ(g.cost(g.stateOf({2, 0}), g.stateOf({3, 0})), GridGraph::kInfinity);
  EXPECT_EQ(g.cost(g.stateOf({3, 0}), g.stateOf({2, 0})), GridGraph::kInfinity);  // downhill too
  // the diagonal (0,1) -> (1,0) rises 0.5 over sqrt2: allowed; (1,1) -> (3,0) is no arc
  EXPECT_DOUBLE_EQ(g.cost(g.stateOf({0, 1}), g.stateOf({1, 0})), std::sqrt(2.0));
  // (2,1) -> (3,0): 1.25 over sqrt2 = 0.88 > 0.5
  EXPECT_EQ(g.cost(g.stateOf({2, 1}), g.stateOf({3, 0})), GridGraph::kInfinity);
  g.forEachPredecessor(g.stateOf({3, 0}), [&](GridGraph::State p, double c) {
    EXPECT_EQ(g.cost(p, g.stateOf({3, 0})), c);
  });
}

TEST(GridGraph, MaxSlopeScalesWithCellSizeAndKeepsTheSlopeTerm) {
  GridWeights w;
  w.slope = 2.0;
  w.maxSlope = 1.0;
  Grid<double> elevation(3, 1, 0.0);
  elevation.at(1, 0) = 0.5;  // 0.5 m over 0.5 m: slope 1, allowed
  elevation.at(2, 0) = 1.5;  // 1 m over 0.5 m: slope 2, forbidden
  const GridGraph g(openGrid(3, 1), elevation, 0.5, w);
  EXPECT_DOUBLE_EQ(g.cost(g.stateOf({0, 0}), g.stateOf({1, 0})), 3.0);
  EXPECT_EQ(g.cost(g.stateOf({1, 0}), g.stateOf({2, 0})), GridGraph::kInfinity);
}

// A forward Dijkstra written from the spec (no turning, no clearance): arc cost
// length * (distance + slope weight * slope), and no arc where slope > max_slope.
double referenceCostWithMaxSlope(const Grid<std::uint8_t>& blocked, const Grid<double>& elevation,
                                 double cellSize, const GridWeights& w, Cell start, Cell goal) {
  const double inf = std::numeric_limits<double>::infinity();
  const int width = blocked.width();
  auto free = [&](int x, int y) { return blocked.contains({x, y}) && blocked.at(x, y) == 0; };
  std::vector<double> dist(blocked.size(), inf);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  dist[static_cast<std::size_t>(start.y * width + start.x)] = 0;
  queue.emplace(0.0, start.y * width + start.x);
  while (!queue.empty()) {
    const auto [d, i] = queue.top();
    queue.pop();
    if (d > dist[static_cast<std::size_t>(i)]) continue;
    const int x = i % width;
    const int y = i / width;
    if (x == goal.x && y == goal.y) return d;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if ((dx == 0 && dy == 0) || !free(x + dx, y + dy)) continue;
        if (dx != 0 && dy != 0 && (!free(x + dx, y) || !free(x, y + dy))) continue;
        const double length = std::hypot(dx, dy);
        const double slope =
            std::abs(elevation.at(x + dx, y + dy) - elevation.at(x, y)) / (length * cellSize);
        if (slope > w.maxSlope) continue;
        const double c = d + length * (w.distance + w.slope * slope);
        const int j = (y + dy) * width + x + dx;
        if (c < dist[static_cast<std::size_t>(j)]) {
          dist[static_cast<std::size_t>(j)] = c;
          queue.emplace(c, j);
        }
      }
  }
  return inf;
}

TEST(GridGraph, PlannerWithMaxSlopeAgreesWithAnIndependentDijkstra) {
  int unreachable = 0;
  int changedByLimit = 0;
  for (std::uint32_t seed = 1; seed <= 16; ++seed) {
    std::mt19937 rng(seed * 104729u);
    const int w = 10 + static_cast<int>(rng() % 15);
    const int h = 10 + static_cast<int>(rng() % 15);
    Grid<std::uint8_t> blocked(w, h, 0);
    for (std::size_t i = 0; i < blocked.size(); ++i) blocked[i] = rng() % 10 == 0 ? 1 : 0;
    Grid<double> elevation(w, h, 0.0);
    for (std::size_t i = 0; i < elevation.size(); ++i) elevation[i] = (rng() % 100) / 100.0;
    const Cell start{0, 0};
    const Cell goal{w - 1, h - 1};
    blocked.at(0, 0) = 0;
    blocked.at(w - 1, h - 1) = 0;
    GridWeights weights;
    weights.slope = (seed % 2) ? 1.5 : 0.0;
    weights.maxSlope = 0.4;
    const double expected =
        referenceCostWithMaxSlope(blocked, elevation, 1.0, weights, start, goal);
    GridPlanner planner(GridGraph(blocked, elevation, 1.0, weights), goal);
    const GridPlan plan = planner.plan(start);
    SCOPED_TRACE("seed " + std::to_string(seed));
    GridWeights unlimited = weights;
    unlimited.maxSlope = std::numeric_limits<double>::infinity();
    const double free = testing::referenceCost(blocked, elevation, 1.0, unlimited, start, goal);
    if (std::isinf(expected)) {
      ++unreachable;
      EXPECT_EQ(plan.status, PlanStatus::NoPath);
      continue;
    }
    ASSERT_EQ(plan.status, PlanStatus::Found);
    EXPECT_NEAR(plan.cost, expected, 1e-9);
    if (expected > free + 1e-9) ++changedByLimit;
    for (std::size_t i = 1; i < plan.path.size(); ++i) {
      const Cell a = plan.path[i - 1];
      const Cell b = plan.path[i];
      const double run = std::hypot(b.x - a.x, b.y - a.y);
      EXPECT_LE(std::abs(elevation.at(b.x, b.y) - elevation.at(a.x, a.y)) / run, 0.4);
    }
  }
  // the cases must exercise the limit: some paths get longer, not everything is cut off
  EXPECT_GT(changedByLimit, 3) << unreachable << " unreachable";
  EXPECT_LT(unreachable, 12) << changedByLimit << " changed";
}

TEST(GridGraph, WithoutMaxSlopeThePlannerMatchesTheSharedReference) {
  Grid<double> elevation(6, 6, 0.0);
  for (int y = 0; y < 6; ++y)
    for (int x = 0; x < 6; ++x) elevation.at(x, y) = (x * 7 + y * 3) % 5 * 0.4;
  GridWeights weights;
  weights.slope = 1.0;
  weights.maxSlope = 100.0;  // far above every slope: same costs as no limit
  GridPlanner planner(GridGraph(openGrid(6, 6), elevation, 1.0, weights), {5, 5});
  const double expected =
      testing::referenceCost(openGrid(6, 6), elevation, 1.0, weights, {0, 0}, {5, 5});
  EXPECT_NEAR(planner.plan({0, 0}).cost, expected, 1e-9);
}

}  // namespace
}  // namespace fleet
