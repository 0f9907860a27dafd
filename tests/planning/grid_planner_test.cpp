#include "fleet/planning/grid_planner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <random>

#include "support/reference_dijkstra.hpp"

namespace fleet {
namespace {

using testing::randomMap;
using testing::referenceCost;

// a path is valid when each step is one of the eight moves, never enters a blocked cell and
// never cuts a corner
void expectValidPath(const GridGraph& g, const std::vector<Cell>& path, Cell from, Cell goal) {
  ASSERT_FALSE(path.empty());
  EXPECT_EQ(path.front(), from);
  EXPECT_EQ(path.back(), goal);
  for (std::size_t i = 0; i < path.size(); ++i) {
    ASSERT_TRUE(g.contains(path[i]));
    EXPECT_FALSE(g.isBlocked(path[i])) << "step " << i;
    if (i == 0) continue;
    const int dx = path[i].x - path[i - 1].x;
    const int dy = path[i].y - path[i - 1].y;
    ASSERT_NE(headingOf(dx, dy), -1) << "step " << i << " is not a unit move";
    if (dx != 0 && dy != 0) {
      EXPECT_FALSE(g.isBlocked({path[i - 1].x + dx, path[i - 1].y})) << "corner cut " << i;
      EXPECT_FALSE(g.isBlocked({path[i - 1].x, path[i - 1].y + dy})) << "corner cut " << i;
    }
  }
}

Cell randomFreeCell(const Grid<std::uint8_t>& blocked, std::mt19937& rng) {
  for (;;) {
    const Cell c{static_cast<int>(rng() % blocked.width()),
                 static_cast<int>(rng() % blocked.height())};
    if (!blocked[c]) return c;
  }
}

struct WeightCase {
  const char* name;
  GridWeights weights;
};

std::vector<WeightCase> weightCases() {
  GridWeights plain;
  GridWeights clearance;
  clearance.obstacle = 1.5;
  clearance.obstacleRadius = 3.0;
  GridWeights slope;
  slope.slope = 4.0;
  GridWeights turn;
  turn.turn = 0.7;
  GridWeights all{1.0, 2.0, 0.8, 2.5, 0.3};
  return {
      {"plain", plain}, {"clearance", clearance}, {"slope", slope}, {"turn", turn}, {"all", all}};
}

TEST(GridPlanner, AgreesWithAnIndependentDijkstraOnRandomMaps) {
  for (const WeightCase& wc : weightCases()) {
    for (std::uint32_t seed = 1; seed <= 12; ++seed) {
      std::mt19937 rng(seed * 7919u);
      const int w = 12 + static_cast<int>(rng() % 20);
      const int h = 12 + static_cast<int>(rng() % 20);
      const auto blocked = randomMap(w, h, 0.25, seed);
      Grid<double> elevation(w, h, 0.0);
      for (std::size_t i = 0; i < elevation.size(); ++i) elevation[i] = (rng() % 100) / 50.0;
      const Cell start = randomFreeCell(blocked, rng);
      const Cell goal = randomFreeCell(blocked, rng);
      const double expected = referenceCost(blocked, elevation, 0.5, wc.weights, start, goal);
      GridPlanner planner(GridGraph(blocked, elevation, 0.5, wc.weights), goal);
      const GridPlan plan = planner.plan(start);
      SCOPED_TRACE(std::string(wc.name) + " seed " + std::to_string(seed));
      if (std::isinf(expected)) {
        EXPECT_EQ(plan.status, PlanStatus::NoPath);
        continue;
      }
      ASSERT_EQ(plan.status, PlanStatus::Found);
      EXPECT_NEAR(plan.cost, expected, 1e-9);
      expectValidPath(planner.graph(), plan.path, start, goal);
      EXPECT_NEAR(pathCost(planner.graph(), plan.path), plan.cost, 1e-9);
    }
  }
}

TEST(GridPlanner, RepairAfterBlockingAndUnblockingEqualsAFreshPlan) {
  for (const WeightCase& wc : weightCases()) {
    for (std::uint32_t seed = 1; seed <= 10; ++seed) {
      SCOPED_TRACE(std::string(wc.name) + " seed " + std::to_string(seed));
      std::mt19937 rng(seed);
      auto truth = randomMap(40, 30, 0.2, seed + 100);
      const Cell start = randomFreeCell(truth, rng);
      const Cell goal = randomFreeCell(truth, rng);
      GridPlanner planner(GridGraph(truth, {}, 1.0, wc.weights), goal);
      GridPlan plan = planner.plan(start);
      if (plan.status != PlanStatus::Found) continue;
      for (int round = 0; round < 6; ++round) {
        // the robot has walked part of the way; cells change near the path and elsewhere
        const Cell robot = plan.path[plan.path.size() / 4];
        std::vector<Cell> changed;
        for (int i = 0; i < 8; ++i) {
          Cell c = (i % 2 == 0 && plan.path.size() > 2)
                       ? plan.path[1 + rng() % (plan.path.size() - 2)]
                       : Cell{static_cast<int>(rng() % 40), static_cast<int>(rng() % 30)};
          if (c == robot || c == goal) continue;
          changed.push_back(c);
        }
        const bool block = round % 3 != 2;
        for (Cell c : changed) truth[c] = block ? 1 : 0;
        planner.setBlocked(changed, block);
        const GridPlan repaired = planner.plan(robot);
        GridPlanner fresh(GridGraph(truth, {}, 1.0, wc.weights), goal);
        const GridPlan scratch = fresh.plan(robot);
        ASSERT_EQ(repaired.status, scratch.status) << "round " << round;
        if (scratch.status != PlanStatus::Found) break;
        EXPECT_NEAR(repaired.cost, scratch.cost, 1e-9) << "round " << round;
        expectValidPath(planner.graph(), repaired.path, robot, goal);
        EXPECT_NEAR(pathCost(planner.graph(), repaired.path), repaired.cost, 1e-9);
        plan = repaired;
      }
    }
  }
}

TEST(GridPlanner, ExtraCostRepairEqualsAFreshPlanWithTheSameCosts) {
  // a detour's penalty on cells of the path, raised and lowered again, repaired by D* and
  // compared with a fresh plan over a graph given the same extra costs
  for (const WeightCase& wc : weightCases()) {
    for (std::uint32_t seed = 1; seed <= 8; ++seed) {
      SCOPED_TRACE(std::string(wc.name) + " seed " + std::to_string(seed));
      std::mt19937 rng(seed);
      const auto map = randomMap(30, 30, 0.15, seed + 300);
      const Cell start = randomFreeCell(map, rng);
      const Cell goal = randomFreeCell(map, rng);
      GridPlanner planner(GridGraph(map, {}, 1.0, wc.weights), goal);
      GridPlan plan = planner.plan(start);
      if (plan.status != PlanStatus::Found || plan.path.size() < 4) continue;
      GridGraph reference(map, {}, 1.0, wc.weights);
      for (int round = 0; round < 4; ++round) {
        std::vector<Cell> cells(plan.path.begin() + 1, plan.path.end() - 1);
        const double cost = round == 3 ? 0.0 : 5.0 * (round + 1);
        planner.setExtraCost(cells, cost);
        reference.setExtraCost(cells, cost);
        const GridPlan repaired = planner.plan(start);
        GridPlanner fresh(reference, goal);
        const GridPlan scratch = fresh.plan(start);
        ASSERT_EQ(repaired.status, scratch.status);
        EXPECT_NEAR(repaired.cost, scratch.cost, 1e-9) << "round " << round;
        EXPECT_NEAR(pathCost(planner.graph(), repaired.path), repaired.cost, 1e-9);
        if (round < 3) {
          EXPECT_EQ(planner.graph().extraCost(cells[0]), cost);
        }
      }
    }
  }
}

TEST(GridPlanner, LargeTurningWeightGivesFewerTurnsAndExactCost) {
  // round a wall, the shortest routes are many and most of them zig-zag; with turning costly
  // the robot takes a few long straight and diagonal legs
  const Grid<std::uint8_t> open(30, 30, 0);
  auto turns = [](const std::vector<Cell>& path) {
    int count = 0;
    for (std::size_t i = 2; i < path.size(); ++i) {
      const int a = headingOf(path[i - 1].x - path[i - 2].x, path[i - 1].y - path[i - 2].y);
      const int b = headingOf(path[i].x - path[i - 1].x, path[i].y - path[i - 1].y);
      if (a != b) ++count;
    }
    return count;
  };
  auto blocked = open;
  for (int y = 0; y < 25; ++y) blocked.at(15, y) = 1;  // a wall to go round
  GridWeights cheap;  // no turning cost: ties between equally short paths fall where they may
  GridWeights costly;
  costly.turn = 5.0;
  GridPlanner a(GridGraph(blocked, {}, 1.0, cheap), {29, 3});
  GridPlanner b(GridGraph(blocked, {}, 1.0, costly), {29, 3});
  const GridPlan pa = a.plan({0, 5});
  const GridPlan pb = b.plan({0, 5});
  ASSERT_EQ(pa.status, PlanStatus::Found);
  ASSERT_EQ(pb.status, PlanStatus::Found);
  EXPECT_LT(turns(pb.path), turns(pa.path));
  EXPECT_LE(turns(pb.path), 4);
  EXPECT_NEAR(pathCost(b.graph(), pb.path), pb.cost, 1e-9);
  EXPECT_NEAR(pb.cost, referenceCost(blocked, {}, 1.0, costly, {0, 5}, {29, 3}), 1e-9);
}

TEST(GridPlanner, SteepHillIsAvoidedOnlyWhenSlopeCosts) {
  const Grid<std::uint8_t> open(21, 21, 0);
  Grid<double> hill(21, 21, 0.0);
  for (int y = 0; y < 21; ++y)
    for (int x = 0; x < 21; ++x)
      hill.at(x, y) = std::max(0.0, 4.0 - 0.8 * std::hypot(x - 10, y - 10));
  auto peakVisited = [](const std::vector<Cell>& path) {
    for (Cell c : path)
      if (std::hypot(c.x - 10, c.y - 10) < 2.0) return true;
    return false;
  };
  GridWeights flat;
  GridWeights steep;
  steep.slope = 5.0;
  GridPlanner over(GridGraph(open, hill, 1.0, flat), {20, 10});
  GridPlanner around(GridGraph(open, hill, 1.0, steep), {20, 10});
  const GridPlan p0 = over.plan({0, 10});
  const GridPlan p1 = around.plan({0, 10});
  EXPECT_TRUE(peakVisited(p0.path));
  EXPECT_FALSE(peakVisited(p1.path));
  EXPECT_DOUBLE_EQ(p0.cost, 20.0);
}

TEST(GridPlanner, ClearancePenaltyKeepsThePathAwayFromWalls) {
  // a 7-wide corridor; without the penalty the straight line along the wall is as short as any
  Grid<std::uint8_t> corridor(30, 9, 0);
  for (int x = 0; x < 30; ++x) corridor.at(x, 0) = corridor.at(x, 8) = 1;
  GridWeights keepAway;
  keepAway.obstacle = 2.0;
  keepAway.obstacleRadius = 4.0;
  GridPlanner planner(GridGraph(corridor, {}, 1.0, keepAway), {29, 1});
  const GridPlan plan = planner.plan({0, 1});
  ASSERT_EQ(plan.status, PlanStatus::Found);
  int maxRow = 0;
  for (Cell c : plan.path) maxRow = std::max(maxRow, c.y);
  EXPECT_GE(maxRow, 3);  // it moves to the middle of the corridor
  EXPECT_NEAR(plan.cost, referenceCost(corridor, {}, 1.0, keepAway, {0, 1}, {29, 1}), 1e-9);
}

TEST(GridPlanner, UnreachableGoalIsReportedPromptly) {
  Grid<std::uint8_t> walled(50, 50, 0);
  for (int x = 0; x < 50; ++x) walled.at(x, 25) = 1;  // the goal side is sealed off
  GridPlanner planner(GridGraph(walled, {}, 1.0, GridWeights{}), {10, 40});
  const GridPlan plan = planner.plan({10, 10});
  EXPECT_EQ(plan.status, PlanStatus::NoPath);
  EXPECT_TRUE(plan.path.empty());
  EXPECT_LE(plan.expansions, 50u * 25u);  // only the goal's side was searched
}

TEST(GridPlanner, RejectsBlockedStartAndGoal) {
  Grid<std::uint8_t> g(5, 5, 0);
  g.at(0, 0) = 1;
  g.at(4, 4) = 1;
  GridPlanner toBlockedGoal(GridGraph(g, {}, 1.0, GridWeights{}), {4, 4});
  EXPECT_EQ(toBlockedGoal.plan({2, 2}).status, PlanStatus::InvalidGoal);
  GridPlanner fromBlocked(GridGraph(g, {}, 1.0, GridWeights{}), {2, 2});
  EXPECT_EQ(fromBlocked.plan({0, 0}).status, PlanStatus::InvalidStart);
  EXPECT_EQ(fromBlocked.plan({7, 0}).status, PlanStatus::InvalidStart);
}

TEST(GridPlanner, GoalThatBecomesBlockedMeansNoPath) {
  Grid<std::uint8_t> g(10, 10, 0);
  GridPlanner planner(GridGraph(g, {}, 1.0, GridWeights{}), {9, 9});
  ASSERT_EQ(planner.plan({0, 0}).status, PlanStatus::Found);
  std::vector<Cell> ring{{8, 8}, {8, 9}, {9, 8}};
  planner.setBlocked(ring, true);
  EXPECT_EQ(planner.plan({0, 0}).status, PlanStatus::NoPath);
  planner.setBlocked(ring, false);
  const GridPlan again = planner.plan({0, 0});
  ASSERT_EQ(again.status, PlanStatus::Found);
  EXPECT_NEAR(again.cost, 9 * std::sqrt(2.0), 1e-9);
}

TEST(GridPlanner, RepairNearTheRobotExpandsFarFewerStatesThanAFreshPlan) {
  Grid<std::uint8_t> open(120, 120, 0);
  GridPlanner planner(GridGraph(open, {}, 1.0, GridWeights{}), {119, 60});
  const GridPlan first = planner.plan({0, 60});
  ASSERT_EQ(first.status, PlanStatus::Found);
  std::vector<Cell> block;
  for (int y = 58; y <= 62; ++y)
    for (int x = 8; x <= 12; ++x) block.push_back({x, y});
  planner.setBlocked(block, true);
  const GridPlan repaired = planner.plan({3, 60});
  auto truth = open;
  for (Cell c : block) truth[c] = 1;
  GridPlanner fresh(GridGraph(truth, {}, 1.0, GridWeights{}), {119, 60});
  const GridPlan scratch = fresh.plan({3, 60});
  ASSERT_EQ(repaired.status, PlanStatus::Found);
  EXPECT_NEAR(repaired.cost, scratch.cost, 1e-9);
  EXPECT_LT(repaired.expansions * 10, scratch.expansions);
}

TEST(GridPlanner, ACostToGoSnapshotStaysAsItWasAfterARepair) {
  // the snapshot shares the planner's graph arrays and D* pages; a repair copies what it
  // changes, so the snapshot others hold keeps the map and costs it was made with
  GridPlanner planner(GridGraph(Grid<std::uint8_t>(12, 3, 0), {}, 1.0, GridWeights{}), {11, 1});
  const std::shared_ptr<const CostToGo> before = planner.costToGo();
  EXPECT_EQ(planner.costToGo(), before);  // nothing changed: the same snapshot
  const GridGraph::State s = before->graph.stateOf({0, 1});
  EXPECT_DOUBLE_EQ(before->at(s), 11.0);
  std::vector<Cell> wall{{5, 0}, {5, 1}, {5, 2}};
  planner.setBlocked(wall, true);
  EXPECT_EQ(planner.plan({0, 1}).status, PlanStatus::NoPath);
  const std::shared_ptr<const CostToGo> after = planner.costToGo();
  EXPECT_NE(after, before);
  EXPECT_EQ(after->at(s), std::numeric_limits<double>::infinity());
  EXPECT_TRUE(after->graph.isBlocked({5, 1}));
  EXPECT_DOUBLE_EQ(before->at(s), 11.0);
  EXPECT_FALSE(before->graph.isBlocked({5, 1}));
  EXPECT_DOUBLE_EQ(before->at(before->graph.stateOf({6, 1})), 5.0);
}

}  // namespace
}  // namespace fleet
