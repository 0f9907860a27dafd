// The coordination diagram (coordination_diagram.cpp): index packing, axis sizes, the move
// graph and its costs, blocked moves, the focus heuristic and lazy state generation.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "fleet/coordination/coordination_diagram.hpp"
#include "fleet/planning/dstar.hpp"
#include "support/coordination_weights.hpp"
#include "support/diagram_oracle.hpp"
#include "support/random_tracks.hpp"

namespace fleet {
namespace {

using State = CoordinationDiagram::State;
using testing::bruteForceOptimum;
using testing::cellLine;
using testing::collisionFree;
using testing::randomCrossingPath;
using testing::stateCount;

using testing::weights;

TEST(CoordinationDiagram, EncodeDecodeAndAxes) {
  CoordinationDiagram d(
      {makeTrack(0, cellLine(0, 0, 5, 0), 1.0, 0.8), makeTrack(1, cellLine(0, 3, 0, 6), 2.0, 0.8)},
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
  std::vector<RobotTrack> nine(9, makeTrack(0, cellLine(0, 0, 3, 0), 1.0, 0.8));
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

TEST(CoordinationDiagram, SwappingCellsDuringAMoveIsBlocked) {
  // neither end state collides, but the robots pass through each other on the way
  const CoordinationDiagram d(
      {makeTrack(0, cellLine(0, 0, 4, 0), 1.0, 0.8), makeTrack(1, cellLine(4, 0, 0, 0), 1.0, 0.8)},
      weights(0, 1, 1, 0), 1.0);
  const State x = d.encode({1, 2});
  const State y = d.encode({2, 3});
  ASSERT_FALSE(d.isCollision(x));
  ASSERT_FALSE(d.isCollision(y));
  EXPECT_TRUE(std::isinf(d.moveCost(x, y, 3u)));
  // far apart, the same kind of move is fine
  EXPECT_FALSE(std::isinf(d.moveCost(d.encode({0, 0}), d.encode({1, 1}), 3u)));
}

TEST(CoordinationDiagram, MoveCostTermsByHand) {
  // far apart: robot 1 (priority 3) halting costs idle and give-way time, robot 0 having
  // arrived costs nothing
  const CoordinationDiagram apart({makeTrack(0, cellLine(0, 0, 2, 0), 1.0, 0.8),
                                   makeTrack(1, cellLine(0, 5, 3, 5), 1.0, 0.8, 3.0)},
                                  weights(0.0, 1.0, 2.0, 0.5), 1.0);
  EXPECT_DOUBLE_EQ(apart.moveCost(apart.encode({0, 0}), apart.encode({1, 0}), 1u), 4.5);
  EXPECT_DOUBLE_EQ(apart.moveCost(apart.encode({0, 0}), apart.encode({1, 1}), 3u), std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(apart.moveCost(apart.encode({2, 1}), apart.encode({2, 2}), 2u), 1.0);
  // crossing at (2, 0), both there at index 2: moving next to the collision state (2, 2)
  // costs the obstacle weight, far from it it does not, into it is impossible
  const CoordinationDiagram cross(
      {makeTrack(0, cellLine(0, 0, 4, 0), 1.0, 0.8), makeTrack(1, cellLine(2, -2, 2, 2), 1.0, 0.8)},
      weights(5.0, 1.0, 1.0, 0.0), 1.0);
  ASSERT_TRUE(cross.isCollision(cross.encode({2, 2})));
  EXPECT_DOUBLE_EQ(cross.moveCost(cross.encode({1, 1}), cross.encode({2, 1}), 1u), 5.0 + 1.0 + 1.0);
  EXPECT_DOUBLE_EQ(cross.moveCost(cross.encode({0, 0}), cross.encode({1, 0}), 1u), 1.0 + 1.0);
  EXPECT_TRUE(std::isinf(cross.moveCost(cross.encode({1, 1}), cross.encode({2, 2}), 3u)));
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

TEST(CoordinationDiagram, StatesAreGeneratedLazily) {
  // three 30-cell tracks through a common centre; re-coordinating near the goal corner
  // touches only a small corner of the 31^3 diagram
  const CoordinationDiagram d({makeTrack(0, cellLine(0, 15, 30, 15), 1.0, 0.8),
                               makeTrack(1, cellLine(15, 0, 15, 30), 1.0, 0.8),
                               makeTrack(2, cellLine(0, 0, 30, 30), std::sqrt(2.0), 0.8)},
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

}  // namespace
}  // namespace fleet
