// Team coordination: groups, the common time grid, and merging groups whose schedules meet.

#include "fleet/coordination/team_coordination.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "fleet/coordination/schedule_cost.hpp"
#include "support/random_tracks.hpp"

namespace fleet {
namespace {

using testing::straightLine;

CoordinationSpec unitWeights() {
  CoordinationSpec w;
  w.distance = 1.0;
  w.idle = 1.0;
  w.safetyMargin = 0.1;
  return w;
}

// every robot's position every 1/20 step on the team grid; true if no two footprints overlap
bool teamCollisionFree(const std::vector<RobotTrack>& tracks, const TeamPlan& plan) {
  std::vector<std::vector<Vec2>> at(tracks.size());
  std::size_t steps = 0;
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    const TeamGroup* g = plan.groupOf(tracks[i].robot);
    std::vector<int> halted;
    for (std::size_t k = 0; k < g->robots.size(); ++k)
      if (g->robots[k] == tracks[i].robot && k < g->profile.profile.haltedSteps.size())
        halted = g->profile.profile.haltedSteps[k];
    const TrackSamples s = sampleTrack(tracks[i], plan.stepSeconds);
    for (int k : scheduleOf(s.end(), halted)) at[i].push_back(s.places[k]);
    steps = std::max(steps, at[i].size());
  }
  const auto position = [&](std::size_t i, double u) {
    const auto m = static_cast<std::size_t>(u);
    if (m + 1 >= at[i].size()) return at[i].back();
    return Vec2(at[i][m] + (u - static_cast<double>(m)) * (at[i][m + 1] - at[i][m]));
  };
  for (std::size_t q = 0; q <= steps * 20; ++q)
    for (std::size_t i = 0; i < tracks.size(); ++i)
      for (std::size_t j = i + 1; j < tracks.size(); ++j)
        if (footprintsOverlap(position(i, q / 20.0), tracks[i].size, position(j, q / 20.0),
                              tracks[j].size, 0.1))
          return false;
  return true;
}

TEST(TeamCoordination, FarApartPairsAreCoordinatedSeparately) {
  const std::vector<RobotTrack> tracks = {
      makeTrack(0, straightLine(Vec2(0, 0), Vec2(10, 10)), 1.0, 0.8),
      makeTrack(1, straightLine(Vec2(10, 0), Vec2(0, 10)), 1.0, 0.8),
      makeTrack(2, straightLine(Vec2(100, 0), Vec2(110, 10)), 1.0, 0.8),
      makeTrack(3, straightLine(Vec2(110, 0), Vec2(100, 10)), 1.0, 0.8),
      makeTrack(4, straightLine(Vec2(50, 50), Vec2(60, 50)), 1.0, 0.8)};
  const TeamPlan plan = coordinateTeam(tracks, unitWeights());
  ASSERT_EQ(plan.groups.size(), 3u);
  EXPECT_EQ(plan.groups[0].robots, (std::vector<int>{0, 1}));
  EXPECT_EQ(plan.groups[1].robots, (std::vector<int>{2, 3}));
  EXPECT_EQ(plan.groups[2].robots, (std::vector<int>{4}));
  EXPECT_EQ(plan.groups[0].profile.method, CoordinationMethod::Exact);
  EXPECT_EQ(plan.groups[2].profile.method, CoordinationMethod::None);
  EXPECT_EQ(plan.merges, 0);
  EXPECT_TRUE(teamCollisionFree(tracks, plan));
}

TEST(TeamCoordination, StepIgnoresThePartialFirstSegment) {
  // a robot caught 0.05 cells before a waypoint: the step is its full cells' 1/speed
  const std::vector<RobotTrack> tracks = {
      makeTrack(0, {Vec2(0.95, 0), Vec2(1, 0), Vec2(2, 0), Vec2(3, 0)}, 2.0, 0.8),
      makeTrack(1, straightLine(Vec2(0, 5), Vec2(5, 5)), 1.0, 0.8)};
  EXPECT_DOUBLE_EQ(teamStep(tracks), 0.5);
  EXPECT_DOUBLE_EQ(teamStep({makeTrack(0, {Vec2(0, 0), Vec2(0.1, 0)}, 1.0, 0.8)}), 1.0);
}

TEST(TeamCoordination, GroupsWhoseSchedulesMeetAreMerged) {
  // Ada (0) and Ben (1) meet at (5, 0) at t = 5; Ben waits below Ada's row. Cleo (2) comes
  // along y = -1 from the right and passes x = 5 at t = 7: long after Ben if nobody waited,
  // but right where Ben waits if he does. So Cleo first forms a group of one, then is merged.
  const std::vector<RobotTrack> tracks = {
      makeTrack(0, straightLine(Vec2(0, 0), Vec2(10, 0)), 1.0, 0.8),
      makeTrack(1, straightLine(Vec2(5, -5), Vec2(5, 5)), 1.0, 0.8),
      makeTrack(2, straightLine(Vec2(12, -1), Vec2(0, -1)), 1.0, 0.8)};
  const std::vector<CollisionFinding> noWait = findCollisions(tracks, 0.1);
  for (const CollisionFinding& f : noWait) EXPECT_NE(f.robotB, 2);  // Cleo meets nobody
  const TeamPlan plan = coordinateTeam(tracks, unitWeights());
  EXPECT_EQ(plan.merges, 1);
  ASSERT_EQ(plan.groups.size(), 1u);
  EXPECT_EQ(plan.groups[0].robots, (std::vector<int>{0, 1, 2}));
  EXPECT_TRUE(plan.groups[0].profile.profile.found);
  EXPECT_TRUE(teamCollisionFree(tracks, plan));
}

}  // namespace
}  // namespace fleet
