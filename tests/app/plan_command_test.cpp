// `fleet plan` (src/app/plan_command.cpp) end to end: MovingAI scenarios as CSV, single
// queries with a repair, worlds as JSON, and bad arguments exit 2 with a message.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fleet/world/movingai.hpp"
#include "support/run_fleet.hpp"
#include "support/shipped_world.hpp"
#include "support/text_lines.hpp"

namespace fleet {
namespace {

using testing::CliRun;
using testing::kShippedWorlds;
using testing::runFleet;
using testing::splitLines;

const std::string kPlanData = FLEET_TEST_DATA_DIR "/movingai/";

TEST(FleetPlan, ScenarioCsvMatchesTheOptimalLengths) {
  const std::string scen = kPlanData + "random-32-32-20-random-1.scen";
  const CliRun r = runFleet("plan --map " + kPlanData + "random-32-32-20.map --scen " + scen);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto lines = splitLines(r.out);
  const auto queries = loadMovingAiScenarios(scen);
  ASSERT_EQ(lines.size(), queries.size() + 1);
  EXPECT_EQ(lines[0], "row,start_x,start_y,goal_x,goal_y,cost,expansions,micros");
  for (std::size_t i = 0; i < queries.size(); ++i) {
    int row, sx, sy, gx, gy;
    double cost;
    unsigned long long expansions;
    long long micros;
    ASSERT_EQ(std::sscanf(lines[i + 1].c_str(), "%d,%d,%d,%d,%d,%lf,%llu,%lld", &row, &sx, &sy, &gx,
                          &gy, &cost, &expansions, &micros),
              8)
        << lines[i + 1];
    EXPECT_EQ(row, static_cast<int>(i));
    EXPECT_EQ(sx, queries[i].startX);
    EXPECT_EQ(gy, queries[i].goalY);
    EXPECT_NEAR(cost, queries[i].optimalLength, 1e-6) << lines[i + 1];
    EXPECT_GT(expansions, 0u);
    // the cost (sixth field) has at least 8 decimals
    std::istringstream fields(lines[i + 1]);
    std::string field;
    for (int k = 0; k < 6; ++k) std::getline(fields, field, ',');
    ASSERT_NE(field.find('.'), std::string::npos) << field;
    EXPECT_GE(field.size() - field.find('.') - 1, 8u) << field;
  }
}

TEST(FleetPlan, UnreachableScenarioRowSaysInf) {
  const std::string dir = ::testing::TempDir();
  const std::string map = dir + "walled.map";
  const std::string scen = dir + "walled.scen";
  std::FILE* f = std::fopen(map.c_str(), "w");
  std::fputs("type octile\nheight 3\nwidth 3\nmap\n..@\n.@.\n@..\n", f);
  std::fclose(f);
  f = std::fopen(scen.c_str(), "w");
  std::fputs("version 1\n0\twalled.map\t3\t3\t0\t0\t2\t2\t0\n", f);
  std::fclose(f);
  const CliRun r = runFleet("plan --map " + map + " --scen " + scen);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto lines = splitLines(r.out);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[1].rfind("0,0,0,2,2,inf,", 0), 0u) << lines[1];
}

TEST(FleetPlan, ScenarioRowsForAnotherMapSizeAreALocatedError) {
  const std::string dir = ::testing::TempDir();
  const std::string map = dir + "small3.map";
  const std::string scen = dir + "big99.scen";
  std::FILE* f = std::fopen(map.c_str(), "w");
  std::fputs("type octile\nheight 3\nwidth 3\nmap\n...\n...\n...\n", f);
  std::fclose(f);
  f = std::fopen(scen.c_str(), "w");
  std::fputs("version 1\n0\tbig.map\t99\t99\t0\t0\t2\t2\t2.8\n", f);
  std::fclose(f);
  const CliRun r = runFleet("plan --map " + map + " --scen " + scen);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find(scen + ":2:"), std::string::npos) << r.err;  // line and column
  EXPECT_NE(r.err.find("99x99"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
}

TEST(FleetPlan, SingleQueryJsonWithRepairInMapCoordinates) {
  const CliRun r = runFleet("plan --map " + kPlanData +
                            "Berlin_1_256.map --start 0,0 --goal 255,255 --block 10,10,14,14 "
                            "--from 5,5 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["cost"].get<double>(), 406.9016, 1e-4);
  EXPECT_GT(j["expansions"].get<int>(), 0);
  EXPECT_EQ(j["path"].front(), nlohmann::json::array({0, 0}));
  EXPECT_EQ(j["path"].back(), nlohmann::json::array({255, 255}));
  const auto& replan = j["replan"];
  EXPECT_EQ(replan["path"].front(), nlohmann::json::array({5, 5}));
  EXPECT_DOUBLE_EQ(replan["cost"].get<double>(), replan["scratch_cost"].get<double>());
  EXPECT_LT(replan["expansions"].get<int>() * 10, replan["scratch_expansions"].get<int>());
  for (const auto& cell : replan["path"]) {
    const int x = cell[0];
    const int y = cell[1];
    EXPECT_FALSE(x >= 10 && x <= 14 && y >= 10 && y <= 14) << "path crosses the block";
  }
}

TEST(FleetPlan, MapCoordinatesAreRowsFromTheTop) {
  // a 3x2 map whose top row is blocked except its left cell: from the top-left corner the
  // path must go down (y grows) first
  const std::string map = ::testing::TempDir() + "flip.map";
  std::FILE* f = std::fopen(map.c_str(), "w");
  std::fputs("type octile\nheight 2\nwidth 3\nmap\n.@@\n...\n", f);
  std::fclose(f);
  const CliRun r = runFleet("plan --map " + map + " --start 0,0 --goal 2,1 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["path"], nlohmann::json::parse("[[0,0],[0,1],[1,1],[2,1]]"));
  EXPECT_DOUBLE_EQ(j["cost"].get<double>(), 3.0);
}

TEST(FleetPlan, WorldJsonPlansEveryRobot) {
  const CliRun r = runFleet(std::string("plan ") + FLEET_SOURCE_DIR "/worlds/showcase.yaml --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["robots"].size(), 2u);
  EXPECT_EQ(j["robots"][0]["name"], "Jay");
  EXPECT_NEAR(j["robots"][0]["cost"].get<double>(), 20 * std::sqrt(2.0), 1e-9);
  EXPECT_EQ(j["robots"][0]["path"].front(), nlohmann::json::array({0, 0}));
  EXPECT_EQ(j["robots"][0]["path"].back(), nlohmann::json::array({20, 20}));
  const CliRun one = runFleet(std::string("plan ") + FLEET_SOURCE_DIR
                              "/worlds/showcase.yaml --robot Stella --json");
  ASSERT_EQ(one.status, 0) << one.err;
  EXPECT_EQ(nlohmann::json::parse(one.out)["robots"].size(), 1u);
}

TEST(FleetPlan, BadArgumentsExitWithStatus2AndAMessage) {
  struct Case {
    std::string args;
    std::string message;
  };
  const std::string map = kPlanData + "empty-8-8.map";
  const std::vector<Case> cases = {
      {"plan --map " + map + " --start 1,x --goal 2,2", "--start: expected X,Y"},
      {"plan --map " + map + " --start 1,1 --goal 9,2", "--goal: cell (9,2) is outside"},
      {"plan --map " + map + " --start 1,1", "needs either --scen FILE or both"},
      {"plan --map " + map + " --start 1,1 --goal 2,2 --block 1,2,3", "--block: expected"},
      {"plan --map /nonexistent.map --start 1,1 --goal 2,2", "/nonexistent.map: cannot open"},
      {"plan", "give a WORLD file or --map"},
      {"plan --map " + map + " --start 1,1 --goal 2,2 --bogus", "--bogus"},
      {std::string("plan ") + FLEET_SOURCE_DIR "/worlds/showcase.yaml --robot Jya",
       "did you mean \"Jay\""},
      {"", "A subcommand is required"},
  };
  for (const Case& c : cases) {
    const CliRun r = runFleet(c.args);
    EXPECT_EQ(r.status, 2) << c.args;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\nstderr: " << r.err;
  }
}

TEST(FleetPlan, JsonGivesMicrosForThePlanAndTheRepair) {
  const CliRun r = runFleet("plan --map " FLEET_TEST_DATA_DIR
                            "/movingai/Berlin_1_256.map --start 0,0 --goal 255,255 --block "
                            "10,10,14,14 --from 5,5 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.contains("micros")) << r.out;
  ASSERT_TRUE(j["replan"].contains("micros")) << r.out;
  // the first plan expands ~47k states, the repair ~60: the repair is the quicker
  EXPECT_GT(j["micros"].get<long long>(), 0);
  EXPECT_GE(j["replan"]["micros"].get<long long>(), 0);
  EXPECT_LT(j["replan"]["micros"].get<long long>(), j["micros"].get<long long>());
  const auto w =
      nlohmann::json::parse(runFleet("plan " + kShippedWorlds + "crossing.yaml --json").out);
  ASSERT_EQ(w["robots"].size(), 2u);
  for (const auto& robot : w["robots"]) EXPECT_TRUE(robot.contains("micros")) << robot.dump();
}

}  // namespace
}  // namespace fleet
