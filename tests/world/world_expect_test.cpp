// The schema extensions of the simulation issue: sim.sensor_rate, robots[i].line_of_sight and
// the `expect:` block of regression expectations (parsing, defaults and every rejection).

#include <gtest/gtest.h>

#include <string>
#include <vector>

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

// ---- halts, arrives, waits_for, detours -----------------------------------------------------

TEST(WorldExpect, HaltsArrivesWaitsForDetours) {
  const WorldSpec w =
      parseWorld(kTwoRobots +
                     "expect:\n"
                     "  halts:\n"
                     "    - {robot: Stella, from: [8.5, 9.5], duration: [0.5, 1.5]}\n"
                     "    - {robot: Jay, duration: [0, 0]}\n"
                     "    - {robot: Jay}\n"
                     "  arrives: {robot: Jay, before: 25}\n"
                     "  waits_for: {Jay: [Stella], Stella: []}\n"
                     "  detours: {Jay: 1, Stella: [0, 2]}\n",
                 "inline.yaml");
  const ExpectSpec& e = w.expect;
  ASSERT_EQ(e.halts.size(), 3u);
  EXPECT_EQ(e.halts[0].robot, "Stella");
  ASSERT_TRUE(e.halts[0].from && e.halts[0].duration);
  EXPECT_EQ(e.halts[0].from->lo, 8.5);
  EXPECT_EQ(e.halts[0].from->hi, 9.5);
  EXPECT_EQ(e.halts[0].duration->lo, 0.5);
  EXPECT_EQ(e.halts[0].duration->hi, 1.5);
  EXPECT_EQ(e.halts[1].robot, "Jay");
  EXPECT_FALSE(e.halts[1].from);
  ASSERT_TRUE(e.halts[1].duration);
  EXPECT_EQ(e.halts[1].duration->hi, 0.0);
  EXPECT_FALSE(e.halts[2].from || e.halts[2].duration);
  ASSERT_EQ(e.arrives.size(), 1u);
  EXPECT_EQ(e.arrives[0].robot, "Jay");
  EXPECT_EQ(e.arrives[0].before, 25.0);
  EXPECT_FALSE(e.arrives[0].after);
  ASSERT_EQ(e.waitsFor.size(), 2u);
  EXPECT_EQ(e.waitsFor[0].robot, "Jay");
  EXPECT_EQ(e.waitsFor[0].robots, std::vector<std::string>{"Stella"});
  EXPECT_EQ(e.waitsFor[1].robot, "Stella");
  EXPECT_TRUE(e.waitsFor[1].robots.empty());
  ASSERT_EQ(e.detours.size(), 2u);
  EXPECT_EQ(e.detours[0].robot, "Jay");
  EXPECT_EQ(e.detours[0].min, 1);
  EXPECT_EQ(e.detours[0].max, 1);
  EXPECT_EQ(e.detours[1].robot, "Stella");
  EXPECT_EQ(e.detours[1].min, 0);
  EXPECT_EQ(e.detours[1].max, 2);
}

TEST(WorldExpect, ArrivesAsAListAndHaltAsOneMap) {
  const WorldSpec w =
      parseWorld(kTwoRobots +
                     "expect:\n"
                     "  arrives: [{robot: Jay, after: 10, before: 25}, {robot: Stella, after: 5}]\n"
                     "  halts: {robot: Stella, from: [9, 9]}\n",
                 "inline.yaml");
  ASSERT_EQ(w.expect.arrives.size(), 2u);
  EXPECT_EQ(w.expect.arrives[0].after, 10.0);
  EXPECT_EQ(w.expect.arrives[0].before, 25.0);
  EXPECT_EQ(w.expect.arrives[1].robot, "Stella");
  EXPECT_EQ(w.expect.arrives[1].after, 5.0);
  EXPECT_FALSE(w.expect.arrives[1].before);
  ASSERT_EQ(w.expect.halts.size(), 1u);
  EXPECT_EQ(w.expect.halts[0].from->lo, 9.0);
  EXPECT_EQ(w.expect.halts[0].from->hi, 9.0);
}

TEST(WorldExpect, NewKindsRejectUnknownRobots) {
  EXPECT_EQ(errorOf(kTwoRobots + "expect:\n  halts: [{robot: Stela, from: [1, 2]}]\n"),
            "inline.yaml:6:19: expect.halts[0].robot: no robot named \"Stela\" (did you mean "
            "\"Stella\"?)");
  EXPECT_EQ(errorOf(kTwoRobots + "expect:\n  arrives: {robot: Kim, before: 25}\n"),
            "inline.yaml:6:20: expect.arrives.robot: no robot named \"Kim\"");
  EXPECT_EQ(errorOf(kTwoRobots + "expect:\n  waits_for: {Jya: [Stella]}\n"),
            "inline.yaml:6:15: expect.waits_for.Jya: no robot named \"Jya\" (did you mean "
            "\"Jay\"?)");
  EXPECT_EQ(errorOf(kTwoRobots + "expect:\n  waits_for: {Jay: [Stella, Stela]}\n"),
            "inline.yaml:6:29: expect.waits_for.Jay[1]: no robot named \"Stela\" (did you mean "
            "\"Stella\"?)");
  EXPECT_EQ(errorOf(kTwoRobots + "expect:\n  detours: {Jim: 1}\n"),
            "inline.yaml:6:13: expect.detours.Jim: no robot named \"Jim\" (did you mean "
            "\"Jay\"?)");
}

