// One robot's agent (agent.hpp): the coordination protocol between its own robot and its
// team view, driven by hand over a bus as Simulation drives it.

#include "fleet/sim/agent.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <optional>
#include <vector>

#include "fleet/world/world_loader.hpp"
#include "support/grid_probe.hpp"

namespace fleet {
namespace {

using testing::GridProbe;

// two robots head-on in a one-cell corridor with a side pocket at (7, 2) (worlds/pocket.yaml)
const char* kPocket = R"(
name: pocket
grid: {width: 15, height: 3}
obstacles:
  - {rect: [0, 0, 14, 0]}
  - {rect: [0, 2, 6, 2]}
  - {rect: [8, 2, 14, 2]}
robots:
  - {name: Ana, start: [0, 1], goal: [14, 1]}
  - {name: Ben, start: [14, 1], goal: [0, 1]}
)";

struct Team {
  explicit Team(const WorldSpec& world) : bus(static_cast<int>(world.robots.size())) {
    for (std::size_t i = 0; i < world.robots.size(); ++i)
      agents.push_back(std::make_unique<RobotAgent>(static_cast<int>(i), world));
  }
  void deliver() {
    bus.flush();
    for (auto& a : agents) a->team().receive(bus);
  }
  // one coordination round at `time` from `positions` (Simulation::coordinate without threads)
  double round(const std::vector<Vec2>& positions, double time, const CoordinationSpec& weights) {
    for (std::size_t i = 0; i < agents.size(); ++i) {
      agents[i]->team().clearOwnMemos();
      agents[i]->broadcastRemainingPath(positions[i], time, bus);
    }
    deliver();
    double total = 0.0;
    for (bool full : {false, true}) {
      for (std::size_t i = 0; i < agents.size(); ++i)
        agents[i]->propose(positions[i], time, weights, full);
      for (auto& a : agents) a->sendProposal(bus);
      deliver();
      total = 0.0;
      for (auto& a : agents) total += a->adopt();
      if (!agents.front()->team().round().wantsFullRound) break;
    }
    return total;
  }
  MessageBus bus;
  std::vector<std::unique_ptr<RobotAgent>> agents;
};

TEST(RobotAgent, BroadcastsItsInitialPathTimedAtItsSpeed) {
  const WorldSpec world = parseWorld(kPocket, "pocket.yaml");
  Team team(world);
  for (auto& a : team.agents) a->planInitial(0.0, team.bus);
  team.deliver();
  const auto& heard = team.agents[1]->team().othersPaths();
  ASSERT_EQ(heard.count(0), 1u);
  const PathMessage& ana = *heard.at(0);
  // where it stands, then the D* path from its start cell to its goal at 1 cell/s from t = 0
  ASSERT_EQ(ana.path.size(), 16u);
  EXPECT_EQ(ana.path[0].position, Vec2(0, 1));
  EXPECT_DOUBLE_EQ(ana.path[0].time, 0.0);
  for (std::size_t i = 1; i < ana.path.size(); ++i) {
    EXPECT_EQ(ana.path[i].position, Vec2(static_cast<double>(i - 1), 1.0));
    EXPECT_DOUBLE_EQ(ana.path[i].time, static_cast<double>(i - 1));
  }
  EXPECT_FALSE(ana.replanned);
  EXPECT_EQ(team.agents[0]->team().othersPaths().at(1)->path.front().position, Vec2(14, 1));
}

TEST(RobotAgent, ARepairIsBroadcastAsAReplannedPathAroundWhatItSensed) {
  const WorldSpec world = parseWorld(R"(
name: room
grid: {width: 8, height: 5}
robots:
  - {name: Ana, start: [0, 2], goal: [7, 2], line_of_sight: false}
  - {name: Ben, start: [7, 4], goal: [0, 4], line_of_sight: false}
)",
                                     "room.yaml");
  Team team(world);
  for (auto& a : team.agents) a->planInitial(0.0, team.bus);
  team.deliver();
  Grid<std::uint8_t> truth(8, 5, 0);
  EXPECT_FALSE(team.agents[0]->senseAndRepair(GridProbe(truth), {0, 2}, 0.5, team.bus));
  truth.at(2, 2) = 1;  // in Ana's way, 2 cells ahead
  RobotAgent& ana = *team.agents[0];
  EXPECT_TRUE(ana.senseAndRepair(GridProbe(truth), {0, 2}, 1.0, team.bus));
  EXPECT_EQ(ana.robot().replans(), 1);
  EXPECT_EQ(ana.robot().paths().back().reason, "sensed");
  team.deliver();
  const PathMessage& repaired = *team.agents[1]->team().othersPaths().at(0);
  EXPECT_TRUE(repaired.replanned);
  EXPECT_EQ(repaired.path.front().position, Vec2(0, 2));
  EXPECT_DOUBLE_EQ(repaired.path.front().time, 1.0);
  EXPECT_EQ(repaired.path.back().position, Vec2(7, 2));
  for (const TimedWaypoint& w : repaired.path) EXPECT_NE(w.position, Vec2(2, 2));
  // its timed path goes on at its speed: longer than the 7 s of the straight way
  EXPECT_GT(repaired.path.back().time, 8.0 - 1e-9);
}

