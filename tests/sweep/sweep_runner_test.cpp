// Loading the worlds of a sweep and running one configuration.

#include "fleet/sweep/sweep_runner.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "fleet/core/content_hash.hpp"
#include "fleet/core/diagnostic.hpp"
#include "support/thrown_error.hpp"
#include "support/world_text.hpp"

namespace fleet {
namespace {

using testing::kTinyWorld;

SweepWorld tinyWorld() {
  return {"tiny.yaml", "tiny", kTinyWorld, {}};
}

TEST(SweepRunner, AWorldsInputsAreItsMapAndScenarioWithTheirContentHashes) {
  const std::string data = FLEET_TEST_DATA_DIR;
  const std::string world =
      ::testing::TempDir() + "sweep_inputs_world_" + std::to_string(getpid()) + ".yaml";
  std::ofstream(world) << "map: {movingai: " << data << "/movingai/random-32-32-10.map}\n"
                       << "scenario: {movingai: " << data
                       << "/movingai/random-32-32-10-random-1.scen, agents: 2}\n";
  const SweepWorld w = loadSweepWorld(world, {});
  ASSERT_EQ(w.inputs.size(), 2u);
  EXPECT_EQ(w.inputs[0].role, "map");
  EXPECT_EQ(w.inputs[0].path, data + "/movingai/random-32-32-10.map");
  EXPECT_EQ(w.inputs[0].hash, contentHash(w.inputs[0].path));
  EXPECT_EQ(w.inputs[1].role, "scenario");
  EXPECT_EQ(w.inputs[1].path, data + "/movingai/random-32-32-10-random-1.scen");
  EXPECT_EQ(w.inputs[1].hash, contentHash(w.inputs[1].path));
  EXPECT_NE(w.inputs[0].hash, w.inputs[1].hash);
  // a world on a plain grid reads nothing else
  std::ofstream(world, std::ios::trunc) << kTinyWorld;
  EXPECT_TRUE(loadSweepWorld(world, {}).inputs.empty());
  std::remove(world.c_str());
}

TEST(SweepRunner, OverridesPairEachParameterWithItsValue) {
  const std::vector<WorldOverride> o = sweepOverrides({"sim.dt", "weights.turn"}, {"0.05", "2"});
  ASSERT_EQ(o.size(), 2u);
  EXPECT_EQ(o[0].name, "sim.dt");
  EXPECT_EQ(o[0].value, "0.05");
  EXPECT_EQ(o[1].name, "weights.turn");
  EXPECT_EQ(o[1].value, "2");
  EXPECT_EQ(sweepOverrides({"sim.dt", "weights.turn"}, {"0.05"}).size(), 1u);
}

TEST(SweepRunner, SameInputsComparesRolesAndContentsNotPaths) {
  const std::vector<SweepInput> a = {{"map", "/one/m.map", "h1"}, {"scenario", "/one/s", "h2"}};
  std::vector<SweepInput> moved = {{"map", "/two/m.map", "h1"}, {"scenario", "/two/s", "h2"}};
  EXPECT_TRUE(sameInputs(a, moved));
  moved[1].hash = "h3";
  EXPECT_FALSE(sameInputs(a, moved));
  EXPECT_FALSE(sameInputs(a, {{"map", "/one/m.map", "h1"}}));
  EXPECT_FALSE(sameInputs(a, {{"heightmap", "/one/m.map", "h1"}, {"scenario", "/one/s", "h2"}}));
}

TEST(SweepRunner, AConfigurationRunsWithItsValuesApplied) {
  const SweepWorld w = tinyWorld();
  const RunResult fast = runSweepConfiguration(w, {"robots.Jay.speed"}, {"2.8284271247461903"}, {});
  const RunResult plain =
      runSweepConfiguration(w, {"robots.Jay.speed"}, {"1.4142135623730951"}, {});
  EXPECT_EQ(plain.run.world, "tiny");
  EXPECT_EQ(plain.run.values, std::vector<std::string>{"1.4142135623730951"});
  EXPECT_EQ(plain.status, "ok");
  EXPECT_GT(plain.makespan, 0.0);
  EXPECT_GT(plain.pathLength, 0.0);
  EXPECT_GT(plain.expansions, 0u);
  EXPECT_GE(plain.wallSeconds, 0.0);
  // the same configuration gives the same row (wall time aside)
  const RunResult again =
      runSweepConfiguration(w, {"robots.Jay.speed"}, {"1.4142135623730951"}, {});
  EXPECT_EQ(again.makespan, plain.makespan);
  EXPECT_EQ(again.pathLength, plain.pathLength);
  EXPECT_EQ(again.expansions, plain.expansions);
  // Jay at twice the speed: the path is as long (to within the physics), the run no longer
  EXPECT_NEAR(fast.pathLength, plain.pathLength, 1e-6);
  EXPECT_LE(fast.makespan, plain.makespan);
  // the values are applied: one simulated second is too short for anyone to arrive
  const RunResult cut = runSweepConfiguration(w, {"sim.max_time"}, {"1"}, {});
  EXPECT_NE(cut.status, "ok");
  EXPECT_EQ(cut.run.values, std::vector<std::string>{"1"});
}

TEST(SweepRunner, ARejectedValueIsAnInputErrorNamingTheParameter) {
  const std::string message = testing::thrownError<InputError>(
      [] { runSweepConfiguration(tinyWorld(), {"sim.dt"}, {"-1"}, {}); });
  EXPECT_NE(message.find("--param sim.dt=-1"), std::string::npos) << message;
}

}  // namespace
}  // namespace fleet
