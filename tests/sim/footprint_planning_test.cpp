// A robot wider than a cell plans on its belief inflated by its footprint (issue 14: a robot of
// size 3 was planned through a one-cell corridor): through the wide opening, not the narrow
// gap, also after it senses a hidden obstacle.

#include <gtest/gtest.h>

#include <string>

#include "fleet/sim/simulation.hpp"
#include "fleet/world/footprint.hpp"
#include "fleet/world/world_loader.hpp"

namespace fleet {
namespace {

// size 2.5 reaches one cell beyond its own: from (2,6) to (16,6) the short way is the one-cell
// gap at (9,6); the wall at x = 9 leaves rows 0-3 open below
const std::string kWide = R"(
name: wide
grid: {width: 19, height: 13}
obstacles:
  - {rect: [9, 7, 9, 12]}
  - {rect: [9, 4, 9, 5]}
robots:
  - {name: Wide, start: [2, 6], goal: [16, 6], size: 2.5}
)";

// every cell of every path the robot planned leaves room for its footprint in the true world
void expectPathsFit(const Simulation& sim, const Grid<std::uint8_t>& trueBlocked) {
  const Grid<std::uint8_t> room = inflateBlocked(trueBlocked, footprintReach(2.5));
  for (const PathRecord& p : sim.agents()[0]->paths())
    for (const Cell& c : p.cells) EXPECT_FALSE(room[c]) << "(" << c.x << "," << c.y << ")";
}

TEST(FootprintPlanning, AWideRobotGoesRoundThroughTheWideOpening) {
  const WorldSpec world = parseWorld(kWide, "wide.yaml");
  Simulation sim(world, 1);
  const RunSummary& s = sim.run();
  EXPECT_EQ(s.status, "ok");
  EXPECT_EQ(s.robotObstacleContacts, 0);
  const std::vector<Cell>& cells = sim.agents()[0]->paths().front().cells;
  bool crossedLow = false;
  for (const Cell& c : cells) crossedLow = crossedLow || (c.x == 9 && c.y >= 1 && c.y <= 2);
  EXPECT_TRUE(crossedLow);
  expectPathsFit(sim, world.blocked);
}

TEST(FootprintPlanning, ASensedObstacleIsInflatedToo) {
  // a hidden obstacle at (9, 3) narrows the opening to rows 0-2: still wide enough at y = 1
  const WorldSpec world =
      parseWorld(kWide + "hidden_obstacles:\n  - {cells: [[9, 3]]}\n", "wide_hidden.yaml");
  Simulation sim(world, 1);
  const RunSummary& s = sim.run();
  EXPECT_EQ(s.status, "ok");
  EXPECT_GE(s.robots[0].replans, 1);
  EXPECT_EQ(s.robotObstacleContacts, 0);
  Grid<std::uint8_t> truth = world.blocked;
  truth[Cell{9, 3}] = 1;
  const std::vector<Cell>& last = sim.agents()[0]->paths().back().cells;
  bool throughRowOne = false;
  for (const Cell& c : last) throughRowOne = throughRowOne || (c.x == 9 && c.y == 1);
  EXPECT_TRUE(throughRowOne);
  const Grid<std::uint8_t> room = inflateBlocked(truth, footprintReach(2.5));
  for (const Cell& c : last) EXPECT_FALSE(room[c]) << "(" << c.x << "," << c.y << ")";
}

}  // namespace
}  // namespace fleet
