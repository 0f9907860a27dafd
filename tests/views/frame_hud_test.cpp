// The HUD on real frames: rendered with and without it, it changes no pixel of any robot or
// goal; every robot is in the picture; superseded paths as render.paths and
// render.old_path_color ask.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "fleet/render/hud.hpp"
#include "fleet/render/renderer.hpp"
#include "fleet/views/scene_builder.hpp"
#include "fleet/world/world_loader.hpp"

namespace fleet {
namespace {

using Kind = SceneCamera::Kind;

// the pixels a robot's or a goal's box covers, from the builder's camera and view
std::vector<PixelRect> robotAndGoalPixels(const Simulation& sim, const SceneBuilder& builder) {
  std::vector<PixelRect> out;
  for (const auto& agent : sim.agents()) {
    const RobotSpec& r = sim.world().robots[agent->robot().id()];
    const Vec2 p = sim.physics().position(agent->robot().id());
    SceneBox robot;
    robot.centre = {p.x(), p.y(), r.size / 2};
    robot.size = {r.size, r.size, r.size};
    SceneBox goal;
    goal.centre = {double(r.goal.x), double(r.goal.y), 0.65};
    goal.size = {1.3, 1.3, 1.3};
    out.push_back(boxFootprint(builder.camera(), builder.viewport(), robot));
    out.push_back(boxFootprint(builder.camera(), builder.viewport(), goal));
  }
  return out;
}

// renders the current state with and without the HUD; checks the HUD left every robot's and
// goal's pixels alone and drew something; returns the frame with the HUD
Image checkHudKeepsClear(const Simulation& sim, Kind view, int width, int height) {
  const SceneBuilder builder(sim, view, width, height);
  const Scene scene = builder.build();
  Renderer renderer(width, height);
  const Image bare = renderer.render(scene);
  Image framed = bare;
  const TextPainter text;
  drawHud(framed, scene.hud, text);
  const std::vector<PixelRect> keep = robotAndGoalPixels(sim, builder);
  int hudPixels = 0;
  int covered = 0;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const std::uint8_t* a = bare.at(x, y);
      const std::uint8_t* b = framed.at(x, y);
      if (a[0] == b[0] && a[1] == b[1] && a[2] == b[2]) continue;
      ++hudPixels;
      for (const PixelRect& r : keep) covered += r.contains(x, y) ? 1 : 0;
    }
  }
  EXPECT_GT(hudPixels, width * height / 20) << sim.world().name;
  EXPECT_EQ(covered, 0) << sim.world().name << ": HUD pixels over robots or goals";
  return framed;
}

void stepTo(Simulation& sim, double t) {
  while (sim.time() < t - 1e-9 && !sim.finished()) sim.step();
}

TEST(FrameHud, CrossingTopViewHudCoversNoRobotOrGoal) {
  // the old HUD hid Stella's goal at (0, 20) in the top-left corner
  const WorldSpec world = loadWorld(FLEET_SOURCE_DIR "/worlds/crossing.yaml");
  Simulation sim(world);
  for (const double t : {0.0, 10.0}) {
    stepTo(sim, t);
    const Image frame = checkHudKeepsClear(sim, Kind::Top, 320, 320);
    // Stella's goal shows its colour (translucent over the floor), not the panel's grey
    const SceneBuilder builder(sim, Kind::Top, 320, 320);
    const Eigen::Vector3d goal = projectToPixel(builder.camera(), builder.viewport(), {0, 20, 1.3});
    const std::uint8_t* px = frame.at(int(goal.x()), int(goal.y()));
    EXPECT_GT(px[1], px[0] + 20) << "t = " << t;  // Stella is green
  }
  checkHudKeepsClear(sim, Kind::Perspective, 320, 320);
}

TEST(FrameHud, FiftyRobotsAreAllInThePictureAndListed) {
  const WorldSpec world = loadWorld(FLEET_SOURCE_DIR "/worlds/dense.yaml");
  ASSERT_EQ(world.robots.size(), 50u);
  Simulation sim(world);
  stepTo(sim, 2.0);
  for (const Kind view : {Kind::Top, Kind::Perspective}) {
    const int size = 300;
    const SceneBuilder builder(sim, view, size, size);
    const PixelRect image{0, 0, size, size};
    EXPECT_FALSE(builder.viewport().intersects(builder.panel()));
    for (const PixelRect& r : robotAndGoalPixels(sim, builder)) {
      EXPECT_TRUE(image.encloses(r));
      EXPECT_TRUE(builder.viewport().encloses(r));
    }
    checkHudKeepsClear(sim, view, size, size);
    // the legend: a swatch per listed robot and the rest summed up
    const Scene scene = builder.build();
    ASSERT_EQ(scene.hud.robots.size(), 50u);
    const TextPainter text;
    const HudLayout layout = layoutHud(scene.hud, size, text);
    EXPECT_GT(layout.listed, 5);
    EXPECT_EQ(layout.listed + layout.more, 50);
    int swatches = 0;
    bool summary = false;
    for (const HudItem& item : layout.items) {
      if (item.kind == HudItem::Kind::Robot) {
        ++swatches;
        EXPECT_TRUE(builder.panel().encloses(item.swatch));
      }
      if (item.kind == HudItem::Kind::Summary && item.text.rfind("+ ", 0) == 0) {
        summary = true;
        EXPECT_EQ(item.text.rfind("+ " + std::to_string(layout.more) + " more", 0), 0u);
      }
    }
    EXPECT_EQ(swatches, layout.listed);
    EXPECT_TRUE(summary);
    // 50 robots: no labels unless asked for
    EXPECT_FALSE(scene.hud.labels);
  }
}

