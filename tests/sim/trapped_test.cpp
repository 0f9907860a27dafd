// Issue 14: a drop onto a robot traps it (the run ends for that stated reason, not at
// max_time), pushes nobody off the grid, and a robot that never arrived has no arrival time.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "fleet/sim/run_outputs.hpp"
#include "fleet/sim/simulation.hpp"
#include "fleet/world/world_loader.hpp"

namespace fleet {
namespace {

// every trace row's footprint lies inside the grid (Box2D's skin of 0.01 per shape allowed)
void expectInsideTheGrid(const Simulation& sim) {
  const WorldSpec& w = sim.world();
  for (const TraceRow& row : sim.trace()) {
    const double half = w.robots[static_cast<std::size_t>(row.robot)].size / 2.0;
    EXPECT_GE(row.position.x() - half, -0.5 - 0.02) << "t = " << row.time;
    EXPECT_GE(row.position.y() - half, -0.5 - 0.02) << "t = " << row.time;
    EXPECT_LE(row.position.x() + half, w.width() - 0.5 + 0.02) << "t = " << row.time;
    EXPECT_LE(row.position.y() + half, w.height() - 0.5 + 0.02) << "t = " << row.time;
  }
}

// 11x11, drop [2, 5] at t = 2 on a robot going (0, 5) -> (10, 5): it stands in (2, 5) then
TEST(Trapped, DropOntoTheRobotsCellTrapsItAndEndsTheRun) {
  const WorldSpec world = parseWorld(R"(
name: trap
grid: {width: 11, height: 11}
events:
  - {at: 2.0, drop: {cells: [[2, 5]]}}
robots:
  - {name: Ana, start: [0, 5], goal: [10, 5]}
)",
                                     "trap.yaml");
  Simulation sim(world, 1);
  const RunSummary& s = sim.run();
  EXPECT_EQ(s.status, "trapped");
  EXPECT_NEAR(s.time, 2.0, 0.05);  // ends at once, not at max_time (300 s)
  const RobotSummary& ana = s.robots[0];
  EXPECT_TRUE(ana.trapped);
  EXPECT_FALSE(ana.reachedGoal);
  EXPECT_FALSE(ana.unreachable);
  EXPECT_FALSE(ana.arrivalTime.has_value());
  EXPECT_EQ(sim.agents()[0]->robot().mode(), RobotMode::Trapped);
  EXPECT_EQ(sim.trace().back().mode, RobotMode::Trapped);
  EXPECT_TRUE(sim.physics().frozen(0));
  // it stays where the drop caught it
  EXPECT_NEAR(sim.physics().position(0).x(), 2.0, 0.05);
  EXPECT_EQ(sim.physics().position(0).y(), 5.0);
  const std::string json = summaryJson(s);
  EXPECT_NE(json.find("\"status\": \"trapped\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"arrival_time\": null"), std::string::npos) << json;
  EXPECT_NE(json.find("\"trapped\": true"), std::string::npos) << json;
}

// found by team_semantic_fuzz: a robot whose start is its goal, two drops onto that cell at
// t = 0; the drop pushed it 0.68 cells off its goal and the run still ended `ok`
TEST(Trapped, ARobotOnItsGoalUnderADropIsTrappedNotArrived) {
  const WorldSpec world = parseWorld(R"(
grid: {width: 13, height: 7}
events:
  - {at: 0, drop: {rect: [0, 0, 0, 0]}}
  - {at: 0, drop: {rect: [0, 0, 0, 0]}}
robots:
  - {name: r0, start: [0, 0], goal: [0, 0], priority: 0}
coordination: {max_exact_robots: 1, wait_bound: 0, max_orders: 1, proposers: 1}
sim: {max_time: 60}
)",
                                     "fuzz_team.yaml");
  Simulation sim(world, 1);
  const RunSummary& s = sim.run();
  EXPECT_EQ(s.status, "trapped");
  EXPECT_TRUE(s.robots[0].trapped);
  EXPECT_FALSE(s.robots[0].reachedGoal);
  EXPECT_LT(s.time, 1.0);
}

