// Detour + velocity control in whole runs (issue 6): corridor_swap, narrow_crossing,
// dead_end, priorities, and the combined strategy against velocity-only and detour-only.

#include <gtest/gtest.h>

#include <random>
#include <string>

#include "fleet/sim/run_outputs.hpp"
#include "fleet/sim/simulation.hpp"
#include "fleet/world/world_loader.hpp"

namespace fleet {
namespace {

WorldSpec scenario(const std::string& name) {
  return loadWorld(std::string(FLEET_SOURCE_DIR "/worlds/") + name + ".yaml");
}

const RobotSummary& robot(const RunSummary& s, const std::string& name) {
  for (const RobotSummary& r : s.robots)
    if (r.name == name) return r;
  throw std::runtime_error("no robot " + name);
}

TEST(Detour, CorridorSwapTheHigherIdTakesTheLoop) {
  const WorldSpec world = scenario("corridor_swap");
  Simulation sim(world);
  const RunSummary& s = sim.run();
  EXPECT_EQ(s.status, "ok");
  EXPECT_EQ(s.robotRobotContacts, 0);
  ASSERT_EQ(s.detours.size(), 1u);
  const DetourSummary& d = s.detours[0];
  EXPECT_EQ(d.robot, "Ben");
  EXPECT_EQ(d.avoid, (std::vector<std::string>{"Ana"}));
  EXPECT_EQ(d.reason, "no_profile");
  EXPECT_TRUE(d.offered);
  EXPECT_TRUE(d.accepted);
  EXPECT_NEAR(d.addedLength, 4.0, 1e-9);
  EXPECT_EQ(d.blockedBefore, 2);
  EXPECT_EQ(d.blockedAfter, 0);
  // Ben's adopted path goes over the loop (row y = 4); his record says why
  const auto& paths = sim.agents()[1]->paths();
  ASSERT_EQ(paths.size(), 2u);
  EXPECT_EQ(paths[1].reason, "detour");
  bool loop = false;
  for (Cell c : paths[1].cells) loop = loop || c.y == 4;
  EXPECT_TRUE(loop);
  EXPECT_TRUE(robot(s, "Ana").halts.empty());
  EXPECT_TRUE(robot(s, "Ben").reachedGoal);
}

TEST(Detour, TheMoreImportantRobotKeepsItsWay) {
  // the same corridor with Ben more important: Ana gives way and takes the loop
  WorldSpec world = scenario("corridor_swap");
  world.robots[1].priority = 2.0;
  Simulation sim(world);
  const RunSummary& s = sim.run();
  EXPECT_EQ(s.status, "ok");
  EXPECT_EQ(s.robotRobotContacts, 0);
  ASSERT_FALSE(s.detours.empty());
  EXPECT_EQ(s.detours[0].robot, "Ana");
  EXPECT_TRUE(s.detours[0].accepted);
}

TEST(Detour, NarrowCrossingAShortDetourBeatsALongWait) {
  WorldSpec velocity = scenario("narrow_crossing");
  velocity.coordination.strategy = CoordinationSpec::Strategy::VelocityOnly;
  Simulation waitOnly(velocity);
  const RunSummary& w = waitOnly.run();
  EXPECT_EQ(w.status, "ok");
  EXPECT_EQ(w.robotRobotContacts, 0);
  EXPECT_TRUE(w.detours.empty());
  EXPECT_GT(robot(w, "Ben").idleTime, 10.0);  // waits for Ana to clear the passage

  Simulation combined(scenario("narrow_crossing"));
  const RunSummary& c = combined.run();
  EXPECT_EQ(c.status, "ok");
  EXPECT_EQ(c.robotRobotContacts, 0);
  ASSERT_EQ(c.detours.size(), 1u);
  EXPECT_EQ(c.detours[0].robot, "Ben");
  EXPECT_EQ(c.detours[0].reason, "long_wait");
  EXPECT_TRUE(c.detours[0].accepted);
  EXPECT_GT(c.detours[0].addedLength, 0.0);
  EXPECT_LT(c.detours[0].costAfter, c.detours[0].costBefore);
  EXPECT_LT(robot(c, "Ben").idleTime, 2.0);
  EXPECT_LT(c.performanceIndex, w.performanceIndex);
  EXPECT_LT(c.makespan, w.makespan);
}

TEST(Detour, DeadEndEndsAtOnceWithStatusDeadlock) {
  Simulation sim(scenario("dead_end"));
  const RunSummary& s = sim.run();
  EXPECT_EQ(s.status, "deadlock");
  EXPECT_EQ(s.robotRobotContacts, 0);
  EXPECT_LT(s.time, 0.1);
  EXPECT_EQ(s.deadlocked, (std::vector<std::string>{"Ana", "Ben"}));
  EXPECT_NE(s.deadlockReason.find("Ana and Ben cannot pass each other"), std::string::npos)
      << s.deadlockReason;
  // both tried a detour; neither found one that lets them pass
  ASSERT_EQ(s.detours.size(), 2u);
  for (const DetourSummary& d : s.detours) EXPECT_FALSE(d.accepted);
}

TEST(Detour, ARobotNotInTheDeadlockCarriesOn) {
  // the dead end plus a third robot crossing the open area far from the corridor
  WorldSpec world = scenario("dead_end");
  RobotSpec cleo;
  cleo.name = "Cleo";
  cleo.start = {12, 0};
  cleo.goal = {12, 4};
  world.robots.push_back(cleo);
  Simulation sim(world);
  const RunSummary& s = sim.run();
  EXPECT_EQ(s.status, "deadlock");
  EXPECT_EQ(s.deadlocked, (std::vector<std::string>{"Ana", "Ben"}));
  EXPECT_TRUE(robot(s, "Cleo").reachedGoal);
  EXPECT_FALSE(robot(s, "Cleo").deadlocked);
  EXPECT_EQ(s.robotRobotContacts, 0);
}

TEST(Detour, AgentsThinkingInParallelChangeNothing) {
  // coordination spreads the agents over threads: one or three give identical outputs
  for (const char* name : {"narrow_crossing", "dead_end", "warehouse"}) {
    SCOPED_TRACE(name);
    const WorldSpec world = scenario(name);
    std::string first;
    for (unsigned threads : {1u, 3u}) {
      Simulation sim(world, threads);
      const RunSummary& s = sim.run();
      const std::string text = summaryJson(s) + traceCsv(sim) + coordinationJson(sim);
      if (first.empty())
        first = text;
      else
        EXPECT_EQ(text, first) << threads << " threads";
    }
  }
}

// a random 12 x 9 world with a wall of random gaps across the middle, two robots that
// cross it in opposite directions
WorldSpec randomTwoRobotWorld(std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::string yaml = "name: random\ngrid: {width: 12, height: 9}\nobstacles:\n";
  for (int y = 0; y < 9; ++y)
    if (rng() % 3 != 0) yaml += "  - {cells: [[6, " + std::to_string(y) + "]]}\n";
  for (int k = 0; k < 6; ++k) {
    const int x = 2 + static_cast<int>(rng() % 8);
    const int y = static_cast<int>(rng() % 9);
    if (x != 6 && x != 0 && x != 11) {
      yaml += "  - {cells: [[" + std::to_string(x) + ", " + std::to_string(y) + "]]}\n";
    }
  }
  const int y0 = static_cast<int>(rng() % 9);
  const int y1 = static_cast<int>(rng() % 9);
  yaml += "robots:\n  - {name: A, start: [0, " + std::to_string(y0) + "], goal: [11, " +
          std::to_string(y1) + "]}\n  - {name: B, start: [11, " + std::to_string((y1 + 3) % 9) +
          "], goal: [0, " + std::to_string((y0 + 4) % 9) + "]}\nsim: {max_time: 120}\n";
  return parseWorld(yaml, "random.yaml");
}

TEST(Detour, CombinedIsNeverWorseThanVelocityOnlyOrDetourOnly) {
  int compared = 0;
  int detoured = 0;
  for (std::uint32_t seed = 1; seed <= 60; ++seed) {
    WorldSpec world;
    try {
      world = randomTwoRobotWorld(seed);
    } catch (const std::exception&) {
      continue;  // a start or goal landed on a wall cell
    }
    const auto run = [&](CoordinationSpec::Strategy strategy) {
      WorldSpec w = world;
      w.coordination.strategy = strategy;
      w.coordination.waitBound = 0.0;  // combined compares for every conflict
      Simulation sim(w);
      return sim.run();
    };
    const RunSummary v = run(CoordinationSpec::Strategy::VelocityOnly);
    const RunSummary d = run(CoordinationSpec::Strategy::DetourOnly);
    const RunSummary c = run(CoordinationSpec::Strategy::Combined);
    EXPECT_EQ(c.robotRobotContacts, 0) << "seed " << seed;
    if (v.status != "ok" || d.status != "ok" || c.status != "ok") continue;
    EXPECT_LE(c.performanceIndex, v.performanceIndex + 1e-9) << "seed " << seed;
    EXPECT_LE(c.performanceIndex, d.performanceIndex + 1e-9) << "seed " << seed;
    ++compared;
    for (const DetourSummary& x : c.detours) detoured += x.accepted ? 1 : 0;
  }
  EXPECT_GT(compared, 15);
  EXPECT_GT(detoured, 0);
}

}  // namespace
}  // namespace fleet
