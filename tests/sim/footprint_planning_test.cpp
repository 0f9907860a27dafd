// A robot wider than a cell plans on its belief inflated by its footprint (issue 14: a robot of
// size 3 was planned through a one-cell corridor): through the wide opening, not the narrow
// gap, also after it senses a hidden obstacle.

#include <gtest/gtest.h>

#include <random>
#include <sstream>
#include <string>

#include "fleet/core/diagnostic.hpp"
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
  for (const PathRecord& p : sim.agents()[0]->robot().paths())
    for (const Cell& c : p.cells) EXPECT_FALSE(room[c]) << "(" << c.x << "," << c.y << ")";
}

TEST(FootprintPlanning, AWideRobotGoesRoundThroughTheWideOpening) {
  const WorldSpec world = parseWorld(kWide, "wide.yaml");
  Simulation sim(world, 1);
  const RunSummary& s = sim.run();
  EXPECT_EQ(s.status, "ok");
  EXPECT_EQ(s.robotObstacleContacts, 0);
  const std::vector<Cell>& cells = sim.agents()[0]->robot().paths().front().cells;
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
  const std::vector<Cell>& last = sim.agents()[0]->robot().paths().back().cells;
  bool throughRowOne = false;
  for (const Cell& c : last) throughRowOne = throughRowOne || (c.x == 9 && c.y == 1);
  EXPECT_TRUE(throughRowOne);
  const Grid<std::uint8_t> room = inflateBlocked(truth, footprintReach(2.5));
  for (const Cell& c : last) EXPECT_FALSE(room[c]) << "(" << c.x << "," << c.y << ")";
}

// the class, not the example: seeded rooms split by walls with gaps of random width, one robot
// of a random size between 1.2 and 4 cells. Whatever the loader accepts runs to a stated end
// (arrived, or unreachable when no way is wide enough) without its body ever touching an
// obstacle (sizes of exactly 3 used to graze the walls of a three-cell gap)
TEST(FootprintPlanning, SeededWideRobotsNeverTouchAWall) {
  std::mt19937 rng(20261216);
  const double sizes[] = {1.2, 2.0, 2.5, 2.9, 3.0, 3.5, 4.0};
  int accepted = 0;
  for (int seed = 0; seed < 120; ++seed) {
    std::string yaml = "name: wide" + std::to_string(seed) +
                       "\ngrid: {width: 20, height: 14}\nsim: {max_time: 120}\nobstacles:\n";
    for (const int x : {6, 13}) {  // two walls across the room, each with one gap
      const int gap = 1 + static_cast<int>(rng() % 9);
      const int from = static_cast<int>(rng() % (15 - gap));
      if (from > 0)
        yaml += "  - {rect: [" + std::to_string(x) + ", 0, " + std::to_string(x) + ", " +
                std::to_string(from - 1) + "]}\n";
      if (from + gap < 14)
        yaml += "  - {rect: [" + std::to_string(x) + ", " + std::to_string(from + gap) + ", " +
                std::to_string(x) + ", 13]}\n";
    }
    const double size = sizes[rng() % 7];
    const int sy = 2 + static_cast<int>(rng() % 10);
    const int gy = 2 + static_cast<int>(rng() % 10);
    std::ostringstream robot;
    robot << "robots:\n  - {name: Wide, start: [2, " << sy << "], goal: [17, " << gy
          << "], size: " << size << "}\n";
    yaml += robot.str();
    WorldSpec world;
    try {
      world = parseWorld(yaml, "wide.yaml");
    } catch (const InputError&) {
      continue;  // a footprint that does not fit its start or goal, or no wide enough way
    }
    ++accepted;
    Simulation sim(world, 1);
    const RunSummary& s = sim.run();
    EXPECT_TRUE(s.status == "ok") << "seed " << seed << " size " << size << ": " << s.status;
    EXPECT_EQ(s.robotObstacleContacts, 0) << "seed " << seed << " size " << size << "\n" << yaml;
  }
  EXPECT_GE(accepted, 40);  // the class is exercised, not skipped
}

}  // namespace
}  // namespace fleet
