// Timed paths: the box around where a schedule goes from a time on (boxOf), which the
// coordination rounds use to skip pairs of robots that cannot meet.

#include "fleet/coordination/timed_path.hpp"

#include <gtest/gtest.h>

namespace fleet {
namespace {

TimedPath path(std::initializer_list<TimedPoint> points) {
  TimedPath p;
  p.points = points;
  return p;
}

TEST(BoxOf, CoversThePositionThenAndEveryLaterWaypointGrown) {
  const TimedPath p = path({{Vec2(0, 0), 0.0}, {Vec2(4, 0), 4.0}, {Vec2(4, 3), 7.0}});
  const PathBox whole = boxOf(p, 0.0, 0.5);
  EXPECT_EQ(whole.lo, Vec2(-0.5, -0.5));
  EXPECT_EQ(whole.hi, Vec2(4.5, 3.5));
  // from t = 2 on the robot is at (2, 0) and goes on to (4, 0) and (4, 3): x from 2
  const PathBox later = boxOf(p, 2.0, 0.0);
  EXPECT_EQ(later.lo, Vec2(2, 0));
  EXPECT_EQ(later.hi, Vec2(4, 3));
  // after it arrives, only where it stays
  const PathBox parked = boxOf(p, 9.0, 0.25);
  EXPECT_EQ(parked.lo, Vec2(3.75, 2.75));
  EXPECT_EQ(parked.hi, Vec2(4.25, 3.25));
}

TEST(BoxOf, BoxesMeetOnlyWhenTheirInteriorsOverlap) {
  const PathBox a{Vec2(0, 0), Vec2(2, 2)};
  EXPECT_TRUE(a.meets({Vec2(1, 1), Vec2(3, 3)}));
  EXPECT_TRUE(a.meets({Vec2(0.5, -1), Vec2(1, 5)}));  // crossing, no corner inside
  EXPECT_FALSE(a.meets({Vec2(2, 0), Vec2(3, 2)}));    // touching edges only
  EXPECT_FALSE(a.meets({Vec2(0, 2.5), Vec2(2, 3)}));
  EXPECT_FALSE(a.meets({Vec2(3, 0), Vec2(4, 2)}));
}

}  // namespace
}  // namespace fleet
