// Inputs the fuzzers (fuzz/) or their runs turned up, kept in
// tests/data/fuzz_regressions/<target>/: each goes through the same entry point as its fuzz target
// and must give a clean error (InputError for the world and MovingAI parsers, std::runtime_error
// for the PNG decoder) or a result, never a crash, a sanitizer report or another exception.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fleet/core/diagnostic.hpp"
#include "fleet/render/image.hpp"
#include "fleet/world/movingai.hpp"
#include "fleet/world/world_loader.hpp"
#include "support/thrown_error.hpp"

namespace fleet {
namespace {

namespace fs = std::filesystem;

// the files kept for `target` (none yet for a target whose fuzzer found nothing)
std::vector<fs::path> inputsOf(const std::string& target) {
  std::vector<fs::path> files;
  const fs::path dir = fs::path(FLEET_TEST_DATA_DIR) / "fuzz_regressions" / target;
  if (!fs::is_directory(dir)) return files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file()) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

std::string readBytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// the world fuzz target's call: the text as a world file in worlds/; its InputError's message
std::string worldError(const std::string& text) {
  WorldLoadOptions options;
  options.readHeightmap = readGrayPng;
  return testing::thrownError(
      [&] { parseWorld(text, std::string(FLEET_SOURCE_DIR) + "/worlds/fuzz.yaml", options); });
}

TEST(FuzzRegressions, WorldLoaderInputsGiveCleanErrors) {
  const std::vector<fs::path> files = inputsOf("world_loader");
  ASSERT_FALSE(files.empty());
  for (const fs::path& f : files) EXPECT_NE(worldError(readBytes(f)), "no error") << f;
}

TEST(FuzzRegressions, HugeGridsAndObstacleListsAreRejectedBeforeAllocating) {
  const std::string dir = std::string(FLEET_TEST_DATA_DIR) + "/fuzz_regressions/world_loader/";
  const std::string at = std::string(FLEET_SOURCE_DIR) + "/worlds/fuzz.yaml:";
  EXPECT_EQ(worldError(readBytes(dir + "grid_8192x8192.yaml")),
            at + "1:7: grid: 8192x8192 is 67108864 cells; at most 4194304 are allowed (2048x2048)");
  EXPECT_EQ(worldError(readBytes(dir + "full_grid_rects_over_cell_limit.yaml")),
            at + "5:12: hidden_obstacles[0].rect: covers 2252800 cells; obstacles, "
                 "hidden_obstacles and events may cover at most 4194304 listed cells in all");
}

TEST(FuzzRegressions, MovingAiInputsGiveCleanErrorsOrMaps) {
  for (const fs::path& f : inputsOf("movingai_map")) {
    try {
      parseMovingAiMap(readBytes(f), "fuzz.map");
    } catch (const InputError&) {
    }
  }
  for (const fs::path& f : inputsOf("movingai_scen")) {
    try {
      parseMovingAiScenarios(readBytes(f), "fuzz.scen");
    } catch (const InputError&) {
    }
  }
}

TEST(FuzzRegressions, HeightmapInputsGiveCleanErrors) {
  const std::vector<fs::path> files = inputsOf("heightmap");
  ASSERT_FALSE(files.empty());
  for (const fs::path& f : files) {
    const std::string bytes = readBytes(f);
    std::string error;
    try {
      decodeGrayPng(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(), "fuzz.png");
    } catch (const std::runtime_error& e) {
      error = e.what();
    }
    EXPECT_NE(error, "") << f;
    if (f.filename().string().rfind("claims_16384x16384", 0) == 0) {
      EXPECT_EQ(error, "PNG fuzz.png: it is 16384x16384 pixels, more than 16777216 in all") << f;
    }
  }
}

}  // namespace
}  // namespace fleet
