#include "fleet/coordination/track.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace fleet {
namespace {

TEST(Track, DropsConsecutiveDuplicatesAndAccumulatesDistance) {
  const RobotTrack t =
      makeTrack(3, {{0, 0}, {0, 0}, {1, 0}, {2, 1}, {2, 1}, {2, 2}}, 2.0, 0.7, 0.5);
  EXPECT_EQ(t.robot, 3);
  EXPECT_DOUBLE_EQ(t.speed, 2.0);
  EXPECT_DOUBLE_EQ(t.size, 0.7);
  EXPECT_DOUBLE_EQ(t.priority, 0.5);
  ASSERT_EQ(t.points.size(), 4u);
  ASSERT_EQ(t.cumulative.size(), 4u);
  EXPECT_DOUBLE_EQ(t.cumulative[0], 0.0);
  EXPECT_DOUBLE_EQ(t.cumulative[1], 1.0);
  EXPECT_DOUBLE_EQ(t.cumulative[2], 1.0 + std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(t.cumulative[3], 2.0 + std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(t.length(), 2.0 + std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(t.duration(), (2.0 + std::sqrt(2.0)) / 2.0);
}

TEST(Track, NonConsecutiveRepeatsAreKept) {
  const RobotTrack t = makeTrack(0, {{0, 0}, {1, 0}, {0, 0}}, 1.0, 0.8);
  ASSERT_EQ(t.points.size(), 3u);
  EXPECT_DOUBLE_EQ(t.length(), 2.0);
  EXPECT_TRUE(t.at(2.0).isApprox(Vec2(0, 0)));
  EXPECT_TRUE(t.at(1.5).isApprox(Vec2(0.5, 0)));
}

TEST(Track, AtInterpolatesAndClamps) {
  const RobotTrack t = makeTrack(0, {{0, 0}, {2, 0}, {2, 3}}, 1.0, 0.8);
  EXPECT_TRUE(t.at(-1.0).isApprox(Vec2(0, 0)));
  EXPECT_TRUE(t.at(0.0).isApprox(Vec2(0, 0)));
  EXPECT_TRUE(t.at(0.5).isApprox(Vec2(0.5, 0)));
  EXPECT_TRUE(t.at(2.0).isApprox(Vec2(2, 0)));
  EXPECT_TRUE(t.at(3.5).isApprox(Vec2(2, 1.5)));
  EXPECT_TRUE(t.at(5.0).isApprox(Vec2(2, 3)));
  EXPECT_TRUE(t.at(100.0).isApprox(Vec2(2, 3)));
  // every waypoint is hit exactly at its cumulative distance
  for (std::size_t i = 0; i < t.points.size(); ++i) EXPECT_EQ(t.at(t.cumulative[i]), t.points[i]);
}

TEST(Track, SinglePointAndEmpty) {
  const RobotTrack one = makeTrack(1, {{4, 5}, {4, 5}}, 1.0, 0.8);
  ASSERT_EQ(one.points.size(), 1u);
  EXPECT_DOUBLE_EQ(one.length(), 0.0);
  EXPECT_DOUBLE_EQ(one.duration(), 0.0);
  EXPECT_EQ(one.at(3.0), Vec2(4, 5));
  const RobotTrack none = makeTrack(2, {}, 1.0, 0.8);
  EXPECT_TRUE(none.points.empty());
  EXPECT_DOUBLE_EQ(none.length(), 0.0);
  EXPECT_EQ(none.at(1.0), Vec2::Zero());
}

TEST(Footprints, HalfWidthIsMeanSidePlusMargin) {
  // h = (0.8 + 0.8) / 2 + 0.1 = 0.9
  EXPECT_TRUE(footprintsOverlap({0, 0}, 0.8, {0.89, 0.89}, 0.8, 0.1));
  EXPECT_FALSE(footprintsOverlap({0, 0}, 0.8, {0.91, 0.0}, 0.8, 0.1));
  EXPECT_FALSE(footprintsOverlap({0, 0}, 0.8, {0.0, -0.91}, 0.8, 0.1));
  EXPECT_FALSE(footprintsOverlap({0, 0}, 0.8, {1, 0}, 0.8, 0.1));  // neighbours: clear
  EXPECT_TRUE(footprintsOverlap({0, 0}, 0.9, {1, 0}, 0.9, 0.2));   // h = 1.1
  EXPECT_TRUE(footprintsOverlap({0, 0}, 0.9, {1, 1}, 0.9, 0.2));   // diagonal neighbours too
  EXPECT_TRUE(footprintsOverlap({3, 3}, 0.5, {3, 3}, 0.5, 0.0));
}

TEST(Footprints, TouchingEdgesDoNotCount) {
  EXPECT_FALSE(footprintsOverlap({0, 0}, 1.0, {1, 0}, 1.0, 0.0));
  EXPECT_FALSE(footprintsOverlap({0, 0}, 0.5, {0.25, 0.75}, 1.0, 0.0));
  EXPECT_TRUE(footprintsOverlap({0, 0}, 0.5, {0.25, 0.74}, 1.0, 0.0));
}

TEST(Footprints, Symmetric) {
  for (double x = -1.5; x <= 1.5; x += 0.125)
    for (double y = -1.5; y <= 1.5; y += 0.125)
      EXPECT_EQ(footprintsOverlap({0, 0}, 0.6, {x, y}, 0.9, 0.1),
                footprintsOverlap({x, y}, 0.9, {0, 0}, 0.6, 0.1));
}

}  // namespace
}  // namespace fleet
