// End-to-end tests of `fleet sweep` and `fleet sweep-merge`: grid size, identical results for
// any --jobs, shards merged equal the whole sweep, resuming after a kill, bad input exits 2.

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>
#include "support/read_text.hpp"
#include "support/run_fleet.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace fleet {
namespace {

using testing::readText;

using testing::CliRun;
using testing::runFleet;

std::size_t lineCount(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

// a fresh directory per test, with a tiny two-robot world in it
class SweepCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = ::testing::TempDir() + "sweep_cli_" + std::to_string(getpid()) + "_" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    world_ = dir_ + "/tiny.yaml";
    std::ofstream(world_)
        << "name: tiny\ngrid: {width: 7, height: 7}\nrobots:\n"
           "  - {name: Jay, start: [0, 0], goal: [6, 6], speed: 1.4142135623730951}\n"
           "  - {name: Stella, start: [6, 0], goal: [0, 6], speed: 1.4142135623730951}\n";
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  // 3 x 2 = 6 configurations
  std::string sweep(const std::string& out, const std::string& extra = "") const {
    return "sweep " + world_ + " --param weights.turn=0:1:0.5 --param robots.Stella.priority=1,3" +
           " --out " + dir_ + "/" + out + " " + extra;
  }
  std::string dir_;
  std::string world_;
};

TEST_F(SweepCli, OneRowPerRunIdenticalForAnyJobCount) {
  const CliRun one = runFleet(sweep("j1", "--jobs 1"));
  ASSERT_EQ(one.status, 0) << one.err;
  const CliRun two = runFleet(sweep("j2", "--jobs 2"));
  ASSERT_EQ(two.status, 0) << two.err;
  const std::string csv = readText(dir_ + "/j1/results.csv");
  EXPECT_EQ(lineCount(csv), 1u + 6u);
  EXPECT_EQ(csv, readText(dir_ + "/j2/results.csv"));
  EXPECT_EQ(readText(dir_ + "/j1/best.json"), readText(dir_ + "/j2/best.json"));
  const auto best = nlohmann::json::parse(readText(dir_ + "/j1/best.json"));
  EXPECT_EQ(best["runs"], 6);
  const std::string bestWorld = dir_ + "/j1/" + best["worlds"][0]["world_file"].get<std::string>();
  const CliRun validate = runFleet("validate " + bestWorld);
  EXPECT_EQ(validate.status, 0) << validate.out << validate.err;
  EXPECT_TRUE(std::filesystem::exists(dir_ + "/j1/plots/tiny_makespan.png"));
  EXPECT_EQ(one.err, "");  // no progress bar when stderr is not a terminal
}

TEST_F(SweepCli, ShardsMergedEqualTheWholeSweep) {
  ASSERT_EQ(runFleet(sweep("all")).status, 0);
  const CliRun s1 = runFleet(sweep("s1", "--shard 1/2"));
  const CliRun s2 = runFleet(sweep("s2", "--shard 2/2"));
  ASSERT_EQ(s1.status, 0) << s1.err;
  ASSERT_EQ(s2.status, 0) << s2.err;
  EXPECT_EQ(lineCount(readText(dir_ + "/s1/results.csv")), 1u + 3u);
  const CliRun merged =
      runFleet("sweep-merge " + dir_ + "/s1 " + dir_ + "/s2 --out " + dir_ + "/merged");
  ASSERT_EQ(merged.status, 0) << merged.err;
  EXPECT_NE(merged.out.find("6 of 6 runs"), std::string::npos) << merged.out;
  EXPECT_EQ(readText(dir_ + "/merged/results.csv"), readText(dir_ + "/all/results.csv"));
  EXPECT_EQ(readText(dir_ + "/merged/best.json"), readText(dir_ + "/all/best.json"));
  EXPECT_EQ(readText(dir_ + "/merged/best_tiny.yaml"), readText(dir_ + "/all/best_tiny.yaml"));
}

TEST_F(SweepCli, AKilledSweepResumesWithoutRedoingOrLosingRuns) {
  ASSERT_EQ(runFleet(sweep("whole")).status, 0);
  // "kill" a sweep: two complete rows and half a line were on disk
  ASSERT_EQ(runFleet(sweep("killed")).status, 0);
  const std::string csv = readText(dir_ + "/killed/results.csv");
  std::size_t cut = 0;
  for (int line = 0; line < 3; ++line) cut = csv.find('\n', cut) + 1;
  std::ofstream(dir_ + "/killed/results.csv", std::ios::trunc) << csv.substr(0, cut + 7);
  std::filesystem::remove(dir_ + "/killed/best.json");
  const CliRun resumed = runFleet(sweep("killed"));
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("2 already done, 4 to run"), std::string::npos) << resumed.out;
  EXPECT_NE(resumed.out.find("dropped 1 incomplete"), std::string::npos) << resumed.out;
  EXPECT_EQ(readText(dir_ + "/killed/results.csv"), readText(dir_ + "/whole/results.csv"));
  EXPECT_EQ(readText(dir_ + "/killed/best.json"), readText(dir_ + "/whole/best.json"));
  // the same command once more runs nothing
  const CliRun again = runFleet(sweep("killed"));
  EXPECT_NE(again.out.find("6 already done, 0 to run"), std::string::npos) << again.out;
}

