// Worlds that load: defaults, obstacle expansion, the MovingAI flip, terrain, worlds/*.yaml.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "fleet/core/diagnostic.hpp"
#include "fleet/render/image.hpp"
#include "fleet/world/world_loader.hpp"
#include "support/temp_dir.hpp"
#include "support/world_text.hpp"

namespace fleet {
namespace {

using testing::kTwoRobots;
using testing::TempDir;

int countBlocked(const Grid<std::uint8_t>& g) {
  int n = 0;
  for (std::uint8_t v : g.data()) n += v;
  return n;
}

TEST(WorldLoader, DefaultsApplied) {
  const WorldSpec w = parseWorld(kTwoRobots, "some/dir/inline.yaml");
  EXPECT_EQ(w.name, "inline");
  EXPECT_EQ(w.sourcePath, "some/dir/inline.yaml");
  EXPECT_EQ(w.mapPath, "");
  EXPECT_EQ(w.width(), 21);
  EXPECT_EQ(w.height(), 21);
  EXPECT_EQ(w.cellSize, 1.0);
  EXPECT_EQ(countBlocked(w.blocked), 0);
  EXPECT_EQ(w.elevation, Grid<double>(21, 21, 0.0));
  EXPECT_TRUE(w.obstacles.empty());
  EXPECT_TRUE(w.hiddenObstacles.empty());
  EXPECT_TRUE(w.events.empty());

  ASSERT_EQ(w.robots.size(), 2u);
  const RobotSpec& jay = w.robots[0];
  EXPECT_EQ(jay.name, "Jay");
  EXPECT_EQ(jay.start, (Cell{0, 0}));
  EXPECT_EQ(jay.goal, (Cell{20, 20}));
  EXPECT_EQ(jay.speed, 1.0);
  EXPECT_EQ(jay.size, 0.8);
  EXPECT_EQ(jay.priority, 1.0);
  EXPECT_EQ(jay.sensorRange, 3.0);
  EXPECT_EQ(jay.color, defaultRobotColor(0));
  EXPECT_EQ(w.robots[1].color, defaultRobotColor(1));

  const WorldSpec defaults;
  EXPECT_EQ(w.weights.distance, defaults.weights.distance);
  EXPECT_EQ(w.weights.obstacleRadius, 2.0);
  EXPECT_EQ(w.coordination.idle, 1.0);
  EXPECT_EQ(w.coordination.safetyMargin, 0.1);
  EXPECT_EQ(w.sim.dt, 1.0 / 60.0);
  EXPECT_EQ(w.sim.maxTime, 300.0);
  EXPECT_EQ(w.render.width, 800);
  EXPECT_EQ(w.render.height, 800);
  EXPECT_EQ(w.render.fps, 10.0);
  EXPECT_EQ(w.render.view, "perspective");
}

TEST(WorldLoader, EveryKeyRead) {
  const WorldSpec w = parseWorld(
      "name: crossing\n"
      "grid: {width: 21, height: 15, cell_size: 0.5}\n"
      "robots:\n"
      "  - {name: Jay, color: \"#FF8000\", start: [0, 0], goal: [20, 14], speed: 2.5, size: 0.6,\n"
      "     priority: 3, sensor_range: 4.5}\n"
      "weights: {distance: 2, slope: 0.5, obstacle: 1.5, obstacle_radius: 3, turn: 0.25}\n"
      "coordination: {obstacle: 4, distance: 2, idle: 0.5, giveway: 1, safety_margin: 0.2}\n"
      "sim: {dt: 0.01, max_time: 60}\n"
      "render: {width: 640, height: 480, fps: 25, view: top}\n",
      "inline.yaml");
  EXPECT_EQ(w.name, "crossing");
  EXPECT_EQ(w.width(), 21);
  EXPECT_EQ(w.height(), 15);
  EXPECT_EQ(w.cellSize, 0.5);
  const RobotSpec& r = w.robots.at(0);
  EXPECT_EQ(r.color, (Rgb{255, 128, 0}));
  EXPECT_EQ(r.goal, (Cell{20, 14}));
  EXPECT_EQ(r.speed, 2.5);
  EXPECT_EQ(r.size, 0.6);
  EXPECT_EQ(r.priority, 3.0);
  EXPECT_EQ(r.sensorRange, 4.5);
  EXPECT_EQ(w.weights.distance, 2.0);
  EXPECT_EQ(w.weights.slope, 0.5);
  EXPECT_EQ(w.weights.obstacle, 1.5);
  EXPECT_EQ(w.weights.obstacleRadius, 3.0);
  EXPECT_EQ(w.weights.turn, 0.25);
  EXPECT_EQ(w.coordination.obstacle, 4.0);
  EXPECT_EQ(w.coordination.distance, 2.0);
  EXPECT_EQ(w.coordination.idle, 0.5);
  EXPECT_EQ(w.coordination.giveway, 1.0);
  EXPECT_EQ(w.coordination.safetyMargin, 0.2);
  EXPECT_EQ(w.sim.dt, 0.01);
  EXPECT_EQ(w.sim.maxTime, 60.0);
  EXPECT_EQ(w.render.width, 640);
  EXPECT_EQ(w.render.height, 480);
  EXPECT_EQ(w.render.fps, 25.0);
  EXPECT_EQ(w.render.view, "top");
}

TEST(WorldLoader, RectExpandsRowMajorAndBlocksPriorMap) {
  const WorldSpec w = parseWorld(kTwoRobots +
                                     "obstacles:\n"
                                     "  - {rect: [1, 2, 2, 3], color: pink}\n"
                                     "  - {cells: [[7, 7], [5, 6]]}\n",
                                 "inline.yaml");
  ASSERT_EQ(w.obstacles.size(), 2u);
  EXPECT_EQ(w.obstacles[0].cells, (std::vector<Cell>{{1, 2}, {2, 2}, {1, 3}, {2, 3}}));
  EXPECT_EQ(w.obstacles[0].color, *parseColor("pink"));
  EXPECT_EQ(w.obstacles[1].cells, (std::vector<Cell>{{7, 7}, {5, 6}}));
  EXPECT_EQ(w.obstacles[1].color, *parseColor("gray"));
  EXPECT_EQ(countBlocked(w.blocked), 6);
  for (Cell c : {Cell{1, 2}, Cell{2, 2}, Cell{1, 3}, Cell{2, 3}, Cell{7, 7}, Cell{5, 6}})
    EXPECT_EQ(w.blocked[c], 1) << c.x << "," << c.y;
}

TEST(WorldLoader, HiddenObstaclesAndEventsAreNotInThePriorMap) {
  const WorldSpec w = parseWorld(kTwoRobots +
                                     "hidden_obstacles:\n"
                                     "  - {rect: [14, 12, 15, 13]}\n"
                                     "events:\n"
                                     "  - {at: 6, drop: {cells: [[1, 1]], color: cyan}}\n"
                                     "  - {at: 4.0, drop: {rect: [12, 12, 13, 13]}}\n"
                                     "  - {at: 6, drop: {cells: [[2, 2]]}}\n"
                                     "  - {at: 0.5, drop: {cells: [[3, 3]]}}\n",
                                 "inline.yaml");
  EXPECT_EQ(countBlocked(w.blocked), 0);
  ASSERT_EQ(w.hiddenObstacles.size(), 1u);
  EXPECT_EQ(w.hiddenObstacles[0].cells.size(), 4u);
  EXPECT_EQ(w.hiddenObstacles[0].color, *parseColor("purple"));
  ASSERT_EQ(w.events.size(), 4u);
  // sorted by time; the two drops at t = 6 keep their file order
  EXPECT_EQ(w.events[0].at, 0.5);
  EXPECT_EQ(w.events[1].at, 4.0);
  EXPECT_EQ(w.events[1].obstacle.color, *parseColor("purple"));
  EXPECT_EQ(w.events[2].obstacle.cells, (std::vector<Cell>{{1, 1}}));
  EXPECT_EQ(w.events[2].obstacle.color, *parseColor("cyan"));
  EXPECT_EQ(w.events[3].obstacle.cells, (std::vector<Cell>{{2, 2}}));
}

TEST(WorldLoader, GoalInsideHiddenObstacleIsKept) {
  const WorldSpec w =
      parseWorld(kTwoRobots + "hidden_obstacles:\n  - {rect: [19, 19, 20, 20]}\n", "inline.yaml");
  EXPECT_EQ(w.robots[0].goal, (Cell{20, 20}));
}

TEST(WorldLoader, ColorsByNameAndHex) {
  const WorldSpec w = parseWorld(
      "grid: {width: 4, height: 4}\n"
      "robots:\n"
      "  - {name: a, color: Blue, start: [0, 0], goal: [3, 3]}\n"
      "  - {name: b, color: \"#00aAfF\", start: [1, 0], goal: [2, 3]}\n"
      "  - {name: c, start: [2, 0], goal: [1, 3]}\n",
      "inline.yaml");
  EXPECT_EQ(w.robots[0].color, *parseColor("blue"));
  EXPECT_EQ(w.robots[1].color, (Rgb{0, 170, 255}));
  EXPECT_EQ(w.robots[2].color, defaultRobotColor(2));
}

TEST(WorldLoader, TerrainRowsStartAtYZero) {
  const WorldSpec w = parseWorld(
      "grid: {width: 3, height: 2}\n"
      "terrain: {elevation: [[0, 0.1, 0.2], [1, 1.5, -2]]}\n"
      "robots:\n  - {name: a, start: [0, 0], goal: [2, 1]}\n",
      "inline.yaml");
  EXPECT_EQ(w.elevation.at(1, 0), 0.1);
  EXPECT_EQ(w.elevation.at(2, 0), 0.2);
  EXPECT_EQ(w.elevation.at(0, 1), 1.0);
  EXPECT_EQ(w.elevation.at(2, 1), -2.0);
}

TEST(WorldLoader, MovingAiMapGivesTheGridSize) {
  const std::string map = FLEET_TEST_DATA_DIR "/movingai/empty-8-8.map";
  const WorldSpec w = parseWorld("map: {movingai: " + map +
                                     "}\ngrid: {cell_size: 0.25}\n"
                                     "robots:\n  - {name: a, start: [0, 0], goal: [7, 7]}\n",
                                 "inline.yaml");
  EXPECT_EQ(w.mapPath, map);
  EXPECT_EQ(w.width(), 8);
  EXPECT_EQ(w.height(), 8);
  EXPECT_EQ(w.cellSize, 0.25);
  EXPECT_EQ(countBlocked(w.blocked), 0);
  EXPECT_EQ(w.elevation, Grid<double>(8, 8, 0.0));
  // width and height may be repeated when they agree with the map
  EXPECT_NO_THROW(parseWorld("map: {movingai: " + map +
                                 "}\ngrid: {width: 8, height: 8}\n"
                                 "robots:\n  - {name: a, start: [0, 0], goal: [7, 7]}\n",
                             "inline.yaml"));
}

TEST(WorldLoader, MovingAiMapIsFlippedToYUpAndMergedWithObstacles) {
  TempDir dir;
  // file row 0 (the top line) has a wall at column 1; Fleet has it at y = height - 1 = 2
  dir.write("maps/m.map", "type octile\nheight 3\nwidth 4\nmap\n.@..\n....\n...T\n");
  const std::string world =
      dir.write("w.yaml",
                "map: {movingai: maps/m.map}\nobstacles:\n  - {cells: [[0, 1]]}\n"
                "robots:\n  - {name: a, start: [0, 0], goal: [3, 2]}\n");
  const WorldSpec w = loadWorld(world);
  EXPECT_EQ(w.name, "w");
  EXPECT_EQ(w.mapPath, (std::filesystem::path(world).parent_path() / "maps/m.map").string());
  EXPECT_EQ(w.width(), 4);
  EXPECT_EQ(w.height(), 3);
  EXPECT_EQ(w.blocked.at(1, 2), 1);  // map row 0
  EXPECT_EQ(w.blocked.at(3, 0), 1);  // map row 2 (`T`)
  EXPECT_EQ(w.blocked.at(0, 1), 1);  // listed obstacle
  EXPECT_EQ(countBlocked(w.blocked), 3);
  EXPECT_EQ(w.obstacles.size(), 1u);  // map cells are not listed as obstacles
}

TEST(WorldLoader, LoadWorldReadsAFile) {
  TempDir dir;
  const std::string path = dir.write("two.yaml", kTwoRobots);
  const WorldSpec w = loadWorld(path);
  EXPECT_EQ(w.name, "two");
  EXPECT_EQ(w.sourcePath, path);
  EXPECT_EQ(w.robots.size(), 2u);
}

TEST(WorldLoader, AliasesAndBlockStyleAreAccepted) {
  const WorldSpec w = parseWorld(
      "grid:\n  width: 5\n  height: 5\n"
      "robots:\n"
      "  - &base\n    name: a\n    start: [0, 0]\n    goal: [4, 4]\n    speed: +2\n"
      "  - name: b\n    start: [4, 0]\n    goal: [0, 4]\n    speed: 1e0\n",
      "inline.yaml");
  EXPECT_EQ(w.robots[0].speed, 2.0);
  EXPECT_EQ(w.robots[1].speed, 1.0);
}

// ---- the report's scenarios -----------------------------------------------------------------

std::vector<std::filesystem::path> worldFiles() {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(FLEET_SOURCE_DIR "/worlds"))
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

TEST(WorldFiles, EveryWorldLoads) {
  std::set<std::string> names;
  for (const std::filesystem::path& file : worldFiles()) {
    SCOPED_TRACE(file.string());
    try {
      WorldLoadOptions options;
      options.readHeightmap = readGrayPng;  // as `fleet` loads them (worlds/hills.yaml)
      const WorldSpec w = loadWorld(file.string(), options);
      EXPECT_EQ(w.name, file.stem().string());
      names.insert(w.name);
    } catch (const InputError& e) {
      ADD_FAILURE() << e.what();
    }
  }
  for (const char* expected : {"showcase", "single_static", "single_dynamic", "crossing",
                               "crossing_obstacles", "three_robots"})
    EXPECT_EQ(names.count(expected), 1u) << expected;
}

WorldSpec scenario(const std::string& name) {
  return loadWorld(FLEET_SOURCE_DIR "/worlds/" + name + ".yaml");
}

TEST(WorldFiles, ScenariosMatchTheReport) {
  for (const char* name : {"showcase", "crossing", "crossing_obstacles", "three_robots"}) {
    SCOPED_TRACE(name);
    const WorldSpec w = scenario(name);
    EXPECT_EQ(w.width(), 21);
    EXPECT_EQ(w.height(), 21);
    ASSERT_GE(w.robots.size(), 2u);
    EXPECT_EQ(w.robots[0].name, "Jay");
    EXPECT_EQ(w.robots[0].color, *parseColor("red"));
    EXPECT_EQ(w.robots[0].start, (Cell{0, 0}));
    EXPECT_EQ(w.robots[0].goal, (Cell{20, 20}));
    EXPECT_EQ(w.robots[1].name, "Stella");
    EXPECT_EQ(w.robots[1].color, *parseColor("green"));
    EXPECT_EQ(w.robots[1].start, (Cell{20, 0}));
    EXPECT_EQ(w.robots[1].goal, (Cell{0, 20}));
  }
  EXPECT_EQ(scenario("three_robots").robots.size(), 3u);

  const WorldSpec single = scenario("single_static");
  ASSERT_EQ(single.robots.size(), 1u);
  EXPECT_EQ(single.blocked.at(10, 10), 1);  // the pink block is on Jay's diagonal

  const WorldSpec dynamic = scenario("single_dynamic");
  EXPECT_EQ(dynamic.blocked, single.blocked);  // the purple obstacle is not in the prior map
  ASSERT_EQ(dynamic.events.size(), 1u);
  EXPECT_GT(dynamic.events[0].at, 0.0);
  EXPECT_EQ(dynamic.events[0].obstacle.color, *parseColor("purple"));

  // crossing_obstacles: no obstacle on or beside either centre diagonal
  const WorldSpec obstacles = scenario("crossing_obstacles");
  EXPECT_GE(obstacles.obstacles.size(), 3u);
  for (int i = 0; i <= 20; ++i)
    for (int d = -1; d <= 1; ++d) {
      for (const Cell c : {Cell{i, i + d}, Cell{i, 20 - i + d}}) {
        if (obstacles.blocked.contains(c)) {
          EXPECT_EQ(obstacles.blocked[c], 0) << c.x << "," << c.y;
        }
      }
    }
}

}  // namespace
}  // namespace fleet
