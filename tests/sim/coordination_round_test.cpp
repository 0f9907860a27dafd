#include "fleet/sim/coordination_round.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "fleet/sim/run_outputs.hpp"
#include "fleet/sim/simulation.hpp"
#include "fleet/world/world_loader.hpp"
#include "support/shipped_world.hpp"

namespace fleet {
namespace {

using testing::shippedWorld;

const RobotSummary& robotNamed(const RunSummary& s, const std::string& name) {
  for (const RobotSummary& r : s.robots)
    if (r.name == name) return r;
  throw std::runtime_error("no robot " + name);
}

bool lists(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

TEST(CoordinationRounds, SingleDynamicRecordsTheStartAndEveryRepairAfterTheDrop) {
  Simulation sim(shippedWorld("single_dynamic"));
  const RunSummary& s = sim.run();
  ASSERT_EQ(s.status, "ok");
  const auto& rounds = sim.rounds();
  // one round at the start, one after each sensing pass in which Jay repaired
  ASSERT_GE(s.robots[0].replans, 1);
  ASSERT_EQ(rounds.size(), static_cast<std::size_t>(s.robots[0].replans) + 1);
  EXPECT_EQ(s.coordinationRounds, static_cast<int>(rounds.size()));
  EXPECT_EQ(rounds[0].index, 0);
  EXPECT_EQ(rounds[0].trigger, RoundTrigger::Start);
  EXPECT_EQ(rounds[0].time, 0.0);
  EXPECT_TRUE(rounds[0].repaired.empty());
  EXPECT_EQ(rounds[1].index, 1);
  EXPECT_EQ(rounds[1].trigger, RoundTrigger::Repair);
  // the drop is at t = 4; Jay repairs when he senses it (sensing passes every 0.1 s)
  EXPECT_GT(rounds[1].time, 4.0);
  EXPECT_EQ(rounds[1].time, sim.agents()[0]->robot().paths()[1].time);
  EXPECT_NEAR(std::remainder(rounds[1].time, 0.1), 0.0, 1e-9);
  EXPECT_EQ(rounds[1].repaired, std::vector<int>{0});
  EXPECT_TRUE(rounds[1].unreachable.empty());
  EXPECT_TRUE(rounds[1].groups.empty());  // alone: nothing to coordinate
  // in coordination.json
  const auto json = nlohmann::json::parse(coordinationJson(sim));
  ASSERT_EQ(json["rounds"].size(), rounds.size());
  EXPECT_EQ(json["coordination_rounds"], static_cast<int>(rounds.size()));
  EXPECT_EQ(json["rounds"][0]["trigger"], "start");
  EXPECT_FALSE(json["rounds"][0].contains("repaired"));
  EXPECT_EQ(json["rounds"][1]["trigger"], "repair");
  EXPECT_EQ(json["rounds"][1]["repaired"], nlohmann::json::array({"Jay"}));
  EXPECT_EQ(json["rounds"][1]["time"].get<double>(), rounds[1].time);
}

// The crossing with Stella slower, so that she passes the centre well after Jay and nobody
// waits; a block dropped at t = 1 onto Jay's diagonal (he sees all of it at once) delays him
// into her: the round after his repair makes him halt for her.
constexpr const char* kCrossingDrop = R"(
name: crossing_drop
grid: {width: 21, height: 21}
events:
  - {at: 1.0, drop: {rect: [4, 4, 7, 7], color: purple}}
robots:
  - {name: Jay, color: red, start: [0, 0], goal: [20, 20], speed: 1.4142135623730951,
     sensor_range: 30, line_of_sight: false}
  - {name: Stella, color: green, start: [20, 0], goal: [0, 20], speed: 1.05}
)";

TEST(CoordinationRounds, AHaltAfterADropIsExplainedByTheRoundThatPlannedIt) {
  Simulation sim(parseWorld(kCrossingDrop, "crossing_drop.yaml"));
  const RunSummary& s = sim.run();
  ASSERT_EQ(s.status, "ok");
  EXPECT_EQ(s.robotRobotContacts, 0);
  const auto& rounds = sim.rounds();
  ASSERT_EQ(rounds.size(), 2u);
  EXPECT_TRUE(rounds[0].collisions.empty());  // nobody has to wait at the start
  for (const RoundRobot& r : rounds[0].robots) EXPECT_TRUE(r.halts.empty());
  EXPECT_EQ(rounds[1].trigger, RoundTrigger::Repair);
  EXPECT_NEAR(rounds[1].time, 1.0, 1e-9);
  EXPECT_EQ(rounds[1].repaired, std::vector<int>{0});
  ASSERT_FALSE(rounds[1].collisions.empty());
  ASSERT_EQ(rounds[1].groups.size(), 1u);
  EXPECT_EQ(rounds[1].groups[0].method, PlanMethod::Diagram);
  // Jay's halt as run is the one round 1 planned, and it yields to Stella
  const RobotSummary& jay = s.robots[0];
  ASSERT_EQ(jay.halts.size(), 1u);
  const auto& planned = rounds[1].robots[0].halts;
  ASSERT_EQ(planned.size(), 1u);
  EXPECT_NEAR(planned[0].from, jay.halts[0].from, 0.05);
  EXPECT_NEAR(planned[0].to, jay.halts[0].to, 0.05);
  EXPECT_EQ(planned[0].yieldsTo, std::vector<int>{1});
  EXPECT_EQ(jay.waitsFor, std::vector<std::string>{"Stella"});
  EXPECT_TRUE(s.robots[1].waitsFor.empty());
  // coordination.json explains it
  const auto json = nlohmann::json::parse(coordinationJson(sim));
  ASSERT_EQ(json["rounds"].size(), 2u);
  EXPECT_TRUE(json["rounds"][0]["robots"][0]["halts"].empty());
  const auto& halt = json["rounds"][1]["robots"][0]["halts"][0];
  EXPECT_EQ(halt["yields_to"], nlohmann::json::array({"Stella"}));
  EXPECT_EQ(halt["from"].get<double>(), planned[0].from);
  EXPECT_EQ(halt["place"][0].get<double>(), planned[0].place.x());
}

TEST(CoordinationRounds, ThreeRobotsWaitOnlyForThoseThatPassFirst) {
  Simulation sim(shippedWorld("three_robots"));
  const RunSummary& s = sim.run();
  ASSERT_EQ(s.status, "ok");
  const CoordinationRound& start = sim.rounds().front();
  // each halt's yields are robots that pass the region while it waits: the robot it yields to
  // is in the region before this one gets there
  for (const RoundRobot& robot : start.robots)
    for (const RoundHalt& h : robot.halts)
      for (int other : h.yieldsTo) EXPECT_NE(other, robot.robot);
  const RobotSummary& jay = robotNamed(s, "Jay");
  const RobotSummary& stella = robotNamed(s, "Stella");
  const RobotSummary& mira = robotNamed(s, "Mira");
  // nobody yields to a robot that halts for it, and a robot that never halts waits for nobody
  for (const RobotSummary* a : {&jay, &stella, &mira}) {
    if (a->halts.empty()) {
      EXPECT_TRUE(a->waitsFor.empty()) << a->name;
    }
    for (const std::string& b : a->waitsFor)
      EXPECT_FALSE(lists(robotNamed(s, b).waitsFor, a->name)) << a->name << " and " << b;
  }
  // Stella goes after Jay: Jay's list does not name her
  EXPECT_FALSE(lists(jay.waitsFor, "Stella"));
  EXPECT_TRUE(lists(stella.waitsFor, "Jay") || lists(stella.waitsFor, "Mira"));
}

TEST(CoordinationRounds, CrossingPlacesTheCollisionAtTheCentreAtTenSeconds) {
  Simulation sim(shippedWorld("crossing"));
  ASSERT_EQ(sim.rounds().size(), 1u);
  const auto& c = sim.rounds()[0].collisions;
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].place.x(), 10.0, 1e-6);
  EXPECT_NEAR(c[0].place.y(), 10.0, 1e-6);
  EXPECT_NEAR(c[0].deepest, 10.0, 1e-6);
  const auto json = nlohmann::json::parse(coordinationJson(sim));
  const auto& top = json["collisions_if_nobody_waits"][0];
  EXPECT_NEAR(top["place"][0].get<double>(), 10.0, 1e-6);
  EXPECT_NEAR(top["place"][1].get<double>(), 10.0, 1e-6);
  EXPECT_NEAR(top["deepest"].get<double>(), 10.0, 1e-6);
  // the interval of contact: |2t - 20| < 0.9
  EXPECT_NEAR(top["start"].get<double>(), 9.55, 1e-6);
  EXPECT_NEAR(top["end"].get<double>(), 10.45, 1e-6);
  EXPECT_EQ(json["rounds"][0]["collisions_if_nobody_waits"], json["collisions_if_nobody_waits"]);
  // Stella halts and yields to Jay; Jay halts for nobody
  const RunSummary& s = sim.run();
  EXPECT_EQ(robotNamed(s, "Stella").waitsFor, std::vector<std::string>{"Jay"});
  EXPECT_TRUE(robotNamed(s, "Jay").waitsFor.empty());
  const auto& stella = sim.rounds()[0].robots[1];
  ASSERT_EQ(stella.halts.size(), 1u);
  EXPECT_NEAR(stella.halts[0].from, 9.0, 1e-6);
  EXPECT_NEAR(stella.halts[0].to, 10.0, 1e-6);
  EXPECT_EQ(stella.halts[0].yieldsTo, std::vector<int>{0});
}

