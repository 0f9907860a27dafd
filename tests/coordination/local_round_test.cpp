// The scope of a coordination round after repairs: the touched groups, grown by every group
// whose kept schedule the new plan meets; far groups are never planned.

#include "fleet/coordination/local_round.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "support/random_tracks.hpp"

namespace fleet {
namespace {

using testing::straightLine;

CoordinationSpec weights() {
  CoordinationSpec w;
  w.distance = 1.0;
  w.idle = 1.0;
  w.safetyMargin = 0.1;
  w.strategy = CoordinationSpec::Strategy::Combined;
  return w;
}

RobotTrack line(int robot, Vec2 a, Vec2 b) {
  return makeTrack(robot, straightLine(a, b), 1.0, 0.8);
}

// the schedule of walking a track at its speed from t = 0 without halts
TimedPath walking(const RobotTrack& t) {
  return timedPathOf(t, {}, 0.0, 1.0);
}

KeptRobot kept(const RobotTrack& t, std::vector<int> group, bool touched) {
  return {walking(t), std::move(group), touched, true};
}

TEST(LocalRound, NobodyTouchedPlansNobody) {
  const std::vector<RobotTrack> tracks{line(0, {0, 0}, {10, 0}), line(1, {0, 5}, {10, 5})};
  const LocalRound round = planLocalRound(
      tracks, {kept(tracks[0], {0}, false), kept(tracks[1], {1}, false)}, weights(), 0.0);
  EXPECT_TRUE(round.robots.empty());
  EXPECT_FALSE(round.everyone);
}

TEST(LocalRound, ARepairReplansItsGroupAndLeavesAFarGroupAlone) {
  // 0 and 1 cross at (5, 5); 2 and 3 cross at (45, 5), forty cells away; 0 repaired
  const std::vector<RobotTrack> tracks{line(0, {0, 0}, {10, 10}), line(1, {10, 0}, {0, 10}),
                                       line(2, {40, 0}, {50, 10}), line(3, {50, 0}, {40, 10})};
  const LocalRound round =
      planLocalRound(tracks,
                     {kept(tracks[0], {0, 1}, true), kept(tracks[1], {0, 1}, false),
                      kept(tracks[2], {2, 3}, false), kept(tracks[3], {2, 3}, false)},
                     weights(), 0.0);
  EXPECT_EQ(round.robots, (std::vector<int>{0, 1}));
  EXPECT_FALSE(round.everyone);
  EXPECT_EQ(round.grown, 0);
  ASSERT_EQ(round.tracks->size(), 2u);
  EXPECT_EQ((*round.tracks)[1].robot, 1);
  // the far pair keeps its schedules, in input order
  ASSERT_EQ(round.kept.size(), 2u);
  EXPECT_EQ(round.kept[0].robot, 2);
  EXPECT_EQ(round.kept[1].robot, 3);
  // the touched pair is coordinated: one group of two with a profile
  ASSERT_NE(round.split.diagram.groupOf(0), nullptr);
  EXPECT_EQ(round.split.diagram.groupOf(0)->robots, (std::vector<int>{0, 1}));
  EXPECT_EQ(round.predicted.size(), 1u);
}

TEST(LocalRound, AKeptScheduleTheNewPlanMeetsJoinsWithItsGroup) {
  // 0 repaired and now drives along y = 0 through (6, 0), where 2 stands until t = 100 (its
  // kept schedule: waiting there for 3, with whom it was coordinated); 4 is far away
  const RobotTrack mover = line(0, {0, 0}, {12, 0});
  const RobotTrack waiter = makeTrack(2, {{6, 0}, {6, 6}}, 1.0, 0.8);
  const RobotTrack partner = line(3, {3, 6}, {9, 6});
  const RobotTrack far = line(4, {30, 30}, {40, 30});
  TimedPath waiting;
  waiting.robot = 2;
  waiting.points = {{{6, 0}, 0.0}, {{6, 0}, 100.0}, {{6, 6}, 106.0}};
  const std::vector<RobotTrack> tracks{mover, waiter, partner, far};
  const LocalRound round = planLocalRound(tracks,
                                          {kept(mover, {0}, true),
                                           {waiting, {2, 3}, false, true},
                                           kept(partner, {2, 3}, false),
                                           kept(far, {4}, false)},
                                          weights(), 0.0);
  EXPECT_EQ(round.robots, (std::vector<int>{0, 2, 3}));
  EXPECT_EQ(round.grown, 1);
  ASSERT_EQ(round.kept.size(), 1u);
  EXPECT_EQ(round.kept[0].robot, 4);
}

TEST(LocalRound, AScopeThatGrowsToEveryoneSaysSo) {
  const std::vector<RobotTrack> tracks{line(0, {0, 0}, {10, 10}), line(1, {10, 0}, {0, 10})};
  const LocalRound round = planLocalRound(
      tracks, {kept(tracks[0], {0, 1}, true), kept(tracks[1], {0, 1}, false)}, weights(), 0.0);
  EXPECT_TRUE(round.everyone);
  EXPECT_TRUE(round.kept.empty());
}

TEST(LocalRound, AVelocityOnlyRoundParksAGroupWithoutAProfile) {
  // head-on in one corridor: waiting cannot settle it; strategy velocity parks both
  CoordinationSpec w = weights();
  w.strategy = CoordinationSpec::Strategy::VelocityOnly;
  const std::vector<RobotTrack> tracks{line(0, {0, 0}, {10, 0}), line(1, {10, 0}, {0, 0}),
                                       line(2, {0, 20}, {10, 20})};
  const LocalRound round = planLocalRound(
      tracks,
      {kept(tracks[0], {0, 1}, true), kept(tracks[1], {0, 1}, false), kept(tracks[2], {2}, false)},
      w, 0.0);
  EXPECT_EQ(round.robots, (std::vector<int>{0, 1}));
  ASSERT_EQ(round.blocked.size(), 1u);
  EXPECT_EQ(round.blocked[0].robots, (std::vector<int>{0, 1}));
}

}  // namespace
}  // namespace fleet
