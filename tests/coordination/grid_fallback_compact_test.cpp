// Shortening the grid fallback's configuration sequence (grid_fallback_compact.cpp): moves
// pulled earlier through a robot's own waits, idle steps dropped, and what must never change —
// the ends, each robot's route, the validity of every step — on hand-made and random
// sequences.

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "coordination/grid_fallback_search.hpp"
#include "support/step_model_oracle.hpp"

namespace fleet {
namespace {

using Configs = std::vector<std::vector<int>>;
using fallback::compactSteps;
using fallback::StepModel;
using fallback::validTransition;
using testing::specValidStep;
using testing::stepModelOf;

// each robot's cells in order, its waits left out
std::vector<std::vector<int>> routesOf(const Configs& configs) {
  std::vector<std::vector<int>> routes(configs.front().size());
  for (const std::vector<int>& q : configs)
    for (std::size_t i = 0; i < q.size(); ++i)
      if (routes[i].empty() || routes[i].back() != q[i]) routes[i].push_back(q[i]);
  return routes;
}

// the sequence with steps in which nobody moves left out
Configs withoutIdleSteps(const Configs& configs) {
  Configs kept{configs.front()};
  for (const std::vector<int>& q : configs)
    if (q != kept.back()) kept.push_back(q);
  return kept;
}

TEST(CompactSteps, AMoveAfterAWaitIsPulledEarlierAndIdleStepsDropped) {
  const StepModel model = stepModelOf({"...."}, {1.0}, {0.8});
  Configs configs = {{0}, {0}, {0}, {1}, {2}};
  EXPECT_EQ(compactSteps(model, configs), 2u);
  EXPECT_EQ(configs, (Configs{{0}, {1}, {2}}));
  // a robot waiting behind another that moves on is pulled up behind it (a straight train)
  const StepModel pair = stepModelOf({"...."}, {1.0, 1.0}, {0.8, 0.8});
  Configs train = {{1, 0}, {2, 0}, {3, 1}};
  EXPECT_EQ(compactSteps(pair, train), 1u);
  EXPECT_EQ(train, (Configs{{1, 0}, {2, 1}, {3, 1}}));
}

TEST(CompactSteps, AFastRobotIsNotPulledUpBehindASlowOne) {
  // robot 1 (1 cell/s) may not enter the cell robot 0 (0.5 cell/s) leaves in the same step
  const StepModel model = stepModelOf({"...."}, {0.5, 1.0}, {0.8, 0.8});
  Configs configs = {{1, 0}, {2, 0}, {3, 1}};
  EXPECT_EQ(compactSteps(model, configs), 0u);
  EXPECT_EQ(configs, (Configs{{1, 0}, {2, 0}, {3, 1}}));
}

TEST(CompactSteps, ShortSequencesAndInvalidOnesAreLeftAsTheyAre) {
  const StepModel model = stepModelOf({"...."}, {1.0, 1.0}, {0.8, 0.8});
  Configs two = {{0, 3}, {0, 3}};
  EXPECT_EQ(compactSteps(model, two), 0u);
  EXPECT_EQ(two, (Configs{{0, 3}, {0, 3}}));
  // ends in a swap: whatever the compaction did, the re-check fails and the input is kept
  const Configs swap = {{0, 3}, {0, 3}, {1, 2}, {2, 1}};
  Configs copy = swap;
  EXPECT_EQ(compactSteps(model, copy), 0u);
  EXPECT_EQ(copy, swap);
}

TEST(CompactSteps, KeepsEndsRoutesAndValidityAndNeverLengthensRandomSequences) {
  const std::vector<std::string> rows = {"....", ".#..", "....", "...."};
  std::mt19937 rng(4711);
  const int dx[4] = {1, 0, -1, 0};
  const int dy[4] = {0, 1, 0, -1};
  std::size_t shortened = 0;
  for (int trial = 0; trial < 150; ++trial) {
    const int n = 2 + trial % 3;
    std::vector<double> speed;
    for (int i = 0; i < n; ++i) speed.push_back(rng() % 4 == 0 ? 0.5 : 1.0);
    const StepModel model = stepModelOf(rows, speed, std::vector<double>(speed.size(), 0.8));
    // a random valid sequence: each step random stays and moves, or everyone stays
    std::vector<int> q;
    while (static_cast<int>(q.size()) < n) {
      const int c = static_cast<int>(rng() % 16);
      if (testing::stepCellFree(rows, 4, c) && std::find(q.begin(), q.end(), c) == q.end())
        q.push_back(c);
    }
    Configs configs{q};
    std::vector<int> scratch;
    for (int step = 0; step < 14; ++step) {
      std::vector<int> next = configs.back();
      for (int i = 0; i < n; ++i) {
        if (rng() % 2 == 0) continue;
        const int d = static_cast<int>(rng() % 4);
        const int x = next[i] % 4 + dx[d];
        const int y = next[i] / 4 + dy[d];
        if (x >= 0 && y >= 0 && x < 4 && y < 4) next[i] = y * 4 + x;
      }
      if (!validTransition(model, configs.back().data(), next.data(), next.size(), scratch))
        next = configs.back();
      configs.push_back(next);
    }
    const Configs original = configs;
    const std::size_t moved = compactSteps(model, configs);
    ASSERT_FALSE(configs.empty());
    EXPECT_EQ(configs.front(), original.front()) << "trial " << trial;
    EXPECT_EQ(configs.back(), original.back()) << "trial " << trial;
    EXPECT_EQ(routesOf(configs), routesOf(original)) << "trial " << trial;
    for (std::size_t s = 0; s + 1 < configs.size(); ++s) {
      EXPECT_TRUE(specValidStep(rows, model, configs[s], configs[s + 1]))
          << "trial " << trial << " step " << s;
      EXPECT_NE(configs[s], configs[s + 1]) << "trial " << trial << " idle step " << s;
    }
    const Configs idleFree = withoutIdleSteps(original);
    EXPECT_LE(configs.size(), idleFree.size()) << "trial " << trial;
    if (moved == 0) {
      EXPECT_EQ(configs, idleFree) << "trial " << trial;
    } else {
      shortened += idleFree.size() - configs.size();
    }
    // nothing is left to pull earlier
    Configs again = configs;
    EXPECT_EQ(compactSteps(model, again), 0u) << "trial " << trial;
    EXPECT_EQ(again, configs) << "trial " << trial;
  }
  EXPECT_GT(shortened, 50u);
}

}  // namespace
}  // namespace fleet