TEST(Trapped, TwoOverlappingDropsOnARobotTrapIt) {
  const WorldSpec world = parseWorld(R"(
name: trap2
grid: {width: 11, height: 11}
events:
  - {at: 2.0, drop: {rect: [1, 4, 2, 6]}}
  - {at: 2.0, drop: {rect: [2, 5, 3, 6]}}
robots:
  - {name: Ana, start: [0, 5], goal: [10, 5]}
  - {name: Ben, start: [0, 0], goal: [10, 0]}
)",
                                     "trap2.yaml");
  Simulation sim(world, 1);
  const RunSummary& s = sim.run();
  EXPECT_EQ(s.status, "trapped");  // Ben arrives, Ana is trapped: the run ends
  EXPECT_LT(s.time, 20.0);
  EXPECT_TRUE(s.robots[0].trapped);
  EXPECT_TRUE(s.robots[1].reachedGoal);
  EXPECT_FALSE(s.robots[1].trapped);
  ASSERT_TRUE(s.robots[1].arrivalTime.has_value());
  EXPECT_NEAR(*s.robots[1].arrivalTime, 10.0, 0.05);
  EXPECT_DOUBLE_EQ(s.makespan, *s.robots[1].arrivalTime);
}

// a drop that covers part of the robot's body but not the cell its centre is in does not
// trap it: Box2D pushes it out, it senses the drop, goes round and arrives
TEST(Trapped, ADropOnTheEdgeOfItsBodyOnlyPushesIt) {
  const WorldSpec world = parseWorld(R"(
name: graze
grid: {width: 11, height: 11}
events:
  - {at: 2.3, drop: {cells: [[3, 5]]}}
robots:
  - {name: Ana, start: [0, 5], goal: [10, 5]}
)",
                                     "graze.yaml");
  Simulation sim(world, 1);
  const RunSummary& s = sim.run();
  EXPECT_EQ(s.status, "ok");
  EXPECT_FALSE(s.robots[0].trapped);
  EXPECT_TRUE(s.robots[0].reachedGoal);
  EXPECT_GE(s.robotObstacleContacts, 1);  // the drop landed on it: a contact
  // the step after the drop: the trace has Box2D's velocity, not the command (+x, 1 cell/s)
  bool sawPushedVelocity = false;
  for (const TraceRow& row : sim.trace())
    if (row.time > 2.3 && row.time < 2.4 && row.velocity.x() < 0.5) sawPushedVelocity = true;
  EXPECT_TRUE(sawPushedVelocity);
}

// 10x10, drop rect [1, 0, 3, 2] at t = 2 on a robot going (0, 0) -> (9, 0): Box2D used to
// push it below y = -0.5, off the grid; now it is trapped there and never leaves the world
TEST(Trapped, ADropOntoARobotNeverPushesItOffTheGrid) {
  const WorldSpec world = parseWorld(R"(
name: edge
grid: {width: 10, height: 10}
events:
  - {at: 2.0, drop: {rect: [1, 0, 3, 2]}}
robots:
  - {name: Ana, start: [0, 0], goal: [9, 0]}
)",
                                     "edge.yaml");
  Simulation sim(world, 1);
  const RunSummary& s = sim.run();
  EXPECT_EQ(s.status, "trapped");
  expectInsideTheGrid(sim);
}

// a robot that never arrived has no arrival time (it used to be the end time, 300.0)
TEST(Trapped, TimeoutLeavesArrivalTimeNull) {
  const WorldSpec world = parseWorld(R"(
name: long
grid: {width: 30, height: 3}
robots:
  - {name: Ana, start: [0, 1], goal: [29, 1]}
sim: {max_time: 2}
)",
                                     "long.yaml");
  Simulation sim(world, 1);
  const RunSummary& s = sim.run();
  EXPECT_EQ(s.status, "timeout");
  EXPECT_FALSE(s.robots[0].arrivalTime.has_value());
  EXPECT_EQ(s.makespan, 0.0);
  EXPECT_NE(summaryJson(s).find("\"arrival_time\": null"), std::string::npos);
}

}  // namespace
}  // namespace fleet
