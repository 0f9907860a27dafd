// Overriding world keys before validation (`--param NAME=VALUE`).

#include <gtest/gtest.h>

#include "fleet/core/diagnostic.hpp"
#include "fleet/world/movingai_scenario.hpp"
#include "fleet/world/world_loader.hpp"
#include "fleet/world/world_overrides.hpp"
#include "support/thrown_error.hpp"

namespace fleet {
namespace {

const std::string kWorld = R"(name: tiny   # a comment
grid: {width: 8, height: 8}
robots:
  - {name: Jay, start: [0, 0], goal: [7, 7]}
  - {name: Stella, start: [7, 0], goal: [0, 7], priority: 2}
weights: {distance: 1.0}
)";

std::string errorOf(const std::vector<WorldOverride>& overrides) {
  return testing::thrownError([&] { parseWorldWithOverrides(kWorld, "tiny.yaml", overrides); });
}

TEST(WorldOverrides, SetsExistingAndNewKeysAndRobotsByName) {
  const WorldSpec w = parseWorldWithOverrides(kWorld, "tiny.yaml",
                                              {{"weights.turn", "0.5"},
                                               {"weights.distance", "2"},
                                               {"coordination.idle", "3"},
                                               {"robots.Stella.priority", "7"},
                                               {"coordination.strategy", "velocity"}});
  EXPECT_DOUBLE_EQ(w.weights.turn, 0.5);
  EXPECT_DOUBLE_EQ(w.weights.distance, 2.0);
  EXPECT_DOUBLE_EQ(w.coordination.idle, 3.0);
  EXPECT_DOUBLE_EQ(w.robots[1].priority, 7.0);
  EXPECT_DOUBLE_EQ(w.robots[0].priority, 1.0);
  EXPECT_EQ(w.name, "tiny");
}

TEST(WorldOverrides, AppliedTextIsAWorldWithTheValues) {
  const std::string text = applyWorldOverrides(kWorld, "tiny.yaml", {{"weights.turn", "0.25"}});
  EXPECT_DOUBLE_EQ(parseWorld(text, "best.yaml").weights.turn, 0.25);
}

TEST(WorldOverrides, ErrorsNameTheParameter) {
  EXPECT_NE(errorOf({{"weights.trun", "1"}}).find("--param weights.trun=1"), std::string::npos);
  EXPECT_NE(errorOf({{"weights.trun", "1"}}).find("did you mean \"turn\""), std::string::npos);
  EXPECT_NE(errorOf({{"weight.turn", "1"}}).find("did you mean \"weights\""), std::string::npos);
  const std::string negative = errorOf({{"coordination.idle", "1"}, {"weights.turn", "-1"}});
  EXPECT_NE(negative.find("--param weights.turn=-1:"), std::string::npos) << negative;
  EXPECT_EQ(negative.find("coordination.idle"), std::string::npos) << negative;
  EXPECT_NE(errorOf({{"robots.Jy.priority", "1"}}).find("no robot named \"Jy\""),
            std::string::npos);
  EXPECT_NE(errorOf({{"robots.Jay.prio", "1"}}).find("--param robots.Jay.prio=1"),
            std::string::npos);
  EXPECT_NE(errorOf({{"name.x", "1"}}).find("is a value"), std::string::npos);
  EXPECT_NE(errorOf({{"weights.turn", "abc"}}).find("expected a number"), std::string::npos);
}

TEST(WorldOverrides, TheWorldsOwnErrorsKeepTheirPosition) {
  try {
    parseWorldWithOverrides("grid: {width: 8, height: 8}\nrobots: 3\n", "bad.yaml",
                            {{"weights.turn", "1"}});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("bad.yaml:2:", 0), 0u) << e.what();
  }
}

TEST(WorldOverrides, AMovingAiInstanceTakesThemLikeAWorldFile) {
  const std::string data = FLEET_TEST_DATA_DIR "/movingai/";
  const std::string map = data + "random-32-32-10.map";
  const std::string scen = data + "random-32-32-10-random-1.scen";
  const WorldSpec plain = loadMovingAiScenarioWorld(map, scen, 12, 40);
  const WorldSpec set = loadMovingAiScenarioWorldWithOverrides(
      map, scen, 12, 40, {{"sim.max_time", "900"}, {"coordination.strategy", "velocity"}});
  EXPECT_EQ(set.sim.maxTime, 900.0);
  EXPECT_EQ(plain.sim.maxTime, SimSpec{}.maxTime);
  EXPECT_EQ(set.coordination.strategy, CoordinationSpec::Strategy::VelocityOnly);
  // otherwise the same world: name, files, grid and robots
  EXPECT_EQ(set.name, plain.name);
  EXPECT_EQ(set.sourcePath, plain.sourcePath);
  EXPECT_EQ(set.mapPath, plain.mapPath);
  EXPECT_EQ(set.blocked.width(), plain.blocked.width());
  EXPECT_TRUE(std::equal(set.blocked.data().begin(), set.blocked.data().end(),
                         plain.blocked.data().begin()));
  ASSERT_EQ(set.robots.size(), plain.robots.size());
  for (std::size_t i = 0; i < set.robots.size(); ++i) {
    EXPECT_EQ(set.robots[i].name, plain.robots[i].name);
    EXPECT_EQ(set.robots[i].start, plain.robots[i].start);
    EXPECT_EQ(set.robots[i].goal, plain.robots[i].goal);
    EXPECT_EQ(set.robots[i].speed, plain.robots[i].speed);
    EXPECT_EQ(set.robots[i].size, plain.robots[i].size);
  }
  // a bad value names the parameter and the instance's .scen
  const std::string error = thrownError([&] {
    loadMovingAiScenarioWorldWithOverrides(map, scen, 12, 40, {{"sim.max_time", "-1"}});
  });
  EXPECT_EQ(error.rfind("fleet: --param sim.max_time=-1: " + scen + ": sim.max_time:", 0), 0u)
      << error;
  // what --map, --scen, --agents and --offset say is not overridden
  for (const char* key : {"scenario.agents", "map.movingai", "scenario"}) {
    const std::string e = thrownError([&] {
      loadMovingAiScenarioWorldWithOverrides(map, scen, 12, 40, {{key, "7"}});
    });
    EXPECT_NE(e.find("is given by --map, --scen, --agents and --offset"), std::string::npos) << e;
  }
}

}  // namespace
}  // namespace fleet
