// End-to-end tests of `fleet plot-scaling`: the scaling benchmark's CSV becomes a PNG; a
// malformed CSV exits 2 naming file:line:col and the column, and writes nothing.

#include <gtest/gtest.h>

#include <unistd.h>
#include "support/run_fleet.hpp"

#include <filesystem>
#include <fstream>
#include <string>

namespace fleet {
namespace {

using testing::CliRun;
using testing::runFleet;

const char* const kHeader =
    "robots,strategy,status,simulated_s,wall_s,x_real_time,wall_s_per_simulated_s,"
    "coordination_rounds,peak_memory_mb\n";

class PlotScalingCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = ::testing::TempDir() + "plot_scaling_cli_" + std::to_string(getpid()) + "_" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string csv(const std::string& rows) const {
    const std::string path = dir_ + "/results.csv";
    std::ofstream(path) << kHeader << rows;
    return path;
  }
  std::string dir_;
};

// width and height from a PNG's IHDR chunk (big-endian at bytes 16 and 20)
std::pair<int, int> pngSize(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string bytes(24, '\0');
  in.read(bytes.data(), 24);
  if (!in || bytes.compare(1, 3, "PNG") != 0) return {0, 0};
  auto be = [&](int at) {
    int v = 0;
    for (int i = 0; i < 4; ++i) v = v * 256 + static_cast<unsigned char>(bytes[at + i]);
    return v;
  };
  return {be(16), be(20)};
}

TEST_F(PlotScalingCli, TheBenchmarksCsvBecomesAPlot) {
  const std::string in =
      csv("10,combined,ok,340.2,3.4,101.3,0.0099,1,79\n"
          "100,combined,ok,340.2,27.2,12.5,0.0799,1,330\n"
          "1000,combined,ok,369.9,230.9,1.6,0.6243,1,2713\n"
          "1000,none,timeout,600.0,74.8,8.0,0.1246,0,2169\n"
          "300,none,failed (exit 3),,,,,,\n");  // no figure: not drawn
  const std::string out = dir_ + "/scaling.png";
  const CliRun r = runFleet("plot-scaling " + in + " " + out + " --title 'Berlin_1_256'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("4 runs of 2 strategies"), std::string::npos) << r.out;
  EXPECT_EQ(pngSize(out), std::make_pair(900, 600));
}

TEST_F(PlotScalingCli, BadCsvExitsTwoNamingLineColumnAndField) {
  const std::string out = dir_ + "/scaling.png";
  struct Case {
    std::string rows, where;
  };
  const Case cases[] = {
      {"10,combined,ok,340.2,3.4,101.3,0.0099,1,79\nten,combined,ok,1,1,1,1,1,1\n",
       ":3:1: robots: expected a number of robots >= 1, got \"ten\""},
      {"10,combined,ok,340.2,3.4,-2,0.0099,1,79\n", ":2:26: x_real_time: expected a positive"},
      {"10,combined,ok,340.2,3.4,1e999,0.0099,1,79\n", ":2:26: x_real_time:"},
      {"10,combined,ok,340.2,3.4,101.3\n", ":2:"},  // too few fields
      {"10,,ok,340.2,3.4,101.3,0.0099,1,79\n", ":2:4: strategy:"},
      {"10,combined,ok,1,1,2,1,1,1\n10,combined,ok,1,1,3,1,1,1\n",
       ":3:1: robots: 10 robots with strategy combined is also on line 2"},
      {"10,combined,timeout,1,1,,1,1,1\n", ": x_real_time: no row has an x_real_time to plot"},
  };
  for (const Case& c : cases) {
    const CliRun r = runFleet("plot-scaling " + csv(c.rows) + " " + out);
    EXPECT_EQ(r.status, 2) << c.rows << r.err;
    EXPECT_NE(r.err.find("results.csv" + c.where), std::string::npos)
        << "rows: " << c.rows << "stderr: " << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << c.rows;
  }
  // the header must name the columns the plot needs
  std::ofstream(dir_ + "/noheader.csv") << "robots,strategy,status\n10,combined,ok\n";
  const CliRun h = runFleet("plot-scaling " + dir_ + "/noheader.csv " + out);
  EXPECT_EQ(h.status, 2);
  EXPECT_NE(h.err.find("noheader.csv:1:1: x_real_time: the header has no column"),
            std::string::npos)
      << h.err;
  const CliRun missing = runFleet("plot-scaling " + dir_ + "/absent.csv " + out);
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("absent.csv"), std::string::npos) << missing.err;
  const CliRun usage = runFleet("plot-scaling " + dir_ + "/absent.csv");
  EXPECT_EQ(usage.status, 2);
}

TEST_F(PlotScalingCli, AnUnwritableOutputExitsThree) {
  const std::string in = csv("10,combined,ok,340.2,3.4,101.3,0.0099,1,79\n");
  const CliRun r = runFleet("plot-scaling " + in + " " + dir_ + "/no/such/dir/scaling.png");
  EXPECT_EQ(r.status, 3) << r.err;
}

}  // namespace
}  // namespace fleet
