#include "fleet/sensing/sensor.hpp"

#include <gtest/gtest.h>

#include "support/grid_probe.hpp"

#include <algorithm>
#include <limits>
#include <utility>
#include <vector>

namespace fleet {
namespace {

using testing::GridProbe;

Grid<std::uint8_t> gridWith(std::initializer_list<Cell> blocked, int w = 15, int h = 15) {
  Grid<std::uint8_t> g(w, h, 0);
  for (Cell c : blocked) g[c] = 1;
  return g;
}

using Cells = std::vector<Cell>;

TEST(Sensor, ReportsExactlyTheHiddenCellsInRange) {
  // (7,5) and (7,6) are 2 and sqrt(5) away; (9,5) is 4 away, beyond the range of 3.
  const GridProbe world(gridWith({{7, 5}, {7, 6}, {9, 5}}));
  Grid<std::uint8_t> belief = gridWith({});
  const Discrepancies d = senseAndUpdate({3.0, true}, {5.0, 5.0}, world, belief);
  EXPECT_EQ(d.nowBlocked, (Cells{{7, 5}, {7, 6}}));
  EXPECT_TRUE(d.nowFree.empty());
  EXPECT_EQ(belief.at(7, 5), 1);
  EXPECT_EQ(belief.at(7, 6), 1);
  EXPECT_EQ(belief.at(9, 5), 0);  // out of range: still unknown
  EXPECT_EQ(belief, gridWith({{7, 5}, {7, 6}}));
}

TEST(Sensor, SecondPassReportsNothingAndCastsNoRay) {
  const GridProbe world(gridWith({{7, 5}, {7, 6}, {3, 3}}));
  Grid<std::uint8_t> belief = gridWith({{3, 3}});  // (3,3) already known
  EXPECT_FALSE(senseAndUpdate({3.0, true}, {5.0, 5.0}, world, belief).empty());
  EXPECT_EQ(world.rays, 2);  // only the two cells whose belief was wrong needed a ray
  world.rays = 0;
  const Discrepancies again = senseAndUpdate({3.0, true}, {5.0, 5.0}, world, belief);
  EXPECT_TRUE(again.empty());
  EXPECT_EQ(world.rays, 0);
}

TEST(Sensor, ObstacleBehindAnotherIsHiddenWithLineOfSight) {
  const GridProbe world(gridWith({{6, 5}, {8, 5}}));
  Grid<std::uint8_t> belief = gridWith({});
  const Discrepancies seen = senseAndUpdate({3.0, true}, {5.0, 5.0}, world, belief);
  EXPECT_EQ(seen.nowBlocked, (Cells{{6, 5}}));
  EXPECT_EQ(belief.at(8, 5), 0);

  Grid<std::uint8_t> belief2 = gridWith({});
  const Discrepancies all = senseAndUpdate({3.0, false}, {5.0, 5.0}, world, belief2);
  EXPECT_EQ(all.nowBlocked, (Cells{{6, 5}, {8, 5}}));
}

TEST(Sensor, FreeCellBehindAnObstacleIsNotSeen) {
  // The belief wrongly blocks (8,5), but it hides behind the true obstacle (6,5).
  const GridProbe world(gridWith({{6, 5}}));
  Grid<std::uint8_t> belief = gridWith({{6, 5}, {8, 5}});
  EXPECT_TRUE(senseAndUpdate({3.0, true}, {5.0, 5.0}, world, belief).empty());
  EXPECT_EQ(belief.at(8, 5), 1);
  EXPECT_EQ(senseAndUpdate({3.0, false}, {5.0, 5.0}, world, belief).nowFree, (Cells{{8, 5}}));
}

TEST(Sensor, RemovedObstacleIsReportedFree) {
  const GridProbe world(gridWith({}));
  Grid<std::uint8_t> belief = gridWith({{7, 5}, {5, 8}, {12, 5}});  // (12,5) out of range
  const Discrepancies d = senseAndUpdate({3.0, true}, {5.0, 5.0}, world, belief);
  EXPECT_TRUE(d.nowBlocked.empty());
  EXPECT_EQ(d.nowFree, (Cells{{7, 5}, {5, 8}}));
  EXPECT_EQ(belief, gridWith({{12, 5}}));
}

TEST(Sensor, OutputsAreRowMajor) {
  const GridProbe world(gridWith({{4, 7}, {6, 3}, {3, 4}, {6, 6}}));
  Grid<std::uint8_t> belief = gridWith({{5, 3}, {7, 4}});
  const Discrepancies d = senseAndUpdate({3.0, true}, {5.0, 5.0}, world, belief);
  EXPECT_EQ(d.nowBlocked, (Cells{{6, 3}, {3, 4}, {6, 6}, {4, 7}}));
  EXPECT_EQ(d.nowFree, (Cells{{5, 3}, {7, 4}}));
}

TEST(Sensor, OwnCellIsAlwaysSeen) {
  // An obstacle dropped on the robot: no ray can see it (the ray starts inside), and a range
  // of 0.1 excludes the cell centre 0.36 away; the robot's own cell is still sensed.
  const GridProbe world(gridWith({{5, 5}}));
  Grid<std::uint8_t> belief = gridWith({});
  const Discrepancies d = senseAndUpdate({0.1, true}, {5.3, 4.8}, world, belief);
  EXPECT_EQ(d.nowBlocked, (Cells{{5, 5}}));
  EXPECT_EQ(belief.at(5, 5), 1);
}

TEST(Sensor, RangeBoundaryIsInclusive) {
  // (8,5) is exactly 3 away, (7,7) is 2.83 away, (8,6) and (7,8) are 3.16 and 3.61 away.
  const GridProbe world(gridWith({{8, 5}, {7, 7}, {8, 6}, {7, 8}}));
  Grid<std::uint8_t> belief = gridWith({});
  const Discrepancies d = senseAndUpdate({3.0, false}, {5.0, 5.0}, world, belief);
  EXPECT_EQ(d.nowBlocked, (Cells{{8, 5}, {7, 7}}));
}

TEST(Sensor, ClipsToTheGridNearItsEdge) {
  const GridProbe world(gridWith({{0, 2}, {2, 0}, {3, 0}}));
  Grid<std::uint8_t> belief = gridWith({});
  const Discrepancies d = senseAndUpdate({2.5, true}, {0.0, 0.0}, world, belief);
  EXPECT_EQ(d.nowBlocked, (Cells{{2, 0}, {0, 2}}));  // (3,0) is behind (2,0) and too far
}

TEST(Sensor, DiagonalNeighbourIsSeenAtItsCornerAndHidesWhatIsBehind) {
  // Robot at (5,5): the ray to (6,6) first touches its corner (5.5,5.5); the rays to (7,7)
  // and (7,6) enter (6,6) first (at (5.5,5.5) and (6,5.5)), so those two stay hidden.
  const GridProbe world(gridWith({{6, 6}, {7, 7}, {7, 6}}));
  Grid<std::uint8_t> belief = gridWith({});
  const Discrepancies d = senseAndUpdate({3.0, true}, {5.0, 5.0}, world, belief);
  EXPECT_EQ(d.nowBlocked, (Cells{{6, 6}}));
}

}  // namespace
}  // namespace fleet
