// The MovingAI .map / .scen importer: the y flip, and file:line:col on malformed input.

#include "fleet/world/movingai.hpp"

#include <gtest/gtest.h>

#include <string>

#include "fleet/core/diagnostic.hpp"
#include "support/thrown_error.hpp"

namespace fleet {
namespace {

std::string mapError(const std::string& text) {
  return testing::thrownError([&] { parseMovingAiMap(text, "m.map"); });
}

std::string scenError(const std::string& text) {
  return testing::thrownError([&] { parseMovingAiScenarios(text, "s.scen"); });
}

TEST(MovingAi, MapIsFlippedToYUp) {
  const MovingAiMap m = parseMovingAiMap("type octile\nheight 3\nwidth 2\nmap\n@.\n..\n.T\n", "m");
  ASSERT_EQ(m.blocked.width(), 2);
  ASSERT_EQ(m.blocked.height(), 3);
  EXPECT_EQ(m.blocked.at(0, 2), 1);  // file row 0 is the top row
  EXPECT_EQ(m.blocked.at(1, 0), 1);  // file row 2 is y = 0
  EXPECT_EQ(m.blocked.at(0, 0), 0);
  EXPECT_EQ(fromMovingAi(0, 0, 3), (Cell{0, 2}));
  EXPECT_EQ(toMovingAi(Cell{1, 0}, 3), (Cell{1, 2}));
}

TEST(MovingAi, LoadsTestData) {
  const MovingAiMap m = loadMovingAiMap(FLEET_TEST_DATA_DIR "/movingai/empty-8-8.map");
  EXPECT_EQ(m.blocked, Grid<std::uint8_t>(8, 8, 0));
}

TEST(MovingAi, WrongHeader) {
  EXPECT_EQ(mapError("kind octile\nheight 2\n"),
            "m.map:1:1: type: expected `type octile` on the first line");
  EXPECT_EQ(mapError("type octile\nheight two\nwidth 2\nmap\n..\n..\n"),
            "m.map:2:8: height: expected an integer in 1..8192, found `two`");
  EXPECT_EQ(mapError("type octile\nheight 2\nwidth 2\nrows\n"),
            "m.map:4:1: header: expected `height N`, `width N` or `map`, found `rows`");
}

// issue 14: these were all read as octile maps
TEST(MovingAi, StrictHeader) {
  const std::string rest = "height 2\nwidth 2\nmap\n..\n..\n";
  EXPECT_EQ(mapError("type hex\n" + rest),
            "m.map:1:6: type: unsupported map type `hex`; only `type octile` maps are read");
  EXPECT_EQ(mapError("typeoctile\n" + rest),
            "m.map:1:1: type: expected `type octile` on the first line");
  EXPECT_EQ(mapError("type\n" + rest), "m.map:1:5: type: expected `type octile`");
  EXPECT_EQ(mapError("type octile x\n" + rest),
            "m.map:1:13: type: unexpected `x` after `type octile`");
  EXPECT_EQ(mapError("type octile\nheight 4 junk\nwidth 2\nmap\n..\n..\n..\n..\n"),
            "m.map:2:10: height: unexpected `junk` after `height N`");
  EXPECT_EQ(mapError("type octile\nheight 2\nwidth  2 2\nmap\n..\n..\n"),
            "m.map:3:10: width: unexpected `2` after `width N`");
  EXPECT_EQ(mapError("type octile\nheight\nwidth 2\nmap\n..\n..\n"),
            "m.map:2:7: height: expected `height N`");
  EXPECT_EQ(mapError("type octile\nheight 2\nheight 3\nwidth 2\nmap\n..\n..\n"),
            "m.map:3:1: height: a second `height` line");
  EXPECT_EQ(mapError("type octile\nheight4\nwidth 2\nmap\n..\n..\n"),
            "m.map:2:1: header: expected `height N`, `width N` or `map`, found `height4`");
  // spaces and tabs between the words are fine
  EXPECT_EQ(mapError("type  octile\nheight\t2\nwidth 2 \nmap\n..\n..\n"), "no error");
}

TEST(MovingAi, ShortMap) {
  EXPECT_EQ(mapError("type octile\nheight 3\nwidth 2\nmap\n..\n..\n"),
            "m.map:7:1: map: expected 3 rows, found 2");
}

TEST(MovingAi, BadCharacterCount) {
  EXPECT_EQ(mapError("type octile\nheight 2\nwidth 3\nmap\n...\n..\n"),
            "m.map:6:3: map: row 1 has 2 characters, expected 3");
}

TEST(MovingAi, MissingFile) {
  try {
    loadMovingAiMap("/nonexistent/fleet.map");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/fleet.map: cannot open file");
  }
}

TEST(MovingAi, ScenariosParse) {
  const std::vector<MovingAiQuery> q =
      parseMovingAiScenarios("version 1\n3\tm.map\t8\t8\t1\t2\t5\t6\t4.24264069\n", "s.scen");
  ASSERT_EQ(q.size(), 1u);
  EXPECT_EQ(q[0].bucket, 3);
  EXPECT_EQ(q[0].map, "m.map");
  EXPECT_EQ(q[0].startY, 2);
  EXPECT_EQ(q[0].goalY, 6);
  EXPECT_DOUBLE_EQ(q[0].optimalLength, 4.24264069);
  EXPECT_FALSE(
      loadMovingAiScenarios(FLEET_TEST_DATA_DIR "/movingai/random-32-32-10-random-1.scen").empty());
}

TEST(MovingAi, BadScenarioRow) {
  EXPECT_EQ(scenError("v 1\n"), "s.scen:1:1: version: expected `version 1` on the first line");
  EXPECT_EQ(scenError("version 1\n0\tm.map\t8\t8\t0\t0\t1\t1\n"),
            "s.scen:2:20: row: expected 9 tab-separated fields, found 8");
  EXPECT_EQ(scenError("version 1\n0\tm.map\t8\t8\t0\t0\t1\t1\t1.4\tx\n"),
            "s.scen:2:25: row: expected 9 tab-separated fields, found 10");
  EXPECT_EQ(scenError("version 2\n"),
            "s.scen:1:9: version: unsupported scenario version `2`; expected `version 1`");
  EXPECT_EQ(scenError("versionx 1\n"),
            "s.scen:1:1: version: expected `version 1` on the first line");
  EXPECT_EQ(scenError("version 1 x\n"), "s.scen:1:11: version: unexpected `x` after `version 1`");
  EXPECT_EQ(scenError("version 1\n0\tm.map\t8\t8\tx\t0\t1\t1\t1.4\n"),
            "s.scen:2:13: start_x: expected a non-negative integer, found `x`");
  EXPECT_EQ(scenError("version 1\n0\tm.map\t8\t8\t0\t0\t1\t1\tlong\n"),
            "s.scen:2:21: optimal_length: expected a non-negative number, found `long`");
}

}  // namespace
}  // namespace fleet
