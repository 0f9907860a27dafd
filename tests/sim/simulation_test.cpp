#include "fleet/sim/simulation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "fleet/sim/run_outputs.hpp"
#include "fleet/world/world_loader.hpp"
#include "support/shipped_world.hpp"

namespace fleet {
namespace {

using testing::shippedWorld;

TEST(Simulation, ReportScenariosArriveWithoutContacts) {
  for (const char* name : {"showcase", "single_static", "single_dynamic"}) {
    SCOPED_TRACE(name);
    const WorldSpec world = shippedWorld(name);
    Simulation sim(world);
    const RunSummary& s = sim.run();
    EXPECT_EQ(s.status, "ok");
    EXPECT_EQ(s.robotRobotContacts, 0);
    EXPECT_EQ(s.robotObstacleContacts, 0);
    for (const RobotSummary& r : s.robots) {
      EXPECT_TRUE(r.reachedGoal) << r.name;
      ASSERT_TRUE(r.arrivalTime.has_value());
      EXPECT_GT(*r.arrivalTime, 0.0);
      EXPECT_LE(*r.arrivalTime, s.makespan);
    }
  }
}

TEST(Simulation, SingleDynamicSensesTheDropAndReplansAroundIt) {
  const WorldSpec world = shippedWorld("single_dynamic");
  ASSERT_EQ(world.events.size(), 1u);
  Simulation sim(world);
  sim.run();
  const RobotAgent& jay = *sim.agents()[0];
  ASSERT_GE(jay.robot().paths().size(), 2u);
  EXPECT_GE(jay.robot().replans(), 1);
  // the first path crosses the dropped cells, the last one does not
  auto crossesDrop = [&](const std::vector<Cell>& cells) {
    for (Cell c : cells)
      for (Cell d : world.events[0].obstacle.cells)
        if (c == d) return true;
    return false;
  };
  EXPECT_TRUE(crossesDrop(jay.robot().paths().front().cells));
  EXPECT_FALSE(crossesDrop(jay.robot().paths().back().cells));
  EXPECT_GE(jay.robot().paths()[1].time, world.events[0].at);
  EXPECT_EQ(sim.summary().robots[0].replans, jay.robot().replans());
  // the robot's own belief now holds the drop; the prior map did not
  for (Cell d : world.events[0].obstacle.cells) EXPECT_FALSE(world.blocked[d]);
}

TEST(Simulation, SameInputsGiveByteIdenticalOutputs) {
  const WorldSpec world = shippedWorld("single_dynamic");
  Simulation a(world);
  Simulation b(world);
  a.run();
  b.run();
  EXPECT_EQ(summaryJson(a.summary()), summaryJson(b.summary()));
  EXPECT_EQ(traceCsv(a), traceCsv(b));
  EXPECT_EQ(pathsJson(a), pathsJson(b));
  EXPECT_EQ(a.physics().stateHash(), b.physics().stateHash());
}

TEST(Simulation, SingleDynamicFinalPosesMatchTheGoldenHash) {
  // FNV-1a over the final robot positions and velocities (PhysicsWorld::stateHash) after
  // the whole single_dynamic run: any change to planning, sensing, control or physics that
  // moves Jay by one bit shows up here. Debian 12 x86-64, Box2D 2.4.1; update deliberately.
  const WorldSpec world = shippedWorld("single_dynamic");
  Simulation sim(world);
  sim.run();
  EXPECT_EQ(sim.steps(), 2233u);
  EXPECT_EQ(sim.physics().stateHash(), 0x46a23dd7b6a40f75ull);
}

TEST(Simulation, GoalSealedByADropEndsUnreachableNotInAHang) {
  const WorldSpec world = parseWorld(R"(
name: sealed
grid: {width: 12, height: 5}
events:
  - {at: 1.0, drop: {cells: [[10, 1], [10, 2], [10, 3], [11, 1], [11, 3]]}}
robots:
  - {name: Ana, start: [0, 2], goal: [11, 2], sensor_range: 4}
sim: {max_time: 100}
)",
                                     "sealed.yaml");
  Simulation sim(world);
  const RunSummary& s = sim.run();
  EXPECT_EQ(s.status, "unreachable");
  EXPECT_LT(s.time, 20.0);
  ASSERT_EQ(s.robots.size(), 1u);
  EXPECT_TRUE(s.robots[0].unreachable);
  EXPECT_FALSE(s.robots[0].reachedGoal);
  ASSERT_FALSE(s.robots[0].halts.empty());
  EXPECT_DOUBLE_EQ(s.robots[0].halts.back().to, s.time);
  EXPECT_EQ(s.robotObstacleContacts, 0);
}

TEST(Simulation, MaxTimeEndsTheRunWithTimeout) {
  const WorldSpec world = parseWorld(R"(
name: long
grid: {width: 30, height: 3}
robots:
  - {name: Ana, start: [0, 1], goal: [29, 1]}
sim: {max_time: 5}
)",
                                     "long.yaml");
  Simulation sim(world);
  const RunSummary& s = sim.run();
  EXPECT_EQ(s.status, "timeout");
  EXPECT_NEAR(s.time, 5.0, 1e-9);
  EXPECT_FALSE(s.robots[0].reachedGoal);
  EXPECT_NEAR(s.robots[0].pathLength, 5.0, 1e-6);  // 1 cell/s for 5 s
}