TEST(WorldExpect, NewKindsRejectBadRanges) {
  EXPECT_EQ(errorOf(kTwoRobots + "expect:\n  halts: [{robot: Jay, from: [9.5, 8.5]}]\n"),
            "inline.yaml:6:30: expect.halts[0].from: the range is empty: lo = 9.5 is greater "
            "than hi = 8.5");
  EXPECT_EQ(errorOf(kTwoRobots + "expect:\n  halts: [{robot: Jay, duration: [1]}]\n"),
            "inline.yaml:6:34: expect.halts[0].duration: expected a range [lo, hi] of two "
            "numbers, found a list of 1 value");
  EXPECT_EQ(errorOf(kTwoRobots + "expect:\n  halts: [{robot: Jay, duration: 1.5}]\n"),
            "inline.yaml:6:34: expect.halts[0].duration: expected a range [lo, hi] of two "
            "numbers, found 1.5");
  EXPECT_EQ(errorOf(kTwoRobots + "expect:\n  halts: [{robot: Jay, from: [-1, 2]}]\n"),
            "inline.yaml:6:31: expect.halts[0].from[0]: must be a finite number >= 0 and <= "
            "10000000, found -1");
  EXPECT_EQ(errorOf(kTwoRobots + "expect:\n  halts: [{from: [1, 2]}]\n"),
            "inline.yaml:6:11: expect.halts[0]: missing required key \"robot\"");
  EXPECT_EQ(errorOf(kTwoRobots + "expect:\n  halts: [{robot: Jay, form: [1, 2]}]\n"),
            "inline.yaml:6:24: expect.halts[0]: unknown key \"form\" (did you mean \"from\"?)");
  EXPECT_EQ(errorOf(kTwoRobots + "expect:\n  arrives: {robot: Jay, after: 30, before: 25}\n"),
            "inline.yaml:6:32: expect.arrives.after: 30 is greater than before (25)");
  EXPECT_EQ(errorOf(kTwoRobots + "expect:\n  arrives: {robot: Jay, before: -1}\n"),
            "inline.yaml:6:33: expect.arrives.before: must be a finite number >= 0 and <= "
            "10000000, found -1");
  EXPECT_EQ(errorOf(kTwoRobots + "expect:\n  detours: {Jay: [3, 1]}\n"),
            "inline.yaml:6:18: expect.detours.Jay: the range is empty: min = 3 is greater than "
            "max = 1");
  EXPECT_EQ(errorOf(kTwoRobots + "expect:\n  detours: {Jay: -1}\n"),
            "inline.yaml:6:18: expect.detours.Jay: must be an integer in 0..1000000000, found -1");
  EXPECT_EQ(errorOf(kTwoRobots + "expect:\n  detours: {Jay: [1, 2, 3]}\n"),
            "inline.yaml:6:18: expect.detours.Jay: expected a count or a range [min, max] of two "
            "integers, found a list of 3 values");
  EXPECT_EQ(errorOf(kTwoRobots + "expect:\n  waits_for: {Jay: Stella}\n"),
            "inline.yaml:6:20: expect.waits_for.Jay: expected a list of robot names, found "
            "\"Stella\"");
  EXPECT_EQ(errorOf(kTwoRobots + "expect:\n  waits_for: {Jay: [Jay]}\n"),
            "inline.yaml:6:21: expect.waits_for.Jay[0]: a robot cannot wait for itself");
  EXPECT_EQ(errorOf(kTwoRobots + "expect:\n  waits_for: {Jay: [Stella, Stella]}\n"),
            "inline.yaml:6:29: expect.waits_for.Jay[1]: \"Stella\" is listed twice");
  EXPECT_EQ(errorOf(kTwoRobots + "expect:\n  waits_for: [Jay]\n"),
            "inline.yaml:6:14: expect.waits_for: expected a map, found a list of 1 value");
  EXPECT_EQ(errorOf(kTwoRobots + "expect:\n  halt: []\n"),
            "inline.yaml:6:3: expect: unknown key \"halt\" (did you mean \"halts\"?)");
}

}  // namespace
}  // namespace fleet
