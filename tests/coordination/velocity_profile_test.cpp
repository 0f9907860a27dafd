// The velocity profile read off the coordination diagram (velocity_profile.cpp): Focussed D*
// from the goal corner, the tie-break among equally cheap moves, the halted steps read off the
// path and its J, checked against dynamic programming over every state of small diagrams.

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <utility>
#include <vector>

#include "fleet/coordination/coordination_diagram.hpp"
#include "fleet/coordination/optimal_walk.hpp"
#include "fleet/coordination/schedule_cost.hpp"
#include "support/coordination_weights.hpp"
#include "support/diagram_oracle.hpp"
#include "support/random_tracks.hpp"

namespace fleet {
namespace {

using State = CoordinationDiagram::State;
using testing::bruteForceCosts;
using testing::bruteForceOptimum;
using testing::cellLine;
using testing::collisionFree;
using testing::randomCrossingPath;
using testing::stateCount;
using testing::waitProfile;
using testing::weights;

// a random group of 2 or 3 robots crossing near (4, 4)
std::vector<RobotTrack> randomProfileGroup(std::mt19937& rng, int dims) {
  std::vector<RobotTrack> tracks;
  for (int i = 0; i < dims; ++i)
    tracks.push_back(makeTrack(i, randomCrossingPath(rng, Vec2(4, 4)), 1.0, 0.8, 1.0 + i % 2));
  return tracks;
}

// the read-off the profile promises, walked on the exact costs of every state: at each state
// the optimal move that keeps the most robots moving, then the one halting the highest ids
std::vector<State> preferredOptimalPath(const CoordinationDiagram& d, State from) {
  const std::vector<double> best = bruteForceCosts(d);
  if (std::isinf(best[from])) return {};
  std::vector<State> path{from};
  for (State x = from; x != d.goal();) {
    const std::vector<int> a = d.decode(x);
    State next = x;
    std::pair<int, unsigned> top{-1, 0};
    d.forEachSuccessor(x, [&](State y, double c) {
      if (std::isinf(c) || !(best[y] + c <= best[x] + optimalTolerance(best[x]))) return;
      const std::vector<int> b = d.decode(y);
      unsigned mask = 0;
      for (std::size_t i = 0; i < a.size(); ++i)
        if (b[i] != a[i]) mask |= 1u << i;
      const std::pair<int, unsigned> rank(std::popcount(mask), ~mask);
      if (top < rank) {
        top = rank;
        next = y;
      }
    });
    if (next == x) return {};
    x = next;
    path.push_back(x);
  }
  return path;
}

TEST(VelocityProfile, ReportCrossingOneRobotHaltsAboutOneStepBeforeTheCentre) {
  const double v = std::sqrt(2.0);
  const CoordinationDiagram d(
      {makeTrack(0, cellLine(0, 0, 20, 20), v, 0.8), makeTrack(1, cellLine(20, 0, 0, 20), v, 0.8)},
      weights(0, 1, 1, 0, 0.1), 1.0);
  ASSERT_EQ(d.axisEnd(0), 20);
  ASSERT_EQ(d.axisEnd(1), 20);
  EXPECT_TRUE(d.isCollision(d.encode({10, 10})));
  EXPECT_FALSE(d.isCollision(d.encode({10, 9})));
  const VelocityProfile p = planVelocityProfile(d);
  ASSERT_TRUE(p.found);
  int halting = 0;
  for (const auto& steps : p.haltedSteps) {
    if (steps.empty()) continue;
    ++halting;
    EXPECT_LE(steps.size(), 2u);
    for (int m : steps) {
      EXPECT_GE(m, 7);
      EXPECT_LE(m, 10);
    }
  }
  EXPECT_EQ(halting, 1);
  EXPECT_EQ(p.haltedSteps[1], (std::vector<int>{9}));  // Stella waits at t = 9, as reported
  EXPECT_EQ(p.performanceIndex, profileCost(d, p.states));
  EXPECT_TRUE(collisionFree(d, p.states));
  EXPECT_EQ(p.states.front(), d.origin());
  EXPECT_EQ(p.states.back(), d.goal());
  EXPECT_NEAR(p.performanceIndex, bruteForceOptimum(d, 0), 1e-9);
}

TEST(VelocityProfile, NoConflictMeansNobodyHalts) {
  // B's track is shorter: once it has arrived it does not count as halted
  const CoordinationDiagram d(
      {makeTrack(0, cellLine(0, 0, 10, 0), 1.0, 0.8), makeTrack(1, cellLine(0, 5, 5, 5), 1.0, 0.8)},
      weights(3, 1, 1, 1), 1.0);
  const VelocityProfile p = planVelocityProfile(d);
  ASSERT_TRUE(p.found);
  EXPECT_TRUE(p.haltedSteps[0].empty());
  EXPECT_TRUE(p.haltedSteps[1].empty());
  EXPECT_EQ(p.states.size(), 11u);
  EXPECT_NEAR(p.performanceIndex, 5 * std::sqrt(2.0) + 5.0, 1e-12);
  EXPECT_EQ(p.performanceIndex, profileCost(d, p.states));
}

TEST(VelocityProfile, ExactSearchBeatsSimpleBaselines) {
  std::mt19937 rng(2024);
  int compared = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int dims = 2 + trial % 2;
    std::vector<RobotTrack> tracks;
    for (int i = 0; i < dims; ++i) {
      tracks.push_back(makeTrack(i, randomCrossingPath(rng, Vec2(4, 4)), 1.0, 0.8, 1.0 + i));
    }
    const CoordinationDiagram d(tracks, weights(trial % 3 == 0 ? 0.5 : 0.0, 1.0, 1.0, 0.25), 1.0);
    const VelocityProfile p = planVelocityProfile(d);
    const double optimum = bruteForceOptimum(d, 0);
    ASSERT_EQ(p.found, !std::isinf(optimum)) << "trial " << trial;
    if (p.found) {
      EXPECT_NEAR(p.performanceIndex, optimum, 1e-9) << "trial " << trial;
      EXPECT_EQ(p.performanceIndex, profileCost(d, p.states));
      EXPECT_TRUE(collisionFree(d, p.states));
    }
    for (int waiter = 0; waiter < dims; ++waiter) {
      for (int k = 0; k <= 8; ++k) {
        const std::vector<State> baseline = waitProfile(d, waiter, k);
        // the baseline must be feasible: no collision state and no collision during a move
        if (!collisionFree(d, baseline) || std::isinf(profileCost(d, baseline))) continue;
        ASSERT_TRUE(p.found) << "trial " << trial;
        EXPECT_LE(p.performanceIndex, profileCost(d, baseline) + 1e-9) << "trial " << trial;
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 50);
}

TEST(VelocityProfile, HeadOnInACorridorHasNoProfile) {
  const CoordinationDiagram d(
      {makeTrack(0, cellLine(0, 0, 4, 0), 1.0, 0.8), makeTrack(1, cellLine(4, 0, 0, 0), 1.0, 0.8)},
      weights(1, 1, 1, 1), 1.0);
  const auto t0 = std::chrono::steady_clock::now();
  const VelocityProfile p = planVelocityProfile(d);
  const auto elapsed = std::chrono::steady_clock::now() - t0;
  EXPECT_FALSE(p.found);
  EXPECT_TRUE(p.states.empty());
  EXPECT_FALSE(p.limitReached);
  EXPECT_GT(p.expansions, 0u);
  EXPECT_LT(elapsed, std::chrono::milliseconds(50));
}

// timings for the performance targets (run with --gtest_also_run_disabled_tests)
TEST(VelocityProfile, DISABLED_Timings) {
  const auto star = [](int robots, int cells) {
    std::vector<RobotTrack> tracks;
    const double pi = std::acos(-1.0);
    for (int i = 0; i < robots; ++i) {
      // tracks through the centre at evenly spread angles, waypoints every cell
      const double a = pi * i / robots;
      const Vec2 dir(std::cos(a), std::sin(a));
      std::vector<Vec2> pts;
      for (int k = 0; k <= cells; ++k) pts.push_back(dir * (k - cells / 2.0));
      tracks.push_back(makeTrack(i, pts, 1.0, 0.8));
    }
    return tracks;
  };
  for (int robots = 2; robots <= 5; ++robots) {
    const CoordinationDiagram d(star(robots, 30), weights(0, 1, 1, 0), 1.0);
    const auto t0 = std::chrono::steady_clock::now();
    const VelocityProfile p = planVelocityProfile(d);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    std::size_t halts = 0;
    for (const auto& h : p.haltedSteps) halts += h.size();
    std::printf(
        "%d robots x 30 cells: %zu states in the product, found %d, J %.3f, %zu halts, "
        "%.2f ms\n",
        robots, stateCount(d), p.found ? 1 : 0, p.performanceIndex, halts, ms);
  }
}

TEST(VelocityProfile, HaltedStepsAreThePathsIdleStepsAndReplayAsSchedules) {
  std::mt19937 rng(909);
  int checked = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int dims = 2 + trial % 2;
    const CoordinationDiagram d(randomProfileGroup(rng, dims), weights(0.0, 1.0, 1.0, 0.5), 1.0);
    // every other trial plans from a random state instead of the origin
    const State from = trial % 2 == 0 ? d.origin() : static_cast<State>(rng() % stateCount(d));
    const VelocityProfile p = planVelocityProfile(d, from);
    if (!p.found) continue;
    ++checked;
    ASSERT_FALSE(p.states.empty());
    EXPECT_EQ(p.states.front(), from);
    EXPECT_EQ(p.states.back(), d.goal());
    std::vector<std::vector<int>> idle(static_cast<std::size_t>(dims));
    for (std::size_t m = 0; m + 1 < p.states.size(); ++m) {
      const std::vector<int> a = d.decode(p.states[m]);
      const std::vector<int> b = d.decode(p.states[m + 1]);
      int advanced = 0;
      for (int i = 0; i < dims; ++i) {
        ASSERT_TRUE(b[i] == a[i] || b[i] == a[i] + 1) << "trial " << trial << " step " << m;
        advanced += b[i] - a[i];
        if (b[i] == a[i] && a[i] < d.axisEnd(i)) idle[i].push_back(static_cast<int>(m));
      }
      EXPECT_GT(advanced, 0) << "trial " << trial << " step " << m;
    }
    EXPECT_EQ(p.haltedSteps, idle) << "trial " << trial;
    if (from != d.origin()) continue;
    // from the origin each robot's halted steps replay its axis of the path
    for (int i = 0; i < dims; ++i) {
      const std::vector<int> replay = scheduleOf(d.axisEnd(i), p.haltedSteps[i]);
      ASSERT_LE(replay.size(), p.states.size());
      for (std::size_t m = 0; m < p.states.size(); ++m) {
        const int expected = m < replay.size() ? replay[m] : d.axisEnd(i);
        EXPECT_EQ(d.decode(p.states[m])[i], expected) << "trial " << trial << " robot " << i;
      }
    }
  }
  EXPECT_GT(checked, 15);
}

TEST(VelocityProfile, AmongOptimalMovesTheMostRobotsKeepMovingAndTheHighestIdsHalt) {
  std::mt19937 rng(4242);
  int compared = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const CoordinationDiagram d(randomProfileGroup(rng, 2 + trial % 2), weights(0, 1, 1, 0), 1.0);
    const std::vector<State> oracle = preferredOptimalPath(d, d.origin());
    const VelocityProfile p = planVelocityProfile(d);
    ASSERT_EQ(p.found, !oracle.empty()) << "trial " << trial;
    if (!p.found) continue;
    EXPECT_EQ(p.states, oracle) << "trial " << trial;
    ++compared;
  }
  EXPECT_GT(compared, 15);
  // two equal robots crossing at the centre: halting either costs the same, robot 1 halts,
  // and as late as it can
  const CoordinationDiagram cross(
      {makeTrack(0, cellLine(0, 3, 6, 3), 1.0, 0.8), makeTrack(1, cellLine(3, 0, 3, 6), 1.0, 0.8)},
      weights(0, 1, 1, 0), 1.0);
  const VelocityProfile p = planVelocityProfile(cross);
  ASSERT_TRUE(p.found);
  EXPECT_TRUE(p.haltedSteps[0].empty());
  ASSERT_FALSE(p.haltedSteps[1].empty());
  // halting one step later would put robot 1 next to robot 0 in the centre
  std::vector<std::vector<int>> later = p.haltedSteps;
  for (int& m : later[1]) ++m;
  EXPECT_TRUE(std::isinf(scheduleCost(cross.tracks(), weights(0, 1, 1, 0), 1.0, later)));
}

TEST(VelocityProfile, AnExpansionLimitStopsTheSearchWithoutAProfile) {
  const CoordinationDiagram d({makeTrack(0, cellLine(0, 0, 8, 8), std::sqrt(2.0), 0.8),
                               makeTrack(1, cellLine(8, 0, 0, 8), std::sqrt(2.0), 0.8)},
                              weights(0, 1, 1, 0), 1.0);
  const VelocityProfile full = planVelocityProfile(d);
  ASSERT_TRUE(full.found);
  EXPECT_FALSE(full.limitReached);
  ASSERT_GT(full.expansions, 2u);
  const VelocityProfile stopped = planVelocityProfile(d, d.origin(), 2);
  EXPECT_TRUE(stopped.limitReached);
  EXPECT_FALSE(stopped.found);
  EXPECT_TRUE(stopped.states.empty());
  EXPECT_LE(stopped.expansions, 2u);
  // a limit the search does not reach changes nothing
  const VelocityProfile enough = planVelocityProfile(d, d.origin(), full.expansions);
  EXPECT_TRUE(enough.found);
  EXPECT_EQ(enough.states, full.states);
  EXPECT_EQ(enough.performanceIndex, full.performanceIndex);
}

TEST(VelocityProfile, ProfileCostAddsTheMoveCostsOfAHandMadePath) {
  // two robots far apart on tracks of 2 and 3 cells; robot 1 (priority 3) halts in step 0
  const CoordinationDiagram d({makeTrack(0, cellLine(0, 0, 2, 0), 1.0, 0.8),
                               makeTrack(1, cellLine(0, 5, 3, 5), 1.0, 0.8, 3.0)},
                              weights(0.0, 1.0, 2.0, 0.5), 1.0);
  const std::vector<State> path = {d.encode({0, 0}), d.encode({1, 0}), d.encode({2, 1}),
                                   d.encode({2, 2}), d.encode({2, 3})};
  // step 0: 1 cell + idle 2 x 1 s + give-way 0.5 x 3 x 1 s; step 1: both advance, sqrt(2);
  // steps 2 and 3: robot 0 has arrived and does not count as halted
  const double expected = 1.0 + 2.0 + 1.5 + std::sqrt(2.0) + 1.0 + 1.0;
  EXPECT_DOUBLE_EQ(profileCost(d, path), expected);
  EXPECT_EQ(profileCost(d, {d.origin()}), 0.0);
  // and a path into a collision state costs infinity
  const CoordinationDiagram head(
      {makeTrack(0, cellLine(0, 0, 4, 0), 1.0, 0.8), makeTrack(1, cellLine(4, 0, 0, 0), 1.0, 0.8)},
      weights(0, 1, 1, 0), 1.0);
  EXPECT_TRUE(std::isinf(profileCost(head, waitProfile(head, 0, 0))));
}

}  // namespace
}  // namespace fleet
