#include "fleet/core/polyline.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace fleet {
namespace {

// (0,0) -> (3,4) -> (3,0) -> (0,0): legs of 5, 4 and 3, so 0, 5, 9, 12 along it
struct Triangle {
  std::vector<Vec2> points;
  std::vector<double> cumulative;
  Triangle() { buildArcLength({{0, 0}, {3, 4}, {3, 0}, {0, 0}}, points, cumulative); }
};

TEST(Polyline, ArcLengthIsTheDistanceWalkedToEachPoint) {
  const Triangle t;
  ASSERT_EQ(t.points.size(), 4u);
  EXPECT_EQ(t.cumulative, (std::vector<double>{0, 5, 9, 12}));
}

TEST(Polyline, OnlyConsecutiveExactDuplicatesAreDropped) {
  std::vector<Vec2> points = {{9, 9}};  // replaced, not appended to
  std::vector<double> cumulative = {42};
  buildArcLength({{0, 0}, {0, 0}, {1, 0}, {1, 0}, {1, 1e-12}, {0, 0}}, points, cumulative);
  // the near-duplicate (1, 1e-12) stays, and so does the return to (0, 0)
  ASSERT_EQ(points.size(), 4u);
  EXPECT_EQ(points[0], Vec2(0, 0));
  EXPECT_EQ(points[1], Vec2(1, 0));
  EXPECT_EQ(points[2], Vec2(1, 1e-12));
  EXPECT_EQ(points[3], Vec2(0, 0));
  ASSERT_EQ(cumulative.size(), 4u);
  EXPECT_DOUBLE_EQ(cumulative[3], 1.0 + 1e-12 + std::hypot(1.0, 1e-12));
}

TEST(Polyline, PointAlongInterpolatesWithinItsLeg) {
  const Triangle t;
  EXPECT_TRUE(pointAlong(t.points, t.cumulative, 2.5).isApprox(Vec2(1.5, 2.0)));
  EXPECT_TRUE(pointAlong(t.points, t.cumulative, 7.0).isApprox(Vec2(3.0, 2.0)));
  EXPECT_TRUE(pointAlong(t.points, t.cumulative, 10.5).isApprox(Vec2(1.5, 0.0)));
  EXPECT_EQ(pointAlong(t.points, t.cumulative, 5.0), Vec2(3, 4));  // exactly on a corner
}

TEST(Polyline, PointAlongIsClampedToTheEnds) {
  const Triangle t;
  EXPECT_EQ(pointAlong(t.points, t.cumulative, 0.0), Vec2(0, 0));
  EXPECT_EQ(pointAlong(t.points, t.cumulative, -3.0), Vec2(0, 0));
  EXPECT_EQ(pointAlong(t.points, t.cumulative, std::numeric_limits<double>::quiet_NaN()),
            Vec2(0, 0));
  EXPECT_EQ(pointAlong({{1, 1}, {2, 1}}, {0, 1}, 99.0), Vec2(2, 1));
  EXPECT_EQ(pointAlong({{4, 2}}, {0}, 1.0), Vec2(4, 2));  // one point
  EXPECT_EQ(pointAlong({}, {}, 1.0), Vec2(0, 0));         // none
}

TEST(Polyline, FirstPointBeyondIsStrictlyBeyond) {
  const Triangle t;
  EXPECT_EQ(firstPointBeyond(t.cumulative, -1.0), 0u);
  EXPECT_EQ(firstPointBeyond(t.cumulative, 0.0), 1u);
  EXPECT_EQ(firstPointBeyond(t.cumulative, 4.999), 1u);
  EXPECT_EQ(firstPointBeyond(t.cumulative, 5.0), 2u);
  EXPECT_EQ(firstPointBeyond(t.cumulative, 12.0), 4u);  // none is beyond the end
}

}  // namespace
}  // namespace fleet
