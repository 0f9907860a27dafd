// The schema extensions of the simulation issue: sim.sensor_rate, robots[i].line_of_sight and
// the `expect:` block of regression expectations (parsing, defaults and every rejection).

#include <gtest/gtest.h>

#include <string>

#include "fleet/core/diagnostic.hpp"
#include "fleet/world/world_loader.hpp"
#include "support/world_text.hpp"

namespace fleet {
namespace {

using testing::kTwoRobots;

using testing::errorOf;

// ---- defaults -------------------------------------------------------------------------------

TEST(WorldExpect, Defaults) {
  const WorldSpec w = parseWorld(kTwoRobots, "inline.yaml");
  EXPECT_EQ(w.sim.sensorRate, 10.0);
  ASSERT_EQ(w.robots.size(), 2u);
  EXPECT_TRUE(w.robots[0].lineOfSight);
  EXPECT_TRUE(w.robots[1].lineOfSight);
  EXPECT_FALSE(w.expect.present);
  EXPECT_FALSE(w.expect.status);
  EXPECT_FALSE(w.expect.allArrive);
  EXPECT_FALSE(w.expect.maxMakespan);
  EXPECT_FALSE(w.expect.maxRobotRobotContacts);
  EXPECT_FALSE(w.expect.maxRobotObstacleContacts);
  EXPECT_TRUE(w.expect.robots.empty());
}

TEST(WorldExpect, EmptyExpectBlockIsPresentButChecksNothing) {
  const WorldSpec w = parseWorld(kTwoRobots + "expect: {}\n", "inline.yaml");
  EXPECT_TRUE(w.expect.present);
  EXPECT_FALSE(w.expect.status);
  EXPECT_FALSE(w.expect.allArrive);
  EXPECT_TRUE(w.expect.robots.empty());
}

// ---- parsing --------------------------------------------------------------------------------

TEST(WorldExpect, SensorRate) {
  EXPECT_EQ(parseWorld(kTwoRobots + "sim: {sensor_rate: 30}\n", "inline.yaml").sim.sensorRate,
            30.0);
  EXPECT_EQ(parseWorld(kTwoRobots + "sim: {sensor_rate: 0.5}\n", "inline.yaml").sim.sensorRate,
            0.5);
  EXPECT_EQ(parseWorld(kTwoRobots + "sim: {sensor_rate: 1000}\n", "inline.yaml").sim.sensorRate,
            1000.0);
}

TEST(WorldExpect, LineOfSight) {
  const WorldSpec w = parseWorld(
      "grid: {width: 21, height: 21}\n"
      "robots:\n"
      "  - {name: Jay, start: [0, 0], goal: [20, 20], line_of_sight: false}\n"
      "  - {name: Stella, start: [20, 0], goal: [0, 20], line_of_sight: true}\n"
      "  - {name: Kim, start: [5, 0], goal: [5, 20], line_of_sight: FALSE}\n",
      "inline.yaml");
  EXPECT_FALSE(w.robots[0].lineOfSight);
  EXPECT_TRUE(w.robots[1].lineOfSight);
  EXPECT_FALSE(w.robots[2].lineOfSight);
}

TEST(WorldExpect, FullBlock) {
  const WorldSpec w = parseWorld(kTwoRobots +
                                     "expect:\n"
                                     "  status: ok\n"
                                     "  all_arrive: true\n"
                                     "  max_makespan: 40.0\n"
                                     "  robot_robot_contacts: 0\n"
                                     "  robot_obstacle_contacts: 2\n"
                                     "  robots:\n"
                                     "    Stella: {reaches_goal: false}\n"
                                     "    Jay: {reaches_goal: true, max_arrival_time: 35.0,\n"
                                     "          max_idle_time: 2.0, min_replans: 1, "
                                     "max_replans: 3}\n",
                                 "inline.yaml");
  const ExpectSpec& e = w.expect;
  EXPECT_TRUE(e.present);
  EXPECT_EQ(e.status, "ok");
  EXPECT_EQ(e.allArrive, true);
  EXPECT_EQ(e.maxMakespan, 40.0);
  EXPECT_EQ(e.maxRobotRobotContacts, 0);
  EXPECT_EQ(e.maxRobotObstacleContacts, 2);
  ASSERT_EQ(e.robots.size(), 2u);
  // file order, not robot order
  EXPECT_EQ(e.robots[0].name, "Stella");
  EXPECT_EQ(e.robots[0].reachesGoal, false);
  EXPECT_FALSE(e.robots[0].maxArrivalTime);
  EXPECT_FALSE(e.robots[0].maxIdleTime);
  EXPECT_FALSE(e.robots[0].minReplans);
  EXPECT_FALSE(e.robots[0].maxReplans);
  EXPECT_EQ(e.robots[1].name, "Jay");
  EXPECT_EQ(e.robots[1].reachesGoal, true);
  EXPECT_EQ(e.robots[1].maxArrivalTime, 35.0);
  EXPECT_EQ(e.robots[1].maxIdleTime, 2.0);
  EXPECT_EQ(e.robots[1].minReplans, 1);
  EXPECT_EQ(e.robots[1].maxReplans, 3);
}

TEST(WorldExpect, EveryStatus) {
  for (const char* status : {"ok", "timeout", "unreachable", "deadlock", "trapped"}) {
    const WorldSpec w =
        parseWorld(kTwoRobots + "expect: {status: " + status + "}\n", "inline.yaml");
    EXPECT_EQ(w.expect.status, status);
  }
}

TEST(WorldExpect, EqualReplanBoundsAndZeroLimits) {
  const WorldSpec w = parseWorld(kTwoRobots +
                                     "expect:\n"
                                     "  max_makespan: 0\n"
                                     "  robots: {Jay: {min_replans: 2, max_replans: 2, "
                                     "max_idle_time: 0}}\n",
                                 "inline.yaml");
  EXPECT_EQ(w.expect.maxMakespan, 0.0);
  ASSERT_EQ(w.expect.robots.size(), 1u);
  EXPECT_EQ(w.expect.robots[0].minReplans, 2);
  EXPECT_EQ(w.expect.robots[0].maxReplans, 2);
  EXPECT_EQ(w.expect.robots[0].maxIdleTime, 0.0);
}

TEST(WorldExpect, RobotWithEmptyExpectations) {
  const WorldSpec w = parseWorld(kTwoRobots + "expect: {robots: {Jay: {}}}\n", "inline.yaml");
  ASSERT_EQ(w.expect.robots.size(), 1u);
  EXPECT_EQ(w.expect.robots[0].name, "Jay");
  EXPECT_FALSE(w.expect.robots[0].reachesGoal);
}

// ---- rejections -----------------------------------------------------------------------------

TEST(WorldExpect, BadSensorRate) {
  EXPECT_EQ(errorOf(kTwoRobots + "sim: {sensor_rate: 0}\n"),
            "inline.yaml:5:20: sim.sensor_rate: must be a finite number > 0 and <= 1000, found 0");
  EXPECT_EQ(errorOf(kTwoRobots + "sim: {sensor_rate: -1}\n"),
            "inline.yaml:5:20: sim.sensor_rate: must be a finite number > 0 and <= 1000, found -1");
  EXPECT_EQ(errorOf(kTwoRobots + "sim: {sensor_rate: 1001}\n"),
            "inline.yaml:5:20: sim.sensor_rate: must be a finite number > 0 and <= 1000, found "
            "1001");
  EXPECT_EQ(errorOf(kTwoRobots + "sim: {sensor_rate: fast}\n"),
            "inline.yaml:5:20: sim.sensor_rate: expected a number, found \"fast\"");
  EXPECT_EQ(errorOf(kTwoRobots + "sim: {sensor_rat: 3}\n"),
            "inline.yaml:5:7: sim: unknown key \"sensor_rat\" (did you mean \"sensor_rate\"?)");
}

TEST(WorldExpect, LineOfSightNotABool) {
  const std::string head =
      "grid: {width: 21, height: 21}\nrobots:\n  - {name: Jay, start: [0, 0], goal: [20, 20], ";
  EXPECT_EQ(errorOf(head + "line_of_sight: 1}\n"),
            "inline.yaml:3:63: robots[0].line_of_sight: expected true or false, found 1");
  EXPECT_EQ(errorOf(head + "line_of_sight: yes}\n"),
            "inline.yaml:3:63: robots[0].line_of_sight: expected true or false, found \"yes\"");
  EXPECT_EQ(errorOf(head + "line_of_sight: \"true\"}\n"),
            "inline.yaml:3:63: robots[0].line_of_sight: expected true or false, found the string "
            "\"true\"");
  EXPECT_EQ(errorOf(head + "line_of_sight: [true]}\n"),
            "inline.yaml:3:63: robots[0].line_of_sight: expected true or false, found a list of 1 "
            "value");
  EXPECT_EQ(errorOf(head + "line_of_sigth: true}\n"),
            "inline.yaml:3:48: robots[0]: unknown key \"line_of_sigth\" (did you mean "
            "\"line_of_sight\"?)");
}

TEST(WorldExpect, UnknownKeys) {
  EXPECT_EQ(errorOf(kTwoRobots + "expect: {all_arrived: true}\n"),
            "inline.yaml:5:10: expect: unknown key \"all_arrived\" (did you mean \"all_arrive\"?)");
  EXPECT_EQ(errorOf(kTwoRobots + "expect: {robots: {Jay: {max_replan: 3}}}\n"),
            "inline.yaml:5:25: expect.robots.Jay: unknown key \"max_replan\" (did you mean "
            "\"max_replans\"?)");
  EXPECT_EQ(errorOf(kTwoRobots + "expekt: {status: ok}\n"),
            "inline.yaml:5:1: unknown key \"expekt\" (did you mean \"expect\"?)");
}

TEST(WorldExpect, UnknownRobotName) {
  EXPECT_EQ(errorOf(kTwoRobots + "expect:\n  robots:\n    Jya: {reaches_goal: true}\n"),
            "inline.yaml:7:5: expect.robots.Jya: no robot named \"Jya\" (did you mean \"Jay\"?)");
  EXPECT_EQ(errorOf(kTwoRobots + "expect:\n  robots:\n    Zebedee: {reaches_goal: true}\n"),
            "inline.yaml:7:5: expect.robots.Zebedee: no robot named \"Zebedee\"");
}

TEST(WorldExpect, RobotNamedTwice) {
  EXPECT_EQ(errorOf(kTwoRobots + "expect:\n  robots:\n    Jay: {}\n    Jay: {}\n"),
            "inline.yaml:8:5: expect.robots: duplicate key \"Jay\" (first given at line 7)");
}

TEST(WorldExpect, MinReplansAboveMax) {
  EXPECT_EQ(errorOf(kTwoRobots + "expect: {robots: {Jay: {min_replans: 4, max_replans: 3}}}\n"),
            "inline.yaml:5:38: expect.robots.Jay.min_replans: 4 is greater than max_replans (3)");
}

TEST(WorldExpect, BadStatus) {
  EXPECT_EQ(errorOf(kTwoRobots + "expect: {status: okay}\n"),
            "inline.yaml:5:18: expect.status: unknown status \"okay\" (did you mean \"ok\"?); "
            "expected one of \"ok\", \"timeout\", \"unreachable\", \"deadlock\", \"trapped\"");
  EXPECT_EQ(errorOf(kTwoRobots + "expect: {status: finished}\n"),
            "inline.yaml:5:18: expect.status: unknown status \"finished\"; expected one of "
            "\"ok\", \"timeout\", \"unreachable\", \"deadlock\", \"trapped\"");
  EXPECT_EQ(errorOf(kTwoRobots + "expect: {status: [ok]}\n"),
            "inline.yaml:5:18: expect.status: expected a string, found a list of 1 value");
}

TEST(WorldExpect, BadTypesAndRanges) {
  EXPECT_EQ(errorOf(kTwoRobots + "expect: {all_arrive: 1}\n"),
            "inline.yaml:5:22: expect.all_arrive: expected true or false, found 1");
  EXPECT_EQ(errorOf(kTwoRobots + "expect: {max_makespan: -1}\n"),
            "inline.yaml:5:24: expect.max_makespan: must be a finite number >= 0 and <= "
            "10000000, found -1");
  EXPECT_EQ(errorOf(kTwoRobots + "expect: {max_makespan: .inf}\n"),
            "inline.yaml:5:24: expect.max_makespan: must be a finite number >= 0 and <= "
            "10000000, found .inf");
  EXPECT_EQ(errorOf(kTwoRobots + "expect: {robot_robot_contacts: -1}\n"),
            "inline.yaml:5:32: expect.robot_robot_contacts: must be an integer in 0..1000000000, "
            "found -1");
  EXPECT_EQ(errorOf(kTwoRobots + "expect: {robot_obstacle_contacts: 0.5}\n"),
            "inline.yaml:5:35: expect.robot_obstacle_contacts: expected an integer, found 0.5");
  EXPECT_EQ(errorOf(kTwoRobots + "expect: {robots: {Jay: {reaches_goal: maybe}}}\n"),
            "inline.yaml:5:39: expect.robots.Jay.reaches_goal: expected true or false, found "
            "\"maybe\"");
  EXPECT_EQ(errorOf(kTwoRobots + "expect: {robots: {Jay: {max_arrival_time: -2}}}\n"),
            "inline.yaml:5:43: expect.robots.Jay.max_arrival_time: must be a finite number >= 0 "
            "and <= 10000000, found -2");
  EXPECT_EQ(errorOf(kTwoRobots + "expect: {robots: {Jay: {max_idle_time: \"2\"}}}\n"),
            "inline.yaml:5:40: expect.robots.Jay.max_idle_time: expected a number, found the "
            "string \"2\"");
  EXPECT_EQ(errorOf(kTwoRobots + "expect: {robots: {Jay: {min_replans: -1}}}\n"),
            "inline.yaml:5:38: expect.robots.Jay.min_replans: must be an integer in "
            "0..1000000000, found -1");
}

TEST(WorldExpect, WrongShapes) {
  EXPECT_EQ(errorOf(kTwoRobots + "expect: [ok]\n"),
            "inline.yaml:5:9: expect: expected a map, found a list of 1 value");
  EXPECT_EQ(errorOf(kTwoRobots + "expect:\n"),
            "inline.yaml:5:1: expect: expected a map, found nothing (null)");
  EXPECT_EQ(errorOf(kTwoRobots + "expect: {robots: [Jay]}\n"),
            "inline.yaml:5:18: expect.robots: expected a map, found a list of 1 value");
  EXPECT_EQ(errorOf(kTwoRobots + "expect: {robots: {Jay: true}}\n"),
            "inline.yaml:5:24: expect.robots.Jay: expected a map, found true");
  EXPECT_EQ(errorOf(kTwoRobots + "expect: {robots: {[Jay]: {}}}\n"),
            "inline.yaml:5:19: expect.robots: expected a key name, found a list of 1 value");
}

}  // namespace
}  // namespace fleet