TEST(CoordinationRounds, DeadlockedGroupsAreReportedNotFound) {
  Simulation sim(shippedWorld("dead_end"));
  const RunSummary& s = sim.run();
  ASSERT_EQ(s.status, "deadlock");
  ASSERT_EQ(s.groups.size(), 1u);
  EXPECT_EQ(s.groups[0].robots, (std::vector<std::string>{"Ana", "Ben"}));
  EXPECT_FALSE(s.groups[0].found);
  EXPECT_FALSE(s.groups[0].reason.empty());
  const auto json = nlohmann::json::parse(summaryJson(s));
  EXPECT_EQ(json["groups"][0]["found"], false);
  EXPECT_TRUE(json["groups"][0].contains("reason"));
}

TEST(CoordinationRounds, AVelocityOnlyDeadlockIsAGroupWithoutAPlanToo) {
  WorldSpec world = shippedWorld("dead_end");
  world.coordination.strategy = CoordinationSpec::Strategy::VelocityOnly;
  Simulation sim(world);
  const RunSummary& s = sim.run();
  ASSERT_EQ(s.status, "deadlock");
  ASSERT_EQ(s.groups.size(), 1u);
  EXPECT_EQ(s.groups[0].robots, (std::vector<std::string>{"Ana", "Ben"}));
  EXPECT_FALSE(s.groups[0].found);
  EXPECT_FALSE(s.groups[0].reason.empty());
}

