// Picking the winners of a sweep and best.json.

#include "fleet/sweep/sweep_best.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace fleet {
namespace {

RunResult row(const std::string& world, std::vector<std::string> values, double makespan,
              const std::string& status = "ok", int contacts = 0) {
  RunResult r;
  r.run = {world, std::move(values)};
  r.status = status;
  r.makespan = makespan;
  r.pathLength = 1.0 / 3.0;
  r.idleTime = 10.0 - makespan;
  r.robotRobotContacts = contacts;
  r.expansions = 12345678901ull;
  return r;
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

TEST(SweepBest, TheMetricDecidesTheWinner) {
  // by makespan configuration 0 wins, by idle time (10 - makespan) configuration 1
  const std::vector<RunResult> rows{row("a", {"0"}, 3), row("a", {"1"}, 7)};
  EXPECT_EQ(selectBest(rows, "makespan").perWorld[0].second, std::optional<std::size_t>(0));
  EXPECT_EQ(selectBest(rows, "idle_time").perWorld[0].second, std::optional<std::size_t>(1));
  EXPECT_DOUBLE_EQ(selectBest(rows, "idle_time").overallMean, 3.0);
}

TEST(SweepBest, AWorldWithoutAnEligibleRunHasNoWinnerAndThereIsNoOverallBest) {
  const std::vector<RunResult> rows{row("a", {"0"}, 4), row("a", {"1"}, 5),
                                    row("b", {"0"}, 1, "timeout"), row("b", {"1"}, 2, "ok", 3)};
  const SweepBest best = selectBest(rows, "makespan");
  ASSERT_EQ(best.perWorld.size(), 2u);
  EXPECT_EQ(best.perWorld[0].second, std::optional<std::size_t>(0));
  EXPECT_EQ(best.perWorld[1].second, std::nullopt);
  EXPECT_FALSE(best.overall);

  const auto json =
      nlohmann::json::parse(bestJson(best, rows, {"weights.turn"}, {"best_a.yaml", ""}));
  EXPECT_EQ(json.at("runs"), 4);
  EXPECT_EQ(json.at("eligible_runs"), 2);
  EXPECT_TRUE(json.at("overall").is_null());
  const auto& b = json.at("worlds").at(1);
  EXPECT_EQ(b.at("world"), "b");
  EXPECT_TRUE(b.at("params").is_null());
  EXPECT_EQ(b.at("reason"), "no run with status ok and no robot-robot contact");
  const auto& a = json.at("worlds").at(0);
  EXPECT_EQ(a.at("params").at("weights.turn"), 0.0);  // numeric values as numbers
  EXPECT_EQ(a.at("makespan"), 4.0);
  EXPECT_EQ(a.at("world_file"), "best_a.yaml");
  EXPECT_EQ(a.at("metrics").at("dstar_expansions"), 12345678901ull);
}

}  // namespace
}  // namespace fleet
