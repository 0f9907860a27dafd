// The GL module as `fleet` uses it (src/app/render_module.cpp): the binary does not link
// OSMesa, commands that draw nothing never open libfleet_gl.so, and a missing or foreign
// module is a clear error (exit 3, outputs absent), not a crash.

#include <gtest/gtest.h>

#include "support/run_fleet.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace fleet {
namespace {

using testing::CliRun;
using testing::runFleet;

const std::string kWorld = FLEET_SOURCE_DIR "/worlds/crossing.yaml";
const std::string kMissing = "env FLEET_GL_MODULE=/nonexistent/libfleet_gl.so ";

std::string commandOutput(const std::string& command) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return out;
  char buffer[4096];
  std::size_t n;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) out.append(buffer, n);
  pclose(pipe);
  return out;
}

TEST(RenderModule, TheBinaryLinksNeitherOsMesaNorLlvm) {
  const std::string libs = commandOutput("ldd " FLEET_BINARY " 2>&1");
  ASSERT_NE(libs.find("libstdc++"), std::string::npos) << libs;  // ldd did list the libraries
  EXPECT_EQ(libs.find("OSMesa"), std::string::npos) << libs;
  EXPECT_EQ(libs.find("libLLVM"), std::string::npos) << libs;
  EXPECT_EQ(libs.find("libGL"), std::string::npos) << libs;
}

TEST(RenderModule, CommandsThatDrawNothingNeverOpenIt) {
  const std::string out = ::testing::TempDir() + "render_module_headless";
  EXPECT_EQ(runFleet("--version", kMissing).status, 0);
  EXPECT_EQ(runFleet("validate " + kWorld, kMissing).status, 0);
  EXPECT_EQ(runFleet("plan " + kWorld, kMissing).status, 0);
  const CliRun r = runFleet("run " + kWorld + " --no-frames --out " + out, kMissing);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(out + "/summary.json"));
}

TEST(RenderModule, AMissingModuleIsAClearErrorAndLeavesNoOutputs) {
  const std::string out = ::testing::TempDir() + "render_module_missing";
  std::filesystem::remove_all(out);
  const CliRun r = runFleet("run " + kWorld + " --size 32x32 --out " + out, kMissing);
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_NE(r.err.find("libfleet_gl.so"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("/nonexistent/libfleet_gl.so: not found"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--no-frames"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out)) << "outputs must be complete or absent";
}

TEST(RenderModule, AFileThatIsNotAModuleIsRefusedWithTheLoadersReason) {
  const std::string fake = ::testing::TempDir() + "render_module_fake.so";
  std::ofstream(fake) << "not an ELF file\n";
  const std::string out = ::testing::TempDir() + "render_module_fake";
  std::filesystem::remove_all(out);
  const CliRun r =
      runFleet("run " + kWorld + " --size 32x32 --out " + out, "env FLEET_GL_MODULE=" + fake + " ");
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_NE(r.err.find(fake + ": "), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("not found"), std::string::npos) << r.err;  // it exists: dlopen's reason
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(RenderModule, FramesAreDrawnThroughTheModuleNextToTheBinary) {
  const std::string out = ::testing::TempDir() + "render_module_frames";
  const CliRun r = runFleet("run " + kWorld + " --size 32x32 --at 5 --out " + out);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(out + "/frames/frame_000000.png"));
  EXPECT_FALSE(std::filesystem::exists(out + "/frames/frame_000001.png"));  // --at: one frame
}

}  // namespace
}  // namespace fleet
