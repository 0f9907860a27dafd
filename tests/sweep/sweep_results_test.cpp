// Run keys, order, shards and the results.csv format.

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <set>

#include "fleet/core/diagnostic.hpp"
#include "fleet/sweep/sweep_best.hpp"
#include "fleet/sweep/sweep_results.hpp"

namespace fleet {
namespace {

RunResult row(const std::string& world, std::vector<std::string> values, double makespan,
              const std::string& status = "ok", int contacts = 0) {
  RunResult r;
  r.run = {world, std::move(values)};
  r.status = status;
  r.makespan = makespan;
  r.pathLength = 1.0 / 3.0;
  r.robotRobotContacts = contacts;
  r.expansions = 12345678901ull;
  return r;
}

TEST(SweepResults, KeysAndOrder) {
  const SweepRun a{"w", {"2", "x"}}, b{"w", {"10", "x"}}, c{"v", {"99", "x"}};
  EXPECT_EQ(runKey(a, {"p.a", "p.b"}), "w|p.a=2|p.b=x");
  EXPECT_TRUE(runLess(a, b));
  EXPECT_TRUE(runLess(c, a));
}

TEST(SweepResults, ShardsAreDisjointAndCoverEverything) {
  std::vector<SweepRun> runs;
  for (int i = 0; i < 7; ++i) runs.push_back({"w", {std::to_string(i)}});
  std::set<std::string> seen;
  std::size_t total = 0;
  for (int k = 1; k <= 3; ++k) {
    for (const SweepRun& r : shardRuns(runs, parseShard(std::to_string(k) + "/3"))) {
      seen.insert(r.values[0]);
      ++total;
    }
  }
  EXPECT_EQ(total, 7u);
  EXPECT_EQ(seen.size(), 7u);
  EXPECT_THROW(parseShard("0/2"), InputError);
  EXPECT_THROW(parseShard("3/2"), InputError);
  EXPECT_THROW(parseShard("1-2"), InputError);
}

TEST(SweepResults, CsvRoundTripsAndDropsTornLines) {
  const std::vector<std::string> names{"weights.turn"};
  const std::string path = ::testing::TempDir() + "sweep_results_roundtrip.csv";
  const RunResult a = row("a,b \"quoted\"", {"0.5"}, 21.25);
  const RunResult b = row("w", {"1"}, 1e-7, "timeout");
  std::string full = resultsLine(b);
  {
    std::ofstream out(path, std::ios::binary);
    out << resultsHeader(names) << "\n" << resultsLine(a) << full.substr(0, full.size() / 2);
  }
  const ResultsFile f = readResults(path, resultsHeader(names));
  ASSERT_EQ(f.rows.size(), 1u);
  EXPECT_EQ(f.tornLines, 1u);
  EXPECT_EQ(resultsLine(f.rows[0]), resultsLine(a));
  EXPECT_THROW(readResults(path, resultsHeader({"other"})), InputError);
  std::remove(path.c_str());
}

TEST(SweepBest, IneligibleRunsNeverWinAndTiesGoToTheFirstRow) {
  const std::vector<RunResult> rows{
      row("a", {"0"}, 5, "timeout"), row("a", {"1"}, 9, "ok", 1), row("a", {"2"}, 12),
      row("a", {"3"}, 12),           row("b", {"0"}, 1),          row("b", {"1"}, 3),
      row("b", {"2"}, 20),           row("b", {"3"}, 2)};
  const SweepBest best = selectBest(rows, "makespan");
  ASSERT_EQ(best.perWorld.size(), 2u);
  EXPECT_EQ(best.perWorld[0].second, std::optional<std::size_t>(2));
  EXPECT_EQ(best.perWorld[1].second, std::optional<std::size_t>(4));
  // overall: configurations 2 (12+20) and 3 (12+2) are eligible everywhere
  ASSERT_TRUE(best.overall);
  EXPECT_EQ(*best.overall, std::vector<std::string>{"3"});
  EXPECT_DOUBLE_EQ(best.overallMean, 7.0);
  const std::string json = bestJson(best, rows, {"weights.turn"}, {"best_a.yaml", "best_b.yaml"});
  EXPECT_NE(json.find("\"weights.turn\": 2"), std::string::npos);
  EXPECT_NE(json.find("best_b.yaml"), std::string::npos);
}

}  // namespace
}  // namespace fleet
