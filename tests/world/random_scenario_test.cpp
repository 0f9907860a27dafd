// Seeded random tasks (`scenario: {random: ...}`): distinct free starts and goals in one
// connected region, far enough apart, the same for the same seed; located errors.

#include "fleet/world/random_scenario.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "../support/world_text.hpp"
#include "fleet/world/world_loader.hpp"

namespace fleet {
namespace {

// a 12x8 grid cut by a wall at x = 8 (a 3-wide region right of it, a 8-wide region left)
Grid<std::uint8_t> walledGrid() {
  Grid<std::uint8_t> g(12, 8, 0);
  for (int y = 0; y < 8; ++y) g.at(8, y) = 1;
  g.at(2, 3) = 1;
  return g;
}

TEST(RandomScenario, DistinctFreeCellsOfTheLargestRegionFarApart) {
  const Grid<std::uint8_t> g = walledGrid();
  const RandomScenarioResult r = drawRandomScenario(g, {{0, 0}, {1, 0}}, {20, 7, 4.0});
  ASSERT_FALSE(r.problem) << *r.problem;
  ASSERT_EQ(r.robots.size(), 20u);
  std::set<Cell> cells;
  for (std::size_t i = 0; i < r.robots.size(); ++i) {
    const RobotSpec& robot = r.robots[i];
    EXPECT_EQ(robot.name, "r" + std::to_string(i));
    for (const Cell c : {robot.start, robot.goal}) {
      EXPECT_EQ(g[c], 0);
      EXPECT_LT(c.x, 8) << "outside the largest region";
      EXPECT_FALSE((c == Cell{0, 0}) || (c == Cell{1, 0})) << "an avoided cell";
      EXPECT_TRUE(cells.insert(c).second) << "a cell used twice";
    }
    EXPECT_GE(std::hypot(robot.goal.x - robot.start.x, robot.goal.y - robot.start.y), 4.0);
  }
}

TEST(RandomScenario, SameSeedSameRobotsOtherSeedOthers) {
  const Grid<std::uint8_t> g = walledGrid();
  const auto cellsOf = [&](std::uint64_t seed) {
    std::vector<Cell> out;
    for (const RobotSpec& r : drawRandomScenario(g, {}, {10, seed, 0.0}).robots) {
      out.push_back(r.start);
      out.push_back(r.goal);
    }
    return out;
  };
  EXPECT_EQ(cellsOf(3), cellsOf(3));
  EXPECT_NE(cellsOf(3), cellsOf(4));
}

TEST(RandomScenario, TooSmallARegionOrTooFarAGoalIsAProblem) {
  const Grid<std::uint8_t> g = walledGrid();
  const RandomScenarioResult small = drawRandomScenario(g, {}, {32, 1, 0.0});  // 62 free cells
  ASSERT_TRUE(small.problem);
  EXPECT_TRUE(small.tooFewCells);
  EXPECT_TRUE(small.robots.empty());
  const RandomScenarioResult far = drawRandomScenario(g, {}, {2, 1, 20.0});  // diagonal < 11
  ASSERT_TRUE(far.problem);
  EXPECT_FALSE(far.tooFewCells);
  EXPECT_NE(far.problem->find("min_distance"), std::string::npos);
}

TEST(RandomScenario, WorldKeyDrawsTheRobots) {
  const WorldSpec w = parseWorld(
      "grid: {width: 30, height: 30}\n"
      "hidden_obstacles: [{rect: [10, 10, 12, 12]}]\n"
      "scenario: {random: {agents: 40, seed: 5, min_distance: 15}}\n",
      "inline.yaml");
  ASSERT_EQ(w.robots.size(), 40u);
  for (const RobotSpec& r : w.robots) {
    EXPECT_GE(std::hypot(r.goal.x - r.start.x, r.goal.y - r.start.y), 15.0);
    for (const Cell c : {r.start, r.goal})
      EXPECT_FALSE(c.x >= 10 && c.x <= 12 && c.y >= 10 && c.y <= 12) << "inside a hidden obstacle";
  }
}

TEST(RandomScenario, LocatedErrors) {
  using testing::errorOf;
  EXPECT_EQ(errorOf("grid: {width: 4, height: 4}\n"
                    "scenario: {random: {agents: 9}}\n"),
            "inline.yaml:2:29: scenario.random.agents: the largest connected free region has 16 "
            "cells; 9 robots need 18 distinct start and goal cells");
  EXPECT_NE(errorOf("grid: {width: 4, height: 4}\n"
                    "scenario: {random: {agents: 2, min_distance: 9}}\n")
                .find("inline.yaml:2:46: scenario.random.min_distance: no free goal at least 9"),
            std::string::npos);
  EXPECT_EQ(errorOf("grid: {width: 4, height: 4}\n"
                    "scenario: {random: {agents: 2}, agents: 3}\n"),
            "inline.yaml:2:41: scenario.agents: give either \"random\" or a MovingAI .scen "
            "(\"movingai\"), not both");
  EXPECT_NE(errorOf("grid: {width: 4, height: 4}\n"
                    "scenario: {random: {agents: 2, sed: 3}}\n")
                .find("scenario.random"),
            std::string::npos);
  EXPECT_NE(errorOf("grid: {width: 4, height: 4}\n"
                    "scenario: {random: {agents: 0}}\n")
                .find("scenario.random.agents"),
            std::string::npos);
}

TEST(RandomScenario, TheCityWorldsLoadTheirTeams) {
  for (const auto& [name, robots] : {std::pair{"city100", 100u}, std::pair{"city1000", 1000u}}) {
    SCOPED_TRACE(name);
    const WorldSpec w = loadWorld(std::string(FLEET_SOURCE_DIR "/worlds/") + name + ".yaml");
    ASSERT_EQ(w.robots.size(), robots);
    std::set<Cell> cells;
    for (const RobotSpec& r : w.robots) {
      EXPECT_TRUE(cells.insert(r.start).second);
      EXPECT_TRUE(cells.insert(r.goal).second);
      EXPECT_EQ(w.blocked[r.start], 0);
      EXPECT_EQ(w.blocked[r.goal], 0);
      EXPECT_GE(std::hypot(r.goal.x - r.start.x, r.goal.y - r.start.y), 100.0);
    }
  }
}

}  // namespace
}  // namespace fleet
