// End-to-end tests of `fleet sweep` and `fleet sweep-merge`: grid size, identical results for
// any --jobs, shards merged equal the whole sweep, resuming after a kill, bad input exits 2.

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>
#include "support/run_fleet.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace fleet {
namespace {

using testing::CliRun;
using testing::runFleet;

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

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
  const std::string csv = readFile(dir_ + "/j1/results.csv");
  EXPECT_EQ(lineCount(csv), 1u + 6u);
  EXPECT_EQ(csv, readFile(dir_ + "/j2/results.csv"));
  EXPECT_EQ(readFile(dir_ + "/j1/best.json"), readFile(dir_ + "/j2/best.json"));
  const auto best = nlohmann::json::parse(readFile(dir_ + "/j1/best.json"));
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
  EXPECT_EQ(lineCount(readFile(dir_ + "/s1/results.csv")), 1u + 3u);
  const CliRun merged =
      runFleet("sweep-merge " + dir_ + "/s1 " + dir_ + "/s2 --out " + dir_ + "/merged");
  ASSERT_EQ(merged.status, 0) << merged.err;
  EXPECT_NE(merged.out.find("6 of 6 runs"), std::string::npos) << merged.out;
  EXPECT_EQ(readFile(dir_ + "/merged/results.csv"), readFile(dir_ + "/all/results.csv"));
  EXPECT_EQ(readFile(dir_ + "/merged/best.json"), readFile(dir_ + "/all/best.json"));
  EXPECT_EQ(readFile(dir_ + "/merged/best_tiny.yaml"), readFile(dir_ + "/all/best_tiny.yaml"));
}

TEST_F(SweepCli, AKilledSweepResumesWithoutRedoingOrLosingRuns) {
  ASSERT_EQ(runFleet(sweep("whole")).status, 0);
  // "kill" a sweep: two complete rows and half a line were on disk
  ASSERT_EQ(runFleet(sweep("killed")).status, 0);
  const std::string csv = readFile(dir_ + "/killed/results.csv");
  std::size_t cut = 0;
  for (int line = 0; line < 3; ++line) cut = csv.find('\n', cut) + 1;
  std::ofstream(dir_ + "/killed/results.csv", std::ios::trunc) << csv.substr(0, cut + 7);
  std::filesystem::remove(dir_ + "/killed/best.json");
  const CliRun resumed = runFleet(sweep("killed"));
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("2 already done, 4 to run"), std::string::npos) << resumed.out;
  EXPECT_NE(resumed.out.find("dropped 1 incomplete"), std::string::npos) << resumed.out;
  EXPECT_EQ(readFile(dir_ + "/killed/results.csv"), readFile(dir_ + "/whole/results.csv"));
  EXPECT_EQ(readFile(dir_ + "/killed/best.json"), readFile(dir_ + "/whole/best.json"));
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

}  // namespace
}  // namespace fleet