TEST(Simulation, HiddenObstacleOnThePathIsSensedAndAvoided) {
  const WorldSpec world = parseWorld(R"(
name: hidden
grid: {width: 15, height: 7}
hidden_obstacles:
  - {rect: [7, 1, 7, 5]}
robots:
  - {name: Ana, start: [0, 3], goal: [14, 3]}
)",
                                     "hidden.yaml");
  Simulation sim(world);
  const RunSummary& s = sim.run();
  EXPECT_EQ(s.status, "ok");
  EXPECT_GE(s.robots[0].replans, 1);
  EXPECT_EQ(s.robotObstacleContacts, 0);
  EXPECT_GT(s.robots[0].pathLength, 14.0 + 1.0);  // it went round
}

TEST(Simulation, RobotsThatTouchAreCounted) {
  // side by side on neighbouring rows, footprints of a whole cell and no safety margin: the
  // collision check sees edges that only touch (no overlap), Box2D reports the contact
  const WorldSpec world = parseWorld(R"(
name: touching
grid: {width: 9, height: 2}
coordination: {safety_margin: 0}
robots:
  - {name: Ana, start: [0, 0], goal: [8, 0], size: 1.0}
  - {name: Ben, start: [0, 1], goal: [8, 1], size: 1.0}
sim: {max_time: 20}
)",
                                     "touching.yaml");
  Simulation sim(world);
  const RunSummary& s = sim.run();
  EXPECT_EQ(s.status, "ok");
  EXPECT_GE(s.robotRobotContacts, 1);
}

TEST(Simulation, HeadOnInAOneCellCorridorEndsInDeadlockWithoutContact) {
  // two robots swapping along one row: no waiting schedule exists and there is no room to
  // detour, so both halt, the run ends at once with status deadlock naming them
  for (const char* strategy : {"combined", "velocity", "detour"}) {
    SCOPED_TRACE(strategy);
    const WorldSpec world = parseWorld(std::string(R"(
name: headon
grid: {width: 9, height: 1}
coordination: {strategy: )") + strategy + R"(}
robots:
  - {name: Ana, start: [0, 0], goal: [8, 0]}
  - {name: Ben, start: [8, 0], goal: [0, 0]}
sim: {max_time: 20}
)",
                                       "headon.yaml");
    Simulation sim(world);
    const RunSummary& s = sim.run();
    EXPECT_EQ(s.status, "deadlock");
    EXPECT_EQ(s.robotRobotContacts, 0);
    EXPECT_EQ(s.deadlocked, (std::vector<std::string>{"Ana", "Ben"}));
    // waiting only: no monotone path; planned together: the complete search is exhausted
    EXPECT_NE(s.deadlockReason.find(std::string(strategy) == "velocity" ? "cannot pass each other"
                                                                        : "no solution"),
              std::string::npos)
        << s.deadlockReason;
    EXPECT_LT(s.time, 0.1);  // decided at t = 0, not at max_time
    for (const RobotSummary& r : s.robots) EXPECT_TRUE(r.deadlocked);
    if (std::string(strategy) != "velocity") {
      ASSERT_EQ(s.groups.size(), 1u);
      EXPECT_EQ(s.groups[0].method, "fallback");
      EXPECT_FALSE(s.groups[0].found);
    }
  }
}

TEST(Simulation, CrossingMakesExactlyOneRobotWaitOneTimeUnitAtNine) {
  // the report's figures 4-6: equal priorities, unit idle cost
  const WorldSpec world = shippedWorld("crossing");
  Simulation sim(world);
  const RunSummary& s = sim.run();
  EXPECT_EQ(s.status, "ok");
  EXPECT_EQ(s.robotRobotContacts, 0);
  int halted = 0;
  for (const RobotSummary& r : s.robots) {
    EXPECT_TRUE(r.reachedGoal) << r.name;
    if (r.halts.empty()) continue;
    ++halted;
    ASSERT_EQ(r.halts.size(), 1u) << r.name;
    EXPECT_NEAR(r.halts[0].from, 9.0, 0.5) << r.name;
    EXPECT_NEAR(r.halts[0].to - r.halts[0].from, 1.0, 0.05) << r.name;
    EXPECT_NEAR(r.idleTime, 1.0, 0.05);
  }
  EXPECT_EQ(halted, 1);
  EXPECT_GT(s.performanceIndex, 0.0);
}