TEST_F(SweepCli, BadNamesAndSpecsExit2BeforeAnyRun) {
  const std::string out = dir_ + "/bad";
  const CliRun unknown = runFleet("sweep " + world_ + " --param weights.trun=0,1 --out " + out);
  EXPECT_EQ(unknown.status, 2);
  EXPECT_NE(unknown.err.find("--param weights.trun=0"), std::string::npos) << unknown.err;
  EXPECT_NE(unknown.err.find("did you mean \"turn\""), std::string::npos) << unknown.err;
  const CliRun value = runFleet("sweep " + world_ + " --param weights.turn=0,1,-1 --out " + out);
  EXPECT_EQ(value.status, 2);
  EXPECT_NE(value.err.find("--param weights.turn=-1"), std::string::npos) << value.err;
  const CliRun spec = runFleet("sweep " + world_ + " --param weights.turn=0:1 --out " + out);
  EXPECT_EQ(spec.status, 2);
  EXPECT_NE(spec.err.find("START:END:STEP"), std::string::npos) << spec.err;
  const CliRun robot = runFleet("sweep " + world_ + " --param robots.Bob.priority=1 --out " + out);
  EXPECT_EQ(robot.status, 2);
  EXPECT_NE(robot.err.find("no robot named \"Bob\""), std::string::npos) << robot.err;
  const CliRun shard = runFleet(sweep("bad", "--shard 3/2"));
  EXPECT_EQ(shard.status, 2);
  EXPECT_FALSE(std::filesystem::exists(out));  // nothing ran, nothing was written
}

TEST_F(SweepCli, PerformanceIndexOverASweptWeightWarns) {
  const std::string base = "sweep " + world_ + " --out " + dir_ + "/";
  // J is computed with coordination.idle: tuning idle on J is misleading
  const CliRun j = runFleet(base + "j --param coordination.idle=0,1 --metric performance_index");
  ASSERT_EQ(j.status, 0) << j.err;
  EXPECT_NE(j.err.find("warning: --metric performance_index: J is computed with "
                       "coordination.idle"),
            std::string::npos)
      << j.err;
  EXPECT_NE(j.err.find("makespan"), std::string::npos) << j.err;
  // a robot's priority weighs its give-way time in J too
  const CliRun p =
      runFleet(base + "p --param robots.Jay.priority=1,2 --metric performance_index --no-plots");
  EXPECT_NE(p.err.find("J is computed with robots.Jay.priority"), std::string::npos) << p.err;
  // the default metric is makespan, and a grid weight does not enter J: no warning
  const CliRun m = runFleet(base + "m --param coordination.idle=0,1 --no-plots");
  ASSERT_EQ(m.status, 0) << m.err;
  EXPECT_EQ(m.err, "");
  EXPECT_NE(readText(dir_ + "/m/best.json").find("\"metric\": \"makespan\""), std::string::npos);
  const CliRun g =
      runFleet(base + "g --param weights.turn=0,1 --metric performance_index --no-plots");
  EXPECT_EQ(g.err, "");
  // sweep-merge warns the same way when it re-ranks by J
  const CliRun merged = runFleet("sweep-merge " + dir_ + "/m --out " + dir_ +
                                 "/mj --metric performance_index --no-plots");
  ASSERT_EQ(merged.status, 0) << merged.err;
  EXPECT_NE(merged.err.find("J is computed with coordination.idle"), std::string::npos)
      << merged.err;
}

