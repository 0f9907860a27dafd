// End-to-end tests of the `fleet` command line: run the built binary, check its output and
// exit status as a user or a script would.

#include <gtest/gtest.h>

#include "support/run_fleet.hpp"

#include <sys/wait.h>
#include <unistd.h>
#include <fstream>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "fleet/world/movingai.hpp"
#include "support/read_text.hpp"

namespace fleet {
namespace {

using testing::readText;

using testing::CliRun;
using testing::runFleet;

const std::string kData = FLEET_TEST_DATA_DIR "/movingai/";

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(FleetPlan, ScenarioCsvMatchesTheOptimalLengths) {
  const std::string scen = kData + "random-32-32-20-random-1.scen";
  const CliRun r = runFleet("plan --map " + kData + "random-32-32-20.map --scen " + scen);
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
  const CliRun r = runFleet("plan --map " + kData +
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
  const std::string map = kData + "empty-8-8.map";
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

TEST(FleetRun, WritesSummaryTraceAndPaths) {
  const std::string out = ::testing::TempDir() + "fleet_run_single_dynamic";
  const CliRun r =
      runFleet(std::string("run ") +
               FLEET_SOURCE_DIR "/worlds/single_dynamic.yaml --no-frames --out " + out);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto summary = nlohmann::json::parse(readText(out + "/summary.json"));
  EXPECT_EQ(summary["world"], "single_dynamic");
  EXPECT_EQ(summary["status"], "ok");
  for (const char* key : {"time", "makespan", "robot_robot_contacts", "robot_obstacle_contacts",
                          "performance_index", "frames_written", "robots"})
    EXPECT_TRUE(summary.contains(key)) << key;
  const auto& jay = summary["robots"][0];
  EXPECT_EQ(jay["name"], "Jay");
  EXPECT_TRUE(jay["reached_goal"].get<bool>());
  EXPECT_GE(jay["replans"].get<int>(), 1);
  const auto trace = splitLines(readText(out + "/trace.csv"));
  ASSERT_GT(trace.size(), 100u);
  EXPECT_EQ(trace[0], "t,robot,x,y,vx,vy,mode");
  EXPECT_EQ(trace[1].rfind("0.0166666", 0), 0u) << trace[1];
  const auto paths = nlohmann::json::parse(readText(out + "/paths.json"));
  EXPECT_GE(paths["robots"][0]["paths"].size(), 2u);
  EXPECT_EQ(paths["robots"][0]["paths"][0]["reason"], "initial");
  // a second run gives byte-identical files
  const std::string again = out + "_again";
  ASSERT_EQ(runFleet(std::string("run ") +
                     FLEET_SOURCE_DIR "/worlds/single_dynamic.yaml --no-frames --out " + again)
                .status,
            0);
  for (const char* file : {"/summary.json", "/trace.csv", "/paths.json"})
    EXPECT_EQ(readText(out + file), readText(again + file)) << file;
}

// --trace-every N: trace.csv keeps steps N, 2N, ... and the last; the summary is unchanged
TEST(FleetRun, TraceEveryKeepsEveryNthStepAndTheLast) {
  const std::string world = FLEET_SOURCE_DIR "/worlds/single_dynamic.yaml";
  const std::string all = ::testing::TempDir() + "fleet_run_trace_every_1";
  const std::string some = ::testing::TempDir() + "fleet_run_trace_every_25";
  ASSERT_EQ(runFleet("run " + world + " --no-frames --out " + all).status, 0);
  const CliRun r = runFleet("run " + world + " --no-frames --trace-every 25 --out " + some);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto every = splitLines(readText(all + "/trace.csv"));
  const auto kept = splitLines(readText(some + "/trace.csv"));
  ASSERT_GT(every.size(), 100u);
  const std::size_t steps = every.size() - 1;  // one robot
  std::vector<std::string> expected = {every[0]};
  for (std::size_t k = 1; k <= steps; ++k)
    if (k % 25 == 0 || k == steps) expected.push_back(every[k]);
  EXPECT_EQ(kept, expected);
  EXPECT_EQ(readText(all + "/summary.json"), readText(some + "/summary.json"));
  for (const char* bad : {"0", "-3", "two", "1.5", ""}) {
    const CliRun e = runFleet("run " + world + " --no-frames --trace-every '" + bad + "' --out " +
                              some + "_bad");
    EXPECT_EQ(e.status, 2) << bad;
    EXPECT_NE(e.err.find("--trace-every"), std::string::npos) << bad << ": " << e.err;
  }
}

TEST(FleetRun, CoordinationJsonRecordsTheCollisionAndTheWait) {
  const std::string out = ::testing::TempDir() + "fleet_run_crossing";
  const CliRun r = runFleet(std::string("run ") +
                            FLEET_SOURCE_DIR "/worlds/crossing.yaml --no-frames --out " + out);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(readText(out + "/coordination.json"));
  ASSERT_EQ(j["collisions_if_nobody_waits"].size(), 1u);
  EXPECT_EQ(j["collisions_if_nobody_waits"][0]["kind"], "vertex");
  EXPECT_NEAR(j["collisions_if_nobody_waits"][0]["place"][0].get<double>(), 10.0, 0.5);
  ASSERT_EQ(j["groups"].size(), 1u);
  const auto& g = j["groups"][0];
  EXPECT_EQ(g["robots"], nlohmann::json::parse(R"(["Jay", "Stella"])"));
  EXPECT_EQ(g["diagram"]["dimensions"], 2);
  EXPECT_TRUE(g["halted_steps"]["Jay"].empty());
  EXPECT_EQ(g["halted_steps"]["Stella"], nlohmann::json::parse("[9]"));
  const auto summary = nlohmann::json::parse(readText(out + "/summary.json"));
  EXPECT_DOUBLE_EQ(summary["performance_index"].get<double>(),
                   g["performance_index"].get<double>());
}

TEST(FleetRun, CheckFailsWithAReadableListAndJunit) {
  const std::string dir = ::testing::TempDir();
  const std::string world = dir + "too_strict.yaml";
  std::FILE* f = std::fopen(world.c_str(), "w");
  std::fputs(
      "name: too_strict\ngrid: {width: 10, height: 3}\nrobots:\n"
      "  - {name: Ana, start: [0, 1], goal: [9, 1]}\n"
      "expect: {max_makespan: 5, robots: {Ana: {min_replans: 1}}}\n",
      f);
  std::fclose(f);
  const std::string junit = dir + "too_strict_junit.xml";
  const CliRun r =
      runFleet("run " + world + " --no-frames --check --out " + dir + "ts --junit " + junit);
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("makespan: expected <= 5, got 9"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("robots.Ana.replans: expected >= 1, got 0"), std::string::npos) << r.out;
  const std::string xml = readText(junit);
  EXPECT_NE(xml.find("<failure"), std::string::npos) << xml;
  EXPECT_NE(xml.find("too_strict"), std::string::npos);
}

TEST(FleetRun, FramesAtTheRequestedSizeAndViewAreCounted) {
  const std::string out = ::testing::TempDir() + "fleet_run_frames";
  const CliRun r =
      runFleet(std::string("run ") +
               FLEET_SOURCE_DIR "/worlds/single_static.yaml --size 96x64 --view top --out " + out);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto summary = nlohmann::json::parse(readText(out + "/summary.json"));
  const int frames = summary["frames_written"].get<int>();
  EXPECT_GE(frames, 307);  // 10 per simulated second over 30.63 s, plus the final state
  const std::string last = out + "/frames/frame_" +
                           std::string(6 - std::to_string(frames - 1).size(), '0') +
                           std::to_string(frames - 1) + ".png";
  const std::string png = readText(last);
  ASSERT_GT(png.size(), 24u) << last;
  // PNG IHDR: width and height, big-endian, at bytes 16..23
  auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned char>(png[at]) << 24) |
           (static_cast<unsigned char>(png[at + 1]) << 16) |
           (static_cast<unsigned char>(png[at + 2]) << 8) | static_cast<unsigned char>(png[at + 3]);
  };
  EXPECT_EQ(be32(16), 96);
  EXPECT_EQ(be32(20), 64);
  EXPECT_NE(r.out.find("frames: " + std::to_string(frames)), std::string::npos) << r.out;
}

TEST(FleetRun, VideoSaysPlainlyWhenFfmpegIsMissing) {
  const std::string out = ::testing::TempDir() + "fleet_run_novideo";
  const CliRun r =
      runFleet(std::string("run ") +
                   FLEET_SOURCE_DIR "/worlds/single_static.yaml --size 32x32 --video --out " + out,
               "env PATH=/nonexistent ");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("ffmpeg is not installed"), std::string::npos) << r.out;
  EXPECT_EQ(readText(out + "/run.mp4"), "");
}

TEST(FleetRun, VideoIsAnMp4WhereFfmpegExists) {
  if (std::system("command -v ffmpeg >/dev/null 2>&1") != 0) GTEST_SKIP() << "no ffmpeg here";
  const std::string out = ::testing::TempDir() + "fleet_run_video";
  const CliRun r =
      runFleet(std::string("run ") +
               FLEET_SOURCE_DIR "/worlds/single_static.yaml --size 64x64 --video --out " + out);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string mp4 = readText(out + "/run.mp4");
  ASSERT_GT(mp4.size(), 1000u);
  EXPECT_EQ(mp4.substr(4, 4), "ftyp");  // an ISO media file
}

TEST(FleetRun, BadSizeOrViewExitsWith2) {
  const std::string world = std::string(FLEET_SOURCE_DIR) + "/worlds/single_static.yaml";
  const CliRun size = runFleet("run " + world + " --size 800by600 --out /tmp/never");
  EXPECT_EQ(size.status, 2);
  EXPECT_NE(size.err.find("--size"), std::string::npos) << size.err;
  const CliRun view = runFleet("run " + world + " --view sideways --out /tmp/never");
  EXPECT_EQ(view.status, 2);
  EXPECT_NE(view.err.find("--view"), std::string::npos) << view.err;
}

TEST(FleetRun, AnUnwritableOutputDirectoryIsReportedWithThePathAndTheOsError) {
  // a regular file where the output directory should go: no signal, the path and the reason,
  // exit 3 (could not write outputs)
  const std::string blocker = ::testing::TempDir() + "fleet_run_blocker";
  { std::ofstream(blocker) << "not a directory"; }
  const std::string world = std::string(FLEET_SOURCE_DIR) + "/worlds/single_static.yaml";
  for (const char* frames : {" --no-frames", ""}) {
    const CliRun r = runFleet("run " + world + frames + " --size 32x32 --out " + blocker + "/x");
    EXPECT_EQ(r.status, 3) << r.err;
    EXPECT_NE(r.err.find(blocker + "/x"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("Not a directory"), std::string::npos) << r.err;
  }
}

TEST(FleetRun, BadWorldIsRejectedBeforeAnythingRuns) {
  const std::string out = ::testing::TempDir() + "fleet_run_never";
  const CliRun r =
      runFleet(std::string("run ") +
               FLEET_SOURCE_DIR "/worlds/showcase.yaml /nonexistent.yaml --out " + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("/nonexistent.yaml: cannot open"), std::string::npos) << r.err;
  EXPECT_EQ(readText(out + "/showcase/summary.json"), "");
}

}  // namespace
}  // namespace fleet
