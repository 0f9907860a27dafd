// The report's figure 4 on a real frame: at t = 10 of worlds/crossing.yaml the short collision
// cube, in Stella's green, shows at (10,10) although Jay's cube stands there.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "fleet/render/renderer.hpp"
#include "fleet/views/scene_builder.hpp"
#include "fleet/world/world_loader.hpp"

namespace fleet {
namespace {

using Kind = SceneCamera::Kind;

std::string describe(const std::uint8_t* p) {
  return "(" + std::to_string(p[0]) + ", " + std::to_string(p[1]) + ", " + std::to_string(p[2]) +
         ")";
}

class CrossingMarker : public ::testing::TestWithParam<Kind> {};

TEST_P(CrossingMarker, ShowsOverJaysCubeAtTimeTen) {
  const WorldSpec world = loadWorld(FLEET_SOURCE_DIR "/worlds/crossing.yaml");
  Simulation sim(world);
  sim.setRecordTrace(false);
  while (sim.time() < 10.0 - 1e-9) sim.step();
  const SceneBuilder builder(sim, GetParam(), 400, 400);
  const Scene scene = builder.build();

  // the scene has the marker, centred on (10,10), and Jay's cube there too
  const SceneBox* marker = nullptr;
  for (const SceneBox& box : scene.boxes) {
    if (box.overlay) marker = &box;
  }
  ASSERT_NE(marker, nullptr) << "no collision marker at t = 10";
  EXPECT_NEAR(marker->centre.x(), 10.0, 1e-9);
  EXPECT_NEAR(marker->centre.y(), 10.0, 1e-9);
  const Vec2 jay = sim.physics().position(0);
  ASSERT_LT((jay - Vec2(10, 10)).norm(), 0.3) << "Jay is not at the collision state";
  SceneBox jayBox;
  jayBox.centre = {jay.x(), jay.y(), world.robots[0].size / 2};
  jayBox.size = {world.robots[0].size, world.robots[0].size, world.robots[0].size};
  const PixelRect jayPixels = boxFootprint(builder.camera(), builder.viewport(), jayBox);

  Renderer renderer(400, 400);
  const Image image = renderer.render(scene);
  // the marker's top centre, inside Jay's footprint: marker green over Jay's red
  const Eigen::Vector3d top = marker->centre + Eigen::Vector3d(0, 0, marker->size.z() / 2);
  const Eigen::Vector3d at = projectToPixel(builder.camera(), builder.viewport(), top);
  const int px = static_cast<int>(std::floor(at.x()));
  const int py = static_cast<int>(std::floor(at.y()));
  ASSERT_TRUE(jayPixels.contains(px, py)) << px << ", " << py;
  ASSERT_TRUE(px >= 2 && py >= 2 && px + 2 < image.width && py + 2 < image.height);
  const Rgba green = marker->color;
  int markerPixels = 0;
  for (int dy = -2; dy <= 2; ++dy) {
    for (int dx = -2; dx <= 2; ++dx) {
      const std::uint8_t* p = image.at(px + dx, py + dy);
      // at least the marker's alpha of its green (the rest from whatever lies beneath)
      const bool markerColoured =
          p[1] >= std::lround(255.0f * green.g * green.a) - 3 && p[1] > p[0] + 60 && p[1] > p[2];
      markerPixels += markerColoured ? 1 : 0;
      EXPECT_TRUE(markerColoured) << "pixel " << px + dx << ", " << py + dy << " is "
                                  << describe(p);
    }
  }
  EXPECT_EQ(markerPixels, 25);

  // without the marker, or with it drawn depth-tested like any box (hidden inside Jay's
  // cube), the same pixel is Jay's red
  Scene bare = scene;
  bare.boxes.erase(std::remove_if(bare.boxes.begin(), bare.boxes.end(),
                                  [](const SceneBox& b) { return b.overlay; }),
                   bare.boxes.end());
  Scene tested = scene;
  for (SceneBox& box : tested.boxes) box.overlay = false;
  for (const Scene* s : {&bare, &tested}) {
    const Image other = renderer.render(*s);
    const std::uint8_t* p = other.at(px, py);
    EXPECT_GT(p[0], p[1] + 60) << describe(p);
  }
}

INSTANTIATE_TEST_SUITE_P(BothViews, CrossingMarker, ::testing::Values(Kind::Perspective, Kind::Top),
                         [](const ::testing::TestParamInfo<Kind>& param) {
                           return param.param == Kind::Perspective ? "Perspective" : "Top";
                         });

}  // namespace
}  // namespace fleet