TEST(RobotAgent, ARepairThatFindsNoWayLeavesItUnreachableAndSendsNothing) {
  std::string text = kPocket;
  text.replace(text.find("goal: [14, 1]}"), 14, "goal: [14, 1], line_of_sight: false}");
  const WorldSpec world = parseWorld(text, "pocket.yaml");
  Team team(world);
  for (auto& a : team.agents) a->planInitial(0.0, team.bus);
  team.deliver();
  // the corridor closed at (3, 1): Ana, at (1, 1), sees it and finds no way round
  Grid<std::uint8_t> truth(15, 3, 0);
  for (int x = 0; x < 15; ++x) truth.at(x, 0) = 1;
  for (int x = 0; x < 15; ++x) truth.at(x, 2) = x != 7;
  truth.at(3, 1) = 1;
  RobotAgent& ana = *team.agents[0];
  const std::uint64_t sent = team.bus.sent();
  EXPECT_TRUE(ana.senseAndRepair(GridProbe(truth), {1, 1}, 1.0, team.bus));
  EXPECT_EQ(ana.robot().mode(), RobotMode::Unreachable);
  EXPECT_EQ(team.bus.sent(), sent);
  // halted for good: it senses no more
  truth.at(3, 1) = 0;
  EXPECT_FALSE(ana.senseAndRepair(GridProbe(truth), {1, 1}, 2.0, team.bus));
  EXPECT_EQ(ana.robot().replans(), 1);
}

TEST(RobotAgent, WithStrategyNoneNobodyListensSoNothingIsSent) {
  std::string text = kPocket;
  text += "coordination: {strategy: none}\n";
  const WorldSpec world = parseWorld(text, "pocket.yaml");
  Team team(world);
  for (auto& a : team.agents) a->planInitial(0.0, team.bus);
  EXPECT_EQ(team.bus.sent(), 0u);
  EXPECT_EQ(team.agents[0]->robot().paths().size(), 1u);  // it still plans
}

