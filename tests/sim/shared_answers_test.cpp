// Work done once per distinct question (issue 15): agents that ask the same pure question of
// the same messages share one answer from the simulation's memo. Sharing must change nothing:
// random seeded teams (with hidden obstacles, so rounds after repairs run too) give
// byte-identical summary.json, trace.csv, schedule.json and coordination.json with the memo on
// and off, on 1 and 3 threads; strategy none runs without any coordination round.

#include <gtest/gtest.h>

#include <string>

#include "fleet/sim/run_outputs.hpp"
#include "fleet/sim/simulation.hpp"
#include "fleet/world/world_loader.hpp"

namespace fleet {
namespace {

// a 20 x 20 floor with a few walls and hidden blocks, `robots` random far-apart tasks
std::string randomTeam(int robots, int seed, const std::string& strategy) {
  return "grid: {width: 20, height: 20}\n"
         "obstacles: [{rect: [4, 4, 5, 12]}, {rect: [12, 8, 16, 9]}, {rect: [9, 15, 10, 19]}]\n"
         "hidden_obstacles: [{rect: [7, 2, 8, 3]}, {rect: [14, 14, 15, 15]}]\n"
         "scenario: {random: {agents: " +
         std::to_string(robots) + ", seed: " + std::to_string(seed) +
         ", min_distance: 10}}\n"
         "coordination: {strategy: " +
         strategy + "}\nsim: {dt: 0.1, max_time: 60}\n";
}

// every output of a run that must not depend on how the work was shared; `rounds` receives
// the coordination rounds it ran
std::string outputsOf(const WorldSpec& world, unsigned threads, bool share, int* rounds = nullptr) {
  Simulation sim(world, threads, share);
  const RunSummary& summary = sim.run();
  if (rounds != nullptr) *rounds = sim.coordinationRounds();
  return summaryJson(summary) + "\n--\n" + traceCsv(sim) + "\n--\n" + scheduleJson(sim) + "\n--\n" +
         coordinationJson(sim);
}

TEST(SharedAnswers, RandomTeamsSameOutputsWithTheMemoOnAndOffOnOneAndThreeThreads) {
  int total = 0;
  int seed = 1;
  for (const char* strategy : {"combined", "velocity", "detour"}) {
    SCOPED_TRACE(std::string(strategy) + " seed " + std::to_string(seed));
    // 16 robots: the conflict search hashes tracks from 16 on
    const WorldSpec world = parseWorld(randomTeam(16, seed++, strategy), "random_team.yaml");
    int rounds = 0;
    const std::string reference = outputsOf(world, 1, true, &rounds);
    total += rounds;
    EXPECT_EQ(outputsOf(world, 3, true), reference);
    EXPECT_EQ(outputsOf(world, 1, false), reference);
    EXPECT_EQ(outputsOf(world, 3, false), reference);
  }
  EXPECT_GT(total, 3) << "some run must re-coordinate after a repair";
}

TEST(SharedAnswers, StrategyNoneRunsNoRoundAndSendsNoMessage) {
  const WorldSpec world = parseWorld(randomTeam(18, 1, "none"), "random_team.yaml");
  Simulation sim(world, 1);
  const RunSummary& s = sim.run();
  EXPECT_EQ(sim.coordinationRounds(), 0);
  EXPECT_TRUE(sim.rounds().empty());
  EXPECT_TRUE(s.groups.empty());
  int replans = 0;
  for (const auto& agent : sim.agents()) {
    EXPECT_TRUE(agent->team().othersPaths().empty())
        << "robot " << agent->robot().id() << " heard a path";
    EXPECT_TRUE(agent->robot().plannedHalts().empty());
    replans += agent->robot().replans();
  }
  EXPECT_GT(replans, 0) << "robots still sense and repair their own D* paths";
  EXPECT_EQ(outputsOf(world, 3, true), outputsOf(world, 1, true));
}

}  // namespace
}  // namespace fleet
