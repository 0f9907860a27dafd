// A team in space-time (spacetime_team.cpp): the priority orders, re-ordering a robot ahead of
// the robots that blocked it, the waits-only / space-time split of a team, schedules made
// from halted steps and their cost, each against hand-built cases or an independent replay.

#include "fleet/coordination/spacetime_team.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "fleet/coordination/schedule_cost.hpp"
#include "support/coordination_weights.hpp"
#include "support/random_tracks.hpp"

namespace fleet {
namespace {

using testing::randomWalk;
using testing::straightLine;
using testing::weights;

std::shared_ptr<const CostToGo> teamModel(const Grid<std::uint8_t>& blocked, Cell goal) {
  GridPlanner planner(GridGraph(blocked, Grid<double>(), 1.0, GridWeights{}), goal);
  return planner.costToGo();
}

SpaceTimeRobot teamRobot(int id, const Grid<std::uint8_t>& blocked, Cell start, Cell goal,
                         double priority = 1.0) {
  SpaceTimeRobot r;
  r.robot = id;
  r.model = teamModel(blocked, goal);
  r.position = centreOf(start);
  r.anchor = start;
  r.priority = priority;
  return r;
}

// a corridor y = 0, x = 0..6, with a pocket (3, 1) above its middle
Grid<std::uint8_t> corridorWithPocket() {
  Grid<std::uint8_t> blocked(7, 2, 1);
  for (int x = 0; x < 7; ++x) blocked.at(x, 0) = 0;
  blocked.at(3, 1) = 0;
  return blocked;
}

// true when no two of the paths ever overlap (exact up to rounding: with no pad a plan may
// leave exactly when another robot's footprint clears, the corners touching for an instant)
bool pathsApart(const std::vector<TimedPath>& paths, double margin) {
  for (std::size_t i = 0; i < paths.size(); ++i)
    for (std::size_t j = i + 1; j < paths.size(); ++j)
      if (firstOverlap(paths[i], paths[j], margin - 1e-9) >= 0.0) return false;
  return true;
}

TEST(SpaceTimeTeam, PriorityOrderIsPriorityThenShortestCostToGoThenId) {
  const Grid<std::uint8_t> open(12, 6, 0);
  const std::vector<SpaceTimeRobot> robots = {
      teamRobot(4, open, {0, 0}, {5, 0}),       // 5 to go
      teamRobot(2, open, {0, 1}, {8, 1}, 2.0),  // the most important
      teamRobot(7, open, {0, 2}, {3, 2}),       // 3 to go
      teamRobot(1, open, {0, 3}, {5, 3})};      // 5 to go, lower id than robot 4
  EXPECT_EQ(priorityOrder(robots), (std::vector<int>{1, 2, 3, 0}));
  EXPECT_EQ(shuffledOrder(robots, 0), priorityOrder(robots));
}

TEST(SpaceTimeTeam, ShuffledOrdersStretchCostsByLessThanAHalf) {
  const Grid<std::uint8_t> open(12, 8, 0);
  // robot 0 first by priority; 1 (4 to go) and 2 (3 + sqrt 2) nearly tie; 3 (7) is just over
  // 1.5 times as far as either
  const std::vector<SpaceTimeRobot> robots = {
      teamRobot(0, open, {0, 0}, {9, 0}, 3.0), teamRobot(1, open, {0, 1}, {4, 1}),
      teamRobot(2, open, {0, 2}, {4, 3}), teamRobot(3, open, {0, 3}, {7, 3})};
  int differ = 0;
  for (unsigned seed = 1; seed <= 40; ++seed) {
    const std::vector<int> order = shuffledOrder(robots, seed);
    EXPECT_EQ(order, shuffledOrder(robots, seed));  // deterministic
    std::vector<int> sorted = order;
    std::sort(sorted.begin(), sorted.end());
    ASSERT_EQ(sorted, (std::vector<int>{0, 1, 2, 3}));
    EXPECT_EQ(order.front(), 0);  // priority is never shuffled
    EXPECT_EQ(order.back(), 3);   // 7 > 1.5 x 4.41: never ahead of 1 or 2
    differ += order != priorityOrder(robots) ? 1 : 0;
  }
  EXPECT_GT(differ, 3);   // 1 and 2 swap for some seeds
  EXPECT_LT(differ, 37);  // and not for others
}

TEST(SpaceTimeTeam, ARobotThatFindsNoPlanGoesAheadOfTheRobotThatBlockedIt) {
  // robot 10 steps down from the pocket onto its goal in the corridor; robot 20 runs the
  // corridor's length: with 10 first, 10 parks in 20's way
  const Grid<std::uint8_t> blocked = corridorWithPocket();
  const std::vector<SpaceTimeRobot> robots = {teamRobot(10, blocked, {3, 1}, {3, 0}),
                                              teamRobot(20, blocked, {0, 0}, {6, 0})};
  SpaceTimeTeamOptions options;
  options.startTime = 1.5;
  const SpaceTimeTeamPlan plan = planTeamSpaceTime(robots, {}, {0, 1}, 7, 2, options);
  ASSERT_TRUE(plan.found) << plan.reason;
  EXPECT_EQ(plan.ordersTried, 2);
  EXPECT_EQ(plan.order, (std::vector<int>{20, 10}));
  EXPECT_EQ(plan.failedRobot, 20);  // in the first order
  EXPECT_TRUE(plan.reason.empty());
  ASSERT_EQ(plan.paths.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(plan.paths[k].robot, robots[k].robot);  // input order
    EXPECT_EQ(plan.paths[k].points.front().time, 1.5);
    EXPECT_EQ(plan.paths[k].points.front().position, robots[k].position);
  }
  EXPECT_EQ(plan.paths[0].points.back().position, Vec2(3, 0));
  EXPECT_EQ(plan.paths[1].points.back().position, Vec2(6, 0));
  EXPECT_GT(plan.paths[0].haltedSeconds(), 0.0);  // 10 waits in the pocket
  EXPECT_TRUE(pathsApart(plan.paths, options.margin));
  // with one order allowed the first failure is final
  options.maxOrders = 1;
  const SpaceTimeTeamPlan once = planTeamSpaceTime(robots, {}, {0, 1}, 7, 2, options);
  EXPECT_FALSE(once.found);
  EXPECT_EQ(once.ordersTried, 1);
  EXPECT_EQ(once.failedRobot, 20);
  EXPECT_EQ(once.reason,
            "no priority order of the 1 tried (max_orders) gave every robot a space-time plan");
}

TEST(SpaceTimeTeam, ARobotThatFailsFirstInTheOrderEndsTheSearch) {
  // a fixed schedule parks for good in the corridor: robot 20 can never get by
  const Grid<std::uint8_t> blocked = corridorWithPocket();
  TimedPath parked;
  parked.robot = 5;
  parked.points = {{Vec2(4, 0), 0.0}};
  const std::vector<SpaceTimeRobot> robots = {teamRobot(20, blocked, {0, 0}, {6, 0}),
                                              teamRobot(10, blocked, {3, 1}, {2, 0})};
  const SpaceTimeTeamPlan plan =
      planTeamSpaceTime(robots, {parked}, {0, 1}, 7, 2, SpaceTimeTeamOptions{});
  EXPECT_FALSE(plan.found);
  EXPECT_EQ(plan.ordersTried, 1);
  EXPECT_EQ(plan.failedRobot, 20);
  EXPECT_EQ(plan.reason,
            "a robot finds no space-time plan even ahead of the robots that blocked it");
  EXPECT_TRUE(plan.paths.empty());
  // without the parked robot the same team is planned, clear of the fixed schedules
  const SpaceTimeTeamPlan free = planTeamSpaceTime(robots, {}, {0, 1}, 7, 2, {});
  ASSERT_TRUE(free.found);
  EXPECT_TRUE(pathsApart(free.paths, 0.1));
}

TEST(SpaceTimeTeam, TimedPathOfWalksTheTrackAndHaltsInTheListedSteps) {
  std::mt19937 rng(606);
  for (int trial = 0; trial < 60; ++trial) {
    const double speed = trial % 3 == 0 ? 0.5 : (trial % 3 == 1 ? 1.0 : 1.3);
    const double dt = trial % 2 == 0 ? 1.0 : 0.5;
    const RobotTrack track =
        makeTrack(trial, randomWalk(rng, Vec2(3, 3), 2 + static_cast<int>(rng() % 5)), speed, 0.8);
    std::vector<int> halts;
    for (int m = 0; m < 14; ++m)
      if (rng() % 3 == 0) halts.push_back(m);
    const double start = 2.0;
    const TimedPath path = timedPathOf(track, halts, start, dt);
    EXPECT_EQ(path.robot, track.robot);
    // the replay: step m runs from index[m] to index[m + 1] at the track's speed
    const std::vector<int> index = scheduleOf(stepsToArrive(track, dt), halts);
    const auto walked = [&](int k) { return std::min(k * speed * dt, track.length()); };
    int haltedStepCount = 0;
    for (std::size_t m = 0; m + 1 < index.size(); ++m) haltedStepCount += index[m] == index[m + 1];
    const std::size_t last = index.size() - 2;  // the arrival step
    const double arrival = start + static_cast<double>(last) * dt +
                           (walked(index[last + 1]) - walked(index[last])) / speed;
    EXPECT_NEAR(path.endTime(), arrival, 1e-9) << "trial " << trial;
    EXPECT_NEAR(path.length(), track.length(), 1e-9) << "trial " << trial;
    EXPECT_NEAR(path.haltedSeconds(), haltedStepCount * dt, 1e-9) << "trial " << trial;
    for (double t = start - 1.0; t < arrival + 1.0; t += 0.05) {
      Vec2 expected = track.at(0.0);
      if (t >= arrival) {
        expected = track.at(track.length());
      } else if (t > start) {
        const auto m = std::min(static_cast<std::size_t>((t - start) / dt), last);
        const double sa = walked(index[m]);
        const double sb = walked(index[m + 1]);
        const double tm = start + static_cast<double>(m) * dt;
        expected = track.at(std::min(sa + speed * (t - tm), sb));
      }
      EXPECT_LT((path.at(t) - expected).norm(), 1e-9) << "trial " << trial << " t " << t;
    }
  }
  // a track of one point stays put
  const TimedPath still = timedPathOf(makeTrack(1, {Vec2(2, 2)}, 1.0, 0.8), {0, 1}, 3.0, 1.0);
  ASSERT_EQ(still.points.size(), 1u);
  EXPECT_EQ(still.points[0].position, Vec2(2, 2));
  EXPECT_EQ(still.points[0].time, 3.0);
}

TEST(SpaceTimeTeam, ScheduleCostOfWeighsLengthAndHaltedSecondsByPriority) {
  TimedPath a;
  a.points = {{Vec2(0, 0), 0.0}, {Vec2(3, 0), 3.0}, {Vec2(3, 0), 5.0}, {Vec2(3, 4), 9.0}};
  TimedPath b;
  b.points = {{Vec2(0, 0), 0.0}, {Vec2(0, 0), 1.0}, {Vec2(1, 0), 2.0}};
  const CoordinationSpec w = weights(0.0, 2.0, 1.0, 0.5);
  // a: 7 cells, 2 s halted at priority 3; b: 1 cell, 1 s halted at the default priority 1
  EXPECT_DOUBLE_EQ(scheduleCostOf({a}, {3.0}, w), 2.0 * 7 + (1.0 + 0.5 * 3.0) * 2);
  EXPECT_DOUBLE_EQ(scheduleCostOf({a, b}, {3.0}, w),
                   2.0 * 7 + (1.0 + 0.5 * 3.0) * 2 + 2.0 * 1 + (1.0 + 0.5) * 1);
  EXPECT_EQ(scheduleCostOf({}, {}, w), 0.0);
  // for a robot alone it is the diagram's J of the same halts
  std::mt19937 rng(17);
  for (int trial = 0; trial < 20; ++trial) {
    const RobotTrack track =
        makeTrack(0, randomWalk(rng, Vec2(4, 4), 3 + trial % 4), 1.0, 0.8, 1.0 + trial % 3);
    std::vector<int> halts;
    for (int m = 0; m < 8; ++m)
      if (rng() % 3 == 0) halts.push_back(m);
    const double expected = scheduleCost({track}, w, 1.0, {halts});
    EXPECT_NEAR(scheduleCostOf({timedPathOf(track, halts, 0.0, 1.0)}, {track.priority}, w),
                expected, 1e-9)
        << "trial " << trial;
  }
}

TEST(SpaceTimeTeam, SplitTeamSendsTheGroupsWaitingCannotSettleWell) {
  // 0 and 1 cross in the middle of 20-cell tracks (waits stretch the group by 10 %); 2 and 3
  // meet head-on (no waits-only profile); 4 and 5 cross 2 cells from their starts on 4-cell
  // tracks (waits stretch the group by 50 %); 6 is alone
  const std::vector<RobotTrack> tracks = {
      makeTrack(0, straightLine(Vec2(0, 10), Vec2(20, 10)), 1.0, 0.8),
      makeTrack(1, straightLine(Vec2(10, 0), Vec2(10, 20)), 1.0, 0.8),
      makeTrack(2, straightLine(Vec2(40, 0), Vec2(46, 0)), 1.0, 0.8),
      makeTrack(3, straightLine(Vec2(46, 0), Vec2(40, 0)), 1.0, 0.8),
      makeTrack(4, straightLine(Vec2(60, 2), Vec2(64, 2)), 1.0, 0.8),
      makeTrack(5, straightLine(Vec2(62, 0), Vec2(62, 4)), 1.0, 0.8),
      makeTrack(6, straightLine(Vec2(80, 0), Vec2(85, 0)), 1.0, 0.8)};
  CoordinationSpec w = weights(0, 1, 1, 0);
  const TeamSplit combined = splitTeam(tracks, w, {});
  EXPECT_EQ(combined.spacetime, (std::vector<int>{2, 3, 4, 5}));
  EXPECT_FALSE(combined.diagramFound);  // 2 and 3 have no waits-only profile
  // the split's own facts, read off the team plan it returns
  const TeamGroup* cross = combined.diagram.groupOf(0);
  const TeamGroup* late = combined.diagram.groupOf(4);
  ASSERT_NE(cross, nullptr);
  ASSERT_NE(late, nullptr);
  EXPECT_LE(cross->steps - cross->freeSteps, w.waitBound * cross->freeSteps);
  EXPECT_GT(late->steps - late->freeSteps, w.waitBound * late->freeSteps);
  // immovable robots are never planned
  EXPECT_EQ(splitTeam(tracks, w, {3, 5}).spacetime, (std::vector<int>{2, 4}));
  // a generous wait bound keeps 4 and 5 waiting
  w.waitBound = 1.0;
  EXPECT_EQ(splitTeam(tracks, w, {}).spacetime, (std::vector<int>{2, 3}));
  w.strategy = CoordinationSpec::Strategy::DetourOnly;
  const TeamSplit detour = splitTeam(tracks, w, {});
  EXPECT_EQ(detour.spacetime, (std::vector<int>{0, 1, 2, 3, 4, 5}));
  EXPECT_FALSE(detour.diagramFound);
  w.strategy = CoordinationSpec::Strategy::VelocityOnly;
  const TeamSplit velocity = splitTeam(tracks, w, {});
  EXPECT_TRUE(velocity.spacetime.empty());
  EXPECT_TRUE(velocity.diagramFound);
  // a team whose groups all have profiles, split by detour: diagramFound stays true
  w.strategy = CoordinationSpec::Strategy::DetourOnly;
  const std::vector<RobotTrack> settled(tracks.begin(), tracks.begin() + 2);
  const TeamSplit both = splitTeam(settled, w, {});
  EXPECT_EQ(both.spacetime, (std::vector<int>{0, 1}));
  EXPECT_TRUE(both.diagramFound);
}

}  // namespace
}  // namespace fleet