TEST(CoordinationRounds, DetoursAreCountedWhereARobotStepsAside) {
  Simulation pocket(shippedWorld("pocket"));
  const RunSummary& p = pocket.run();
  ASSERT_EQ(p.status, "ok");
  // one of them steps into the pocket at (7, 2), which is on neither D* path
  const int detours = p.robots[0].detours + p.robots[1].detours;
  EXPECT_GE(detours, 1);
  const auto json = nlohmann::json::parse(summaryJson(p));
  EXPECT_EQ(json["robots"][0]["detours"].get<int>() + json["robots"][1]["detours"].get<int>(),
            detours);
  Simulation crossing(shippedWorld("crossing"));
  for (const RobotSummary& r : crossing.run().robots) EXPECT_EQ(r.detours, 0) << r.name;
}

TEST(CoordinationRounds, ARepairInASpaceTimePlanReplansOnlyTheRobotThatRepaired) {
  // corner_swap is planned in space-time; a block dropped on Ana's way at t = 2 makes her
  // repair, and only she is re-planned, among the others' schedules
  const WorldSpec world = parseWorld(R"(
name: corner_swap_drop
grid: {width: 20, height: 20}
events:
  - {at: 2.0, drop: {rect: [4, 4, 5, 5], color: purple}}
robots:
  - {name: Ana, color: red, start: [0, 0], goal: [19, 19]}
  - {name: Ben, color: blue, start: [19, 19], goal: [0, 0]}
  - {name: Cai, color: green, start: [19, 0], goal: [0, 19]}
  - {name: Dee, color: orange, start: [0, 19], goal: [19, 0]}
)",
                                     "corner_swap_drop.yaml");
  Simulation sim(world);
  const RunSummary& s = sim.run();
  ASSERT_EQ(s.status, "ok");
  const auto& rounds = sim.rounds();
  ASSERT_GE(rounds.size(), 2u);
  EXPECT_EQ(rounds[0].scope, "team");
  EXPECT_EQ(rounds[1].repaired, std::vector<int>{0});
  EXPECT_EQ(rounds[1].scope, "repaired");
  ASSERT_EQ(rounds[1].groups.size(), 1u);
  EXPECT_EQ(rounds[1].groups[0].robots, std::vector<int>{0});
  EXPECT_EQ(rounds[1].groups[0].method, PlanMethod::SpaceTime);
  EXPECT_TRUE(rounds[1].robots[0].replanned);
  for (int r = 1; r < 4; ++r) EXPECT_FALSE(rounds[1].robots[r].replanned);
  // her new path's collisions if nobody waited are hers only
  for (const CollisionFinding& c : rounds[1].collisions) EXPECT_EQ(c.robotA, 0);
  // the others still follow the start's group plan: it stays in the summary
  const bool teamGroup = std::any_of(s.groups.begin(), s.groups.end(), [](const GroupSummary& g) {
    return g.robots.size() == 4 && g.method == "spacetime";
  });
  EXPECT_TRUE(teamGroup);
}

