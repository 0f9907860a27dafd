// MovingAI MAPF instances as teams: row selection, the y flip, offsets, shortages, and the
// world file's `scenario:` key with located errors.

#include "fleet/world/movingai_scenario.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "fleet/core/diagnostic.hpp"
#include "fleet/world/color.hpp"
#include "fleet/world/world_loader.hpp"
#include "support/temp_dir.hpp"
#include "support/thrown_error.hpp"

namespace fleet {
namespace {

// a 4x4 map; the file's row 1 (from the top), column 1 is blocked: Fleet cell (1, 2)
const std::string kMap = "type octile\nheight 4\nwidth 4\nmap\n....\n.@..\n....\n....\n";

// one scenario row for the 4x4 map (file coordinates, y down)
std::string row(int sx, int sy, int gx, int gy, int width = 4) {
  return "0\tm.map\t" + std::to_string(width) + "\t4\t" + std::to_string(sx) + "\t" +
         std::to_string(sy) + "\t" + std::to_string(gx) + "\t" + std::to_string(gy) + "\t1\n";
}

// rows 1 and 2 repeat row 0's start and goal
const std::string kScen = "version 1\n" + row(0, 0, 3, 3) + row(0, 0, 2, 3) + row(1, 0, 3, 3) +
                          row(3, 0, 0, 3) + row(2, 2, 2, 0);

Grid<std::uint8_t> mapGrid() {
  return parseMovingAiMap(kMap, "m.map").blocked;
}

using testing::TempDir;
using testing::thrownError;

TEST(MovingAiScenario, RowsRepeatingAStartOrAGoalAreSkippedAndYIsFlipped) {
  const MovingAiScenarioFile scen = parseMovingAiScenarioFile(kScen, "s.scen");
  ASSERT_EQ(scen.queries.size(), 5u);
  const auto robots = selectScenarioRobots(scen, mapGrid(), 3, 0);
  ASSERT_EQ(robots.size(), 3u);
  // rows 0, 3 and 4: file (x, y) becomes Fleet (x, 3 - y)
  EXPECT_EQ(robots[0].start, (Cell{0, 3}));
  EXPECT_EQ(robots[0].goal, (Cell{3, 0}));
  EXPECT_EQ(robots[1].start, (Cell{3, 3}));
  EXPECT_EQ(robots[1].goal, (Cell{0, 0}));
  EXPECT_EQ(robots[2].start, (Cell{2, 1}));
  EXPECT_EQ(robots[2].goal, (Cell{2, 3}));
  for (std::size_t i = 0; i < robots.size(); ++i) {
    EXPECT_EQ(robots[i].name, "r" + std::to_string(i));
    EXPECT_EQ(robots[i].color, defaultRobotColor(i));
    EXPECT_EQ(robots[i].speed, 1.0);
    EXPECT_EQ(robots[i].size, 0.8);
  }
  // fewer wanted: the first rows only
  EXPECT_EQ(selectScenarioRobots(scen, mapGrid(), 1, 0).size(), 1u);
}

TEST(MovingAiScenario, OffsetStartsAtThatRow) {
  const MovingAiScenarioFile scen = parseMovingAiScenarioFile(kScen, "s.scen");
  // from row 1 on, rows 1 and 2 no longer repeat anything taken
  const auto robots = selectScenarioRobots(scen, mapGrid(), 3, 1);
  ASSERT_EQ(robots.size(), 3u);
  EXPECT_EQ(robots[0].start, (Cell{0, 3}));  // row 1
  EXPECT_EQ(robots[0].goal, (Cell{2, 0}));
  EXPECT_EQ(robots[1].start, (Cell{1, 3}));  // row 2
  EXPECT_EQ(robots[2].start, (Cell{3, 3}));  // row 3
  EXPECT_EQ(robots[0].name, "r0");
  EXPECT_TRUE(selectScenarioRobots(scen, mapGrid(), 2, 5).empty());
}

TEST(MovingAiScenario, TooFewRowsIsAnErrorNamingTheFile) {
  const TempDir dir;
  const std::string map = dir.write("m.map", kMap);
  const std::string scen = dir.write("s.scen", kScen);
  EXPECT_EQ(selectScenarioRobots(parseMovingAiScenarioFile(kScen, scen), mapGrid(), 4, 0).size(),
            3u);
  EXPECT_EQ(thrownError([&] { loadMovingAiScenarioWorld(map, scen, 4, 0); }),
            scen +
                ": agents: has 5 rows; from row 0 on they give 3 robots with distinct starts and "
                "goals, 4 requested");
  EXPECT_EQ(thrownError([&] { loadMovingAiScenarioWorld(map, scen, 1, 9); }),
            scen +
                ": agents: has 5 rows; from row 9 on they give 0 robots with distinct starts and "
                "goals, 1 requested");
  const WorldSpec world = loadMovingAiScenarioWorld(map, scen, 3, 1);
  EXPECT_EQ(world.name, "s_n3_o1");
  EXPECT_EQ(world.robots.size(), 3u);
  EXPECT_EQ(world.blocked, mapGrid());
  EXPECT_EQ(world.elevation.width(), 4);
}

TEST(MovingAiScenario, ARowUsedThatIsBlockedOrForAnotherMapIsLocatedInTheScenFile) {
  // row 1 sits on line 4 (after an empty line); its start_x field is at column 13
  const std::string blocked = "version 1\n" + row(0, 0, 3, 3) + "\n" + row(1, 1, 3, 2);
  EXPECT_EQ(thrownError([&] {
              selectScenarioRobots(parseMovingAiScenarioFile(blocked, "b.scen"), mapGrid(), 2, 0);
            }),
            "b.scen:4:13: start: cell (1,1) of row 1 (file coordinates, y down) is blocked");
  // a blocked row after the robots needed is never looked at
  EXPECT_EQ(
      selectScenarioRobots(parseMovingAiScenarioFile(blocked, "b.scen"), mapGrid(), 1, 0).size(),
      1u);
  const std::string outside = "version 1\n" + row(0, 0, 4, 3);
  EXPECT_EQ(thrownError([&] {
              selectScenarioRobots(parseMovingAiScenarioFile(outside, "o.scen"), mapGrid(), 1, 0);
            }),
            "o.scen:2:17: goal: cell (4,3) of row 0 is outside the 4x4 map");
  const std::string wide = "version 1\n" + row(0, 0, 3, 3, 5);
  EXPECT_EQ(thrownError([&] {
              selectScenarioRobots(parseMovingAiScenarioFile(wide, "w.scen"), mapGrid(), 1, 0);
            }),
            "w.scen:2:9: width: row 0 is for a 5x4 map, the map is 4x4");
}

// issue 14: a .scen written for a 99x99 map was accepted for an 8x8 map; every row is checked,
// with the column of the field that is wrong
TEST(MovingAiScenario, EveryRowMustBeForThisMap) {
  const TempDir dir;
  std::string rows8;
  for (int i = 0; i < 8; ++i) rows8 += std::string(8, '.') + "\n";
  const std::string map8 = dir.write("m8.map", "type octile\nheight 8\nwidth 8\nmap\n" + rows8);
  const std::string s99 = dir.write(
      "s.scen", "version 1\n0\tm.map\t8\t8\t0\t0\t1\t1\t1.4\n0\tm.map\t99\t99\t1\t1\t2\t2\t1.4\n");
  EXPECT_EQ(thrownError([&] { loadMovingAiScenarioWorld(map8, s99, 1, 0); }),
            s99 + ":3:9: width: row 1 is for a 99x99 map, the map is 8x8");
  const std::string tall = dir.write("t.scen", "version 1\n0\tm.map\t8\t9\t0\t0\t1\t1\t1.4\n");
  EXPECT_EQ(thrownError([&] { loadMovingAiScenarioWorld(map8, tall, 1, 0); }),
            tall + ":2:11: height: row 0 is for a 8x9 map, the map is 8x8");
  // a y outside the map is reported at the y column
  const std::string outside = dir.write(
      "o.scen", "version 1\n0\tm.map\t8\t8\t0\t0\t1\t1\t1.4\n0\tm.map\t8\t8\t1\t8\t2\t2\t1\n");
  EXPECT_EQ(thrownError([&] { loadMovingAiScenarioWorld(map8, outside, 1, 0); }),
            outside + ":3:15: start: cell (1,8) of row 1 is outside the 8x8 map");
}

TEST(MovingAiScenario, TooManyAgentsForTheDefaultSimAreRefused) {
  const TempDir dir;
  const std::string map = dir.write("m.map", kMap);
  const std::string scen = dir.write("s.scen", kScen);
  // (fleet run --agents stops at 1000, which the default sim allows)
  EXPECT_EQ(thrownError([&] { loadMovingAiScenarioWorld(map, scen, 1112, 0); }),
            scen +
                ": agents: 1112 robots for the default 18000 steps are more than the limit of "
                "20000000 robot-steps; use a world file with a shorter sim.max_time");
}

TEST(MovingAiScenario, WorldNameAndTheShippedBenchmark) {
  EXPECT_EQ(scenarioWorldName("a/b/random-32-32-10-random-1.scen", 5, 100),
            "random-32-32-10-random-1_n5_o100");
  const std::string data = FLEET_TEST_DATA_DIR "/movingai/";
  const WorldSpec world = loadMovingAiScenarioWorld(data + "random-32-32-10.map",
                                                    data + "random-32-32-10-random-1.scen", 5, 0);
  EXPECT_EQ(world.name, "random-32-32-10-random-1_n5_o0");
  ASSERT_EQ(world.robots.size(), 5u);
  // the first row: 11 6 -> 7 18 in the file's y-down rows of a 32-row map
  EXPECT_EQ(world.robots[0].start, (Cell{11, 25}));
  EXPECT_EQ(world.robots[0].goal, (Cell{7, 13}));
  for (const RobotSpec& r : world.robots) {
    EXPECT_FALSE(world.blocked[r.start]);
    EXPECT_FALSE(world.blocked[r.goal]);
  }
}

// ---- the world file's `scenario:` key ----------------------------------------------------------

class ScenarioKey : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_.write("m.map", kMap);
    dir_.write("s.scen", kScen);
  }
  WorldSpec parse(const std::string& text) const { return parseWorld(text, dir_.path("w.yaml")); }
  std::string errorOfWorld(const std::string& text) const {
    return thrownError([&] { parse(text); });
  }
  std::string where() const { return dir_.path("w.yaml"); }
  TempDir dir_;
};

