// A joint schedule given as halted steps (schedule_cost.cpp): each robot's index per step,
// and J move by move, checked against the coordination diagram's own path cost, hand-computed
// sums and a blocked move.

#include "fleet/coordination/schedule_cost.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <vector>

#include "fleet/coordination/coordination_diagram.hpp"
#include "support/coordination_weights.hpp"
#include "support/diagram_oracle.hpp"
#include "support/random_tracks.hpp"

namespace fleet {
namespace {

using testing::cellLine;
using testing::randomCrossingPath;
using testing::weights;

// random strictly increasing halted steps in [0, 12)
std::vector<int> randomHalts(std::mt19937& rng) {
  std::vector<int> halts;
  for (int m = 0; m < 12; ++m)
    if (rng() % 4 == 0) halts.push_back(m);
  return halts;
}

TEST(ScheduleCost, IndexAdvancesUnlessHalted) {
  EXPECT_EQ(scheduleOf(3, {}), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(scheduleOf(3, {0, 2, 3}), (std::vector<int>{0, 0, 1, 1, 1, 2, 3}));
  EXPECT_EQ(scheduleOf(0, {}), (std::vector<int>{0}));
}

TEST(ScheduleCost, CostEqualsTheDiagramsProfileCost) {
  std::mt19937 rng(5);
  int compared = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int dims = 2 + trial % 2;
    std::vector<RobotTrack> tracks;
    for (int i = 0; i < dims; ++i)
      tracks.push_back(makeTrack(i, randomCrossingPath(rng, Vec2(4, 4)), 1.0, 0.8, 1.0 + i));
    const CoordinationSpec w = weights(trial % 2 == 0 ? 0.5 : 0.0, 1.0, 1.0, 0.25);
    const CoordinationDiagram d(tracks, w, 1.0);
    const VelocityProfile p = planVelocityProfile(d);
    if (!p.found) continue;
    EXPECT_DOUBLE_EQ(scheduleCost(tracks, w, 1.0, p.haltedSteps), p.performanceIndex)
        << "trial " << trial;
    ++compared;
  }
  EXPECT_GT(compared, 15);
}

TEST(ScheduleCost, ScheduleOfMatchesAStepByStepReplay) {
  // halts at or after the arrival step are ignored
  EXPECT_EQ(scheduleOf(2, {2, 5}), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(scheduleOf(2, {1, 2}), (std::vector<int>{0, 1, 1, 1, 2}));
  std::mt19937 rng(31);
  for (int trial = 0; trial < 200; ++trial) {
    const int end = static_cast<int>(rng() % 9);
    const std::vector<int> halts = randomHalts(rng);
    const std::set<int> halting(halts.begin(), halts.end());
    std::vector<int> expected{0};
    for (int step = 0; expected.back() < end; ++step)
      expected.push_back(expected.back() + (halting.count(step) != 0 ? 0 : 1));
    EXPECT_EQ(scheduleOf(end, halts), expected) << "trial " << trial;
  }
}

TEST(ScheduleCost, AddsTheMoveCostsOfAHandMadeSchedule) {
  // two robots far apart on tracks of 2 and 3 cells; robot 1 (priority 3) halts in step 0:
  // step 0 costs 1 cell + idle 2 x 1 s + give-way 0.5 x 3 x 1 s, step 1 sqrt(2) (both
  // advance), steps 2 and 3 one cell each (robot 0 has arrived and does not count as halted)
  const std::vector<RobotTrack> tracks = {makeTrack(0, cellLine(0, 0, 2, 0), 1.0, 0.8),
                                          makeTrack(1, cellLine(0, 5, 3, 5), 1.0, 0.8, 3.0)};
  EXPECT_DOUBLE_EQ(scheduleCost(tracks, weights(0.0, 1.0, 2.0, 0.5), 1.0, {{}, {0}}),
                   1.0 + 2.0 + 1.5 + std::sqrt(2.0) + 1.0 + 1.0);
  // nobody halting: sqrt(2) twice, then robot 1's last cell
  EXPECT_DOUBLE_EQ(scheduleCost(tracks, weights(0.0, 1.0, 2.0, 0.5), 1.0, {{}, {}}),
                   2.0 * std::sqrt(2.0) + 1.0);
  // one robot alone walks its length whatever the step
  const std::vector<RobotTrack> alone = {makeTrack(4, cellLine(0, 0, 5, 0), 1.0, 0.8)};
  EXPECT_NEAR(scheduleCost(alone, weights(0.0, 1.0, 1.0, 0.0), 0.5, {{}}), 5.0, 1e-12);
  // a halt of 0.5 s at idle weight 1
  EXPECT_NEAR(scheduleCost(alone, weights(0.0, 1.0, 1.0, 0.0), 0.5, {{3}}), 5.5, 1e-12);
}

TEST(ScheduleCost, AgreesBitForBitWithTheDiagramsCostOfAnySchedule) {
  // random (not optimal) schedules, some colliding: the same J as the diagram's path cost
  std::mt19937 rng(77);
  int finite = 0;
  int infinite = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const int dims = 2 + trial % 2;
    std::vector<RobotTrack> tracks;
    std::vector<std::vector<int>> halted;
    for (int i = 0; i < dims; ++i) {
      tracks.push_back(
          makeTrack(i, randomCrossingPath(rng, Vec2(4, 4)), 0.7 + 0.3 * i, 0.8, 1.0 + i));
      halted.push_back(randomHalts(rng));
    }
    const CoordinationSpec w = weights(trial % 3 == 0 ? 0.5 : 0.0, 1.0, 1.5, 0.25);
    const double dt = trial % 4 == 0 ? 0.5 : 1.0;
    const CoordinationDiagram d(tracks, w, dt);
    if (trial % 2 == 0) {
      // a collision-free schedule with a few late extra halts
      const VelocityProfile p = planVelocityProfile(d);
      if (p.found) {
        halted = p.haltedSteps;
        for (std::vector<int>& h : halted)
          if (rng() % 2 == 0 && (h.empty() || h.back() < 20)) h.push_back(20);
      }
    }
    std::vector<std::vector<int>> axes;
    std::size_t steps = 0;
    for (int i = 0; i < dims; ++i) {
      axes.push_back(scheduleOf(d.axisEnd(i), halted[i]));
      steps = std::max(steps, axes.back().size() - 1);
    }
    std::vector<CoordinationDiagram::State> states;
    for (std::size_t m = 0; m <= steps; ++m) {
      std::vector<int> index;
      for (const std::vector<int>& a : axes) index.push_back(a[std::min(m, a.size() - 1)]);
      states.push_back(d.encode(index));
    }
    const double expected = profileCost(d, states);
    const double cost = scheduleCost(tracks, w, dt, halted);
    if (std::isinf(expected)) {
      EXPECT_TRUE(std::isinf(cost)) << "trial " << trial;
      ++infinite;
    } else {
      EXPECT_EQ(cost, expected) << "trial " << trial;
      ++finite;
    }
  }
  EXPECT_GT(finite, 20);
  EXPECT_GT(infinite, 20);
}

TEST(ScheduleCost, RobotsThatMeetOnlyBetweenStepsMakeItInfinite) {
  // small robots passing each other: at every step they are half a cell apart or more, but
  // during the second step they cross
  const std::vector<RobotTrack> tracks = {makeTrack(0, {Vec2(0, 0), Vec2(4, 0)}, 1.0, 0.3),
                                          makeTrack(1, {Vec2(3.5, 0), Vec2(-0.5, 0)}, 1.0, 0.3)};
  const CoordinationSpec w = weights(0, 1, 1, 0);
  for (int m = 0; m <= 4; ++m)
    ASSERT_FALSE(footprintsOverlap(tracks[0].at(m), 0.3, tracks[1].at(m), 0.3, w.safetyMargin));
  EXPECT_TRUE(std::isinf(scheduleCost(tracks, w, 1.0, {{}, {}})));
  // the same pass one lane apart is fine
  const std::vector<RobotTrack> apart = {makeTrack(0, {Vec2(0, 0), Vec2(4, 0)}, 1.0, 0.3),
                                         makeTrack(1, {Vec2(4, 1), Vec2(0, 1)}, 1.0, 0.3)};
  EXPECT_TRUE(std::isfinite(scheduleCost(apart, w, 1.0, {{}, {}})));
}

}  // namespace
}  // namespace fleet
