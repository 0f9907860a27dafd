// A robot's footprint against the grid: reach, the inflated map and its free components.

#include "fleet/world/footprint.hpp"

#include <gtest/gtest.h>

namespace fleet {
namespace {

TEST(Footprint, Reach) {
  EXPECT_EQ(footprintReach(0.05), 0);
  EXPECT_EQ(footprintReach(0.8), 0);
  EXPECT_EQ(footprintReach(1.0), 0);  // touching the neighbours' edges is not overlapping
  EXPECT_EQ(footprintReach(1.01), 1);
  EXPECT_EQ(footprintReach(2.5), 1);
  EXPECT_EQ(footprintReach(2.9), 1);  // 1.45 + 0.05 clearance: exactly the next cell's edge
  EXPECT_EQ(footprintReach(3.0), 2);  // would touch the cells beside its 3x3: Box2D contact
  EXPECT_EQ(footprintReach(3.2), 2);
  EXPECT_EQ(footprintReach(4.9), 2);
  EXPECT_EQ(footprintReach(5.0), 3);
}

TEST(Footprint, InflationBlocksCellsNearObstaclesAndTheBorder) {
  Grid<std::uint8_t> g(7, 7, 0);
  g.at(3, 3) = 1;
  EXPECT_EQ(inflateBlocked(g, 0), g);
  const Grid<std::uint8_t> one = inflateBlocked(g, 1);
  for (int y = 0; y < 7; ++y)
    for (int x = 0; x < 7; ++x) {
      const bool nearWall = x == 0 || y == 0 || x == 6 || y == 6;
      const bool nearBlock = std::abs(x - 3) <= 1 && std::abs(y - 3) <= 1;
      EXPECT_EQ(one.at(x, y), nearWall || nearBlock ? 1 : 0) << x << "," << y;
    }
  const Grid<std::uint8_t> three = inflateBlocked(Grid<std::uint8_t>(5, 5, 0), 3);
  EXPECT_EQ(three, Grid<std::uint8_t>(5, 5, 1));  // no cell fits a 7x7 footprint
}

TEST(Footprint, ComponentsDoNotCutCorners) {
  // two free cells touching only diagonally, between blocked ones, are not connected
  Grid<std::uint8_t> g(2, 2, 0);
  g.at(1, 0) = 1;
  g.at(0, 1) = 1;
  const Grid<int> c = freeComponents(g);
  EXPECT_EQ(c.at(1, 0), -1);
  EXPECT_NE(c.at(0, 0), c.at(1, 1));
  const Grid<int> open = freeComponents(Grid<std::uint8_t>(3, 3, 0));
  EXPECT_EQ(open.at(0, 0), open.at(2, 2));
}

}  // namespace
}  // namespace fleet
