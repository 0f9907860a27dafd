// The grid fallback's step model and LaCAM search (grid_fallback_search.cpp, internal header
// src/coordination/grid_fallback_search.hpp): valid steps against the rules written out again
// on coordinates, and found / exhausted against a breadth-first search over every joint
// configuration of small grids.

#include "coordination/grid_fallback_search.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "support/step_model_oracle.hpp"

namespace fleet {
namespace {

using fallback::searchLacam;
using fallback::SearchResult;
using fallback::SearchStatus;
using fallback::StepModel;
using fallback::validTransition;
using testing::reachableConfigs;
using testing::specValidStep;
using testing::stepDistances;
using testing::stepModelOf;

bool stepOk(const StepModel& model, const std::vector<int>& from, const std::vector<int>& to) {
  std::vector<int> scratch;
  return validTransition(model, from.data(), to.data(), from.size(), scratch);
}

SearchResult searchOn(const StepModel& model, const std::vector<int>& starts,
                      const std::vector<int>& goals, FallbackLimits limits = {}) {
  return searchLacam(model, starts, goals, stepDistances(model, goals), limits);
}

TEST(StepModel, ClearanceAndFollowingAtSpeed) {
  const StepModel model = stepModelOf({"...."}, {1.0, 0.5, 0.95}, {0.8, 0.8, 0.8});
  EXPECT_DOUBLE_EQ(model.clearance(0, 1), 0.9);
  EXPECT_TRUE(model.followOk(1, 0));   // slow behind fast
  EXPECT_FALSE(model.followOk(0, 1));  // fast behind slow: 0.5 / 1 < 0.9
  EXPECT_TRUE(model.followOk(0, 2));   // 0.95 / 1 >= 0.9
  EXPECT_EQ(model.neighbour(0, 0), 1);
  EXPECT_EQ(model.neighbour(0, 2), -1);  // off the grid
  EXPECT_EQ(model.neighbour(0, 1), -1);
}

TEST(ValidTransition, HandMadeSteps) {
  // cells: row y = 1 is 4..7, row y = 0 is 0..3; (3, 1) is blocked
  const std::vector<std::string> rows = {"...#", "...."};
  const StepModel model = stepModelOf(rows, {1.0, 1.0, 1.0, 1.0}, {0.8, 0.8, 0.8, 0.8});
  EXPECT_TRUE(stepOk(model, {0, 1}, {0, 1}));               // everyone stays
  EXPECT_FALSE(stepOk(model, {0, 1}, {1, 0}));              // swap
  EXPECT_FALSE(stepOk(model, {0, 2}, {1, 1}));              // both onto one cell
  EXPECT_TRUE(stepOk(model, {0, 1, 2}, {1, 2, 3}));         // a straight train
  EXPECT_FALSE(stepOk(model, {0, 1}, {1, 5}));              // following at an angle
  EXPECT_FALSE(stepOk(model, {0, 1, 5, 4}, {1, 5, 4, 0}));  // rotating on a 2 x 2 square
  EXPECT_FALSE(stepOk(model, {3}, {7}));                    // onto the blocked cell
  EXPECT_FALSE(stepOk(model, {0}, {2}));                    // two cells at once
  EXPECT_FALSE(stepOk(model, {0}, {5}));                    // diagonal
  EXPECT_FALSE(stepOk(model, {0}, {8}));                    // off the grid
  EXPECT_FALSE(stepOk(model, {-1}, {0}));
  // a fast robot may not follow a slow one, the other way round is fine
  const StepModel mixed = stepModelOf(rows, {1.0, 0.5}, {0.8, 0.8});
  EXPECT_FALSE(stepOk(mixed, {0, 1}, {1, 2}));
  EXPECT_TRUE(stepOk(mixed, {1, 0}, {2, 1}));
}

TEST(ValidTransition, AgreesWithTheRulesOnRandomStepsAndKeepsItsScratchClean) {
  const std::vector<std::string> rows = {"....", ".#..", "...#", "...."};
  std::mt19937 rng(2718);
  std::vector<int> shared;  // one scratch for every call, as the search uses it
  int valid = 0;
  int invalid = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const int n = 2 + trial % 4;
    std::vector<double> speed, size;
    for (int i = 0; i < n; ++i) {
      speed.push_back(rng() % 3 == 0 ? 0.5 : 1.0);
      size.push_back(rng() % 3 == 0 ? 0.5 : 0.8);
    }
    const StepModel model = stepModelOf(rows, speed, size);
    // distinct free start cells
    std::vector<int> from;
    while (static_cast<int>(from.size()) < n) {
      const int c = static_cast<int>(rng() % 16);
      if (testing::stepCellFree(rows, 4, c) && std::find(from.begin(), from.end(), c) == from.end())
        from.push_back(c);
    }
    // mostly stays and single moves (any in-grid neighbour, blocked or not), now and then a jump
    std::vector<int> to = from;
    const int dx[4] = {1, 0, -1, 0};
    const int dy[4] = {0, 1, 0, -1};
    for (int i = 0; i < n; ++i) {
      const unsigned r = rng() % 12;
      if (r < 4) continue;
      if (r == 11) {
        to[i] = static_cast<int>(rng() % 16);
        continue;
      }
      const int d = static_cast<int>(r % 4);
      const int x = from[i] % 4 + dx[d];
      const int y = from[i] / 4 + dy[d];
      if (x >= 0 && y >= 0 && x < 4 && y < 4) to[i] = y * 4 + x;
    }
    const bool expected = specValidStep(rows, model, from, to);
    EXPECT_EQ(validTransition(model, from.data(), to.data(), from.size(), shared), expected)
        << "trial " << trial;
    EXPECT_EQ(stepOk(model, from, to), expected) << "trial " << trial;
    (expected ? valid : invalid) += 1;
  }
  EXPECT_GT(valid, 300);
  EXPECT_GT(invalid, 300);
}

TEST(SearchLacam, FoundExactlyWhenTheGoalsAreReachableAndExhaustsEveryConfiguration) {
  std::mt19937 rng(1618);
  const std::vector<std::vector<std::string>> maps = {
      {"..", ".."}, {"...", ".#.", "..."}, {"....", "#..#"}, {"...", "..."}, {"....."}};
  int found = 0;
  int exhausted = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const std::vector<std::string>& rows = maps[static_cast<std::size_t>(trial) % maps.size()];
    const int w = static_cast<int>(rows.front().size());
    const int cells = w * static_cast<int>(rows.size());
    std::vector<int> freeCells;
    for (int c = 0; c < cells; ++c)
      if (testing::stepCellFree(rows, w, c)) freeCells.push_back(c);
    const int n = std::min<int>(2 + trial % 2, static_cast<int>(freeCells.size()) - 1);
    std::shuffle(freeCells.begin(), freeCells.end(), rng);
    const std::vector<int> starts(freeCells.begin(), freeCells.begin() + n);
    std::shuffle(freeCells.begin(), freeCells.end(), rng);
    const std::vector<int> goals(freeCells.begin(), freeCells.begin() + n);
    std::vector<double> speed(static_cast<std::size_t>(n), 1.0);
    if (trial % 3 == 0) speed[0] = 0.5;
    const StepModel model = stepModelOf(rows, speed, std::vector<double>(speed.size(), 0.8));
    const auto reachable = reachableConfigs(rows, model, starts);
    const SearchResult result = searchOn(model, starts, goals);
    if (reachable.count(goals) != 0) {
      ASSERT_EQ(result.status, SearchStatus::Found) << "trial " << trial;
      ASSERT_GE(result.configs.size(), 1u);
      EXPECT_EQ(result.configs.front(), starts);
      EXPECT_EQ(result.configs.back(), goals);
      for (std::size_t s = 0; s + 1 < result.configs.size(); ++s)
        EXPECT_TRUE(specValidStep(rows, model, result.configs[s], result.configs[s + 1]))
            << "trial " << trial << " step " << s;
      EXPECT_LE(result.nodes, reachable.size());
      ++found;
    } else {
      // complete: no solution only after generating every reachable configuration once
      EXPECT_EQ(result.status, SearchStatus::Exhausted) << "trial " << trial;
      EXPECT_TRUE(result.configs.empty());
      EXPECT_EQ(result.nodes, reachable.size()) << "trial " << trial;
      ++exhausted;
    }
  }
  EXPECT_GT(found, 40);
  EXPECT_GT(exhausted, 10);
}

