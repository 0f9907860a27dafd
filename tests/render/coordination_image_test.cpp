#include "fleet/render/coordination_image.hpp"

#include <gtest/gtest.h>

#include <cmath>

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
  EXPECT_NEAR(p.xMax, 20 * std::sqrt(2.0), 1e-9);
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
}

}  // namespace
}  // namespace fleet
