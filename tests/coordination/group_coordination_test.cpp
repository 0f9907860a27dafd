// Coordinating one conflict group (group_coordination.cpp): which search is used and why,
// the early answer for a pair that cannot pass, and the fallback's reasons.

#include "fleet/coordination/group_coordination.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "fleet/coordination/coordination_diagram.hpp"
#include "support/coordination_weights.hpp"
#include "support/random_tracks.hpp"

namespace fleet {
namespace {

using testing::straightLine;
using testing::weights;

const char* const kCannotPassText =
    "{0} and {1} cannot pass each other by waiting (no monotone path in their diagram)";

TEST(CoordinateGroup, ExactUpToTheLimitThenPrioritised) {
  std::vector<RobotTrack> tracks;
  const double pi = std::acos(-1.0);
  for (int i = 0; i < 5; ++i) {
    const Vec2 dir(std::cos(pi * i / 5), std::sin(pi * i / 5));
    tracks.push_back(makeTrack(i, straightLine(-8.0 * dir, 8.0 * dir), 1.0, 0.8));
  }
  CoordinationSpec w = weights(0, 1, 1, 0);
  const GroupProfile five = coordinateGroup(tracks, w, 1.0);
  EXPECT_EQ(five.method, CoordinationMethod::Prioritised);
  EXPECT_EQ(five.reason, "5 robots > max_exact_robots 4");
  EXPECT_TRUE(five.profile.found);
  tracks.pop_back();
  const GroupProfile four = coordinateGroup(tracks, w, 1.0);
  EXPECT_EQ(four.method, CoordinationMethod::Exact);
  EXPECT_TRUE(four.reason.empty());
  EXPECT_TRUE(four.profile.found);
  w.maxExpansions = 10;
  const GroupProfile stopped = coordinateGroup(tracks, w, 1.0);
  EXPECT_EQ(stopped.method, CoordinationMethod::Prioritised);
  EXPECT_EQ(stopped.reason, "exact search stopped at max_expansions 10");
  EXPECT_TRUE(stopped.profile.found);
  EXPECT_GE(stopped.profile.performanceIndex, four.profile.performanceIndex - 1e-9);
  EXPECT_STREQ(toString(CoordinationMethod::Prioritised), "prioritised");
}

TEST(CoordinateGroup, AGroupOfOneOrNoneNeedsNoSearch) {
  const CoordinationSpec w = weights(0, 1, 1, 0);
  const GroupProfile none = coordinateGroup({}, w, 1.0);
  EXPECT_EQ(none.method, CoordinationMethod::None);
  EXPECT_TRUE(none.profile.found);
  EXPECT_TRUE(none.profile.haltedSteps.empty());
  const GroupProfile one =
      coordinateGroup({makeTrack(3, straightLine(Vec2(0, 0), Vec2(5, 0)), 1.0, 0.8)}, w, 1.0);
  EXPECT_EQ(one.method, CoordinationMethod::None);
  EXPECT_TRUE(one.profile.found);
  ASSERT_EQ(one.profile.haltedSteps.size(), 1u);
  EXPECT_TRUE(one.profile.haltedSteps[0].empty());
  EXPECT_EQ(one.profile.expansions, 0u);
  EXPECT_TRUE(one.reason.empty());
}

TEST(CoordinateGroup, AnExactProfileIsTheDiagramsOwn) {
  std::vector<RobotTrack> tracks;
  const double pi = std::acos(-1.0);
  for (int i = 0; i < 3; ++i) {
    const Vec2 dir(std::cos(pi * i / 3), std::sin(pi * i / 3));
    tracks.push_back(makeTrack(10 + i, straightLine(-6.0 * dir, 6.0 * dir), 1.0, 0.8, 1.0 + i));
  }
  const CoordinationSpec w = weights(0, 1, 1, 0.5);
  const GroupProfile group = coordinateGroup(tracks, w, 1.0);
  const VelocityProfile direct = planVelocityProfile(CoordinationDiagram(tracks, w, 1.0));
  ASSERT_TRUE(direct.found);
  EXPECT_EQ(group.method, CoordinationMethod::Exact);
  EXPECT_TRUE(group.reason.empty());
  EXPECT_TRUE(group.reasonRobots.empty());
  EXPECT_EQ(group.profile.states, direct.states);
  EXPECT_EQ(group.profile.haltedSteps, direct.haltedSteps);
  EXPECT_EQ(group.profile.performanceIndex, direct.performanceIndex);
}

TEST(CoordinateGroup, TwoRobotsHeadOnCannotPassByWaiting) {
  const std::vector<RobotTrack> tracks = {
      makeTrack(7, straightLine(Vec2(0, 0), Vec2(6, 0)), 1.0, 0.8),
      makeTrack(9, straightLine(Vec2(6, 0), Vec2(0, 0)), 1.0, 0.8)};
  const GroupProfile group = coordinateGroup(tracks, weights(0, 1, 1, 0), 1.0);
  EXPECT_EQ(group.method, CoordinationMethod::Exact);
  EXPECT_FALSE(group.profile.found);
  EXPECT_EQ(group.reason, kCannotPassText);
  EXPECT_EQ(group.reasonRobots, (std::vector<int>{7, 9}));
}

TEST(CoordinateGroup, ABlockingPairAnswersForTheWholeGroupWithoutTheBigSearch) {
  // 7 and 9 head-on on y = 0; 3 crosses the lane just as 7 gets there and could wait for it
  const std::vector<RobotTrack> tracks = {
      makeTrack(3, straightLine(Vec2(2, -2), Vec2(2, 6)), 1.0, 0.8),
      makeTrack(7, straightLine(Vec2(0, 0), Vec2(8, 0)), 1.0, 0.8),
      makeTrack(9, straightLine(Vec2(8, 0), Vec2(0, 0)), 1.0, 0.8)};
  const CoordinationSpec w = weights(0, 1, 1, 0);
  // the oracle: pairs alone
  EXPECT_TRUE(planVelocityProfile(CoordinationDiagram({tracks[0], tracks[1]}, w, 1.0)).found);
  EXPECT_FALSE(planVelocityProfile(CoordinationDiagram({tracks[1], tracks[2]}, w, 1.0)).found);
  const GroupProfile group = coordinateGroup(tracks, w, 1.0);
  EXPECT_EQ(group.method, CoordinationMethod::Exact);
  EXPECT_FALSE(group.profile.found);
  EXPECT_EQ(group.reason, kCannotPassText);
  EXPECT_EQ(group.reasonRobots, (std::vector<int>{7, 9}));
  EXPECT_EQ(group.profile.haltedSteps.size(), 3u);
  EXPECT_EQ(group.profile.expansions, 0u);  // the three-robot diagram was never searched
}

TEST(CoordinateGroup, ADiagramTooLargeToBuildFallsBackToPrioritised) {
  // eight robots on parallel lanes, 256 steps each: 257^8 > 2^63 states
  std::vector<RobotTrack> tracks;
  for (int i = 0; i < 8; ++i)
    tracks.push_back(makeTrack(i, {Vec2(0, 2.0 * i), Vec2(256, 2.0 * i)}, 1.0, 0.8));
  CoordinationSpec w = weights(0, 1, 1, 0);
  w.maxExactRobots = 8;
  const GroupProfile group = coordinateGroup(tracks, w, 1.0);
  EXPECT_EQ(group.method, CoordinationMethod::Prioritised);
  EXPECT_EQ(group.reason,
            "exact diagram not built: coordination diagram: too many states (>= 2^63)");
  ASSERT_TRUE(group.profile.found);
  ASSERT_EQ(group.profile.haltedSteps.size(), 8u);
  for (const std::vector<int>& h : group.profile.haltedSteps) EXPECT_TRUE(h.empty());
  // all eight walk every step: 256 steps of sqrt(8) cells in the diagram
  EXPECT_NEAR(group.profile.performanceIndex, 256 * std::sqrt(8.0), 1e-6);
}

TEST(CoordinateGroup, WhenPrioritisedFailsTooTheReasonSaysSo) {
  // five robots (more than max_exact_robots 4), two of them head-on in one lane
  std::vector<RobotTrack> tracks = {makeTrack(0, straightLine(Vec2(0, 0), Vec2(6, 0)), 1.0, 0.8),
                                    makeTrack(1, straightLine(Vec2(6, 0), Vec2(0, 0)), 1.0, 0.8)};
  for (int i = 2; i < 5; ++i)
    tracks.push_back(makeTrack(i, straightLine(Vec2(0, 3.0 * i), Vec2(6, 3.0 * i)), 1.0, 0.8));
  const GroupProfile group = coordinateGroup(tracks, weights(0, 1, 1, 0), 1.0);
  EXPECT_EQ(group.method, CoordinationMethod::Prioritised);
  EXPECT_FALSE(group.profile.found);
  EXPECT_EQ(group.reason,
            "5 robots > max_exact_robots 4; no robot order gave every robot a schedule");
}

TEST(CoordinateGroup, MethodNames) {
  EXPECT_STREQ(toString(CoordinationMethod::None), "none");
  EXPECT_STREQ(toString(CoordinationMethod::Exact), "exact");
  EXPECT_STREQ(toString(CoordinationMethod::Prioritised), "prioritised");
}

}  // namespace
}  // namespace fleet