TEST_F(SweepCli, AResumeAfterTheMapChangedRerunsTheWorld) {
  // a world on a MovingAI map; the second map has a wall the robots must go around
  const std::string map = dir_ + "/room.map";
  const auto writeMap = [&](bool wall) {
    std::ofstream out(map, std::ios::trunc);
    out << "type octile\nheight 7\nwidth 7\nmap\n";
    for (int y = 0; y < 7; ++y) out << (wall && y >= 1 && y <= 5 ? "...@..." : ".......") << "\n";
  };
  writeMap(false);
  const std::string world = dir_ + "/room.yaml";
  std::ofstream(world) << "name: room\nmap: {movingai: room.map}\nrobots:\n"
                          "  - {name: Jay, start: [0, 3], goal: [6, 3]}\n";
  const std::string cmd =
      "sweep " + world + " --param weights.turn=0,1 --no-plots --out " + dir_ + "/";
  ASSERT_EQ(runFleet(cmd + "r").status, 0);
  const std::string before = readText(dir_ + "/r/results.csv");
  writeMap(true);
  const CliRun resumed = runFleet(cmd + "r");
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("0 already done, 2 to run"), std::string::npos) << resumed.out;
  EXPECT_NE(resumed.out.find("room.map changed since the runs in"), std::string::npos)
      << resumed.out;
  // exactly what a fresh sweep on the new map gives, no row of the old map left
  ASSERT_EQ(runFleet(cmd + "fresh").status, 0);
  EXPECT_EQ(readText(dir_ + "/r/results.csv"), readText(dir_ + "/fresh/results.csv"));
  EXPECT_NE(readText(dir_ + "/r/results.csv"), before);
  EXPECT_EQ(lineCount(readText(dir_ + "/r/results.csv")), 1u + 2u);
  // unchanged since: nothing to redo
  const CliRun again = runFleet(cmd + "r");
  EXPECT_NE(again.out.find("2 already done, 0 to run"), std::string::npos) << again.out;
  // shards of the two maps do not merge
  writeMap(false);
  ASSERT_EQ(runFleet(cmd + "old").status, 0);
  const CliRun mixed = runFleet("sweep-merge " + dir_ + "/old " + dir_ + "/fresh --out " + dir_ +
                                "/mixed --no-plots");
  EXPECT_EQ(mixed.status, 2) << mixed.out;
  EXPECT_NE(mixed.err.find("is a shard of another sweep"), std::string::npos) << mixed.err;
}

TEST_F(SweepCli, WorldNamesThatCollideAsFileNamesExit2) {
  const std::string a = dir_ + "/a.yaml", b = dir_ + "/b.yaml";
  const std::string robots =
      "grid: {width: 5, height: 5}\nrobots:\n  - {name: Jay, start: [0, 0], goal: [4, 4]}\n";
  std::ofstream(a) << "name: \"x y\"\n" << robots;
  std::ofstream(b) << "name: x_y\n" << robots;
  const CliRun r =
      runFleet("sweep " + a + " " + b + " --param weights.turn=0 --out " + dir_ + "/out");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.err.find(b + ": world name \"x_y\" and world name \"x y\" of " + a),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("best_x_y.yaml"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir_ + "/out"));
  std::ofstream(b, std::ios::trunc) << "name: X_Y\n" << robots;  // case only
  std::ofstream(a, std::ios::trunc) << "name: x_y\n" << robots;
  EXPECT_EQ(
      runFleet("sweep " + a + " " + b + " --param weights.turn=0 --out " + dir_ + "/out").status,
      2);
}

TEST_F(SweepCli, MergeOfACorruptResultsFileIsALocatedError) {
  ASSERT_EQ(runFleet(sweep("s1", "--shard 1/2 --no-plots")).status, 0);
  std::string csv = readText(dir_ + "/s1/results.csv");
  // line 3 overwritten by bytes of a binary file
  const std::size_t line3 = csv.find('\n', csv.find('\n') + 1) + 1;
  const std::size_t end = csv.find('\n', line3);
  csv.replace(line3, end - line3,
              std::string("\x7f"
                          "ELF\x02\x01\x01\0\0\x1b]0;pwned\x07",
                          19));
  std::ofstream(dir_ + "/s1/results.csv", std::ios::binary | std::ios::trunc) << csv;
  const CliRun r = runFleet("sweep-merge " + dir_ + "/s1 --out " + dir_ + "/m --no-plots");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.err.find(dir_ + "/s1/results.csv:3:1: unprintable byte in \"\\x7fELF\\x02\\x01"),
            std::string::npos)
      << r.err;
  for (const char c : r.err)
    EXPECT_TRUE(c == '\n' || static_cast<unsigned char>(c) >= 0x20) << "raw byte in " << r.err;
  EXPECT_EQ(r.out.find('\x1b'), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir_ + "/m/results.csv"));
}

}  // namespace
}  // namespace fleet
