// Detour and wait planned together (issue 12) in whole runs: the team worlds, the corridor
// worlds of issue 6, a truly blocked dead end, thread independence, and the combined strategy
// against waiting only on random instances.

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>

#include "fleet/sim/run_outputs.hpp"
#include "fleet/sim/simulation.hpp"
#include "fleet/world/world_loader.hpp"
#include "support/shipped_world.hpp"

namespace fleet {
namespace {

using testing::shippedWorld;

const RobotSummary& robot(const RunSummary& s, const std::string& name) {
  for (const RobotSummary& r : s.robots)
    if (r.name == name) return r;
  throw std::runtime_error("no robot " + name);
}

double costOf(const RunSummary& s) {  // distance + idle with unit weights, as executed
  double total = 0.0;
  for (const RobotSummary& r : s.robots) total += r.pathLength + r.idleTime;
  return total;
}

TEST(TeamPlanning, TheTeamWorldsAllArriveWithoutContact) {
  for (const char* name : {"corner_swap", "pocket", "circle", "dense"}) {
    SCOPED_TRACE(name);
    Simulation sim(shippedWorld(name));
    const RunSummary& s = sim.run();
    EXPECT_EQ(s.status, "ok");
    EXPECT_EQ(s.robotRobotContacts, 0);
    EXPECT_EQ(s.robotObstacleContacts, 0);
    for (const RobotSummary& r : s.robots) EXPECT_TRUE(r.reachedGoal) << r.name;
    ASSERT_FALSE(s.groups.empty());
    // prioritised space-time planning, or (the pocket: whoever goes first ignores the other
    // and no order works) the complete fallback
    bool planned = false;
    for (const GroupSummary& g : s.groups)
      planned = planned || g.method == "spacetime" || g.method == "fallback";
    EXPECT_TRUE(planned);
  }
}

TEST(TeamPlanning, WaitingAloneDeadlocksThePocket) {
  WorldSpec world = shippedWorld("pocket");
  world.coordination.strategy = CoordinationSpec::Strategy::VelocityOnly;
  Simulation sim(world);
  EXPECT_EQ(sim.run().status, "deadlock");
}

TEST(TeamPlanning, CorridorSwapOneRobotTakesTheLoop) {
  Simulation sim(shippedWorld("corridor_swap"));
  const RunSummary& s = sim.run();
  EXPECT_EQ(s.status, "ok");
  EXPECT_EQ(s.robotRobotContacts, 0);
  const double longest = std::max(robot(s, "Ana").pathLength, robot(s, "Ben").pathLength);
  EXPECT_GT(longest, 14.5);  // the corridor is 14 cells; the loop is longer
}

TEST(TeamPlanning, NarrowCrossingBeatsWaiting) {
  WorldSpec world = shippedWorld("narrow_crossing");
  Simulation combined(world);
  const RunSummary c = combined.run();
  world.coordination.strategy = CoordinationSpec::Strategy::VelocityOnly;
  Simulation waits(world);
  const RunSummary w = waits.run();
  EXPECT_EQ(c.status, "ok");
  EXPECT_EQ(w.status, "ok");
  EXPECT_LT(c.makespan, w.makespan);
  EXPECT_LT(costOf(c), costOf(w));
}

TEST(TeamPlanning, DeadEndEndsAtOnceWithStatusDeadlock) {
  Simulation sim(shippedWorld("dead_end"));
  const RunSummary& s = sim.run();
  EXPECT_EQ(s.status, "deadlock");
  EXPECT_EQ(s.deadlocked, (std::vector<std::string>{"Ana", "Ben"}));
  EXPECT_LT(s.time, 0.1);
  EXPECT_EQ(s.robotRobotContacts, 0);
  EXPECT_NE(s.deadlockReason.find("no solution"), std::string::npos) << s.deadlockReason;
  ASSERT_EQ(s.groups.size(), 1u);
  EXPECT_EQ(s.groups[0].method, "fallback");
  EXPECT_FALSE(s.groups[0].found);
}

TEST(TeamPlanning, AgentsThinkingInParallelChangeNothing) {
  // coordination spreads the agents over threads: one or three give identical outputs
  for (const char* name : {"narrow_crossing", "dead_end", "warehouse", "dense"}) {
    SCOPED_TRACE(name);
    const WorldSpec world = shippedWorld(name);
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

TEST(TeamPlanning, CombinedIsNeverWorseThanWaitingOnRandomInstances) {
  int compared = 0;
  int planned = 0;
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
    const RunSummary c = run(CoordinationSpec::Strategy::Combined);
    EXPECT_EQ(c.robotRobotContacts, 0) << "seed " << seed;
    if (v.status == "ok") {
      EXPECT_EQ(c.status, "ok") << "seed " << seed;
      // executed distance + idle (dt-quantised: a little slack per robot)
      EXPECT_LE(costOf(c), costOf(v) + 0.1) << "seed " << seed;
      ++compared;
    }
    for (const GroupSummary& g : c.groups) planned += g.method == "spacetime" ? 1 : 0;
  }
  EXPECT_GT(compared, 15);
  EXPECT_GT(planned, 0);
}

TEST(TeamPlanning, ReplanningAfterADropKeepsTheTeamApart) {
  // seeded teams of 12 on a 16 x 16 floor with 20 random obstacles; a 2 x 2 block dropped at
  // t = 3 makes robots repair, and the team is re-planned in space-time from where everyone
  // stands: never a robot-robot contact, never a hang
  int replanned = 0;
  for (std::uint32_t seed = 1; seed <= 6; ++seed) {
    SCOPED_TRACE(seed);
    std::mt19937 rng(seed);
    std::vector<Cell> blocked;
    std::vector<Cell> used;
    const auto taken = [](const std::vector<Cell>& v, Cell c) {
      return std::find(v.begin(), v.end(), c) != v.end();
    };
    while (blocked.size() < 20) {
      const Cell c{static_cast<int>(rng() % 16), static_cast<int>(rng() % 16)};
      if (!taken(blocked, c)) blocked.push_back(c);
    }
    std::string yaml = "name: drop\ngrid: {width: 16, height: 16}\nobstacles:\n";
    for (Cell c : blocked)
      yaml += "  - {cells: [[" + std::to_string(c.x) + ", " + std::to_string(c.y) + "]]}\n";
    yaml += "robots:\n";
    const auto freeCell = [&] {
      for (;;) {
        const Cell c{static_cast<int>(rng() % 16), static_cast<int>(rng() % 16)};
        if (!taken(blocked, c) && !taken(used, c)) {
          used.push_back(c);
          return c;
        }
      }
    };
    for (int k = 0; k < 12; ++k) {
      const Cell a = freeCell();
      const Cell b = freeCell();
      yaml += "  - {name: r" + std::to_string(k) + ", start: [" + std::to_string(a.x) + ", " +
              std::to_string(a.y) + "], goal: [" + std::to_string(b.x) + ", " +
              std::to_string(b.y) + "]}\n";
    }
    const int dx = 2 + static_cast<int>(rng() % 11);
    const int dy = 2 + static_cast<int>(rng() % 11);
    yaml += "events:\n  - {at: 3.0, drop: {rect: [" + std::to_string(dx) + ", " +
            std::to_string(dy) + ", " + std::to_string(dx + 1) + ", " + std::to_string(dy + 1) +
            "]}}\nsim: {max_time: 120}\n";
    WorldSpec world;
    try {
      world = parseWorld(yaml, "drop.yaml");
    } catch (const std::exception&) {
      continue;  // a goal cut off from its start
    }
    Simulation sim(world);
    const RunSummary& s = sim.run();
    EXPECT_EQ(s.robotRobotContacts, 0);
    EXPECT_NE(s.status, "timeout");
    replanned += s.coordinationRounds > 1 ? 1 : 0;
  }
  EXPECT_GT(replanned, 2);
}

}  // namespace
}  // namespace fleet
