// The GL module's entry point (src/views/frame_module.cpp, compiled into this test as it is
// into libfleet_gl.so): it refuses a caller built with another interface or other layouts,
// saying both sides' numbers, and otherwise returns a FrameSink that draws exactly the
// frames FrameRecorder draws.

#include "fleet/views/frame_module.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>

#include "support/read_text.hpp"
#include "support/shipped_world.hpp"

extern "C" fleet::FrameSink* fleet_gl_open_frames(const fleet::FrameModuleAbi& abi,
                                                  const fleet::Simulation& sim,
                                                  const fleet::FrameOptions& options, char* error,
                                                  std::size_t errorSize);

namespace fleet {
namespace {

using testing::readText;
using testing::shippedWorld;

// one frame per second over the first 3 s, 24 x 24 pixels, into a fresh `dir`
FrameOptions moduleFrameOptions(const std::string& dir) {
  std::filesystem::remove_all(dir);
  FrameOptions options;
  options.width = options.height = 24;
  options.fps = 1.0;
  options.to = 3.0;
  options.view = SceneCamera::Kind::Top;
  options.dir = dir;
  return options;
}

std::string moduleFrameFile(const std::string& dir, int k) {
  char name[32];
  std::snprintf(name, sizeof name, "/frame_%06d.png", k);
  return dir + name;
}

TEST(FrameModule, TheEntryPointIsTheExportedName) {
  EXPECT_STREQ(kFrameModuleEntry, "fleet_gl_open_frames");
  EXPECT_STREQ(kFrameModuleFile, "libfleet_gl.so");
  const FrameModuleEntry entry = &fleet_gl_open_frames;  // the type the loader casts it to
  EXPECT_NE(entry, nullptr);
}

TEST(FrameModule, AnotherInterfaceOrLayoutIsRefusedWithBothSidesNumbers) {
  const WorldSpec world = shippedWorld("crossing");
  const Simulation sim(world);
  const FrameOptions options = moduleFrameOptions(::testing::TempDir() + "frame_module_refused");
  const FrameModuleAbi mine;
  FrameModuleAbi other;
  other.version = mine.version + 1;
  char error[512] = {};
  EXPECT_EQ(fleet_gl_open_frames(other, sim, options, error, sizeof error), nullptr);
  const std::string sizes = std::to_string(mine.simulationSize) + " bytes, options " +
                            std::to_string(mine.optionsSize) + " bytes";
  EXPECT_EQ(std::string(error), "built for another fleet (interface 1, simulation " + sizes +
                                    "; this fleet: 2, " + std::to_string(mine.simulationSize) +
                                    ", " + std::to_string(mine.optionsSize) + ")");
  FrameModuleAbi wider;
  wider.simulationSize = mine.simulationSize + 8;
  EXPECT_EQ(fleet_gl_open_frames(wider, sim, options, error, sizeof error), nullptr);
  EXPECT_NE(std::string(error).find("this fleet: 1, " + std::to_string(wider.simulationSize)),
            std::string::npos)
      << error;
  FrameModuleAbi options2;
  options2.optionsSize = mine.optionsSize - 1;
  char small[16];
  EXPECT_EQ(fleet_gl_open_frames(options2, sim, options, small, sizeof small), nullptr);
  EXPECT_EQ(std::strlen(small), sizeof small - 1);     // cut to the buffer, terminated
  EXPECT_FALSE(std::filesystem::exists(options.dir));  // nothing made for a refused caller
}

TEST(FrameModule, TheSinkDrawsWhatFrameRecorderDraws) {
  const WorldSpec world = shippedWorld("crossing");
  const std::string viaModule = ::testing::TempDir() + "frame_module_sink";
  const std::string direct = ::testing::TempDir() + "frame_module_direct";
  int sinkFrames = 0;
  {
    Simulation sim(world);
    char error[512] = {};
    std::unique_ptr<FrameSink> sink(fleet_gl_open_frames(
        FrameModuleAbi{}, sim, moduleFrameOptions(viaModule), error, sizeof error));
    ASSERT_NE(sink, nullptr) << error;
    EXPECT_EQ(error[0], '\0');
    sink->capture(false);
    EXPECT_EQ(sink->framesRendered(), 1);  // t = 0
    while (!sim.finished()) {
      sim.step();
      sink->capture(sim.finished());
    }
    sinkFrames = sink->finish();
    EXPECT_EQ(sink->framesRendered(), sinkFrames);
  }
  int recorderFrames = 0;
  {
    Simulation sim(world);
    FrameRecorder recorder(sim, moduleFrameOptions(direct));
    recorder.capture();
    while (!sim.finished()) {
      sim.step();
      recorder.capture(sim.finished());
    }
    recorderFrames = recorder.finish();
  }
  EXPECT_EQ(sinkFrames, 4);  // t = 0, 1, 2, 3
  ASSERT_EQ(sinkFrames, recorderFrames);
  for (int k = 0; k < sinkFrames; ++k) {
    const std::string frame = readText(moduleFrameFile(viaModule, k));
    ASSERT_FALSE(frame.empty()) << k;
    EXPECT_EQ(frame, readText(moduleFrameFile(direct, k))) << k;
  }
}

}  // namespace
}  // namespace fleet