TEST_F(ScenarioKey, RobotsComeFromTheRowsRelativeToTheWorldFile) {
  const WorldSpec w = parse(
      "map: {movingai: m.map}\n"
      "scenario: {movingai: s.scen, agents: 3, offset: 1}\n"
      "expect: {robots: {r2: {reaches_goal: true}}}\n");
  ASSERT_EQ(w.robots.size(), 3u);
  EXPECT_EQ(w.robots[0].name, "r0");
  EXPECT_EQ(w.robots[0].start, (Cell{0, 3}));
  EXPECT_EQ(w.robots[2].start, (Cell{3, 3}));
  EXPECT_EQ(w.name, "w");
  ASSERT_EQ(w.expect.robots.size(), 1u);
  // offset defaults to 0
  const WorldSpec first =
      parse("map: {movingai: m.map}\nscenario: {movingai: s.scen, agents: 2}\n");
  EXPECT_EQ(first.robots[1].start, (Cell{3, 3}));  // row 3: rows 1 and 2 repeat row 0
}

TEST_F(ScenarioKey, LocatedErrors) {
  const std::string w = where();
  EXPECT_EQ(errorOfWorld("map: {movingai: m.map}\n"
                         "scenario: {movingai: s.scen, agents: 2}\n"
                         "robots:\n  - {name: Jay, start: [0, 0], goal: [3, 3]}\n"),
            w + ":2:11: scenario: give either \"robots\" or \"scenario\", not both");
  EXPECT_EQ(errorOfWorld("grid: {width: 4, height: 4}\n"
                         "scenario: {movingai: s.scen, agents: 2}\n"),
            w + ":2:11: scenario: needs a MovingAI map: give map: {movingai: FILE.map} too");
  EXPECT_EQ(errorOfWorld("map: {movingai: m.map}\nscenario: {movingai: s.scen, agent: 2}\n"),
            w + ":2:30: scenario: unknown key \"agent\" (did you mean \"agents\"?)");
  EXPECT_EQ(errorOfWorld("map: {movingai: m.map}\nscenario: {movingai: s.scen}\n"),
            w + ":2:11: scenario: missing required key \"agents\"");
  EXPECT_EQ(errorOfWorld("map: {movingai: m.map}\nscenario: {movingai: s.scen, agents: 0}\n"),
            w + ":2:38: scenario.agents: must be an integer in 1..1000, found 0");
  EXPECT_EQ(
      errorOfWorld("map: {movingai: m.map}\nscenario: {movingai: s.scen, agents: 2, offset: -1}\n"),
      w + ":2:49: scenario.offset: must be an integer in 0..1000000000, found -1");
  EXPECT_EQ(
      errorOfWorld("map: {movingai: m.map}\nscenario: {movingai: x.scen, agents: 2}\n"),
      w + ":2:22: scenario.movingai: cannot open scenario file \"" + dir_.path("x.scen") + "\"");
  EXPECT_EQ(errorOfWorld("map: {movingai: m.map}\nscenario: {movingai: s.scen, agents: 4}\n"),
            w + ":2:38: scenario.agents: \"" + dir_.path("s.scen") +
                "\" has 5 rows; from row 0 on they give 3 robots with distinct starts and goals, "
                "4 requested");
  // a start inside a hidden obstacle (row 0 starts on Fleet cell (0, 3))
  EXPECT_EQ(errorOfWorld("map: {movingai: m.map}\nhidden_obstacles: [{cells: [[0, 3]]}]\n"
                         "scenario: {movingai: s.scen, agents: 1}\n"),
            w + ":3:11: scenario: start cell (0,3) of r0 is inside hidden_obstacles[0]; a robot "
                "cannot start inside an obstacle");
  // a row blocked by an obstacle of the world is reported in the .scen file
  EXPECT_EQ(errorOfWorld("map: {movingai: m.map}\nobstacles: [{cells: [[3, 0]]}]\n"
                         "scenario: {movingai: s.scen, agents: 1}\n"),
            dir_.path("s.scen") +
                ":2:17: goal: cell (3,3) of row 0 (file coordinates, y down) is blocked");
}

}  // namespace
}  // namespace fleet