TEST(Simulation, EveryAgentAdoptsTheSameProposal) {
  for (const char* name : {"crossing", "three_robots", "crossing_obstacles"}) {
    SCOPED_TRACE(name);
    const WorldSpec world = shippedWorld(name);
    Simulation sim(world);
    const ProposalMessage& first = sim.agents()[0]->team().adopted();
    ASSERT_GE(first.group.size(), 2u);
    for (const auto& agent : sim.agents()) {
      const ProposalMessage& p = agent->team().adopted();
      EXPECT_EQ(p.group, first.group);
      EXPECT_EQ(p.performanceIndex, first.performanceIndex);
      EXPECT_EQ(p.haltedSteps, first.haltedSteps);
      // each agent computed its own proposal from messages and it is no better than the one
      // adopted (minimum J)
      EXPECT_LE(p.performanceIndex, agent->team().ownProposal().performanceIndex);
    }
    const RunSummary& s = sim.run();
    EXPECT_EQ(s.robotRobotContacts, 0);
  }
}

TEST(Simulation, ARepairMakesTheGroupReCoordinateFromWhereEveryoneStands) {
  // the crossing, plus a block dropped onto Jay's diagonal at t = 3: he repairs, broadcasts,
  // and the two coordinate again from their current positions
  const WorldSpec world = parseWorld(R"(
name: crossing_drop
grid: {width: 21, height: 21}
events:
  - {at: 3.0, drop: {rect: [6, 6, 7, 7], color: purple}}
robots:
  - {name: Jay, color: red, start: [0, 0], goal: [20, 20], speed: 1.4142135623730951}
  - {name: Stella, color: green, start: [20, 0], goal: [0, 20], speed: 1.4142135623730951}
)",
                                     "crossing_drop.yaml");
  Simulation sim(world);
  EXPECT_EQ(sim.coordinationRounds(), 1);
  const RunSummary& s = sim.run();
  EXPECT_EQ(s.status, "ok");
  EXPECT_GE(s.robots[0].replans, 1);
  EXPECT_GE(sim.coordinationRounds(), 2);
  EXPECT_GT(sim.agents()[1]->team().adopted().startTime,
            2.9);  // the latest round began after the drop
  EXPECT_EQ(s.robotRobotContacts, 0);
  EXPECT_EQ(s.robotObstacleContacts, 0);
}

TEST(Simulation, WarehouseIsPlannedInSpaceTimeWithoutContacts) {
  const WorldSpec world = shippedWorld("warehouse");
  ASSERT_GE(world.robots.size(), 12u);
  ASSERT_EQ(world.blocked.width(), 64);
  Simulation sim(world);
  const RunSummary& s = sim.run();
  EXPECT_EQ(s.status, "ok");
  EXPECT_EQ(s.robotRobotContacts, 0);
  EXPECT_EQ(s.robotObstacleContacts, 0);
  ASSERT_FALSE(s.groups.empty());
  bool large = false;
  for (const GroupSummary& g : s.groups) {
    EXPECT_TRUE(g.found);
    if (g.robots.size() > 4) {
      // above max_exact_robots: space-time, or the prioritised diagram's waits when cheaper
      EXPECT_TRUE(g.method == "spacetime" || g.method == "diagram") << g.method;
      large = true;
    }
  }
  for (const RobotSummary& r : s.robots) EXPECT_TRUE(r.reachedGoal) << r.name;
  EXPECT_TRUE(large);  // without coordination they would collide
}

TEST(Simulation, AGroupAboveTheExactLimitIsCoordinatedByPriority) {
  // three_robots with the exact search limited to two robots: the same zero contacts, the
  // summary names the method and why
  WorldSpec world = shippedWorld("three_robots");
  world.coordination.maxExactRobots = 2;
  world.coordination.strategy = CoordinationSpec::Strategy::VelocityOnly;  // waits only
  Simulation sim(world);
  const RunSummary& s = sim.run();
  EXPECT_EQ(s.status, "ok");
  EXPECT_EQ(s.robotRobotContacts, 0);
  ASSERT_EQ(s.groups.size(), 1u);
  EXPECT_EQ(s.groups[0].method, "diagram");
  EXPECT_EQ(s.groups[0].search, "prioritised");
  EXPECT_EQ(s.groups[0].reason, "3 robots > max_exact_robots 2");
  EXPECT_TRUE(s.groups[0].found);
  // the exact search of the same world is at least as good
  Simulation exact(shippedWorld("three_robots"));
  EXPECT_EQ(exact.summary().groups.at(0).method, "diagram");
  EXPECT_EQ(exact.summary().groups.at(0).search, "exact");
  EXPECT_LE(exact.summary().groups[0].performanceIndex, s.groups[0].performanceIndex + 1e-9);
}

