// Pixel checks of the OSMesa renderer: no golden files except one small image.
//
// The golden image tests/data/render/golden_perspective_96.png is regenerated with
//   FLEET_REGENERATE_GOLDEN=1 build-render/tests/render/render_test --gtest_filter='*Golden*'
// (look at it before committing it).

#include "fleet/render/renderer.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include "fleet/render/image.hpp"
#include "fleet/render/scene.hpp"

namespace fleet {
namespace {

using Kind = SceneCamera::Kind;

constexpr Rgba kRed{0.9f, 0.1f, 0.1f, 1.0f};
constexpr Rgba kBlue{0.1f, 0.2f, 0.9f, 1.0f};

std::uint8_t unorm(float v) {
  return static_cast<std::uint8_t>(std::lround(v * 255.0f));
}

Scene emptyScene(Kind kind) {
  Scene scene;
  scene.gridWidth = 21;
  scene.gridHeight = 21;
  scene.camera = defaultCamera(21, 21, kind);
  return scene;
}

SceneBox robotAt(double x, double y, const Rgba& color) {
  SceneBox box;
  box.centre = {x, y, 0.4};
  box.size = {0.8, 0.8, 0.8};
  box.color = color;
  return box;
}

// A small scene with one of everything, for the golden image and the determinism checks.
Scene fixedScene() {
  Scene scene = emptyScene(Kind::Perspective);
  scene.boxes.push_back(robotAt(3, 2, kRed));
  scene.boxes.back().outlined = true;
  scene.boxes.push_back(robotAt(17, 3, Rgba{0.1f, 0.7f, 0.2f, 1}));
  SceneBox goal = robotAt(18, 18, Rgba{0.9f, 0.1f, 0.1f, 0.35f});
  goal.size = {1.2, 1.2, 1.2};
  goal.centre.z() = 0.6;
  scene.boxes.push_back(goal);
  SceneBox obstacle;
  obstacle.centre = {10, 10, 0.5};
  obstacle.size = {3, 2, 1};
  obstacle.color = Rgba{0.95f, 0.55f, 0.7f, 1};
  scene.boxes.push_back(obstacle);
  SceneLine path;
  path.points = {{3, 2, 0.05}, {8, 7, 0.05}, {8, 13, 0.05}, {18, 18, 0.05}};
  path.color = kRed;
  scene.lines.push_back(path);
  SceneLine old = path;
  old.points = {{3, 2, 0.04}, {18, 18, 0.04}};
  old.color = Rgba{0.1f, 0.7f, 0.2f, 0.4f};
  scene.lines.push_back(old);
  return scene;
}

const std::uint8_t* pixelAt(const Image& image, const Eigen::Vector3d& p) {
  const int x = std::clamp(static_cast<int>(std::floor(p.x())), 0, image.width - 1);
  const int y = std::clamp(static_cast<int>(std::floor(p.y())), 0, image.height - 1);
  return image.at(x, y);
}

bool near(const std::uint8_t* p, const Rgba& c, int tolerance) {
  return std::abs(p[0] - unorm(c.r)) <= tolerance && std::abs(p[1] - unorm(c.g)) <= tolerance &&
         std::abs(p[2] - unorm(c.b)) <= tolerance;
}

std::string describe(const std::uint8_t* p) {
  return "(" + std::to_string(p[0]) + ", " + std::to_string(p[1]) + ", " + std::to_string(p[2]) +
         ")";
}

std::filesystem::path rendererScratchDir() {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("fleet_renderer_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

std::string readBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

class RendererViews : public ::testing::TestWithParam<Kind> {};

TEST_P(RendererViews, RobotColourAtItsProjectedTopCentre) {
  Scene scene = emptyScene(GetParam());
  scene.boxes.push_back(robotAt(5, 7, kRed));
  Renderer renderer(320, 240);
  const Image image = renderer.render(scene);
  ASSERT_EQ(image.width, 320);
  ASSERT_EQ(image.height, 240);
  const Eigen::Vector3d top = projectToPixel(scene.camera, 320, 240, {5, 7, 0.8});
  const std::uint8_t* p = pixelAt(image, top);
  EXPECT_GT(p[0], 150) << describe(p);
  EXPECT_LT(p[1], 80) << describe(p);
  EXPECT_LT(p[2], 80) << describe(p);
  // Empty floor far from the box, in the middle of a cell (away from grid lines).
  const std::uint8_t* floor = pixelAt(image, projectToPixel(scene.camera, 320, 240, {15, 14, 0}));
  EXPECT_TRUE(near(floor, scene.floor, 3)) << describe(floor);
  // Outside the floor: the background.
  const std::uint8_t* corner = image.at(0, 0);
  if (GetParam() == Kind::Perspective) {
    EXPECT_TRUE(near(corner, scene.background, 3)) << describe(corner);
  }
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) ASSERT_EQ(image.rgba[i], 255);
}

TEST_P(RendererViews, MovingTheBoxChangesTheFrame) {
  Scene scene = emptyScene(GetParam());
  scene.boxes.push_back(robotAt(5, 7, kRed));
  Renderer renderer(200, 200);
  const Image before = renderer.render(scene);
  scene.boxes[0].centre.x() += 0.25;
  const Image after = renderer.render(scene);
  EXPECT_NE(before.rgba, after.rgba);
  const Eigen::Vector3d moved = projectToPixel(scene.camera, 200, 200, {5.25, 7, 0.8});
  EXPECT_GT(pixelAt(after, moved)[0], 150);
}

TEST_P(RendererViews, TranslucentBoxBlendsWithTheFloor) {
  Scene scene = emptyScene(GetParam());
  scene.gridLine = scene.floor;  // the floor seen through the box is plain floor
  SceneBox goal = robotAt(12, 9, kBlue);
  goal.color.a = 0.5f;
  scene.boxes.push_back(goal);
  Renderer renderer(320, 320);
  const Image image = renderer.render(scene);
  const std::uint8_t* p = pixelAt(image, projectToPixel(scene.camera, 320, 320, {12, 9, 0.8}));
  // Top face (shade 1) half over the floor: between the two, per channel.
  const Rgba expected{0.5f * (kBlue.r + scene.floor.r), 0.5f * (kBlue.g + scene.floor.g),
                      0.5f * (kBlue.b + scene.floor.b), 1};
  EXPECT_TRUE(near(p, expected, 4)) << describe(p);
  EXPECT_FALSE(near(p, scene.floor, 20)) << describe(p);
  EXPECT_FALSE(near(p, kBlue, 20)) << describe(p);
}

TEST_P(RendererViews, PathLineIsDrawnInItsColourAndFadedWhenTranslucent) {
  Scene scene = emptyScene(GetParam());
  SceneLine line;
  line.points = {{2, 4, 0.05}, {18, 4, 0.05}};
  line.color = kBlue;
  line.width = 6;
  scene.lines.push_back(line);
  line.points = {{2, 16, 0.05}, {10, 16, 0.05}, {18, 16, 0.05}};
  line.color.a = 0.4f;
  scene.lines.push_back(line);
  Renderer renderer(400, 400);
  const Image image = renderer.render(scene);
  const std::uint8_t* solid = pixelAt(image, projectToPixel(scene.camera, 400, 400, {10, 4, 0.05}));
  EXPECT_TRUE(near(solid, kBlue, 3)) << describe(solid);
  // The faded line blends once, also where its segments join at (10, 16).
  const Rgba faded{0.4f * kBlue.r + 0.6f * scene.floor.r, 0.4f * kBlue.g + 0.6f * scene.floor.g,
                   0.4f * kBlue.b + 0.6f * scene.floor.b, 1};
  for (double x : {6.0, 10.0}) {
    const std::uint8_t* p = pixelAt(image, projectToPixel(scene.camera, 400, 400, {x, 16, 0.05}));
    EXPECT_TRUE(near(p, faded, 4)) << "x=" << x << " " << describe(p);
  }
}

INSTANTIATE_TEST_SUITE_P(BothViews, RendererViews, ::testing::Values(Kind::Perspective, Kind::Top),
                         [](const ::testing::TestParamInfo<Kind>& param) {
                           return param.param == Kind::Top ? std::string("Top")
                                                           : std::string("Perspective");
                         });

TEST(Renderer, BoxEdgesAreAntiAliased) {
  Scene scene = emptyScene(Kind::Perspective);
  scene.gridLine = scene.floor;  // no grid lines: only box edges can mix colours
  scene.boxes.push_back(robotAt(10, 10, kRed));
  Renderer renderer(400, 400);
  const Image image = renderer.render(scene);
  // Without multisampling every pixel would be the floor or one of the face shades.
  std::vector<Rgba> pure{scene.floor, scene.background};
  for (double shade : {1.0, 0.8, 0.65, 0.6, 0.55, 0.45}) {
    const auto f = static_cast<float>(shade);
    pure.push_back(Rgba{kRed.r * f, kRed.g * f, kRed.b * f, 1});
  }
  const Eigen::Vector3d c = projectToPixel(scene.camera, 400, 400, {10, 10, 0.4});
  int mixed = 0;
  for (int y = static_cast<int>(c.y()) - 30; y < static_cast<int>(c.y()) + 30; ++y) {
    for (int x = static_cast<int>(c.x()) - 30; x < static_cast<int>(c.x()) + 30; ++x) {
      const std::uint8_t* p = image.at(x, y);
      if (std::none_of(pure.begin(), pure.end(), [&](const Rgba& q) { return near(p, q, 2); })) {
        ++mixed;
      }
    }
  }
  EXPECT_GT(mixed, 20);
}

TEST(Renderer, OutlinedBoxHasDarkEdges) {
  Scene scene = emptyScene(Kind::Top);
  scene.boxes.push_back(robotAt(10, 10, kRed));
  scene.boxes.back().outlined = true;
  Renderer renderer(800, 800);
  const Image image = renderer.render(scene);
  // Across the top face's west edge at x = 9.6: a dark pixel; the face's centre: red.
  const Eigen::Vector3d edge = projectToPixel(scene.camera, 800, 800, {9.6, 10, 0.8});
  int darkest = 255;
  for (int dx = -3; dx <= 3; ++dx) {
    darkest = std::min<int>(
        darkest, image.at(static_cast<int>(edge.x()) + dx, static_cast<int>(edge.y()))[0]);
  }
  EXPECT_LT(darkest, 120);
  const std::uint8_t* centre =
      pixelAt(image, projectToPixel(scene.camera, 800, 800, {10, 10, 0.8}));
  EXPECT_TRUE(near(centre, kRed, 3)) << describe(centre);
}

TEST(Renderer, GridLinesSeparateTheCells) {
  const Scene scene = emptyScene(Kind::Top);
  Renderer renderer(800, 800);
  const Image image = renderer.render(scene);
  // The line between columns 10 and 11 (x = 10.5), 1 px wide: one pixel near it is close to
  // the grid colour; the cell centres on both sides are floor.
  const Eigen::Vector3d line = projectToPixel(scene.camera, 800, 800, {10.5, 7, 0});
  int darkest = 255;
  for (int dx = -2; dx <= 2; ++dx) {
    darkest = std::min<int>(
        darkest, image.at(static_cast<int>(line.x()) + dx, static_cast<int>(line.y()))[0]);
  }
  EXPECT_LE(std::abs(darkest - unorm(scene.gridLine.r)), 25) << darkest;
  for (double x : {10.0, 11.0}) {
    const std::uint8_t* p = pixelAt(image, projectToPixel(scene.camera, 800, 800, {x, 7, 0}));
    EXPECT_TRUE(near(p, scene.floor, 3)) << describe(p);
  }
}

TEST(Renderer, ViewportLeavesTheRestOfTheImageToTheBackground) {
  Scene scene = emptyScene(Kind::Top);
  scene.viewport = {0, 0, 120, 200};  // the left part; the right is the HUD's
  Renderer renderer(200, 200);
  const Image image = renderer.render(scene);
  for (int y = 0; y < 200; y += 7)
    for (int x = 121; x < 200; x += 7) EXPECT_TRUE(near(image.at(x, y), scene.background, 1));
  // the floor's centre projects into the viewport's centre
  const Eigen::Vector3d c = projectToPixel(scene.camera, scene.viewport, {10, 10, 0});
  EXPECT_NEAR(c.x(), 60, 1e-9);
  EXPECT_TRUE(near(pixelAt(image, c), scene.floor, 3));
}

TEST(Renderer, StraightJointsInAPathDrawTheSameLine) {
  // a path with a point per cell, and the same path as its corner points only
  for (const Kind kind : {Kind::Top, Kind::Perspective}) {
    Scene fine = emptyScene(kind);
    Scene coarse = emptyScene(kind);
    SceneLine line;
    line.color = kRed;
    for (int x = 2; x <= 12; ++x) line.points.push_back({double(x), 4, 0.03});
    for (int k = 1; k <= 6; ++k) line.points.push_back({12.0 + k, 4.0 + k, 0.03});
    fine.lines.push_back(line);
    line.points = {{2, 4, 0.03}, {12, 4, 0.03}, {18, 10, 0.03}};
    coarse.lines.push_back(line);
    line.color.a = 0.5f;  // and translucent
    line.points = {{2, 15, 0.03}, {10, 15, 0.03}, {18, 15, 0.03}};
    coarse.lines.push_back(line);
    for (int x = 2; x <= 18; ++x) line.points.push_back({double(x), 15, 0.03});
    line.points.erase(line.points.begin(), line.points.begin() + 3);
    fine.lines.push_back(line);
    Renderer renderer(160, 160);
    EXPECT_EQ(renderer.render(fine).rgba, renderer.render(coarse).rgba);
  }
}

TEST(Renderer, OpaqueBoxHidesTheLineBehindIt) {
  Scene scene = emptyScene(Kind::Top);
  SceneLine line;
  line.points = {{2, 10, 0.05}, {18, 10, 0.05}};
  line.color = kBlue;
  line.width = 8;
  scene.lines.push_back(line);
  scene.boxes.push_back(robotAt(10, 10, kRed));
  Renderer renderer(400, 400);
  const Image image = renderer.render(scene);
  EXPECT_TRUE(near(pixelAt(image, projectToPixel(scene.camera, 400, 400, {10, 10, 0.8})), kRed, 3));
  EXPECT_TRUE(
      near(pixelAt(image, projectToPixel(scene.camera, 400, 400, {5, 10, 0.05})), kBlue, 3));
}

TEST(Renderer, RendersAreByteIdentical) {
  const Scene scene = fixedScene();
  Renderer renderer(160, 120);
  const Image first = renderer.render(scene);
  const Image second = renderer.render(scene);
  EXPECT_EQ(first.rgba, second.rgba);
  Renderer other(160, 120);
  EXPECT_EQ(other.render(scene).rgba, first.rgba);
}

TEST(Renderer, WorksFromAnotherThreadAndAlongsideAnotherRenderer) {
  const Scene scene = fixedScene();
  Renderer a(96, 96);
  Renderer b(64, 64);
  const Image reference = a.render(scene);
  EXPECT_EQ(b.render(scene).width, 64);
  Image fromThread;
  std::thread([&] { fromThread = a.render(scene); }).join();
  EXPECT_EQ(fromThread.rgba, reference.rgba);
  EXPECT_EQ(a.render(scene).rgba, reference.rgba);
}

TEST(Renderer, RenderIntoAnImageReusesItAndGivesTheSamePixels) {
  const Scene scene = fixedScene();
  Renderer renderer(160, 120);
  const Image reference = renderer.render(scene);
  Image reused = Image::filled(160, 120, 1, 2, 3);
  const std::uint8_t* storage = reused.rgba.data();
  renderer.render(scene, reused);
  EXPECT_EQ(reused.rgba.data(), storage);
  EXPECT_EQ(reused.rgba, reference.rgba);
  Image wrongSize = Image::filled(7, 5, 0, 0, 0);
  renderer.render(scene, wrongSize);
  EXPECT_EQ(wrongSize.width, 160);
  EXPECT_EQ(wrongSize.height, 120);
  EXPECT_EQ(wrongSize.rgba, reference.rgba);
}

// A run-like scene: static obstacles first (one translucent), then moving boxes and a path.
Scene sceneWithStaticBoxes(double robotX) {
  Scene scene = emptyScene(Kind::Perspective);
  SceneBox wall;
  wall.centre = {8, 12, 0.45};
  wall.size = {5, 1, 0.9};
  wall.color = kBlue;
  scene.boxes.push_back(wall);
  wall.centre = {14, 6, 0.45};
  wall.size = {1, 4, 0.9};
  wall.color = Rgba{0.4f, 0.4f, 0.45f, 1};
  scene.boxes.push_back(wall);
  wall.centre = {4, 16, 0.45};
  wall.size = {2, 2, 0.9};
  wall.color = Rgba{0.6f, 0.2f, 0.7f, 0.4f};
  scene.boxes.push_back(wall);
  scene.staticBoxCount = scene.boxes.size();
  scene.boxes.push_back(robotAt(robotX, 12, kRed));  // at x = 5.5 it overlaps the wall
  scene.boxes.back().outlined = true;
  SceneBox goal = robotAt(18, 18, Rgba{0.9f, 0.1f, 0.1f, 0.35f});
  goal.size = {1.2, 1.2, 1.2};
  scene.boxes.push_back(goal);
  scene.lines.push_back({{{2, 2, 0.03}, {10, 2, 0.03}, {10, 14, 0.03}}, kRed, 3.5f});
  scene.lines.push_back({{{3, 3, 0.03}, {3, 18, 0.03}}, Rgba{0.5f, 0.9f, 0.5f, 0.55f}, 2.5f});
  return scene;
}

TEST(Renderer, StaticCacheGivesTheSameFramesAsDrawingEverything) {
  Renderer cached(200, 160);
  Renderer uncached(200, 160);
  uncached.setStaticCache(false);
  std::vector<Scene> scenes;
  for (double x : {2.0, 3.5, 5.5, 5.5}) scenes.push_back(sceneWithStaticBoxes(x));
  scenes.push_back(sceneWithStaticBoxes(4.0));
  scenes.back().boxes[0].centre.x() += 1.0;  // the static content changes: redrawn
  scenes.push_back(scenes.back());
  scenes.back().gridLine.a = 0.5f;  // translucent grid lines use the stencil
  scenes.push_back(scenes.back());
  scenes.back().camera = defaultCamera(21, 21, Kind::Top);
  scenes.push_back(fixedScene());  // no static boxes: only floor and grid cached
  // a view smaller than the image (the HUD panel's layout): after the first frame only the
  // view is copied and read back; robots and paths cut by the view's edges
  for (double x : {2.0, 12.0, 19.5, 20.5, 20.5}) {
    scenes.push_back(sceneWithStaticBoxes(x));
    scenes.back().viewport = {30, 8, 140, 120};
    scenes.back().lines.push_back({{{-3, 12, 0.03}, {25, 12, 0.03}}, kBlue, 3.5f});
  }
  scenes.push_back(scenes.back());
  scenes.back().viewport = {0, 40, 200, 120};  // the view moves: the static layer is redrawn
  scenes.push_back(scenes.back());
  // only the rectangle the moving geometry can touch is redrawn: a frame with none (the
  // static layer alone), one robot in a corner, a path reaching behind the camera (the near
  // plane: the whole view), a static outlined box (its outline is drawn every frame)
  scenes.push_back(sceneWithStaticBoxes(5.5));
  scenes.back().boxes.resize(scenes.back().staticBoxCount);
  scenes.back().lines.clear();
  scenes.push_back(scenes.back());
  scenes.back().boxes.push_back(robotAt(0, 0, kRed));
  scenes.push_back(scenes.back());
  scenes.back().lines.push_back(
      {{{10, 10, 0.03}, scenes.back().camera.eye * 2.0 - scenes.back().camera.target},
       kBlue,
       3.5f});
  scenes.push_back(sceneWithStaticBoxes(12.0));
  scenes.back().boxes[1].outlined = true;
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    const Image a = cached.render(scenes[i]);
    const Image b = uncached.render(scenes[i]);
    EXPECT_EQ(a.rgba, b.rgba) << "scene " << i;
  }
  // frames differ where the robot moved, so the copy is not stale
  EXPECT_NE(cached.render(scenes[0]).rgba, cached.render(scenes[1]).rgba);
}

// A top-view frame of a run: superseded paths (translucent, low) crossing each other, under
// robots and under the current paths (opaque, higher), a translucent goal over them, a
// collision marker over everything.
Scene topRunScene(double robotY) {
  Scene scene = emptyScene(Kind::Top);
  SceneBox wall;
  wall.centre = {14, 6, 0.45};
  wall.size = {1, 4, 0.9};
  wall.color = Rgba{0.4f, 0.4f, 0.45f, 1};
  scene.boxes.push_back(wall);
  wall.centre = {6, 14, 0.45};
  wall.outlined = true;  // a static box whose outline is drawn every frame
  scene.boxes.push_back(wall);
  scene.staticBoxCount = scene.boxes.size();
  const Rgba fadedRed{0.9f, 0.4f, 0.4f, 0.45f};
  const Rgba fadedBlue{0.4f, 0.5f, 0.9f, 0.6f};
  scene.lines.push_back(
      {{{3, 2, 0.03}, {3, 9, 0.03}, {10, 9, 0.03}, {10, 3, 0.03}, {3, 9, 0.03}}, fadedRed, 2.5f});
  scene.lines.push_back({{{3, robotY, 0.06}, {3, 18, 0.06}}, kRed, 3.5f});
  scene.lines.push_back({{{1, 9, 0.03}, {19, 9, 0.03}}, fadedBlue, 2.5f});
  scene.lines.push_back({{{8, 1, 0.06}, {8, 19, 0.06}, {2, 19, 0.06}}, kBlue, 3.5f});
  SceneBox goal = robotAt(3, 9, Rgba{0.9f, 0.1f, 0.1f, 0.5f});
  goal.size = {1.3, 1.3, 1.3};
  goal.centre.z() = 0.65;
  scene.boxes.push_back(goal);
  scene.boxes.push_back(robotAt(3, robotY, kRed));
  scene.boxes.push_back(robotAt(10, 9 - robotY / 4, kBlue));  // on the faded paths
  scene.boxes.back().outlined = true;
  SceneBox marker;
  marker.centre = {8, 9, 0.12};
  marker.size = {0.7, 0.7, 0.24};
  marker.color = Rgba{0.2f, 0.8f, 0.2f, 0.85f};
  marker.overlay = true;
  scene.boxes.push_back(marker);
  return scene;
}

TEST(Renderer, TopViewDrawsTheSupersededPathsOnceWithTheSamePixels) {
  Renderer cached(220, 180);
  Renderer uncached(220, 180);
  uncached.setStaticCache(false);
  std::vector<Scene> scenes;
  for (double y : {2.0, 2.5, 5.0, 8.6, 9.0}) scenes.push_back(topRunScene(y));
  scenes.push_back(scenes.back());
  scenes.back().lines[2].color.a = 0.3f;  // a superseded path changes: the layer is redrawn
  scenes.push_back(scenes.back());
  scenes.back().lines.push_back(
      {{{2, 4, 0.03}, {18, 16, 0.03}}, Rgba{0.2f, 0.8f, 0.2f, 0.5f}, 2.5f});
  scenes.push_back(scenes.back());
  scenes.back().viewport = {40, 0, 180, 180};
  scenes.push_back(scenes.back());
  scenes.back().gridLine.a = 0.5f;  // translucent grid lines use the stencil too
  // a translucent line above an opaque box, and one level with the opaque paths: drawn in
  // scene order among them (the order matters there)
  scenes.push_back(topRunScene(5.0));
  scenes.back().lines[0].points.push_back({3, 5, 1.5});
  scenes.push_back(topRunScene(5.0));
  for (auto& p : scenes.back().lines[2].points) p.z() = 0.06;
  scenes.push_back(topRunScene(6.0));  // and back
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    const Image a = cached.render(scenes[i]);
    const Image b = uncached.render(scenes[i]);
    EXPECT_EQ(a.rgba, b.rgba) << "scene " << i;
  }
  EXPECT_NE(cached.render(scenes[0]).rgba, cached.render(scenes[1]).rgba);
}

// Child mode for the LP_NUM_THREADS check: renders fixedScene() to $FLEET_RENDER_CHILD_OUT.
TEST(RendererChild, DISABLED_WriteFixedScene) {
  const char* out = std::getenv("FLEET_RENDER_CHILD_OUT");
  ASSERT_NE(out, nullptr) << "run by SameFramesWithOneAndTwoLlvmpipeThreads";
  Renderer renderer(200, 200);
  writePng(renderer.render(fixedScene()), out);
}

// llvmpipe reads LP_NUM_THREADS when the context is created, so each value runs in a child
// process (this test binary in child mode).
TEST(Renderer, SameFramesWithOneAndTwoLlvmpipeThreads) {
  const std::string exe = std::filesystem::read_symlink("/proc/self/exe").string();
  const auto dir = rendererScratchDir();
  std::array<std::string, 2> frames;
  for (int threads : {1, 2}) {
    const auto png = dir / ("lp_threads_" + std::to_string(threads) + ".png");
    const auto log = dir / ("lp_threads_" + std::to_string(threads) + ".log");
    // (without the sharding variables of a sharded run, which would filter the child's test out)
    const std::string command =
        "env -u GTEST_TOTAL_SHARDS -u GTEST_SHARD_INDEX LP_NUM_THREADS=" + std::to_string(threads) +
        " FLEET_RENDER_CHILD_OUT='" + png.string() + "' '" + exe +
        "' --gtest_also_run_disabled_tests"
        " --gtest_filter=RendererChild.DISABLED_WriteFixedScene > '" +
        log.string() + "' 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0) << command << "\n" << readBytes(log);
    frames[static_cast<std::size_t>(threads - 1)] = readBytes(png);
    ASSERT_FALSE(frames[static_cast<std::size_t>(threads - 1)].empty());
  }
  EXPECT_EQ(frames[0], frames[1]);
  Renderer renderer(200, 200);
  const auto here = encodePng(renderer.render(fixedScene()));
  EXPECT_EQ(std::string(here.begin(), here.end()), frames[0]);
}

TEST(Renderer, MatchesTheGoldenImage) {
  const std::string path = std::string(FLEET_TEST_DATA_DIR) + "/render/golden_perspective_96.png";
  Renderer renderer(96, 96);
  const Image image = renderer.render(fixedScene());
  if (std::getenv("FLEET_REGENERATE_GOLDEN")) {
    std::filesystem::create_directories(std::filesystem::path(path).parent_path());
    writePng(image, path);
    GTEST_SKIP() << "wrote " << path;
  }
  const PngInfo golden = readPng(path);
  ASSERT_EQ(golden.width, 96);
  ASSERT_EQ(golden.height, 96);
  int close = 0;
  int maxDiff = 0;
  for (int y = 0; y < 96; ++y) {
    for (int x = 0; x < 96; ++x) {
      int diff = 0;
      for (int c = 0; c < 3; ++c) {
        diff = std::max(diff, std::abs(image.at(x, y)[c] - golden.image.at(x, y)[c]));
      }
      maxDiff = std::max(maxDiff, diff);
      if (diff <= 8) ++close;
    }
  }
  EXPECT_GE(close, 96 * 96 * 99 / 100) << "max channel difference " << maxDiff;
}

TEST(Renderer, RejectsAnEmptySize) {
  EXPECT_THROW(Renderer(0, 10), std::runtime_error);
}

}  // namespace
}  // namespace fleet
