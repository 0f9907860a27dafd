#include "fleet/control/path_follower.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace fleet {
namespace {

constexpr double kDt = 1.0 / 60.0;

// Drives the follower with exact integration (position += v * dt) until done; returns the
// number of steps and checks |v| <= bound on every step.
int runToEnd(PathFollower& f, Vec2& position, double dt, double speedBound) {
  int steps = 0;
  while (!f.done() && steps < 1000000) {
    const Vec2 v = f.command(position, dt, false);
    EXPECT_LE(v.norm(), speedBound) << "step " << steps;
    position += v * dt;
    ++steps;
  }
  return steps;
}

TEST(PathFollower, StraightPathAdvancesSpeedTimesDtPerStep) {
  PathFollower f(1.5);
  f.setPath({{0.0, 0.0}, {10.0, 0.0}});
  EXPECT_DOUBLE_EQ(f.length(), 10.0);
  Vec2 p(0.0, 0.0);
  for (int k = 1; k <= 200; ++k) {
    p += f.command(p, kDt, false) * kDt;
    EXPECT_NEAR(p.x(), k * 1.5 * kDt, 1e-12);
    EXPECT_NEAR(p.y(), 0.0, 1e-12);
    EXPECT_NEAR(f.progress(), k * 1.5 * kDt, 1e-12);
  }
}

TEST(PathFollower, NeverOvershootsTheLastWaypoint) {
  PathFollower f(1.0);
  f.setPath({{2.0, 3.0}, {3.0, 3.0}});
  Vec2 p(2.0, 3.0);
  // Steps of 0.3 cells: 0.3, 0.6, 0.9, then only the remaining 0.1.
  EXPECT_EQ(runToEnd(f, p, 0.3, 1.0 + 1e-12), 4);
  EXPECT_TRUE(f.done());
  EXPECT_NEAR((p - Vec2(3.0, 3.0)).norm(), 0.0, 1e-12);
  EXPECT_EQ(f.progress(), f.length());
  EXPECT_EQ(f.command(p, 0.3, false), Vec2::Zero());
  EXPECT_EQ(f.progress(), f.length());
}

TEST(PathFollower, HaltingKeepsProgressAndGivesZeroVelocity) {
  PathFollower f(1.0);
  f.setPath({{0.0, 0.0}, {0.0, 5.0}});
  Vec2 p(0.0, 0.0);
  for (int k = 0; k < 30; ++k) p += f.command(p, kDt, false) * kDt;
  const double before = f.progress();
  for (int k = 0; k < 10; ++k) {
    EXPECT_EQ(f.command(p, kDt, true), Vec2::Zero());
    EXPECT_EQ(f.progress(), before);
  }
  p += f.command(p, kDt, false) * kDt;  // resumes where it stopped
  EXPECT_NEAR(p.y(), 31.0 * kDt, 1e-12);
}

TEST(PathFollower, LShapedPathKeepsSpeedAndTakesLengthOverSpeedSteps) {
  const std::vector<Vec2> l{{0.0, 0.0}, {3.0, 0.0}, {3.0, 2.0}};
  {  // dt exact in binary: no rounding at all
    PathFollower f(1.0);
    f.setPath(l);
    Vec2 p = l.front();
    EXPECT_EQ(runToEnd(f, p, 0.25, 1.0 + 1e-12), 20);
    EXPECT_NEAR((p - l.back()).norm(), 0.0, 1e-12);
  }
  {  // the default step: 5 cells at 1 cell/s is exactly 300 steps, not 301
    PathFollower f(1.0);
    f.setPath(l);
    Vec2 p = l.front();
    // 1e-9: the end snap may add up to ~1e-13 cells to the last step (see path_follower.cpp)
    EXPECT_EQ(runToEnd(f, p, kDt, 1.0 + 1e-9), 300);
    EXPECT_NEAR((p - l.back()).norm(), 0.0, 1e-12);
  }
  {  // a step straddling the corner cuts it: the chord is shorter than the arc
    PathFollower f(1.0);
    f.setPath(l);
    Vec2 p = l.front();
    for (int k = 0; k < 7; ++k) p += f.command(p, 0.4, false) * 0.4;  // s = 2.8
    const Vec2 v = f.command(p, 0.4, false);                          // to s = 3.2
    EXPECT_NEAR(v.norm(), std::sqrt(0.08) / 0.4, 1e-12);
    p += v * 0.4;
    EXPECT_NEAR((p - Vec2(3.0, 0.2)).norm(), 0.0, 1e-12);
    EXPECT_EQ(8 + runToEnd(f, p, 0.4, 1.0 + 1e-12), 13);  // ceil(5 / 0.4)
  }
}

TEST(PathFollower, StepCountIsLengthOverSpeedRoundedUp) {
  // Summing dt = 1/60 step by step drifts; the end snap keeps integral lengths exact.
  for (int len = 1; len <= 40; ++len) {
    for (double speed : {0.5, 1.0, 2.0}) {
      PathFollower f(speed);
      f.setPath({{0.0, 0.0}, {static_cast<double>(len), 0.0}});
      Vec2 p(0.0, 0.0);
      const int expected = static_cast<int>(std::lround(len / speed * 60.0));
      EXPECT_EQ(runToEnd(f, p, kDt, speed + 1e-9), expected) << len << " at " << speed;
    }
  }
}

TEST(PathFollower, StaysOnThePolylineUnderExactIntegration) {
  PathFollower f(0.7);
  f.setPath({{0.0, 0.0}, {1.0, 1.0}, {1.0, 3.0}, {-2.0, 3.0}});
  Vec2 p(0.0, 0.0);
  while (!f.done()) {
    p += f.command(p, kDt, false) * kDt;
    EXPECT_NEAR((p - f.pointAt(f.progress())).norm(), 0.0, 1e-12);
  }
  EXPECT_NEAR((p - Vec2(-2.0, 3.0)).norm(), 0.0, 1e-12);
}

TEST(PathFollower, CorrectsDriftTowardsThePathPoint) {
  PathFollower f(1.0);
  f.setPath({{0.0, 0.0}, {10.0, 0.0}});
  const Vec2 v = f.command({0.0, 0.1}, 0.5, false);  // pushed off the path by 0.1
  EXPECT_NEAR(v.x(), 1.0, 1e-12);
  EXPECT_NEAR(v.y(), -0.2, 1e-12);
}

TEST(PathFollower, APushedRobotReturnsAtItsSpeedWithoutWalkingOn) {
  PathFollower f(1.0);
  f.setPath({{0.0, 0.0}, {10.0, 0.0}});
  const Vec2 v = f.command({0.0, 2.0}, 0.1, false);  // shoved two cells sideways
  EXPECT_NEAR(v.norm(), 1.0, 1e-12);
  EXPECT_NEAR(v.x(), 0.0, 1e-12);
  EXPECT_NEAR(v.y(), -1.0, 1e-12);
  EXPECT_EQ(f.progress(), 0.0);
}

TEST(PathFollower, DropsDuplicateWaypoints) {
  PathFollower f(1.0);
  f.setPath({{0.0, 0.0}, {0.0, 0.0}, {2.0, 0.0}, {2.0, 0.0}, {2.0, 0.0}, {2.0, 1.0}});
  ASSERT_EQ(f.waypoints().size(), 3u);
  EXPECT_DOUBLE_EQ(f.length(), 3.0);
  EXPECT_EQ(f.pointAt(2.5), Vec2(2.0, 0.5));
  EXPECT_EQ(f.pointAt(2.0), Vec2(2.0, 0.0));
  EXPECT_EQ(f.pointAt(-1.0), Vec2(0.0, 0.0));
  EXPECT_EQ(f.pointAt(9.0), Vec2(2.0, 1.0));
}

TEST(PathFollower, EmptyOrSinglePointPathIsDone) {
  PathFollower f(1.0);
  EXPECT_TRUE(f.done());  // no path yet
  EXPECT_EQ(f.command({1.0, 1.0}, kDt, false), Vec2::Zero());
  f.setPath({});
  EXPECT_EQ(f.length(), 0.0);
  EXPECT_TRUE(f.done());
  EXPECT_EQ(f.command({1.0, 1.0}, kDt, false), Vec2::Zero());
  f.setPath({{4.0, 2.0}, {4.0, 2.0}});
  EXPECT_EQ(f.waypoints().size(), 1u);
  EXPECT_EQ(f.length(), 0.0);
  EXPECT_TRUE(f.done());
  EXPECT_EQ(f.pointAt(1.0), Vec2(4.0, 2.0));
  EXPECT_EQ(f.command({4.0, 2.0}, kDt, false), Vec2::Zero());
}

TEST(PathFollower, SetPathRestartsProgress) {
  PathFollower f(2.0);
  f.setPath({{0.0, 0.0}, {4.0, 0.0}});
  Vec2 p(0.0, 0.0);
  for (int k = 0; k < 10; ++k) p += f.command(p, kDt, false) * kDt;
  EXPECT_GT(f.progress(), 0.0);
  f.setPath({p, {p.x(), 2.0}});
  EXPECT_EQ(f.progress(), 0.0);
  EXPECT_DOUBLE_EQ(f.length(), 2.0);
  EXPECT_FALSE(f.done());
}

}  // namespace
}  // namespace fleet