TEST(Simulation, AgentsHearEachOthersPaths) {
  const WorldSpec world = shippedWorld("crossing");
  Simulation sim(world);
  sim.step();
  const auto& heard = sim.agents()[0]->team().othersPaths();
  ASSERT_EQ(heard.count(1), 1u);
  EXPECT_EQ(sim.agents()[1]->team().othersPaths().count(0), 1u);
  const PathMessage& stella = *heard.at(1);
  EXPECT_DOUBLE_EQ(stella.path.front().time, 0.0);
  EXPECT_NEAR(stella.path.back().time, 20.0, 1e-9);  // 20 diagonal steps at sqrt(2) cells/s
}

TEST(Simulation, ARepairOnALongStraightRunPlansFromTheCellAheadNotTheRunsEnd) {
  // pocket's fallback keeps only its schedules' turns (Ben: 8 -> 0, Ana: 7 -> 14 in one
  // waypoint); a block dropped into a second pocket makes them repair mid-run: each repaired
  // path starts at the cell the robot is heading for, next to where it stands
  const WorldSpec world = parseWorld(R"(
name: pocket_drop
grid: {width: 15, height: 3}
obstacles:
  - {rect: [0, 0, 14, 0]}
  - {rect: [0, 2, 6, 2]}
  - {rect: [8, 2, 10, 2]}
  - {rect: [12, 2, 14, 2]}
events:
  - {at: 1.5, drop: {rect: [11, 2, 11, 2]}}
robots:
  - {name: Ana, color: red, start: [0, 1], goal: [14, 1]}
  - {name: Ben, color: blue, start: [14, 1], goal: [0, 1]}
)",
                                     "pocket_drop.yaml");
  Simulation sim(world);
  std::vector<std::size_t> seen(2, 0);
  int checked = 0;
  while (!sim.finished()) {
    sim.step();
    for (int r = 0; r < 2; ++r) {
      const auto& paths = sim.agents()[static_cast<std::size_t>(r)]->robot().paths();
      for (; seen[static_cast<std::size_t>(r)] < paths.size();
           ++seen[static_cast<std::size_t>(r)]) {
        const PathRecord& p = paths[seen[static_cast<std::size_t>(r)]];
        if (p.reason != "sensed" || p.cells.empty()) continue;
        const Vec2 at = sim.physics().position(r);
        const Vec2 gap = centreOf(p.cells.front()) - at;
        EXPECT_LE(std::max(std::abs(gap.x()), std::abs(gap.y())), 1.0 + 1e-6)
            << world.robots[static_cast<std::size_t>(r)].name << " at t = " << p.time;
        ++checked;
      }
    }
  }
  EXPECT_GE(checked, 2);
  EXPECT_EQ(sim.summary().status, "ok");
  EXPECT_EQ(sim.summary().robotRobotContacts, 0);
}

// strategy velocity: Ana and Ben head-on in a closed corridor cannot pass by waiting and
// are parked at t = 0; Cy's repair (a hidden obstacle on its row) runs a later round. That
// round must weigh their paths, not the spots they are parked on: seeing no conflict there,
// it released them into each other (robot-robot contacts)
TEST(Simulation, ALaterRoundKeepsAParkedPairParkedWhileItCannotPass) {
  const WorldSpec world = parseWorld(R"(
name: parked_pair
grid: {width: 12, height: 7}
obstacles:
  - {rect: [0, 2, 11, 2]}
  - {rect: [0, 4, 11, 4]}
hidden_obstacles:
  - {rect: [5, 6, 5, 6]}
robots:
  - {name: Ana, start: [1, 3], goal: [10, 3]}
  - {name: Ben, start: [10, 3], goal: [1, 3]}
  - {name: Cy, start: [0, 6], goal: [11, 6], sensor_range: 3.0}
coordination: {strategy: velocity}
sim: {max_time: 40}
)",
                                     "parked_pair.yaml");
  Simulation sim(world);
  const RunSummary& s = sim.run();
  const auto later = std::find_if(sim.rounds().begin(), sim.rounds().end(),
                                  [](const CoordinationRound& r) { return r.time > 0.0; });
  ASSERT_NE(later, sim.rounds().end()) << "no round after the start: the test needs one";
  EXPECT_EQ(s.robotRobotContacts, 0);
  EXPECT_EQ(s.status, "deadlock");
  ASSERT_EQ(s.robots.size(), 3u);
  EXPECT_TRUE(s.robots[0].deadlocked);
  EXPECT_TRUE(s.robots[1].deadlocked);
  EXPECT_TRUE(s.robots[2].reachedGoal);
  EXPECT_LT(s.robots[0].pathLength, 0.5);  // parked where it stood
  EXPECT_LT(s.robots[1].pathLength, 0.5);
}

}  // namespace
}  // namespace fleet
