// End-to-end: `fleet run --map --scen --agents` on a MovingAI instance writes schedule.json,
// and `fleet check-schedule` accepts it, rejects a tampered one (exit 1) and a malformed one
// (exit 2, file:line:col).

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "fleet/world/movingai.hpp"
#include "support/read_text.hpp"
#include "support/run_fleet.hpp"

namespace fleet {
namespace {

using testing::readText;

using testing::CliRun;
using testing::runFleet;

const std::string kMovingAiData = FLEET_TEST_DATA_DIR "/movingai/";
const std::string kMap = kMovingAiData + "random-32-32-10.map";
const std::string kScen = kMovingAiData + "random-32-32-10-random-1.scen";

std::string writeFile(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// runs the 5-robot instance once for the whole file
class ScheduleCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // one directory per process: ctest runs each test of this file as a process of its own
    out_ = ::testing::TempDir() + "fleet_schedule_cli_n5_" + std::to_string(getpid());
    run_ = new CliRun(runFleet("run --map " + kMap + " --scen " + kScen +
                               " --agents 5 --no-frames --out " + out_));
  }
  static void TearDownTestSuite() {
    delete run_;
    run_ = nullptr;
  }
  static std::string schedulePath() { return out_ + "/schedule.json"; }
  static inline std::string out_;
  static inline CliRun* run_ = nullptr;
};

TEST_F(ScheduleCli, RunOnAMovingAiInstanceWritesScheduleJson) {
  ASSERT_EQ(run_->status, 0) << run_->err;
  EXPECT_NE(run_->out.find("random-32-32-10-random-1_n5_o0: "), std::string::npos) << run_->out;
  EXPECT_NE(run_->out.find("schedule.json"), std::string::npos) << run_->out;
  const auto summary = nlohmann::json::parse(readText(out_ + "/summary.json"));
  EXPECT_EQ(summary["world"], "random-32-32-10-random-1_n5_o0");
  ASSERT_EQ(summary["robots"].size(), 5u);
  const auto schedule = nlohmann::json::parse(readText(schedulePath()));
  ASSERT_EQ(schedule["robots"].size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    const auto& r = schedule["robots"][i];
    EXPECT_EQ(r["name"], "r" + std::to_string(i));
    EXPECT_EQ(r["size"], 0.8);
    ASSERT_GE(r["waypoints"].size(), 2u);
    EXPECT_EQ(r["waypoints"][0]["t"], 0.0);
    EXPECT_EQ(r["waypoints"].back()["t"], summary["time"]);
  }
  // the first row, 11 6 -> 7 18 in the file's y-down rows, in Fleet's cells (y up)
  const auto& r0 = schedule["robots"][0]["waypoints"];
  EXPECT_EQ(r0[0]["x"], 11.0);
  EXPECT_EQ(r0[0]["y"], 25.0);
  EXPECT_NEAR(r0.back()["x"].get<double>(), 7.0, 1e-9);
  EXPECT_NEAR(r0.back()["y"].get<double>(), 13.0, 1e-9);
}

TEST_F(ScheduleCli, CheckScheduleAcceptsTheRunsSchedule) {
  ASSERT_EQ(run_->status, 0) << run_->err;
  const auto summary = nlohmann::json::parse(readText(out_ + "/summary.json"));
  const CliRun r = runFleet("check-schedule --map " + kMap + " " + schedulePath());
  char expected[96];
  std::snprintf(expected, sizeof expected, "valid: 5 robots, makespan %.2f s\n",
                summary["time"].get<double>());
  if (summary["robot_robot_contacts"] == 0 && summary["robot_obstacle_contacts"] == 0) {
    EXPECT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_EQ(r.out, expected);
  } else {  // the physics let robots touch: the check must say so
    EXPECT_EQ(r.status, 1) << r.out << r.err;
  }
  EXPECT_EQ(r.err, "");
}

TEST_F(ScheduleCli, TheWorldKeyRunsTheSameInstance) {
  ASSERT_EQ(run_->status, 0) << run_->err;
  const std::string world = writeFile(
      "fleet_schedule_cli_world.yaml",
      "map: {movingai: " + kMap + "}\nscenario: {movingai: " + kScen + ", agents: 5, offset: 0}\n");
  const std::string out =
      ::testing::TempDir() + "fleet_schedule_cli_world_" + std::to_string(getpid());
  const CliRun r = runFleet("run " + world + " --no-frames --out " + out);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(readText(out + "/schedule.json"), readText(schedulePath()));
  // checked against the world file, with its (default) safety margin
  const CliRun c = runFleet("check-schedule " + world + " " + out + "/schedule.json");
  EXPECT_EQ(c.status,
            run_->out.find("robot-robot 0, robot-obstacle 0") != std::string::npos ? 0 : 1)
      << c.out << c.err;
}

TEST_F(ScheduleCli, ATamperedScheduleExitsOneWithTheFirstViolation) {
  ASSERT_EQ(run_->status, 0) << run_->err;
  auto schedule = nlohmann::json::parse(readText(schedulePath()));
  // r1 follows r0's motion exactly: they collide at once where r0 starts
  auto collide = schedule;
  collide["robots"][1]["waypoints"] = collide["robots"][0]["waypoints"];
  const CliRun c = runFleet("check-schedule --map " + kMap + " " +
                            writeFile("fleet_schedule_collide.json", collide.dump()));
  EXPECT_EQ(c.status, 1) << c.err;
  EXPECT_EQ(c.out, "collision: r0 and r1 at (11.00, 25.00), t = 0.00 s\n");
  // r2 starts on a blocked cell
  const Grid<std::uint8_t> blocked = loadMovingAiMap(kMap).blocked;
  std::size_t cell = 0;
  while (!blocked[cell]) ++cell;
  const Cell b = blocked.cellAt(cell);
  auto walled = schedule;
  walled["robots"][2]["waypoints"][0]["x"] = b.x;
  walled["robots"][2]["waypoints"][0]["y"] = b.y;
  const CliRun w = runFleet("check-schedule --map " + kMap + " " +
                            writeFile("fleet_schedule_walled.json", walled.dump()));
  EXPECT_EQ(w.status, 1) << w.err;
  EXPECT_EQ(w.out, "blocked: r2 overlaps blocked cell (" + std::to_string(b.x) + ", " +
                       std::to_string(b.y) + ") at t = 0.00 s\n");
  // r3 starts west of the map
  auto away = schedule;
  away["robots"][3]["waypoints"][0]["x"] = -3.0;
  const CliRun a = runFleet("check-schedule --map " + kMap + " " +
                            writeFile("fleet_schedule_away.json", away.dump()));
  EXPECT_EQ(a.status, 1) << a.err;
  EXPECT_EQ(a.out.rfind("outside: r3 leaves the 32x32 grid at (-3.00, ", 0), 0u) << a.out;
  EXPECT_NE(a.out.find("), t = 0.00 s"), std::string::npos) << a.out;
  // a margin so large that everyone collides at t = 0
  const CliRun m = runFleet("check-schedule --map " + kMap + " " + schedulePath() + " --margin 40");
  EXPECT_EQ(m.status, 1) << m.err;
  EXPECT_EQ(m.out.rfind("collision: r0 and r1 at ", 0), 0u) << m.out;
}

// the error printed for a schedule file with this text (exit status must be 2)
std::string malformed(const std::string& name, const std::string& text) {
  const std::string path = writeFile(name, text);
  const CliRun r = runFleet("check-schedule --map " + kMap + " " + path);
  EXPECT_EQ(r.status, 2) << text;
  EXPECT_EQ(r.out, "");
  const std::string prefix = path + ":";
  EXPECT_EQ(r.err.rfind(prefix, 0), 0u) << r.err;
  return r.err.substr(std::min(prefix.size(), r.err.size()));
}

TEST(ScheduleCliErrors, MalformedSchedulesExitTwoWithLineAndColumn) {
  EXPECT_EQ(malformed("fleet_bad_syntax.json", "{\"robots\": [\n  {\"name\": \"r0\",]\n}\n"),
            "2:17: JSON syntax error: syntax error while parsing object key - unexpected ']'; "
            "expected string literal\n");
  EXPECT_EQ(malformed("fleet_bad_missing.json",
                      "{\"robots\": [\n  {\"name\": \"r0\", \"size\": 0.8, \"waypoints\": [\n"
                      "    {\"x\": 1, \"y\": 1}]}]}\n"),
            "3:5: robots[0].waypoints[0]: missing required key \"t\"\n");
  EXPECT_EQ(malformed("fleet_bad_size.json",
                      "{\"robots\": [{\"name\": \"r0\", \"size\": -0.8, \"waypoints\": "
                      "[{\"x\": 1, \"y\": 1, \"t\": 0}]}]}"),
            "1:36: robots[0].size: expected a number > 0 and <= 100\n");
  EXPECT_EQ(malformed("fleet_bad_time.json",
                      "{\"robots\": [{\"name\": \"r0\", \"size\": 0.8, \"waypoints\": [\n"
                      "  {\"x\": 1, \"y\": 1, \"t\": 2},\n"
                      "  {\"x\": 2, \"y\": 1, \"t\": 2}]}]}"),
            "3:25: robots[0].waypoints[1].t: times must increase: 2 is not after the previous "
            "waypoint's 2\n");
  EXPECT_EQ(malformed("fleet_bad_negative_time.json",
                      "{\"robots\": [{\"name\": \"r0\", \"size\": 0.8, \"waypoints\": [\n"
                      "  {\"x\": 1, \"y\": 1, \"t\": -1}]}]}"),
            "2:25: robots[0].waypoints[0].t: expected a number >= 0 and <= 1e+12\n");
  EXPECT_EQ(malformed("fleet_bad_key.json",
                      "{\"robots\": [{\"name\": \"r0\", \"sise\": 0.8, \"waypoints\": []}]}"),
            "1:28: robots[0].sise: unknown key \"sise\" (did you mean \"size\"?)\n");
  EXPECT_EQ(malformed("fleet_bad_type.json", "{\"robots\": {}}"),
            "1:12: robots: expected a list of robots, found an object\n");
  EXPECT_EQ(malformed("fleet_bad_name.json",
                      "{\"robots\": [{\"name\": \"a\", \"size\": 1, \"waypoints\": [{\"x\": 1, "
                      "\"y\": 1, \"t\": 0}]},\n {\"name\": \"a\", \"size\": 1, \"waypoints\": "
                      "[{\"x\": 3, \"y\": 1, \"t\": 0}]}]}"),
            "2:11: robots[1].name: duplicate robot name \"a\" (also robots[0])\n");
  // schema_version may be left out (above); given, it must be the one fleet writes
  EXPECT_EQ(malformed("fleet_bad_version.json", "{\"schema_version\": 2, \"robots\": []}"),
            "1:20: schema_version: expected 1 (the schema_version of the schedule.json this "
            "fleet writes, docs/outputs.md), found 2\n");
  EXPECT_EQ(
      malformed("fleet_bad_version_type.json", "{\"robots\": [],\n \"schema_version\": \"1\"}"),
      "2:20: schema_version: expected 1 (the schema_version of the schedule.json this "
      "fleet writes, docs/outputs.md), found a string\n");
  EXPECT_EQ(malformed("fleet_bad_version_twice.json",
                      "{\"schema_version\": 1, \"schema_version\": 1, \"robots\": []}"),
            "1:23: schema_version: duplicate key \"schema_version\"\n");
  EXPECT_EQ(malformed("fleet_bad_empty.json", ""),
            "1:1: JSON syntax error: syntax error while parsing value - unexpected end of "
            "input; expected '[', '{', or a literal\n");
}

TEST(ScheduleCliErrors, BadArgumentsExitTwo) {
  const std::string good = writeFile(
      "fleet_good_schedule.json",
      "{\"robots\": [{\"name\": \"a\", \"size\": 0.8, \"waypoints\": [{\"x\": 1, \"y\": 1, "
      "\"t\": 0}]}]}");
  for (const std::string& args :
       {"check-schedule --map " + kMap + " " + good + " --margin -1",
        "check-schedule --map " + kMap + " " + good + " --margin nan",
        "check-schedule --map " + kMap + " " + good + " " + good, "check-schedule " + good,
        "check-schedule --map " + kMap + " /nonexistent.json",
        "check-schedule --map /nonexistent.map " + good}) {
    const CliRun r = runFleet(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.out << r.err;
    EXPECT_NE(r.err, "") << args;
  }
  // a single robot standing on a free cell is valid, without schema_version or with 1
  const CliRun ok = runFleet("check-schedule --map " + kMap + " " + good);
  EXPECT_EQ(ok.status, 0) << ok.err;
  const std::string versioned = writeFile(
      "fleet_good_versioned_schedule.json",
      "{\"schema_version\": 1, \"robots\": [{\"name\": \"a\", \"size\": 0.8, \"waypoints\": "
      "[{\"x\": 1, \"y\": 1, \"t\": 0}]}]}");
  const CliRun okVersioned = runFleet("check-schedule --map " + kMap + " " + versioned);
  EXPECT_EQ(okVersioned.status, 0) << okVersioned.err;
  EXPECT_EQ(okVersioned.out, "valid: 1 robot, makespan 0.00 s\n");
}

TEST(ScheduleCliErrors, RunArgumentsForAMovingAiInstance) {
  const std::string out = ::testing::TempDir() + "fleet_schedule_cli_never";
  const struct {
    std::string args;
    std::string message;
  } cases[] = {
      {"run --map " + kMap + " --agents 5", "fleet: --scen: "},
      {"run --scen " + kScen + " --agents 5", "fleet: --map: "},
      {"run --map " + kMap + " --scen " + kScen, "fleet: --agents: "},
      {"run --map " + kMap + " --scen " + kScen + " --agents 0", "fleet: --agents: "},
      {"run --map " + kMap + " --scen " + kScen + " --agents 2 --offset -1", "fleet: --offset: "},
      {"run " + std::string(FLEET_SOURCE_DIR) + "/worlds/crossing.yaml --map " + kMap + " --scen " +
           kScen + " --agents 2",
       "fleet: --map: "},
      {"run --map " + kMap + " --scen " + kScen + " --agents 5 --offset 459",
       kScen + ": agents: has 461 rows; from row 459 on they give 2 robots"},
  };
  for (const auto& c : cases) {
    const CliRun r = runFleet(c.args + " --no-frames --out " + out);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.err;
    EXPECT_EQ(r.err.rfind(c.message, 0), 0u) << c.args << "\n" << r.err;
  }
  EXPECT_EQ(readText(out + "/summary.json"), "");
}

}  // namespace
}  // namespace fleet