TEST(SearchLacam, TwoRobotsCannotSwapInACorridor) {
  const std::vector<std::string> rows = {"...."};
  const StepModel model = stepModelOf(rows, {1.0, 1.0}, {0.8, 0.8});
  const SearchResult result = searchOn(model, {0, 3}, {3, 0});
  EXPECT_EQ(result.status, SearchStatus::Exhausted);
  EXPECT_EQ(result.nodes, reachableConfigs(rows, model, {0, 3}).size());
}

TEST(SearchLacam, LimitsStopTheSearchAndAGoalStartNeedsNoStep) {
  const std::vector<std::string> rows = {"....", "....", "...."};
  const StepModel model = stepModelOf(rows, {1.0, 1.0, 1.0}, {0.8, 0.8, 0.8});
  const std::vector<int> starts = {0, 1, 2};
  const std::vector<int> goals = {11, 10, 9};
  const SearchResult full = searchOn(model, starts, goals);
  ASSERT_EQ(full.status, SearchStatus::Found);
  ASSERT_GT(full.nodes, 2u);
  FallbackLimits one;
  one.maxNodes = 1;
  const SearchResult nodeLimited = searchOn(model, starts, goals, one);
  EXPECT_EQ(nodeLimited.status, SearchStatus::NodeLimit);
  EXPECT_EQ(nodeLimited.nodes, 1u);
  EXPECT_TRUE(nodeLimited.configs.empty());
  FallbackLimits tiny;
  tiny.maxMemoryBytes = 64;
  EXPECT_EQ(searchOn(model, starts, goals, tiny).status, SearchStatus::MemoryLimit);
  const SearchResult home = searchOn(model, goals, goals);
  EXPECT_EQ(home.status, SearchStatus::Found);
  EXPECT_EQ(home.configs, (std::vector<std::vector<int>>{goals}));
  EXPECT_EQ(home.nodes, 1u);
  // deterministic
  const SearchResult again = searchOn(model, starts, goals);
  EXPECT_EQ(again.configs, full.configs);
  EXPECT_EQ(again.nodes, full.nodes);
}

}  // namespace
}  // namespace fleet