// two crossings forty cells apart; a block dropped on Ana's way makes her repair
const char* kTwoCrossings = R"(
name: two_crossings
grid: {width: 61, height: 21}
events:
  - {at: 2.0, drop: {rect: [6, 6, 7, 7], color: purple}}
robots:
  - {name: Ana, color: red, start: [0, 0], goal: [20, 20]}
  - {name: Ben, color: blue, start: [20, 0], goal: [0, 20]}
  - {name: Cai, color: green, start: [40, 0], goal: [60, 20]}
  - {name: Dee, color: orange, start: [60, 0], goal: [40, 20]}
)";

TEST(CoordinationRounds, ARepairReCoordinatesOnlyItsGroupAndFarGroupsKeepTheirPlan) {
  Simulation sim(parseWorld(kTwoCrossings, "two_crossings.yaml"));
  const RunSummary& s = sim.run();
  ASSERT_EQ(s.status, "ok");
  EXPECT_EQ(s.robotRobotContacts, 0);
  const auto& rounds = sim.rounds();
  ASSERT_GE(rounds.size(), 2u);
  EXPECT_EQ(rounds[0].scope, "team");
  ASSERT_EQ(rounds[0].groups.size(), 2u);
  for (std::size_t k = 1; k < rounds.size(); ++k) {
    // each repair is Ana's; her group is re-coordinated (at the first, Ana and Ben; later
    // the group her last round left her in), Cai and Dee are not
    EXPECT_EQ(rounds[k].repaired, std::vector<int>{0});
    EXPECT_EQ(rounds[k].scope, "groups");
    EXPECT_TRUE(rounds[k].robots[0].replanned);
    if (k == 1) {
      EXPECT_TRUE(rounds[k].robots[1].replanned);
    }
    EXPECT_FALSE(rounds[k].robots[2].replanned);
    EXPECT_FALSE(rounds[k].robots[3].replanned);
    for (const RoundGroup& g : rounds[k].groups)
      for (int r : g.robots) EXPECT_LT(r, 2);
  }
  // the far pair's group from the start is still in force
  const bool farGroup = std::any_of(s.groups.begin(), s.groups.end(), [](const GroupSummary& g) {
    return g.robots == std::vector<std::string>{"Cai", "Dee"};
  });
  EXPECT_TRUE(farGroup);
  // and Cai and Dee move exactly as they do when nothing is dropped
  WorldSpec calm = parseWorld(kTwoCrossings, "two_crossings.yaml");
  calm.events.clear();
  Simulation quiet(calm);
  const RunSummary& q = quiet.run();
  for (int r : {2, 3}) {
    EXPECT_EQ(s.robots[r].arrivalTime, q.robots[r].arrivalTime) << s.robots[r].name;
    EXPECT_EQ(s.robots[r].idleTime, q.robots[r].idleTime) << s.robots[r].name;
    EXPECT_EQ(s.robots[r].pathLength, q.robots[r].pathLength) << s.robots[r].name;
  }
}

}  // namespace
}  // namespace fleet
