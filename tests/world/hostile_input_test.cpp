// A hostile input set (issue 8): truncated files, binary garbage, huge numbers, wrong types
// and deep nesting all give a located error (inline.yaml:LINE:COL: ...) and never a crash, a
// hang or an unexpected exception type.

#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "support/world_text.hpp"

namespace fleet {
namespace {

using testing::errorOf;

void expectLocatedError(const std::string& yaml, const std::string& what) {
  const std::string error = errorOf(yaml);
  EXPECT_EQ(error.rfind("inline.yaml:", 0), 0u) << what << ": " << error;
}

std::string fileText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(HostileInput, EveryTruncationOfAWorldIsALocatedErrorOrLoads) {
  const std::string world = fileText(FLEET_SOURCE_DIR "/worlds/crossing_obstacles.yaml");
  ASSERT_GT(world.size(), 200u);
  int errors = 0;
  for (std::size_t n = 0; n < world.size(); n += 7) {
    const std::string error = errorOf(world.substr(0, n));
    if (error == "no error") continue;  // cut at a point that is still a whole world
    EXPECT_EQ(error.rfind("inline.yaml:", 0), 0u) << "prefix " << n << ": " << error;
    ++errors;
  }
  EXPECT_GT(errors, 20);
}

TEST(HostileInput, BinaryGarbage) {
  std::mt19937 rng(8);
  for (int trial = 0; trial < 200; ++trial) {
    std::string bytes(1 + rng() % 400, '\0');
    for (char& c : bytes) c = static_cast<char>(rng() % 256);
    const std::string error = errorOf(bytes);
    EXPECT_NE(error.rfind("unexpected exception", 0), 0u) << error;
    if (error != "no error") {
      EXPECT_EQ(error.rfind("inline.yaml:", 0), 0u) << error;
    }
  }
}

TEST(HostileInput, HugeNumbersWrongTypesAndDeepNesting) {
  const std::string robots = "robots:\n  - {name: Jay, start: [0, 0], goal: [3, 3]}\n";
  expectLocatedError("grid: {width: 1e400, height: 4}\n" + robots, "huge width");
  expectLocatedError("grid: {width: 99999999999999999999, height: 4}\n" + robots, "huge int");
  expectLocatedError("grid: {width: 4, height: 4}\nsim: {dt: 1e-300}\n" + robots, "tiny dt");
  expectLocatedError("grid: {width: 4, height: 4}\nsim: {max_time: .inf}\n" + robots, "inf");
  expectLocatedError("grid: {width: [4], height: 4}\n" + robots, "list for an int");
  expectLocatedError("grid: {width: 4, height: 4}\nrobots: {name: Jay}\n", "map for a list");
  expectLocatedError("grid: {width: 4, height: 4}\nrobots: 7\n", "number for a list");
  expectLocatedError("grid: {width: 4, height: 4}\n" + robots + "weights: {turn: yes}\n",
                     "bool for a number");
  for (const int depth : {100, 10000, 200000}) {
    const std::string deep =
        "grid: {width: 4, height: 4}\nrobots: " + std::string(depth, '[') + std::string(depth, ']');
    expectLocatedError(deep, "nesting " + std::to_string(depth));
    const std::string deepMaps = "grid: {width: 4, height: 4}\nrobots:\n" +
                                 std::string(static_cast<std::size_t>(depth), '{') +
                                 std::string(static_cast<std::size_t>(depth), '}');
    expectLocatedError(deepMaps, "map nesting " + std::to_string(depth));
  }
}

}  // namespace
}  // namespace fleet