TEST(RobotAgent, HeadOnInACorridorBothAdoptTheTeamsFallbackThroughThePocket) {
  const WorldSpec world = parseWorld(kPocket, "pocket.yaml");
  Team team(world);
  for (auto& a : team.agents) a->planInitial(0.0, team.bus);
  team.deliver();
  const std::vector<Vec2> starts{{0, 1}, {14, 1}};
  const double total = team.round(starts, 0.0, world.coordination);
  const RobotAgent& ana = *team.agents[0];
  const RobotAgent& ben = *team.agents[1];
  // waiting alone deadlocks: the pair goes to space-time, where neither proposer's orders
  // find a plan (worlds/pocket.yaml's round 0), so both adopt the whole team's fallback
  EXPECT_EQ(ana.team().round().spaceTimeGroup, (std::vector<int>{0, 1}));
  ASSERT_EQ(ana.team().heardProposals().size(), 2u);
  for (const HeardProposal& p : ana.team().heardProposals()) {
    EXPECT_EQ(p.method, PlanMethod::SpaceTime);
    EXPECT_FALSE(p.found);
  }
  EXPECT_EQ(ana.team().adopted().group, (std::vector<int>{0, 1}));
  EXPECT_EQ(ana.team().adopted().method, PlanMethod::Fallback);
  EXPECT_TRUE(ana.team().adopted().found);
  EXPECT_DOUBLE_EQ(ana.team().adopted().performanceIndex, 34.0);
  EXPECT_EQ(ben.team().adopted().performanceIndex, ana.team().adopted().performanceIndex);
  EXPECT_DOUBLE_EQ(total, ana.team().adopted().performanceIndex);  // the group counted once
  EXPECT_FALSE(ana.team().round().deadlocked);
  EXPECT_EQ(ana.team().roundTracks().size(), 2u);
  ASSERT_EQ(ana.team().groupTracks().size(), 2u);
  EXPECT_EQ(ana.team().groupTracks()[1].robot, 1);
  // the plans they follow never bring them closer than the safety margin
  const TimedPath a = ana.robot().scheduleFrom(starts[0], 0.0);
  const TimedPath b = ben.robot().scheduleFrom(starts[1], 0.0);
  EXPECT_LT(firstOverlap(a, b, world.coordination.safetyMargin), 0.0);
  EXPECT_EQ(a.points.back().position, Vec2(14, 1));
  EXPECT_EQ(b.points.back().position, Vec2(0, 1));
  bool pocket = false;
  for (const TimedPath* p : {&a, &b})
    for (const TimedPoint& q : p->points) pocket = pocket || q.position == Vec2(7, 2);
  EXPECT_TRUE(pocket);  // one of them steps aside
  EXPECT_EQ(ana.robot().paths().back().reason, "fallback");
  EXPECT_EQ(ben.robot().paths().back().reason, "fallback");
}

TEST(RobotAgent, TheReportsMethodDeadlocksThePairAndParksIt) {
  std::string text = kPocket;
  text += "coordination: {strategy: velocity}\n";
  const WorldSpec world = parseWorld(text, "pocket.yaml");
  Team team(world);
  for (auto& a : team.agents) a->planInitial(0.0, team.bus);
  team.deliver();
  team.round({{0, 1}, {14, 1}}, 0.0, world.coordination);
  for (const auto& agent : team.agents) {
    EXPECT_TRUE(agent->team().round().deadlocked);
    EXPECT_EQ(agent->team().round().blockedGroup, (std::vector<int>{0, 1}));
    EXPECT_EQ(agent->robot().mode(), RobotMode::Deadlocked);
    EXPECT_EQ(agent->robot().command({0, 1}, 0.0, 0.1), Vec2::Zero());
  }
  EXPECT_FALSE(team.agents[0]->team().predictedCollisions().empty());
}

TEST(RobotAgent, ATrappedRobotIsNoLongerDeadlockedAndStaysPut) {
  std::string text = kPocket;
  text += "coordination: {strategy: velocity}\n";
  const WorldSpec world = parseWorld(text, "pocket.yaml");
  Team team(world);
  for (auto& a : team.agents) a->planInitial(0.0, team.bus);
  team.deliver();
  team.round({{0, 1}, {14, 1}}, 0.0, world.coordination);
  team.agents[0]->trap();
  EXPECT_EQ(team.agents[0]->robot().mode(), RobotMode::Trapped);
  EXPECT_FALSE(team.agents[0]->team().round().deadlocked);
  EXPECT_TRUE(team.agents[0]->robot().plannedHalts().empty());
}

}  // namespace
}  // namespace fleet
