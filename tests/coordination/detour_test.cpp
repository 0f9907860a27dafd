// Choosing who detours, judging a detour, and parking deadlocked robots.

#include "fleet/coordination/detour.hpp"

#include <gtest/gtest.h>

#include "support/random_tracks.hpp"

#include <cmath>
#include <vector>

namespace fleet {
namespace {

using testing::straightLine;

CoordinationSpec spec(CoordinationSpec::Strategy strategy) {
  CoordinationSpec w;
  w.strategy = strategy;
  return w;
}

// Ana and Ben head-on along one row: no profile
std::vector<RobotTrack> headOn(double anaPriority = 1.0, double benPriority = 1.0) {
  return {makeTrack(0, straightLine(Vec2(0, 0), Vec2(8, 0)), 1.0, 0.8, anaPriority),
          makeTrack(1, straightLine(Vec2(8, 0), Vec2(0, 0)), 1.0, 0.8, benPriority)};
}

TEST(ChooseDetour, TheLowerPriorityGivesWayThenTheOther) {
  const CoordinationSpec w = spec(CoordinationSpec::Strategy::Combined);
  const auto tracks = headOn();
  const TeamPlan plan = coordinateTeam(tracks, w);
  ASSERT_EQ(plan.blockedRobots(), 2);
  const auto first = chooseDetour(plan, tracks, w, {});
  ASSERT_TRUE(first);
  EXPECT_EQ(first->robot, 1);  // equal priorities: the higher id
  EXPECT_EQ(first->avoid, (std::vector<int>{0}));
  EXPECT_EQ(first->reason, "no_profile");
  const auto second = chooseDetour(plan, tracks, w, {1});
  ASSERT_TRUE(second);
  EXPECT_EQ(second->robot, 0);
  EXPECT_FALSE(chooseDetour(plan, tracks, w, {0, 1}));
  // Ana less important: she goes first
  const auto lower = headOn(0.5, 1.0);
  EXPECT_EQ(chooseDetour(coordinateTeam(lower, w), lower, w, {})->robot, 0);
}

TEST(ChooseDetour, StrategiesDecideWhatCallsForADetour) {
  // the report's crossing: a one-step wait, well inside the default wait bound
  const std::vector<RobotTrack> crossing = {
      makeTrack(0, straightLine(Vec2(0, 0), Vec2(20, 20)), 1.0, 0.8),
      makeTrack(1, straightLine(Vec2(20, 0), Vec2(0, 20)), 1.0, 0.8)};
  const CoordinationSpec combined = spec(CoordinationSpec::Strategy::Combined);
  EXPECT_FALSE(chooseDetour(coordinateTeam(crossing, combined), crossing, combined, {}));
  CoordinationSpec always = combined;
  always.waitBound = 0.0;
  const auto wait = chooseDetour(coordinateTeam(crossing, always), crossing, always, {});
  ASSERT_TRUE(wait);
  EXPECT_EQ(wait->reason, "long_wait");
  const CoordinationSpec detour = spec(CoordinationSpec::Strategy::DetourOnly);
  EXPECT_EQ(chooseDetour(coordinateTeam(crossing, detour), crossing, detour, {})->reason,
            "conflict");
  const CoordinationSpec velocity = spec(CoordinationSpec::Strategy::VelocityOnly);
  const auto blocked = headOn();
  EXPECT_FALSE(chooseDetour(coordinateTeam(blocked, velocity), blocked, velocity, {}));
}

TEST(AcceptDetour, FewerBlockedRobotsThenLowerCost) {
  const CoordinationSpec w = spec(CoordinationSpec::Strategy::Combined);
  const TeamPlan blocked = coordinateTeam(headOn(), w);
  // Ben on a parallel row two cells up: no conflict, a little longer
  const std::vector<RobotTrack> apart = {
      makeTrack(0, straightLine(Vec2(0, 0), Vec2(8, 0)), 1.0, 0.8),
      makeTrack(1, {Vec2(8, 0), Vec2(7, 1), Vec2(6, 2), Vec2(2, 2), Vec2(1, 1), Vec2(0, 0)}, 1.0,
                0.8)};
  const TeamPlan free = coordinateTeam(apart, w);
  EXPECT_EQ(free.blockedRobots(), 0);
  EXPECT_TRUE(acceptDetour(free, blocked, w));
  EXPECT_FALSE(acceptDetour(blocked, free, w));
  EXPECT_FALSE(acceptDetour(free, free, w));  // not strictly better
}

TEST(ParkDeadlocks, BlockedRobotsAreParkedAndTheRestPlannedAroundThem) {
  // Ana and Ben head-on; Cleo's path runs through Ben's start, where he is parked for good,
  // so she is blocked too (a cascade); Dan is far away and unaffected
  std::vector<RobotTrack> tracks = headOn();
  tracks.push_back(makeTrack(2, straightLine(Vec2(8, -4), Vec2(8, 4)), 1.0, 0.8));
  tracks.push_back(makeTrack(3, straightLine(Vec2(50, 0), Vec2(60, 0)), 1.0, 0.8));
  std::vector<TeamGroup> blocked;
  const TeamPlan plan =
      planWithDeadlocksParked(tracks, spec(CoordinationSpec::Strategy::Combined), blocked);
  std::vector<int> parked;
  for (const TeamGroup& g : blocked)
    for (int id : g.robots) parked.push_back(id);
  std::sort(parked.begin(), parked.end());
  parked.erase(std::unique(parked.begin(), parked.end()), parked.end());
  EXPECT_EQ(parked, (std::vector<int>{0, 1, 2}));
  ASSERT_EQ(blocked.size(), 2u);  // Ana and Ben first, then Ben (parked) and Cleo
  EXPECT_EQ(blocked[0].robots, (std::vector<int>{0, 1}));
  EXPECT_EQ(plan.blockedRobots(), 0);
  const TeamGroup* dan = plan.groupOf(3);
  ASSERT_NE(dan, nullptr);
  EXPECT_TRUE(dan->profile.profile.found);
}

TEST(ParkDeadlocks, RobotsAlreadyStillNeedNothing) {
  // two robots that overlap where they stand and go nowhere: nothing to park, the loop ends
  const std::vector<RobotTrack> tracks = {makeTrack(0, {Vec2(0, 0)}, 1.0, 0.8),
                                          makeTrack(1, {Vec2(0.5, 0)}, 1.0, 0.8)};
  std::vector<TeamGroup> blocked;
  const TeamPlan plan =
      planWithDeadlocksParked(tracks, spec(CoordinationSpec::Strategy::Combined), blocked);
  EXPECT_TRUE(blocked.empty());
  EXPECT_EQ(plan.blockedRobots(), 0);
}

}  // namespace
}  // namespace fleet
