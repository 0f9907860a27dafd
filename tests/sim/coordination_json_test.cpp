// coordination.json (src/sim/coordination_json.cpp), checked field by field against the
// rounds the simulation recorded: robots by name, `end: null` for a meeting that never ends,
// the keys each kind of round and group has (and only those), the latest round's findings at
// the top level, and the same text for the same run.

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fleet/sim/run_outputs.hpp"
#include "fleet/sim/simulation.hpp"
#include "fleet/world/world_loader.hpp"
#include "support/shipped_world.hpp"

namespace fleet {
namespace {

using CoordJson = nlohmann::ordered_json;
using testing::shippedWorld;

std::vector<std::string> coordKeys(const CoordJson& j) {
  std::vector<std::string> out;
  for (auto it = j.begin(); it != j.end(); ++it) out.push_back(it.key());
  return out;
}

CoordJson coordNames(const std::vector<int>& ids, const std::vector<std::string>& names) {
  CoordJson out = CoordJson::array();
  for (int id : ids) out.push_back(names[static_cast<std::size_t>(id)]);
  return out;
}

void expectCollision(const CoordJson& j, const CollisionFinding& c,
                     const std::vector<std::string>& names) {
  EXPECT_EQ(coordKeys(j),
            (std::vector<std::string>{"robots", "kind", "start", "end", "deepest", "place"}));
  EXPECT_EQ(j["robots"], CoordJson::array({names[c.robotA], names[c.robotB]}));
  EXPECT_EQ(j["kind"], toString(c.kind));
  EXPECT_EQ(j["start"].get<double>(), c.start);
  if (std::isfinite(c.end))
    EXPECT_EQ(j["end"].get<double>(), c.end);
  else
    EXPECT_TRUE(j["end"].is_null()) << j.dump();  // JSON has no infinity
  EXPECT_EQ(j["deepest"].get<double>(), c.deepest);
  EXPECT_EQ(j["place"], CoordJson::array({c.place.x(), c.place.y()}));
}

void expectGroup(const CoordJson& j, const RoundGroup& g, const std::vector<std::string>& names) {
  std::vector<std::string> keys = {"robots", "method"};
  const bool search = g.method == PlanMethod::Diagram && g.search != CoordinationMethod::None;
  if (search) keys.push_back("search");
  if (!g.reason.empty()) keys.push_back("reason");
  keys.insert(keys.end(), {"found", "start_time"});
  if (g.method == PlanMethod::SpaceTime) keys.push_back("orders_tried");
  keys.push_back("performance_index");
  if (g.stepSeconds > 0.0) keys.insert(keys.end(), {"step_seconds", "diagram", "halted_steps"});
  if (!g.proposals.empty()) keys.push_back("proposals");
  ASSERT_EQ(coordKeys(j), keys) << j.dump();
  EXPECT_EQ(j["robots"], coordNames(g.robots, names));
  EXPECT_EQ(j["method"], toString(g.method));
  if (search) {
    EXPECT_EQ(j["search"], toString(g.search));
  }
  if (!g.reason.empty()) {
    const std::string reason = j["reason"];
    EXPECT_EQ(reason.find('{'), std::string::npos) << reason;  // ids became names
    for (int id : g.reasonRobots)
      EXPECT_NE(reason.find(names[static_cast<std::size_t>(id)]), std::string::npos) << reason;
  }
  EXPECT_EQ(j["found"], g.found);
  EXPECT_EQ(j["start_time"].get<double>(), g.startTime);
  if (g.method == PlanMethod::SpaceTime) {
    EXPECT_EQ(j["orders_tried"], g.ordersTried);
  }
  EXPECT_EQ(j["performance_index"].get<double>(), g.performanceIndex);
  if (g.stepSeconds > 0.0) {
    EXPECT_EQ(j["step_seconds"].get<double>(), g.stepSeconds);
    const std::size_t dimensions =
        g.search == CoordinationMethod::Prioritised ? 2 : g.robots.size();
    EXPECT_EQ(j["diagram"]["dimensions"], dimensions);
    ASSERT_EQ(j["diagram"]["axis_steps"].size(), g.tracks.size());
    for (std::size_t i = 0; i < g.tracks.size(); ++i)
      EXPECT_EQ(j["diagram"]["axis_steps"][i], stepsToArrive(g.tracks[i], g.stepSeconds));
    ASSERT_EQ(j["halted_steps"].size(), g.robots.size());
    for (std::size_t i = 0; i < g.robots.size(); ++i) {
      const CoordJson& halted = j["halted_steps"][names[g.robots[i]]];
      if (i < g.haltedSteps.size())
        EXPECT_EQ(halted, CoordJson(g.haltedSteps[i]));
      else
        EXPECT_EQ(halted, CoordJson::array());
    }
  }
  ASSERT_EQ(j.value("proposals", CoordJson::array()).size(), g.proposals.size());
  for (std::size_t i = 0; i < g.proposals.size(); ++i) {
    const HeardProposal& p = g.proposals[i];
    const CoordJson& pj = j["proposals"][i];
    std::vector<std::string> pkeys = {"proposer", "found", "method"};
    if (p.found) pkeys.push_back("performance_index");
    if (p.method == PlanMethod::SpaceTime) pkeys.push_back("orders_tried");
    EXPECT_EQ(coordKeys(pj), pkeys) << pj.dump();
    EXPECT_EQ(pj["proposer"], names[p.proposer]);
    EXPECT_EQ(pj["found"], p.found);
    EXPECT_EQ(pj["method"], toString(p.method));
    if (p.found) {
      EXPECT_EQ(pj["performance_index"].get<double>(), p.performanceIndex);
    }
  }
}

void expectRound(const CoordJson& j, const CoordinationRound& r,
                 const std::vector<std::string>& names) {
  std::vector<std::string> keys = {"index", "time", "trigger"};
  if (r.trigger == RoundTrigger::Repair) keys.insert(keys.end(), {"repaired", "unreachable"});
  if (!r.trapped.empty()) keys.push_back("trapped");
  keys.insert(keys.end(), {"scope", "performance_index", "collisions_if_nobody_waits", "groups",
                           "deadlocked", "robots"});
  ASSERT_EQ(coordKeys(j), keys);
  EXPECT_EQ(j["index"], r.index);
  EXPECT_EQ(j["time"].get<double>(), r.time);
  EXPECT_EQ(j["trigger"], toString(r.trigger));
  if (r.trigger == RoundTrigger::Repair) {
    EXPECT_EQ(j["repaired"], coordNames(r.repaired, names));
    EXPECT_EQ(j["unreachable"], coordNames(r.unreachable, names));
  }
  if (!r.trapped.empty()) {
    EXPECT_EQ(j["trapped"], coordNames(r.trapped, names));
  }
  EXPECT_EQ(j["scope"], r.scope);
  EXPECT_EQ(j["performance_index"].get<double>(), r.performanceIndex);
  ASSERT_EQ(j["collisions_if_nobody_waits"].size(), r.collisions.size());
  for (std::size_t i = 0; i < r.collisions.size(); ++i)
    expectCollision(j["collisions_if_nobody_waits"][i], r.collisions[i], names);
  ASSERT_EQ(j["groups"].size(), r.groups.size());
  for (std::size_t i = 0; i < r.groups.size(); ++i) expectGroup(j["groups"][i], r.groups[i], names);
  CoordJson deadlocked = CoordJson::array();
  std::size_t replanned = 0;
  for (const RoundRobot& robot : r.robots) {
    if (robot.deadlocked) deadlocked.push_back(names[robot.robot]);
    if (!robot.replanned) continue;  // only the robots this round planned are listed
    ASSERT_LT(replanned, j["robots"].size());
    const CoordJson& rj = j["robots"][replanned++];
    EXPECT_EQ(coordKeys(rj), (std::vector<std::string>{"name", "detour", "halts"}));
    EXPECT_EQ(rj["name"], names[robot.robot]);
    EXPECT_EQ(rj["detour"], robot.detour);
    ASSERT_EQ(rj["halts"].size(), robot.halts.size());
    for (std::size_t h = 0; h < robot.halts.size(); ++h) {
      const RoundHalt& halt = robot.halts[h];
      const CoordJson& hj = rj["halts"][h];
      EXPECT_EQ(hj["from"].get<double>(), halt.from);
      EXPECT_EQ(hj["to"].get<double>(), halt.to);
      EXPECT_EQ(hj["place"], CoordJson::array({halt.place.x(), halt.place.y()}));
      EXPECT_EQ(hj["yields_to"], coordNames(halt.yieldsTo, names));
    }
  }
  EXPECT_EQ(j["robots"].size(), replanned);
  EXPECT_EQ(j["deadlocked"], deadlocked);
}

// runs `world` and checks its coordination.json against the rounds; returns the text
std::string checkCoordinationJson(const WorldSpec& world) {
  Simulation sim(world);
  sim.run();
  const std::string text = coordinationJson(sim);
  EXPECT_EQ(text.back(), '\n');
  EXPECT_EQ(text.substr(0, 22), "{\n  \"schema_version\": ");  // indented by two
  const CoordJson j = CoordJson::parse(text);
  EXPECT_EQ(coordKeys(j), (std::vector<std::string>{
                              "schema_version", "world", "coordination_rounds",
                              "collisions_if_nobody_waits", "groups", "deadlocked", "rounds"}));
  EXPECT_EQ(j["schema_version"], 1);
  EXPECT_EQ(j["world"], world.name);
  EXPECT_EQ(j["coordination_rounds"], sim.coordinationRounds());
  EXPECT_EQ(j["deadlocked"], CoordJson(sim.summary().deadlocked));
  std::vector<std::string> names;
  for (const RobotSpec& r : world.robots) names.push_back(r.name);
  const auto& rounds = sim.rounds();
  EXPECT_EQ(j["rounds"].size(), rounds.size());
  for (std::size_t i = 0; i < rounds.size() && i < j["rounds"].size(); ++i) {
    SCOPED_TRACE(world.name + " round " + std::to_string(i));
    expectRound(j["rounds"][i], rounds[i], names);
  }
  // the top level repeats the latest round's collisions and groups
  if (rounds.empty()) {
    EXPECT_EQ(j["collisions_if_nobody_waits"], CoordJson::array());
    EXPECT_EQ(j["groups"], CoordJson::array());
  } else {
    EXPECT_EQ(j["collisions_if_nobody_waits"], j["rounds"].back()["collisions_if_nobody_waits"]);
    EXPECT_EQ(j["groups"], j["rounds"].back()["groups"]);
  }
  return text;
}

TEST(CoordinationJson, ADiagramGroupWithItsStepsAndHalts) {
  const std::string text = checkCoordinationJson(shippedWorld("crossing"));
  const CoordJson j = CoordJson::parse(text);
  ASSERT_EQ(j["groups"].size(), 1u);
  EXPECT_EQ(j["groups"][0]["method"], "diagram");
  EXPECT_EQ(j["groups"][0]["robots"], CoordJson::array({"Jay", "Stella"}));
  EXPECT_EQ(j["groups"][0]["diagram"]["dimensions"], 2);
}

TEST(CoordinationJson, ASpaceTimeTeamWithEveryProposal) {
  const std::string text = checkCoordinationJson(shippedWorld("corner_swap"));
  const CoordJson j = CoordJson::parse(text);
  ASSERT_EQ(j["groups"].size(), 1u);
  EXPECT_EQ(j["groups"][0]["method"], "spacetime");
  EXPECT_FALSE(j["groups"][0].contains("search"));
  EXPECT_FALSE(j["groups"][0]["proposals"].empty());
}

TEST(CoordinationJson, ADeadlockNamesItsRobotsAndTheReason) {
  const std::string text = checkCoordinationJson(shippedWorld("dead_end"));
  const CoordJson j = CoordJson::parse(text);
  EXPECT_EQ(j["deadlocked"], CoordJson::array({"Ana", "Ben"}));
  ASSERT_EQ(j["groups"].size(), 1u);
  EXPECT_TRUE(j["groups"][0].contains("reason"));
}

TEST(CoordinationJson, RepairRoundsListWhoRepaired) {
  const std::string text = checkCoordinationJson(shippedWorld("single_dynamic"));
  const CoordJson j = CoordJson::parse(text);
  ASSERT_GE(j["rounds"].size(), 2u);
  EXPECT_EQ(j["rounds"][1]["repaired"], CoordJson::array({"Jay"}));
  EXPECT_TRUE(j["groups"].empty());  // alone: nothing to coordinate
}

// Stella cannot reach her goal (walled in) and stays on her start, which is Jay's goal: if
// nobody waited they would meet there and stay met
constexpr const char* kParkedOnAGoal = R"(name: parked
grid: {width: 11, height: 11}
obstacles: [{rect: [8, 0, 8, 2]}, {rect: [9, 2, 10, 2]}]
robots:
  - {name: Jay, start: [0, 5], goal: [5, 5]}
  - {name: Stella, start: [5, 5], goal: [10, 0]}
)";

TEST(CoordinationJson, AMeetingThatNeverEndsHasANullEnd) {
  const CoordJson j =
      CoordJson::parse(checkCoordinationJson(parseWorld(kParkedOnAGoal, "parked.yaml")));
  ASSERT_EQ(j["collisions_if_nobody_waits"].size(), 1u);
  EXPECT_EQ(j["collisions_if_nobody_waits"][0]["kind"], "vertex");
  EXPECT_TRUE(j["collisions_if_nobody_waits"][0]["end"].is_null());
  EXPECT_EQ(j["deadlocked"], CoordJson::array({"Jay"}));
}

// The grid fallback's reasons name robots as every other message does ("the goal of Jay
// (5, 5) is blocked"), not by id ("robot 0"): {k} placeholders resolved when written.
TEST(CoordinationJson, AFallbackReasonNamesTheRobotsByName) {
  const CoordJson j =
      CoordJson::parse(checkCoordinationJson(parseWorld(kParkedOnAGoal, "parked.yaml")));
  ASSERT_EQ(j["groups"].size(), 1u);
  const std::string reason = j["groups"][0].value("reason", "");
  EXPECT_EQ(reason.find("robot 0"), std::string::npos) << reason;
  EXPECT_NE(reason.find("Jay"), std::string::npos) << reason;
}

TEST(CoordinationJson, TheSameRunGivesTheSameText) {
  EXPECT_EQ(checkCoordinationJson(shippedWorld("three_robots")),
            checkCoordinationJson(shippedWorld("three_robots")));
}

}  // namespace
}  // namespace fleet
