// Every way a world file is rejected: file:line:col, field path and wording of the message.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "fleet/core/diagnostic.hpp"
#include "fleet/world/world_loader.hpp"
#include "support/temp_dir.hpp"
#include "support/world_text.hpp"

namespace fleet {
namespace {

using testing::errorOf;
using testing::kGrid;
using testing::kJay;
using testing::TempDir;
using testing::withRobot;

TEST(WorldErrors, ValidBaseWorldLoads) {
  EXPECT_EQ(errorOf(withRobot(kJay)), "no error");
}

// ---- YAML level -----------------------------------------------------------------------------

TEST(WorldErrors, YamlSyntaxError) {
  EXPECT_EQ(errorOf("grid: {width: 21, height: 21\nrobots: []\n"),
            "inline.yaml:2:7: YAML syntax error: end of map flow not found");
}

// yaml-cpp 0.7's LoadAll loops forever (allocating) on these; they must be syntax errors
TEST(WorldErrors, YamlInputThatHangsYamlCpp) {
  EXPECT_EQ(errorOf(",name: m\n" + withRobot(kJay)),
            "inline.yaml:1:1: YAML syntax error: unexpected `,`");
  EXPECT_EQ(errorOf(withRobot(kJay) + "--- ,\n"),
            "inline.yaml:4:5: YAML syntax error: unexpected `,`");
}

TEST(WorldErrors, EmptyFile) {
  EXPECT_EQ(errorOf(""), "inline.yaml:1:1: world file is empty");
  EXPECT_EQ(errorOf("# only a comment\n\n"), "inline.yaml:1:1: world file is empty");
  EXPECT_EQ(errorOf("---\n"), "inline.yaml:1:1: world file is empty");
}

TEST(WorldErrors, TopLevelNotAMap) {
  EXPECT_EQ(errorOf("- a\n- b\n"),
            "inline.yaml:1:1: expected a map of world settings at the top level, found a list "
            "of 2 values");
  EXPECT_EQ(errorOf("hello\n"),
            "inline.yaml:1:1: expected a map of world settings at the top level, found \"hello\"");
}

TEST(WorldErrors, SeveralDocuments) {
  EXPECT_EQ(errorOf(withRobot(kJay) + "---\nname: x\n"),
            "inline.yaml:5:1: expected a single YAML document, found another one here (remove "
            "the `---`)");
  EXPECT_EQ(errorOf("---\n---\n" + withRobot(kJay)),
            "inline.yaml:3:1: expected a single YAML document, found another one here (remove "
            "the `---`)");
  EXPECT_EQ(errorOf(withRobot(kJay) + "---\n"), "no error");  // an empty trailing document
}

TEST(WorldErrors, NonScalarKey) {
  EXPECT_EQ(errorOf(withRobot(kJay, "[a, b]: 1\n")),
            "inline.yaml:4:1: expected a key name, found a list of 2 values");
}

// ---- keys -----------------------------------------------------------------------------------

TEST(WorldErrors, UnknownTopLevelKeySuggestsNearest) {
  EXPECT_EQ(errorOf(kGrid + "robot:\n  - " + kJay + "\n"),
            "inline.yaml:2:1: unknown key \"robot\" (did you mean \"robots\"?)");
}

TEST(WorldErrors, UnknownRobotKeySuggestsNearest) {
  EXPECT_EQ(errorOf(withRobot("{name: Jay, start: [0, 0], goal: [20, 20], sped: 2}")),
            "inline.yaml:3:48: robots[0]: unknown key \"sped\" (did you mean \"speed\"?)");
}

TEST(WorldErrors, UnknownKeyWithoutNearMatchListsValidKeys) {
  EXPECT_EQ(errorOf(withRobot(kJay, "sim: {dt: 0.1, wobble: 3}\n")),
            "inline.yaml:4:16: sim: unknown key \"wobble\"; valid keys: dt, max_time, sensor_rate");
}

TEST(WorldErrors, UnknownNestedKeys) {
  EXPECT_EQ(errorOf(withRobot(kJay, "weights: {trun: 1}\n")),
            "inline.yaml:4:11: weights: unknown key \"trun\" (did you mean \"turn\"?)");
  EXPECT_EQ(
      errorOf(withRobot(kJay, "events:\n  - {at: 1, drop: {rect: [1, 1, 2, 2], colour: red}}\n")),
      "inline.yaml:5:40: events[0].drop: unknown key \"colour\" (did you mean \"color\"?)");
  EXPECT_EQ(errorOf(withRobot(kJay, "render: {veiw: top}\n")),
            "inline.yaml:4:10: render: unknown key \"veiw\" (did you mean \"view\"?)");
  EXPECT_EQ(errorOf("grid: {width: 21, height: 21, cellsize: 2}\nrobots:\n  - " + kJay + "\n"),
            "inline.yaml:1:31: grid: unknown key \"cellsize\" (did you mean \"cell_size\"?)");
}

TEST(WorldErrors, DuplicateKey) {
  EXPECT_EQ(errorOf(kGrid + "robots:\n  - name: Jay\n    start: [0, 0]\n    goal: [20, 20]\n"
                            "    start: [1, 1]\n"),
            "inline.yaml:6:5: robots[0]: duplicate key \"start\" (first given at line 4)");
}

TEST(WorldErrors, MissingRequiredKeys) {
  EXPECT_EQ(errorOf(withRobot(kJay) + "  - {name: Stella, start: [20, 0]}\n"),
            "inline.yaml:4:5: robots[1]: missing required key \"goal\"");
  EXPECT_EQ(errorOf(withRobot("{start: [0, 0], goal: [20, 20]}")),
            "inline.yaml:3:5: robots[0]: missing required key \"name\"");
  EXPECT_EQ(errorOf(kGrid), "inline.yaml:1:1: missing required key \"robots\"");
  EXPECT_EQ(errorOf("robots:\n  - " + kJay + "\n"),
            "inline.yaml:1:1: missing required key \"grid\" (give grid.width and grid.height, or "
            "a map)");
  EXPECT_EQ(errorOf("grid: {width: 21}\nrobots:\n  - " + kJay + "\n"),
            "inline.yaml:1:7: grid: missing required key \"height\"");
  EXPECT_EQ(errorOf(withRobot(kJay, "events:\n  - {drop: {cells: [[1, 1]]}}\n")),
            "inline.yaml:5:5: events[0]: missing required key \"at\"");
  EXPECT_EQ(errorOf(withRobot(kJay, "events:\n  - {at: 2}\n")),
            "inline.yaml:5:5: events[0]: missing required key \"drop\"");
  EXPECT_EQ(errorOf(withRobot(kJay, "terrain: {}\n")),
            "inline.yaml:4:10: terrain: missing required key \"elevation\" or \"heightmap\"");
}

TEST(WorldErrors, ObstacleNeedsExactlyOneOfRectAndCells) {
  EXPECT_EQ(errorOf(withRobot(kJay, "obstacles:\n  - {color: pink}\n")),
            "inline.yaml:5:5: obstacles[0]: missing required key \"rect\" or \"cells\"");
  EXPECT_EQ(errorOf(withRobot(kJay, "obstacles:\n  - {rect: [1, 1, 2, 2], cells: [[3, 3]]}\n")),
            "inline.yaml:5:33: obstacles[0]: give either \"rect\" or \"cells\", not both");
}

// ---- types ----------------------------------------------------------------------------------

TEST(WorldErrors, StringWhereNumberExpected) {
  EXPECT_EQ(errorOf(withRobot("{name: Jay, start: [0, 0], goal: [20, 20], speed: fast}")),
            "inline.yaml:3:55: robots[0].speed: expected a number, found \"fast\"");
  EXPECT_EQ(errorOf(withRobot("{name: Jay, start: [0, 0], goal: [20, 20], speed: \"2\"}")),
            "inline.yaml:3:55: robots[0].speed: expected a number, found the string \"2\"");
  EXPECT_EQ(errorOf(withRobot(kJay, "weights:\n  turn:\n")),
            "inline.yaml:5:3: weights.turn: expected a number, found nothing (null)");
}

TEST(WorldErrors, ScalarWhereListOrMapExpected) {
  EXPECT_EQ(errorOf(kGrid + "robots: 5\n"),
            "inline.yaml:2:9: robots: expected a list of robots, found 5");
  EXPECT_EQ(errorOf("grid: [21, 21]\nrobots:\n  - " + kJay + "\n"),
            "inline.yaml:1:7: grid: expected a map, found a list of 2 values");
  EXPECT_EQ(errorOf(withRobot(kJay, "obstacles: {rect: [1, 1, 2, 2]}\n")),
            "inline.yaml:4:12: obstacles: expected a list of obstacles, found a map");
  EXPECT_EQ(errorOf(withRobot(kJay, "sim: fast\n")),
            "inline.yaml:4:6: sim: expected a map, found \"fast\"");
}

TEST(WorldErrors, RectOfOtherThanFourIntegers) {
  EXPECT_EQ(errorOf(withRobot(kJay, "obstacles:\n  - {rect: [1, 1, 2]}\n")),
            "inline.yaml:5:12: obstacles[0].rect: expected a rect [x0, y0, x1, y1] of 4 "
            "integers, found a list of 3 values");
  EXPECT_EQ(errorOf(withRobot(kJay, "obstacles:\n  - {rect: [1, 1, 2, x]}\n")),
            "inline.yaml:5:22: obstacles[0].rect: y1 must be an integer, found \"x\"");
  EXPECT_EQ(errorOf(withRobot(kJay, "obstacles:\n  - {rect: 4}\n")),
            "inline.yaml:5:12: obstacles[0].rect: expected a rect [x0, y0, x1, y1] of 4 "
            "integers, found 4");
}

TEST(WorldErrors, CellThatIsNotTwoIntegers) {
  EXPECT_EQ(errorOf(withRobot("{name: Jay, start: 0, goal: [20, 20]}")),
            "inline.yaml:3:24: robots[0].start: expected a cell [x, y] of two integers, found 0");
  EXPECT_EQ(errorOf(withRobot("{name: Jay, start: [0, 0, 0], goal: [20, 20]}")),
            "inline.yaml:3:24: robots[0].start: expected a cell [x, y] of two integers, found a "
            "list of 3 values");
  EXPECT_EQ(errorOf(withRobot("{name: Jay, start: {x: 0, y: 0}, goal: [20, 20]}")),
            "inline.yaml:3:24: robots[0].start: expected a cell [x, y] of two integers, found a "
            "map");
  EXPECT_EQ(errorOf(withRobot(kJay, "obstacles:\n  - {cells: [[1, 1], [2]]}\n")),
            "inline.yaml:5:22: obstacles[0].cells[1]: expected a cell [x, y] of two integers, "
            "found a list of 1 value");
  EXPECT_EQ(errorOf(withRobot(kJay, "obstacles:\n  - {cells: []}\n")),
            "inline.yaml:5:13: obstacles[0].cells: expected at least one cell [x, y]");
}

TEST(WorldErrors, NonIntegerCoordinate) {
  EXPECT_EQ(errorOf(withRobot("{name: Jay, start: [1.5, 0], goal: [20, 20]}")),
            "inline.yaml:3:25: robots[0].start: x must be an integer, found 1.5");
  EXPECT_EQ(errorOf(withRobot("{name: Jay, start: [0, 0], goal: [20, \"1\"]}")),
            "inline.yaml:3:43: robots[0].goal: y must be an integer, found the string \"1\"");
}

TEST(WorldErrors, NonIntegerGridSide) {
  EXPECT_EQ(errorOf("grid: {width: 20.5, height: 21}\nrobots:\n  - " + kJay + "\n"),
            "inline.yaml:1:15: grid.width: expected an integer, found 20.5");
}

TEST(WorldErrors, BadColors) {
  EXPECT_EQ(errorOf(withRobot("{name: Jay, color: rde, start: [0, 0], goal: [20, 20]}")),
            "inline.yaml:3:24: robots[0].color: unknown colour \"rde\" (did you mean \"red\"?); "
            "expected one of red, green, blue, yellow, orange, purple, pink, cyan, magenta, "
            "brown, gray, grey, black, white, or \"#rrggbb\"");
  EXPECT_EQ(errorOf(withRobot("{name: Jay, color: \"#12345\", start: [0, 0], goal: [20, 20]}")),
            "inline.yaml:3:24: robots[0].color: expected \"#rrggbb\" with 6 hex digits, found "
            "\"#12345\"");
  // an unquoted #rrggbb is a YAML comment, leaving the key without a value
  EXPECT_EQ(errorOf(kGrid + "robots:\n  - name: Jay\n    color: #ff0000\n    start: [0, 0]\n"
                            "    goal: [20, 20]\n"),
            "inline.yaml:4:5: robots[0].color: expected a colour name or \"#rrggbb\", found "
            "nothing (null) (quote hex colours: \"#ff0000\", since # starts a YAML comment)");
}

TEST(WorldErrors, UnknownRenderView) {
  EXPECT_EQ(errorOf(withRobot(kJay, "render: {view: tpo}\n")),
            "inline.yaml:4:16: render.view: unknown view \"tpo\" (did you mean \"top\"?); "
            "expected \"perspective\" or \"top\"");
}

TEST(WorldErrors, EmptyNames) {
  EXPECT_EQ(errorOf(withRobot("{name: \"\", start: [0, 0], goal: [20, 20]}")),
            "inline.yaml:3:12: robots[0].name: must not be empty");
  EXPECT_EQ(errorOf("name: \"\"\n" + withRobot(kJay)), "inline.yaml:1:7: name: must not be empty");
}

// ---- numbers --------------------------------------------------------------------------------

TEST(WorldErrors, NanAndInfinity) {
  EXPECT_EQ(errorOf(withRobot("{name: Jay, start: [0, 0], goal: [20, 20], speed: .nan}")),
            "inline.yaml:3:55: robots[0].speed: must be a finite number > 0 and <= 1000000, "
            "found .nan");
  EXPECT_EQ(errorOf(withRobot("{name: Jay, start: [0, 0], goal: [20, 20], size: -.inf}")),
            "inline.yaml:3:54: robots[0].size: must be a finite number > 0 and <= 100, found "
            "-.inf");
  EXPECT_EQ(errorOf(withRobot(kJay, "weights: {distance: 1e999}\n")),
            "inline.yaml:4:21: weights.distance: must be a finite number >= 0 and <= 1000000, "
            "found 1e999");
}

TEST(WorldErrors, AbsurdNumbers) {
  EXPECT_EQ(errorOf("grid: {width: 9000, height: 21}\nrobots:\n  - " + kJay + "\n"),
            "inline.yaml:1:15: grid.width: must be an integer in 1..8192, found 9000");
  EXPECT_EQ(errorOf(withRobot("{name: Jay, start: [0, 0], goal: [20, 20], speed: 2e6}")),
            "inline.yaml:3:55: robots[0].speed: must be a finite number > 0 and <= 1000000, "
            "found 2e6");
  EXPECT_EQ(errorOf(withRobot(kJay, "render: {width: 100000}\n")),
            "inline.yaml:4:17: render.width: must be an integer in 16..8192, found 100000");
  EXPECT_EQ(errorOf(withRobot(kJay, "sim: {dt: 0.000001, max_time: 1000}\n")),
            "inline.yaml:4:11: sim.dt: sim.max_time / sim.dt is 1000000000 steps, more than the "
            "limit of 100000000");
}

TEST(WorldErrors, NonPositiveValues) {
  EXPECT_EQ(errorOf(withRobot("{name: Jay, start: [0, 0], goal: [20, 20], speed: 0}")),
            "inline.yaml:3:55: robots[0].speed: must be a finite number > 0 and <= 1000000, "
            "found 0");
  EXPECT_EQ(errorOf(withRobot("{name: Jay, start: [0, 0], goal: [20, 20], size: -1}")),
            "inline.yaml:3:54: robots[0].size: must be a finite number > 0 and <= 100, found -1");
  EXPECT_EQ(errorOf("grid: {width: 21, height: 21, cell_size: 0}\nrobots:\n  - " + kJay + "\n"),
            "inline.yaml:1:42: grid.cell_size: must be a finite number > 0 and <= 1000, found 0");
  EXPECT_EQ(errorOf(withRobot(kJay, "sim: {dt: 0}\n")),
            "inline.yaml:4:11: sim.dt: must be a finite number > 0 and <= 10, found 0");
  EXPECT_EQ(errorOf(withRobot(kJay, "sim: {max_time: -3}\n")),
            "inline.yaml:4:17: sim.max_time: must be a finite number > 0 and <= 10000000, found "
            "-3");
  EXPECT_EQ(errorOf(withRobot(kJay, "render: {fps: 0}\n")),
            "inline.yaml:4:15: render.fps: must be a finite number > 0 and <= 1000, found 0");
  EXPECT_EQ(errorOf(withRobot(kJay, "render: {width: 0}\n")),
            "inline.yaml:4:17: render.width: must be an integer in 16..8192, found 0");
  EXPECT_EQ(errorOf(withRobot(kJay, "render: {height: -5}\n")),
            "inline.yaml:4:18: render.height: must be an integer in 16..8192, found -5");
  EXPECT_EQ(errorOf("grid: {width: 0, height: 21}\nrobots:\n  - " + kJay + "\n"),
            "inline.yaml:1:15: grid.width: must be an integer in 1..8192, found 0");
}

TEST(WorldErrors, CoordinationStrategyAndLimits) {
  EXPECT_EQ(errorOf(withRobot(kJay, "coordination: {strategy: wait}\n")),
            "inline.yaml:4:26: coordination.strategy: expected one of combined, velocity, detour, "
            "none, got 'wait'");
  EXPECT_EQ(errorOf(withRobot(kJay, "coordination: {max_exact_robots: 9}\n")),
            "inline.yaml:4:34: coordination.max_exact_robots: must be an integer in 1..8, found 9");
  EXPECT_EQ(errorOf(withRobot(kJay, "coordination: {wait_bound: -1}\n")),
            "inline.yaml:4:28: coordination.wait_bound: must be a finite number >= 0 and <= "
            "1000000, found -1");
  EXPECT_EQ(errorOf(withRobot(kJay, "coordination: {max_orders: 1.5}\n")),
            "inline.yaml:4:28: coordination.max_orders: expected an integer, found 1.5");
  EXPECT_EQ(errorOf(withRobot(kJay, "coordination: {proposers: 0}\n")),
            "inline.yaml:4:27: coordination.proposers: must be an integer in 1..1000, found 0");
  EXPECT_EQ(errorOf(withRobot(kJay, "coordination: {max_detour_rounds: 4}\n")),
            "inline.yaml:4:35: coordination.max_detour_rounds: no longer used: detours are "
            "planned in space-time (see max_orders, proposers)");
  const WorldSpec w = parseWorld("grid: {width: 21, height: 21}\nrobots:\n  - " + kJay +
                                     "\ncoordination: {strategy: velocity, max_expansions: 7, "
                                     "max_orders: 3, proposers: 5}\n",
                                 "inline.yaml");
  EXPECT_EQ(w.coordination.strategy, CoordinationSpec::Strategy::VelocityOnly);
  EXPECT_EQ(w.coordination.maxExpansions, 7);
  EXPECT_EQ(w.coordination.maxOrders, 3);
  EXPECT_EQ(w.coordination.proposers, 5);
}

TEST(WorldErrors, TooManyRobots) {
  std::string robots;
  for (int i = 0; i < 1001; ++i)
    robots += "  - {name: r" + std::to_string(i) + ", start: [" + std::to_string(i % 40) + ", " +
              std::to_string(i / 40) + "], goal: [0, 39]}\n";
  EXPECT_EQ(errorOf("grid: {width: 40, height: 40}\nrobots:\n" + robots),
            "inline.yaml:3:3: robots: at most 1000 robots, found 1001");
}

TEST(WorldErrors, NegativeValues) {
  EXPECT_EQ(errorOf(withRobot(kJay, "weights: {turn: -0.5}\n")),
            "inline.yaml:4:17: weights.turn: must be a finite number >= 0 and <= 1000000, found "
            "-0.5");
  EXPECT_EQ(errorOf(withRobot(kJay, "coordination: {idle: -1}\n")),
            "inline.yaml:4:22: coordination.idle: must be a finite number >= 0 and <= 1000000, "
            "found -1");
  EXPECT_EQ(errorOf(withRobot(kJay, "coordination: {safety_margin: -0.1}\n")),
            "inline.yaml:4:31: coordination.safety_margin: must be a finite number >= 0 and <= "
            "100, found -0.1");
  EXPECT_EQ(errorOf(withRobot("{name: Jay, start: [0, 0], goal: [20, 20], priority: -1}")),
            "inline.yaml:3:58: robots[0].priority: must be a finite number >= 0 and <= 1000000, "
            "found -1");
  EXPECT_EQ(errorOf(withRobot("{name: Jay, start: [0, 0], goal: [20, 20], sensor_range: -2}")),
            "inline.yaml:3:62: robots[0].sensor_range: must be a finite number >= 0 and <= "
            "16384, found -2");
  EXPECT_EQ(errorOf(withRobot(kJay, "events:\n  - {at: -1, drop: {cells: [[5, 5]]}}\n")),
            "inline.yaml:5:10: events[0].at: must be a finite number >= 0 and <= 10000000, found "
            "-1");
}

TEST(WorldErrors, TimeStepLongerThanRun) {
  EXPECT_EQ(errorOf(withRobot(kJay, "sim: {dt: 2, max_time: 1}\n")),
            "inline.yaml:4:11: sim.dt: must not exceed sim.max_time (1)");
}

// ---- cells against the grid -----------------------------------------------------------------

TEST(WorldErrors, CellsOutsideTheGrid) {
  EXPECT_EQ(errorOf(withRobot(kJay) + "  - {name: Stella, start: [20, 0], goal: [25, 3]}\n"),
            "inline.yaml:4:42: robots[1].goal: cell (25,3) is outside the 21x21 grid");
  EXPECT_EQ(errorOf(withRobot("{name: Jay, start: [-1, 0], goal: [20, 20]}")),
            "inline.yaml:3:24: robots[0].start: cell (-1,0) is outside the 21x21 grid");
  EXPECT_EQ(errorOf(withRobot(kJay, "obstacles:\n  - {cells: [[3, 3], [3, 21]]}\n")),
            "inline.yaml:5:22: obstacles[0].cells[1]: cell (3,21) is outside the 21x21 grid");
  EXPECT_EQ(errorOf(withRobot(kJay, "obstacles:\n  - {rect: [9, 4, 21, 6]}\n")),
            "inline.yaml:5:12: obstacles[0].rect: corner (21,6) is outside the 21x21 grid");
  EXPECT_EQ(errorOf(withRobot(kJay, "hidden_obstacles:\n  - {rect: [-2, 4, 1, 6]}\n")),
            "inline.yaml:5:12: hidden_obstacles[0].rect: corner (-2,4) is outside the 21x21 "
            "grid");
  EXPECT_EQ(errorOf(withRobot(kJay,
                              "events:\n  - {at: 1, drop: {cells: [[1, 1]]}}\n"
                              "  - {at: 2, drop: {cells: [[1, 1]]}}\n"
                              "  - {at: 3, drop: {cells: [[1, 1], [30, 1]]}}\n")),
            "inline.yaml:7:36: events[2].drop.cells[1]: cell (30,1) is outside the 21x21 grid");
}

TEST(WorldErrors, InvertedRect) {
  EXPECT_EQ(errorOf(withRobot(kJay, "obstacles:\n  - {rect: [11, 4, 9, 6]}\n")),
            "inline.yaml:5:12: obstacles[0].rect: x0 = 11 is greater than x1 = 9; a rect is "
            "[x0, y0, x1, y1] with x0 <= x1");
  EXPECT_EQ(errorOf(withRobot(kJay, "obstacles:\n  - {rect: [9, 6, 11, 4]}\n")),
            "inline.yaml:5:12: obstacles[0].rect: y0 = 6 is greater than y1 = 4; a rect is "
            "[x0, y0, x1, y1] with y0 <= y1");
}

TEST(WorldErrors, StartOrGoalInsideObstacle) {
  const std::string obstacles =
      "obstacles:\n  - {cells: [[5, 5]]}\n  - {rect: [18, 18, 20, 20], color: pink}\n";
  EXPECT_EQ(errorOf(withRobot(kJay, obstacles)),
            "inline.yaml:3:38: robots[0].goal: goal cell (20,20) is inside obstacles[1]");
  EXPECT_EQ(errorOf(withRobot("{name: Jay, start: [5, 5], goal: [10, 10]}", obstacles)),
            "inline.yaml:3:24: robots[0].start: start cell (5,5) is inside obstacles[0]");
}

TEST(WorldErrors, StartInsideHiddenObstacle) {
  EXPECT_EQ(errorOf(withRobot(kJay,
                              "hidden_obstacles:\n  - {cells: [[1, 1]]}\n"
                              "  - {rect: [0, 0, 1, 1]}\n")),
            "inline.yaml:3:24: robots[0].start: start cell (0,0) is inside hidden_obstacles[1]; "
            "a robot cannot start inside an obstacle");
}

TEST(WorldErrors, GoalInsideHiddenObstacleIsAllowed) {
  EXPECT_EQ(errorOf(withRobot(kJay, "hidden_obstacles:\n  - {rect: [19, 19, 20, 20]}\n")),
            "no error");
}

// ---- robots ---------------------------------------------------------------------------------

TEST(WorldErrors, EmptyRobotList) {
  EXPECT_EQ(errorOf(kGrid + "robots: []\n"),
            "inline.yaml:2:9: robots: expected at least one robot");
}

TEST(WorldErrors, DuplicateRobotNames) {
  EXPECT_EQ(errorOf(withRobot(kJay) + "  - {name: Jay, start: [20, 0], goal: [0, 20]}\n"),
            "inline.yaml:4:12: robots[1].name: duplicate robot name \"Jay\" (also robots[0])");
}

TEST(WorldErrors, SharedStartOrGoal) {
  EXPECT_EQ(errorOf(withRobot(kJay) + "  - {name: Stella, start: [0, 0], goal: [0, 20]}\n"),
            "inline.yaml:4:27: robots[1].start: robots \"Jay\" and \"Stella\" both start at (0,0)");
  EXPECT_EQ(errorOf(withRobot(kJay) + "  - {name: Stella, start: [20, 0], goal: [20, 20]}\n"),
            "inline.yaml:4:42: robots[1].goal: robots \"Jay\" and \"Stella\" share the goal "
            "(20,20)");
}

// ---- map and terrain ------------------------------------------------------------------------

TEST(WorldErrors, MissingMapFile) {
  EXPECT_EQ(errorOf("map: {movingai: maps/none.map}\nrobots:\n  - " + kJay + "\n"),
            "inline.yaml:1:17: map.movingai: cannot open map file \"maps/none.map\"");
}

TEST(WorldErrors, MissingMapFileResolvedAgainstWorldDirectory) {
  TempDir dir;
  const std::string world =
      dir.write("w.yaml", "map: {movingai: ../maps/none.map}\nrobots:\n  - " + kJay + "\n");
  try {
    loadWorld(world);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string resolved =
        (std::filesystem::path(world).parent_path().parent_path() / "maps/none.map").string();
    EXPECT_EQ(std::string(e.what()),
              world + ":1:17: map.movingai: cannot open map file \"" + resolved + "\"");
  }
}

TEST(WorldErrors, MalformedMapFilePropagatesItsLocation) {
  TempDir dir;
  const std::string map = dir.write("bad.map", "type octile\nheight 2\nwidth 3\nmap\n...\n..\n");
  EXPECT_EQ(errorOf("map: {movingai: " + map + "}\nrobots:\n  - " + kJay + "\n"),
            map + ":6:3: map: row 1 has 2 characters, expected 3");
}

TEST(WorldErrors, GridDisagreesWithMap) {
  const std::string map = FLEET_TEST_DATA_DIR "/movingai/empty-8-8.map";
  EXPECT_EQ(
      errorOf("map: {movingai: " + map +
              "}\ngrid: {width: 8, height: 21}\nrobots:\n"
              "  - {name: Jay, start: [0, 0], goal: [7, 7]}\n"),
      "inline.yaml:2:26: grid.height: 21 disagrees with the height 8 of the map \"" + map + "\"");
}

TEST(WorldErrors, StartBlockedInTheMap) {
  TempDir dir;
  const std::string map =
      dir.write("m.map", "type octile\nheight 3\nwidth 3\nmap\n...\n.@.\n...\n");
  EXPECT_EQ(
      errorOf("map: {movingai: " + map +
              "}\nrobots:\n"
              "  - {name: Jay, start: [1, 1], goal: [2, 2]}\n"),
      "inline.yaml:3:24: robots[0].start: start cell (1,1) is blocked in the map \"" + map + "\"");
}

TEST(WorldErrors, TerrainOfTheWrongShape) {
  std::string rows = "terrain:\n  elevation:\n";
  for (int y = 0; y < 21; ++y) {
    rows += "    - [";
    for (int x = 0; x < (y == 3 ? 20 : 21); ++x) rows += x == 0 ? "0" : ", 0";
    rows += "]\n";
  }
  EXPECT_EQ(errorOf(withRobot(kJay, rows)),
            "inline.yaml:9:7: terrain.elevation[3]: row has 20 values, expected 21");
  EXPECT_EQ(errorOf(withRobot(kJay, "terrain: {elevation: [[0, 1], [1, 2]]}\n")),
            "inline.yaml:4:22: terrain.elevation: has 2 rows, expected 21 (one per grid row, "
            "y = 0 first)");
}

TEST(WorldErrors, TerrainValueNotANumber) {
  TempDir dir;
  const std::string map = dir.write("m.map", "type octile\nheight 2\nwidth 2\nmap\n..\n..\n");
  EXPECT_EQ(errorOf("map: {movingai: " + map +
                    "}\nterrain: {elevation: [[0, 1], [1, high]]}\n"
                    "robots:\n  - {name: Jay, start: [0, 0], goal: [1, 1]}\n"),
            "inline.yaml:2:35: terrain.elevation[1][1]: expected a number, found \"high\"");
}

// ---- files ----------------------------------------------------------------------------------

TEST(WorldErrors, MissingWorldFile) {
  try {
    loadWorld("/nonexistent/fleet/x.yaml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/fleet/x.yaml: cannot open file");
    EXPECT_EQ(e.diagnostic().where.line, 0);
  }
}

// ---- robustness -----------------------------------------------------------------------------

// every single-character deletion or replacement of a full world is either accepted or an
// InputError with a location; nothing else escapes (no yaml-cpp exceptions, no crashes)
TEST(WorldErrors, MutatedWorldsOnlyThrowInputError) {
  const std::string world =
      "name: m\ngrid: {width: 21, height: 21, cell_size: 1.0}\n"
      "obstacles:\n  - {rect: [9, 4, 11, 6], color: pink}\n  - {cells: [[3, 3], [3, 4]]}\n"
      "hidden_obstacles:\n  - {rect: [14, 12, 15, 13], color: purple}\n"
      "events:\n  - {at: 4.0, drop: {rect: [12, 12, 13, 13], color: \"#aa00ff\"}}\n"
      "robots:\n  - {name: Jay, color: red, start: [0, 0], goal: [20, 20], speed: 1.0}\n"
      "  - name: Stella\n    start: [20, 0]\n    goal: [0, 20]\n"
      "weights: {distance: 1.0, slope: 0.0, obstacle: 0.0, obstacle_radius: 2, turn: 0.0}\n"
      "coordination: {obstacle: 0.0, distance: 1.0, idle: 1.0, giveway: 0.0}\n"
      "sim: {dt: 0.016666667, max_time: 300}\nrender: {width: 800, height: 800, view: top}\n";
  ASSERT_EQ(errorOf(world), "no error");
  using namespace std::string_literals;
  const std::string replacements = "\0:[]{}-,#\"'&*!|>%@ \n\t9"s;
  int rejected = 0;
  for (std::size_t i = 0; i < world.size(); ++i) {
    std::vector<std::string> variants{world.substr(0, i) + world.substr(i + 1)};
    for (char c : replacements) variants.push_back(world.substr(0, i) + c + world.substr(i + 1));
    for (const std::string& text : variants) {
      const std::string error = errorOf(text);
      ASSERT_EQ(error.find("unexpected exception"), std::string::npos) << error << "\n" << text;
      if (error != "no error") {
        ++rejected;
        ASSERT_EQ(error.rfind("inline.yaml:", 0), 0u) << error;
      }
    }
  }
  EXPECT_GT(rejected, 0);
}

}  // namespace
}  // namespace fleet
