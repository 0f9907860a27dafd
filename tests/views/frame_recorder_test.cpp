// Frames of real runs, checked by pixels that need no golden file.

#include "fleet/views/frame_recorder.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "fleet/render/hud.hpp"
#include "fleet/render/image.hpp"
#include "fleet/render/renderer.hpp"
#include "fleet/render/text.hpp"
#include "fleet/world/world_loader.hpp"
#include "support/pixel_colour.hpp"

namespace fleet {
namespace {

std::string readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string frameName(const std::string& dir, int k) {
  char name[32];
  std::snprintf(name, sizeof name, "/frame_%06d.png", k);
  return dir + name;
}

// runs a world with frames into a fresh directory; returns the frame count
int recordRun(const WorldSpec& world, const std::string& dir, int size,
              SceneCamera::Kind view = SceneCamera::Kind::Top) {
  std::filesystem::remove_all(dir);
  Simulation sim(world);
  FrameOptions options;
  options.width = options.height = size;
  options.view = view;
  options.fps = world.render.fps;
  options.dir = dir;
  FrameRecorder frames(sim, options);
  frames.capture();
  while (!sim.finished()) {
    sim.step();
    frames.capture(sim.finished());
  }
  return frames.finish();
}

// where a world point lands in size x size top-view frames of `world` (beside the HUD panel)
Eigen::Vector3d topPixel(const WorldSpec& world, int size, const Eigen::Vector3d& point) {
  Simulation sim(world);
  const SceneBuilder builder(sim, SceneCamera::Kind::Top, size, size);
  return projectToPixel(builder.camera(), builder.viewport(), point);
}

using testing::nearColour;

TEST(FrameRecorder, FramesAtTheWorldsRateShowTheRobotAndTheDrop) {
  const WorldSpec world = loadWorld(FLEET_SOURCE_DIR "/worlds/single_dynamic.yaml");
  const std::string dir = ::testing::TempDir() + "frames_single_dynamic";
  const int count = recordRun(world, dir, 200);
  // 10 frames per simulated second over a 37.2 s run, plus the last state
  EXPECT_GE(count, 372);
  EXPECT_LE(count, 374);
  const PngInfo first = readPng(frameName(dir, 0));
  EXPECT_EQ(first.width, 200);
  EXPECT_EQ(first.height, 200);
  // the robot's colour at its projected position in the first frame
  const Eigen::Vector3d jay = topPixel(world, 200, {0.0, 0.0, 0.4});
  EXPECT_TRUE(nearColour(first.image.at(int(jay.x()), int(jay.y())), world.robots[0].color, 40));
  // the drop's colour: absent before t = 4 s, present after, at the drop's centre
  const Cell d = world.events[0].obstacle.cells[world.events[0].obstacle.cells.size() / 2];
  const Eigen::Vector3d at = topPixel(world, 200, {double(d.x), double(d.y), 0.9});
  const Rgb purple = world.events[0].obstacle.color;
  const PngInfo before = readPng(frameName(dir, 39));  // t = 3.9 s
  const PngInfo after = readPng(frameName(dir, 41));   // t = 4.1 s
  EXPECT_FALSE(nearColour(before.image.at(int(at.x()), int(at.y())), purple, 30));
  EXPECT_TRUE(nearColour(after.image.at(int(at.x()), int(at.y())), purple, 40));
  // consecutive frames differ while the robot moves
  EXPECT_NE(readBytes(frameName(dir, 10)), readBytes(frameName(dir, 11)));
}

TEST(FrameRecorder, PredictedCollisionIsMarkedUntilItsTime) {
  // the report's figure 4: a short cube where the uncoordinated paths would collide
  const WorldSpec world = loadWorld(FLEET_SOURCE_DIR "/worlds/crossing.yaml");
  const std::string dir = ::testing::TempDir() + "frames_crossing_marker";
  recordRun(world, dir, 200);
  // the marker sits on (10, 10), the deepest overlap; sample inside it, below the centre
  const Eigen::Vector3d at = topPixel(world, 200, {10.0, 9.75, 0.24});
  const Rgb stella = world.robots[1].color;
  const PngInfo early = readPng(frameName(dir, 40));   // t = 4 s: still ahead
  const PngInfo later = readPng(frameName(dir, 150));  // t = 15 s: past
  EXPECT_TRUE(nearColour(early.image.at(int(at.x()), int(at.y())), stella, 60));
  EXPECT_FALSE(nearColour(later.image.at(int(at.x()), int(at.y())), stella, 60));
}

TEST(FrameRecorder, TwoRunsGiveByteIdenticalFrames) {
  const WorldSpec world = loadWorld(FLEET_SOURCE_DIR "/worlds/showcase.yaml");
  const std::string a = ::testing::TempDir() + "frames_a";
  const std::string b = ::testing::TempDir() + "frames_b";
  const int n = recordRun(world, a, 128, SceneCamera::Kind::Perspective);
  ASSERT_EQ(recordRun(world, b, 128, SceneCamera::Kind::Perspective), n);
  for (int k = 0; k < n; k += 37) EXPECT_EQ(readBytes(frameName(a, k)), readBytes(frameName(b, k)));
}

// Every frame, rendered on the recorder's own thread and encoded reusing bands of the frame
// before, decodes to the pixels of its scene drawn directly (Renderer, then the HUD).
TEST(FrameRecorder, FramesHaveThePixelsOfTheirScenesDrawnDirectly) {
  const WorldSpec world = loadWorld(FLEET_SOURCE_DIR "/worlds/crossing.yaml");
  const std::string dir = ::testing::TempDir() + "frames_direct";
  const int size = 160;
  const int n = recordRun(world, dir, size);
  ASSERT_GT(n, 100);
  Simulation sim(world);
  const SceneBuilder builder(sim, SceneCamera::Kind::Top, size, size);
  Renderer renderer(size, size);
  const TextPainter text;
  int k = 0;
  int compared = 0;
  auto compare = [&] {
    Image expected = renderer.render(builder.build());
    drawHud(expected, builder.build().hud, text);
    const PngInfo frame = readPng(frameName(dir, k));
    for (std::size_t i = 0; i < expected.rgba.size(); i += 4) {
      for (std::size_t c = 0; c < 3; ++c) {
        ASSERT_EQ(frame.image.rgba[i + c], expected.rgba[i + c])
            << "frame " << k << " at " << i / 4;
      }
    }
    ++compared;
  };
  // the recorder's schedule: frame k at the first step at or after k / fps
  while (k < n) {
    if (static_cast<double>(k) <= sim.time() * world.render.fps + 1e-6) {
      if (k % 7 == 0 || k + 1 == n) compare();
      ++k;
      continue;
    }
    if (sim.finished()) break;
    sim.step();
  }
  EXPECT_GE(compared, n / 7);
}

TEST(FrameRecorder, StopsWithoutFinishWhileFramesAreQueued) {
  const WorldSpec world = loadWorld(FLEET_SOURCE_DIR "/worlds/showcase.yaml");
  const std::string dir = ::testing::TempDir() + "frames_unfinished";
  std::filesystem::remove_all(dir);
  Simulation sim(world);
  FrameOptions options;
  options.width = options.height = 96;
  options.fps = 50;
  options.dir = dir;
  {
    FrameRecorder frames(sim, options);
    for (int i = 0; i < 40; ++i) {
      sim.step();
      frames.capture();
    }
    EXPECT_GT(frames.framesRendered(), 10);
  }  // destroyed at once: queued scenes dropped, the threads joined
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    EXPECT_EQ(entry.path().extension(), ".png");  // no temporary left
    ++files;
  }
  EXPECT_LE(files, 40);
}

TEST(FrameRecorder, UnwritableDirectoryIsReportedWithThePath) {
  const WorldSpec world = loadWorld(FLEET_SOURCE_DIR "/worlds/showcase.yaml");
  Simulation sim(world);
  FrameOptions options;
  options.width = options.height = 64;
  options.dir = "/proc/fleet_cannot_be_here";
  try {
    FrameRecorder frames(sim, options);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/proc/fleet_cannot_be_here"), std::string::npos);
  }
}

}  // namespace
}  // namespace fleet
