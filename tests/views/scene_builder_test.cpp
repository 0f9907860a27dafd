// SceneBuilder on a world with terrain: the robot and its path stand on the ground in
// perspective, and the top view keeps the same height field (flat ground, shading only).

#include "fleet/views/scene_builder.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "fleet/render/image.hpp"
#include "fleet/render/scene.hpp"
#include "fleet/render/terrain.hpp"
#include "fleet/sim/simulation.hpp"
#include "fleet/world/world_loader.hpp"

namespace fleet {
namespace {

using Kind = SceneCamera::Kind;

TEST(SceneBuilder, HillsWorldStandsRobotAndPathOnTheGround) {
  WorldLoadOptions options;
  options.readHeightmap = readGrayPng;
  WorldSpec world = loadWorld(FLEET_SOURCE_DIR "/worlds/hills.yaml", options);
  world.weights.slope = 0.0;  // straight over the hill
  world.robots[0].start = {14, 15};
  Simulation sim(world);
  const SceneBuilder perspective(sim, Kind::Perspective);
  const SceneBuilder top(sim, Kind::Top);
  const Scene p = perspective.build();
  const Scene t = top.build();
  ASSERT_NE(p.terrain, nullptr);
  ASSERT_NE(t.terrain, nullptr);
  EXPECT_EQ(p.terrain->heights, t.terrain->heights);
  const double ground = perspective.groundAt(14, 15);
  EXPECT_GT(ground, 0.5);
  EXPECT_EQ(top.groundAt(14, 15), 0.0);
  // the robot box (the last opaque one) sits on the ground; the path rises over the hill
  double robotZ = 0;
  for (const SceneBox& b : p.boxes)
    if (b.color.a == 1.0f) robotZ = b.centre.z();
  EXPECT_NEAR(robotZ, ground + world.robots[0].size / 2, 1e-9);
  ASSERT_FALSE(p.lines.empty());
  double highest = 0;
  for (const auto& q : p.lines.back().points) highest = std::max(highest, q.z());
  EXPECT_GT(highest, 4.0);
}

}  // namespace
}  // namespace fleet
