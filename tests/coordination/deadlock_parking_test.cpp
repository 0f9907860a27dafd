// Parking deadlocked robots: the waits-only team plan around robots that cannot go on.

#include "fleet/coordination/team_coordination.hpp"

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
