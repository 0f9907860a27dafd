#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <stdexcept>
#include <vector>

#include "fleet/coordination/coordination_diagram.hpp"
#include "fleet/planning/dstar.hpp"
#include "support/coordination_weights.hpp"
#include "support/random_tracks.hpp"

namespace fleet {
namespace {

using State = CoordinationDiagram::State;
using testing::randomCrossingPath;

using testing::weights;

// waypoints on every cell of the straight (or diagonal) segment a -> b
std::vector<Vec2> line(int ax, int ay, int bx, int by) {
  std::vector<Vec2> pts;
  const int n = std::max(std::abs(bx - ax), std::abs(by - ay));
  const int sx = (bx > ax) - (bx < ax);
  const int sy = (by > ay) - (by < ay);
  for (int k = 0; k <= n; ++k) pts.emplace_back(ax + k * sx, ay + k * sy);
  return pts;
}

std::size_t stateCount(const CoordinationDiagram& d) {
  std::size_t n = 1;
  for (int i = 0; i < d.dimensions(); ++i) n *= static_cast<std::size_t>(d.axisEnd(i) + 1);
  return n;
}

// exact optimum by dynamic programming over every state (successors have larger ids)
double bruteForceOptimum(const CoordinationDiagram& d, State from) {
  const std::size_t n = stateCount(d);
  std::vector<double> best(n, CoordinationDiagram::kInfinity);
  best[d.goal()] = 0.0;
  for (std::size_t s = n; s-- > 0;) {
    d.forEachSuccessor(static_cast<State>(s),
                       [&](State y, double c) { best[s] = std::min(best[s], best[y] + c); });
  }
  return best[from];
}

// robot `waiter` waits `k` steps at its start, everyone else goes at once (k = 0: all go)
std::vector<State> waitProfile(const CoordinationDiagram& d, int waiter, int k) {
  std::vector<State> states;
  for (int m = 0;; ++m) {
    std::vector<int> idx(static_cast<std::size_t>(d.dimensions()));
    bool done = true;
    for (int i = 0; i < d.dimensions(); ++i) {
      const int walked = i == waiter ? std::max(0, m - k) : m;
      idx[i] = std::min(walked, d.axisEnd(i));
      done = done && idx[i] == d.axisEnd(i);
    }
    const State s = d.encode(idx);
    if (states.empty() || states.back() != s) states.push_back(s);
    if (done) return states;
  }
}

bool collisionFree(const CoordinationDiagram& d, const std::vector<State>& states) {
  return std::none_of(states.begin(), states.end(), [&](State s) { return d.isCollision(s); });
}

TEST(CoordinationDiagram, EncodeDecodeAndAxes) {
  CoordinationDiagram d(
      {makeTrack(0, line(0, 0, 5, 0), 1.0, 0.8), makeTrack(1, line(0, 3, 0, 6), 2.0, 0.8)},
      weights(0, 1, 1, 0), 0.5);
  EXPECT_EQ(d.axisEnd(0), 10);  // 5 cells at 0.5 cells/step
  EXPECT_EQ(d.axisEnd(1), 3);   // 3 cells at 1 cell/step
  EXPECT_EQ(d.decode(d.encode({7, 2})), (std::vector<int>{7, 2}));
  EXPECT_EQ(d.decode(d.goal()), (std::vector<int>{10, 3}));
  EXPECT_EQ(d.positionOf(d.encode({3, 1}), 0), Vec2(1.5, 0));
  EXPECT_EQ(d.positionOf(d.encode({3, 1}), 1), Vec2(0, 4));
  EXPECT_THROW(d.encode({11, 0}), std::invalid_argument);
}

TEST(CoordinationDiagram, RejectsMoreThanEightRobotsAndHugeProducts) {
  std::vector<RobotTrack> nine(9, makeTrack(0, line(0, 0, 3, 0), 1.0, 0.8));
  EXPECT_THROW(CoordinationDiagram(nine, weights(0, 1, 1, 0), 1.0), std::invalid_argument);
  // 8 robots with 2^20 indices each: 2^160 states
  std::vector<RobotTrack> huge(8, makeTrack(0, {Vec2(0, 0), Vec2(1 << 20, 0)}, 1.0, 0.8));
  EXPECT_THROW(CoordinationDiagram(huge, weights(0, 1, 1, 0), 1.0), std::invalid_argument);
}

TEST(CoordinationDiagram, SuccessorAndPredecessorCostsAgree) {
  std::mt19937 rng(7);
  for (int dims = 2; dims <= 3; ++dims) {
    for (int trial = 0; trial < 5; ++trial) {
      std::vector<RobotTrack> tracks;
      for (int i = 0; i < dims; ++i) {
        RobotTrack t =
            makeTrack(i, randomCrossingPath(rng, Vec2(4, 4)), 1.0 + 0.3 * i, 0.8, 1.0 + i);
        tracks.push_back(t);
      }
      const CoordinationDiagram d(tracks, weights(2.0, 1.0, 1.0, 0.5), 0.7);
      const std::size_t n = stateCount(d);
      std::size_t arcs = 0;
      for (State x = 0; x < n; ++x) {
        d.forEachSuccessor(x, [&](State y, double c) {
          ++arcs;
          int matches = 0;
          d.forEachPredecessor(y, [&](State z, double cz) {
            if (z != x) return;
            ++matches;
            if (std::isinf(c)) {
              EXPECT_TRUE(std::isinf(cz));
            } else {
              EXPECT_EQ(c, cz);
            }
          });
          EXPECT_EQ(matches, 1) << "arc " << x << " -> " << y;
        });
        // and every predecessor arc is a successor arc
        d.forEachPredecessor(x, [&](State z, double) {
          int matches = 0;
          d.forEachSuccessor(z, [&](State y, double) { matches += y == x; });
          EXPECT_EQ(matches, 1);
        });
      }
      EXPECT_GT(arcs, n);
    }
  }
}

TEST(CoordinationDiagram, ReportCrossingOneRobotHaltsAboutOneStepBeforeTheCentre) {
  const double v = std::sqrt(2.0);
  const CoordinationDiagram d(
      {makeTrack(0, line(0, 0, 20, 20), v, 0.8), makeTrack(1, line(20, 0, 0, 20), v, 0.8)},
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

TEST(CoordinationDiagram, SwappingCellsDuringAMoveIsBlocked) {
  // neither end state collides, but the robots pass through each other on the way
  const CoordinationDiagram d(
      {makeTrack(0, line(0, 0, 4, 0), 1.0, 0.8), makeTrack(1, line(4, 0, 0, 0), 1.0, 0.8)},
      weights(0, 1, 1, 0), 1.0);
  const State x = d.encode({1, 2});
  const State y = d.encode({2, 3});
  ASSERT_FALSE(d.isCollision(x));
  ASSERT_FALSE(d.isCollision(y));
  EXPECT_TRUE(std::isinf(d.moveCost(x, y, 3u)));
  // far apart, the same kind of move is fine
  EXPECT_FALSE(std::isinf(d.moveCost(d.encode({0, 0}), d.encode({1, 1}), 3u)));
}

TEST(CoordinationDiagram, NoConflictMeansNobodyHalts) {
  // B's track is shorter: once it has arrived it does not count as halted
  const CoordinationDiagram d(
      {makeTrack(0, line(0, 0, 10, 0), 1.0, 0.8), makeTrack(1, line(0, 5, 5, 5), 1.0, 0.8)},
      weights(3, 1, 1, 1), 1.0);
  const VelocityProfile p = planVelocityProfile(d);
  ASSERT_TRUE(p.found);
  EXPECT_TRUE(p.haltedSteps[0].empty());
  EXPECT_TRUE(p.haltedSteps[1].empty());
  EXPECT_EQ(p.states.size(), 11u);
  EXPECT_NEAR(p.performanceIndex, 5 * std::sqrt(2.0) + 5.0, 1e-12);
  EXPECT_EQ(p.performanceIndex, profileCost(d, p.states));
}

TEST(CoordinationDiagram, ExactSearchBeatsSimpleBaselines) {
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

TEST(CoordinationDiagram, FocusIsAConsistentLowerBound) {
  std::mt19937 rng(77);
  int arcs = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const int dims = 2 + trial % 2;
    std::vector<RobotTrack> tracks;
    for (int i = 0; i < dims; ++i)
      tracks.push_back(makeTrack(i, randomCrossingPath(rng, Vec2(4, 4)), 1.0, 0.8, 1.0 + i));
    const CoordinationDiagram d(tracks, weights(0.5, 1.0, 1.0, 0.25), 1.0);
    const State robot = static_cast<State>(rng() % stateCount(d));
    EXPECT_EQ(d.focus(robot, robot), 0.0);
    for (State x = 0; x < stateCount(d); ++x) {
      const std::vector<int> a = d.decode(robot);
      const std::vector<int> b = d.decode(x);
      bool ahead = true;
      for (int i = 0; i < dims; ++i) ahead = ahead && b[i] >= a[i];
      EXPECT_EQ(std::isinf(d.focus(robot, x)), !ahead);
      // consistency on every finite arc x -> y (with focus(robot, robot) = 0 it implies a
      // lower bound on the cost of every path from the robot)
      d.forEachSuccessor(x, [&](State y, double c) {
        if (std::isinf(c) || !ahead) return;
        EXPECT_LE(d.focus(robot, y), d.focus(robot, x) + c + 1e-12);
        ++arcs;
      });
    }
    // and the focussed search from that state still finds the brute-force optimum
    const VelocityProfile p = planVelocityProfile(d, robot);
    const double optimum = bruteForceOptimum(d, robot);
    ASSERT_EQ(p.found, !std::isinf(optimum)) << "trial " << trial;
    if (p.found) {
      EXPECT_NEAR(p.performanceIndex, optimum, 1e-9) << "trial " << trial;
    }
  }
  EXPECT_GT(arcs, 1000);
}

TEST(CoordinationDiagram, FourRobotSearchTouchesASmallPartOfTheProduct) {
  // four 30-cell tracks through one centre: ~920,000 states in the product
  std::vector<RobotTrack> tracks;
  const double pi = std::acos(-1.0);
  for (int i = 0; i < 4; ++i) {
    const Vec2 dir(std::cos(pi * i / 4), std::sin(pi * i / 4));
    std::vector<Vec2> pts;
    for (int k = 0; k <= 30; ++k) pts.push_back(dir * (k - 15.0));
    tracks.push_back(makeTrack(i, pts, 1.0, 0.8));
  }
  const CoordinationDiagram d(tracks, weights(0, 1, 1, 0), 1.0);
  DStar<CoordinationDiagram, HashStore<State>> dstar(d, 0);
  const State goals[] = {d.goal()};
  dstar.reset(goals);
  ASSERT_EQ(dstar.computePath(0), PlanStatus::Found);
  EXPECT_LT(dstar.store().touched(), stateCount(d) / 10);
  EXPECT_TRUE(planVelocityProfile(d).found);
}

TEST(CoordinationDiagram, HeadOnInACorridorHasNoProfile) {
  const CoordinationDiagram d(
      {makeTrack(0, line(0, 0, 4, 0), 1.0, 0.8), makeTrack(1, line(4, 0, 0, 0), 1.0, 0.8)},
      weights(1, 1, 1, 1), 1.0);
  const auto t0 = std::chrono::steady_clock::now();
  const VelocityProfile p = planVelocityProfile(d);
  const auto elapsed = std::chrono::steady_clock::now() - t0;
  EXPECT_FALSE(p.found);
  EXPECT_TRUE(p.states.empty());
  EXPECT_LT(elapsed, std::chrono::milliseconds(50));
}

TEST(CoordinationDiagram, StatesAreGeneratedLazily) {
  // three 30-cell tracks through a common centre; re-coordinating near the goal corner
  // touches only a small corner of the 31^3 diagram
  const CoordinationDiagram d(
      {makeTrack(0, line(0, 15, 30, 15), 1.0, 0.8), makeTrack(1, line(15, 0, 15, 30), 1.0, 0.8),
       makeTrack(2, line(0, 0, 30, 30), std::sqrt(2.0), 0.8)},
      weights(0, 1, 1, 0), 1.0);
  ASSERT_EQ(stateCount(d), 31u * 31u * 31u);
  DStar<CoordinationDiagram, HashStore<State>> dstar(d, 0);
  const State goals[] = {d.goal()};
  dstar.reset(goals);
  const State from = d.encode({24, 25, 26});
  ASSERT_EQ(dstar.computePath(from), PlanStatus::Found);
  EXPECT_LT(dstar.store().touched() * 20, stateCount(d));
  // and the full search from the origin still finds the crossing schedule
  const VelocityProfile p = planVelocityProfile(d);
  ASSERT_TRUE(p.found);
  EXPECT_TRUE(collisionFree(d, p.states));
}

// timings for the performance targets (run with --gtest_also_run_disabled_tests)
TEST(CoordinationDiagram, DISABLED_Timings) {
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

}  // namespace
}  // namespace fleet
