// `fleet validate` (src/app/validate_command.cpp): `ok` and exit 0 for a good world, the
// located error and exit 2 for a bad one.

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "support/run_fleet.hpp"

namespace fleet {
namespace {

using testing::CliRun;
using testing::runFleet;

TEST(FleetValidate, OkOrTheErrorWithExitStatus) {
  const CliRun ok = runFleet(std::string("validate ") + FLEET_SOURCE_DIR "/worlds/crossing.yaml");
  EXPECT_EQ(ok.status, 0) << ok.err;
  EXPECT_EQ(ok.out, "ok\n");
  const std::string bad = ::testing::TempDir() + "bad_world.yaml";
  std::FILE* f = std::fopen(bad.c_str(), "w");
  std::fputs(
      "name: bad\ngrid: {width: 21, height: 21}\nrobots:\n  - {name: A, start: [0, 0], "
      "goal: [25, 3]}\n",
      f);
  std::fclose(f);
  const CliRun r = runFleet("validate " + bad);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(bad + ":4:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("robots[0].goal"), std::string::npos) << r.err;
}

TEST(FleetValidate, ReadsHeightmapsWithTheBinarysPngDecoder) {
  // a world with a PNG heightmap: a loader without a decoder would refuse it
  const CliRun r = runFleet(std::string("validate ") + FLEET_SOURCE_DIR "/worlds/hills.yaml");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "ok\n");
}

TEST(FleetValidate, SyntaxErrorsAndMissingFilesAreLocatedAndExit2) {
  const std::string broken = ::testing::TempDir() + "validate_broken.yaml";
  std::FILE* f = std::fopen(broken.c_str(), "w");
  std::fputs("name: broken\ngrid: {width: 5, height: 3\n", f);  // the map is never closed
  std::fclose(f);
  const CliRun syntax = runFleet("validate " + broken);
  EXPECT_EQ(syntax.status, 2);
  EXPECT_EQ(syntax.out, "");
  EXPECT_NE(syntax.err.find(broken + ":"), std::string::npos) << syntax.err;
  EXPECT_NE(syntax.err.find("YAML syntax error"), std::string::npos) << syntax.err;
  const CliRun missing = runFleet("validate /nonexistent/world.yaml");
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("/nonexistent/world.yaml: cannot open"), std::string::npos)
      << missing.err;
  const CliRun none = runFleet("validate");  // the world is required
  EXPECT_EQ(none.status, 2);
  EXPECT_NE(none.err.find("world"), std::string::npos) << none.err;
}

}  // namespace
}  // namespace fleet
