#include "fleet/views/coordination_image.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "fleet/world/world_loader.hpp"

namespace fleet {
namespace {

TEST(CoordinationImage, CrossingGivesOnePlotWhoseScheduleAvoidsTheRegion) {
  const WorldSpec world = loadWorld(FLEET_SOURCE_DIR "/worlds/crossing.yaml");
  Simulation sim(world);
  const auto plots = coordinationPlots(sim, 80);
  ASSERT_EQ(plots.size(), 1u);
  const DiagramPlot& p = plots[0];
  EXPECT_EQ(p.title, "Jay vs Stella");
  // axes: each robot's time along its own path (20 s at sqrt(2) cells/s), cells secondary
  EXPECT_NEAR(p.xMax, 20.0, 1e-9);
  EXPECT_NEAR(p.yMax, 20.0, 1e-9);
  EXPECT_EQ(p.xLabel, "Stella: time along own path (s)");
  EXPECT_EQ(p.yLabel, "Jay: time along own path (s)");
  EXPECT_NEAR(p.xSecondaryScale, std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(p.ySecondaryScale, std::sqrt(2.0), 1e-12);
  ASSERT_GE(p.schedule.size(), 2u);
  EXPECT_NEAR(p.schedule.back().x(), p.xMax, 1e-9);
  EXPECT_NEAR(p.schedule.back().y(), p.yMax, 1e-9);
  int shaded = 0;
  for (std::size_t i = 0; i < p.collision.size(); ++i) shaded += p.collision[i];
  EXPECT_GT(shaded, 0);  // the potential collision at the centre
  // the straight diagonal (nobody waits) would cross the region; the schedule's points don't
  EXPECT_TRUE(p.collision.at(40, 40));
  for (const Eigen::Vector2d& q : p.schedule) {
    const int a = std::min(79, static_cast<int>(q.x() / p.xMax * 80));
    const int b = std::min(79, static_cast<int>(q.y() / p.yMax * 80));
    EXPECT_FALSE(p.collision.at(a, b)) << q.transpose();
  }
}

TEST(CoordinationImage, ThreeRobotsGiveThePairwiseProjections) {
  const WorldSpec world = loadWorld(FLEET_SOURCE_DIR "/worlds/three_robots.yaml");
  Simulation sim(world);
  EXPECT_EQ(coordinationPlots(sim, 40).size(), 3u);
}

TEST(CoordinationImage, NothingToPlotForALoneRobot) {
  const WorldSpec world = loadWorld(FLEET_SOURCE_DIR "/worlds/single_static.yaml");
  Simulation sim(world);
  EXPECT_TRUE(coordinationPlots(sim).empty());
  EXPECT_FALSE(writeCoordinationPng(sim, ::testing::TempDir() + "never.png"));
  EXPECT_EQ(explainingRound(sim), -1);
  EXPECT_TRUE(writeCoordinationPngs(sim, ::testing::TempDir()).empty());
}

TEST(CoordinationImage, CrossingDiagramShowsStellasOneSecondHaltAtNineSeconds) {
  const WorldSpec world = loadWorld(FLEET_SOURCE_DIR "/worlds/crossing.yaml");
  Simulation sim(world);
  EXPECT_EQ(explainingRound(sim), 0);
  const auto plots = coordinationPlots(sim, 40);
  ASSERT_EQ(plots.size(), 1u);
  // x is Stella's time: the schedule stays at x = 9 s while Jay's time runs from 9 to 10 s
  bool halt = false;
  const auto& q = plots[0].schedule;
  for (std::size_t k = 1; k < q.size(); ++k)
    halt = halt || (std::abs(q[k].x() - 9.0) < 1e-6 && std::abs(q[k - 1].x() - 9.0) < 1e-6 &&
                    q[k].y() > q[k - 1].y() + 0.5);
  EXPECT_TRUE(halt);
}

// The crossing with Stella slower and a block dropped on Jay's diagonal at t = 1: the halt is
// planned in the round after the repair, so coordination.png shows that round; the start
// had no diagram (nobody had to wait), so there is no other picture.
TEST(CoordinationImage, TheRoundThatPlannedTheHaltIsCoordinationPng) {
  const WorldSpec world = parseWorld(R"(
name: crossing_drop
grid: {width: 21, height: 21}
events:
  - {at: 1.0, drop: {rect: [4, 4, 7, 7], color: purple}}
robots:
  - {name: Jay, color: red, start: [0, 0], goal: [20, 20], speed: 1.4142135623730951,
     sensor_range: 30, line_of_sight: false}
  - {name: Stella, color: green, start: [20, 0], goal: [0, 20], speed: 1.05}
)",
                                     "crossing_drop.yaml");
  Simulation sim(world);
  sim.run();
  ASSERT_EQ(sim.rounds().size(), 2u);
  const int shown = explainingRound(sim);
  EXPECT_EQ(shown, 1);
  const std::string dir = ::testing::TempDir() + "coordination_rounds";
  std::filesystem::create_directories(dir);
  const std::vector<std::string> files = writeCoordinationPngs(sim, dir);
  EXPECT_EQ(files, std::vector<std::string>{"coordination.png"});
  for (const std::string& f : files) EXPECT_TRUE(std::filesystem::exists(dir + "/" + f)) << f;
  const auto plots = coordinationPlots(sim);
  ASSERT_FALSE(plots.empty());
  EXPECT_NE(plots[0].title.find("round " + std::to_string(shown)), std::string::npos);
}

}  // namespace
}  // namespace fleet

namespace fleet {
namespace {

// The crossing with Stella a little slower (they would still meet at the start) and one cell
// dropped on Jay's diagonal at t = 1: both rounds have a diagram; the halt that was carried
// out is round 1's, so coordination.png is round 1 and the start goes to coordination_0.png.
TEST(CoordinationImage, EveryOtherRoundWithADiagramGetsItsOwnPicture) {
  const WorldSpec world = parseWorld(R"(
name: crossing_one_cell_drop
grid: {width: 21, height: 21}
events:
  - {at: 1.0, drop: {rect: [5, 5, 5, 5], color: purple}}
robots:
  - {name: Jay, color: red, start: [0, 0], goal: [20, 20], speed: 1.4142135623730951,
     sensor_range: 30, line_of_sight: false}
  - {name: Stella, color: green, start: [20, 0], goal: [0, 20], speed: 1.3}
)",
                                     "crossing_one_cell_drop.yaml");
  Simulation sim(world);
  const RunSummary& s = sim.run();
  ASSERT_EQ(sim.rounds().size(), 2u);
  ASSERT_EQ(s.robots[0].halts.size(), 1u);  // Jay halts once, as round 1 planned
  EXPECT_EQ(explainingRound(sim), 1);
  EXPECT_FALSE(coordinationPlots(sim, sim.rounds()[0], 20).empty());
  const std::string dir = ::testing::TempDir() + "coordination_two_rounds";
  std::filesystem::create_directories(dir);
  const std::vector<std::string> files = writeCoordinationPngs(sim, dir);
  EXPECT_EQ(files, (std::vector<std::string>{"coordination.png", "coordination_0.png"}));
  for (const std::string& f : files) EXPECT_TRUE(std::filesystem::exists(dir + "/" + f)) << f;
}

}  // namespace
}  // namespace fleet