TEST(FrameHud, LabelsInTopViewUpToThirtyRobots) {
  WorldSpec world = loadWorld(FLEET_SOURCE_DIR "/worlds/crossing.yaml");
  Simulation sim(world);
  EXPECT_TRUE(SceneBuilder(sim, Kind::Top, 200, 200).build().hud.labels);
  EXPECT_FALSE(SceneBuilder(sim, Kind::Perspective, 200, 200).build().hud.labels);
  world.render.labels = "false";
  Simulation quiet(world);
  EXPECT_FALSE(SceneBuilder(quiet, Kind::Top, 200, 200).build().hud.labels);
  world.render.labels = "true";
  Simulation loud(world);
  EXPECT_TRUE(SceneBuilder(loud, Kind::Perspective, 200, 200).build().hud.labels);
  // crossing's two labels are placed (there is room beside both robots)
  const Scene scene = SceneBuilder(sim, Kind::Top, 400, 400).build();
  const TextPainter text;
  const std::vector<HudLabel> labels = placeLabels(scene.hud, 400, text);
  ASSERT_EQ(labels.size(), 2u);
  EXPECT_EQ(labels[0].text, "Jay");
  EXPECT_EQ(labels[1].text, "Stella");
}

TEST(FrameHud, NarrowCrossingFillsTheWideImage) {
  const WorldSpec world = loadWorld(FLEET_SOURCE_DIR "/worlds/narrow_crossing.yaml");
  ASSERT_EQ(world.render.width, 800);
  ASSERT_EQ(world.render.height, 480);
  Simulation sim(world);
  const SceneBuilder builder(sim, Kind::Top);  // the world's 800 x 480
  const Eigen::Vector3d lo = projectToPixel(builder.camera(), builder.viewport(), {-0.5, -0.5, 0});
  const Eigen::Vector3d hi = projectToPixel(builder.camera(), builder.viewport(), {20.5, 10.5, 0});
  EXPECT_GT(hi.x() - lo.x(), 1.3 * 448);  // was 448 x 234
  EXPECT_GT(lo.y() - hi.y(), 1.3 * 234);
  EXPECT_TRUE(builder.viewport().encloses(
      {int(lo.x()), int(hi.y()), int(hi.x() - lo.x()), int(lo.y() - hi.y())}));
}

// Jay after the drop in single_dynamic: several repairs, so several superseded paths
struct Repaired {
  std::vector<SceneLine> lines;
  std::size_t paths = 0;
};
Repaired repairedJay(WorldSpec world) {
  Simulation sim(world);
  while (!sim.finished() && (sim.agents()[0]->robot().paths().size() < 3 || sim.time() < 8.0))
    sim.step();
  Repaired out;
  out.paths = sim.agents()[0]->robot().paths().size();
  out.lines = SceneBuilder(sim, Kind::Top, 200, 200).build().lines;
  return out;
}

bool sameColor(const Rgba& c, const Rgb& rgb, float alpha) {
  return std::abs(c.r - rgb.r / 255.0f) < 1e-6f && std::abs(c.g - rgb.g / 255.0f) < 1e-6f &&
         std::abs(c.b - rgb.b / 255.0f) < 1e-6f && std::abs(c.a - alpha) < 1e-6f;
}

TEST(FrameHud, OnlyTheFirstAndTheCurrentPathByDefault) {
  WorldSpec world = loadWorld(FLEET_SOURCE_DIR "/worlds/single_dynamic.yaml");
  ASSERT_TRUE(world.render.oldPathColor.has_value());
  const Rgb green = *world.render.oldPathColor;
  EXPECT_EQ(world.render.paths, "first_and_current");
  const Repaired first = repairedJay(world);
  ASSERT_GE(first.paths, 3u);
  ASSERT_EQ(first.lines.size(), 2u);  // the first path and the current one
  EXPECT_TRUE(sameColor(first.lines[0].color, green, 0.8f));
  EXPECT_TRUE(sameColor(first.lines[1].color, world.robots[0].color, 1.0f));
  // the first line is Jay's first plan: it starts at his start cell
  EXPECT_EQ(first.lines[0].points.front().x(), world.robots[0].start.x);
  EXPECT_EQ(first.lines[0].points.front().y(), world.robots[0].start.y);

  world.render.paths = "all";
  const Repaired all = repairedJay(world);
  EXPECT_EQ(all.lines.size(), all.paths);  // every superseded one plus the current
  world.render.paths = "current";
  EXPECT_EQ(repairedJay(world).lines.size(), 1u);

  // without old_path_color: the robot's own colour, faded and translucent
  world.render.paths = "first_and_current";
  world.render.oldPathColor.reset();
  const Repaired faded = repairedJay(world);
  ASSERT_EQ(faded.lines.size(), 2u);
  const Rgba c = faded.lines[0].color;
  EXPECT_LT(c.a, 1.0f);
  EXPECT_NEAR(c.r, 0.5f * world.robots[0].color.r / 255.0f + 0.5f, 1e-6f);
  EXPECT_FALSE(sameColor(c, green, c.a));
}

}  // namespace
}  // namespace fleet
