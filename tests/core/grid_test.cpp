#include "fleet/core/grid.hpp"

#include <gtest/gtest.h>

namespace fleet {
namespace {

TEST(Grid, RowMajorWithRowZeroFirst) {
  Grid<int> g(3, 2, 7);
  EXPECT_EQ(g.size(), 6u);
  g.at(2, 1) = 5;
  EXPECT_EQ(g[g.index(2, 1)], 5);
  EXPECT_EQ(g.index(2, 1), 5u);
  EXPECT_EQ(g.cellAt(5), (Cell{2, 1}));
  EXPECT_TRUE(g.contains(0, 0));
  EXPECT_FALSE(g.contains(3, 0));
  EXPECT_FALSE(g.contains(0, -1));
}

TEST(Heading, ChangeIsTheSmallestRotation) {
  EXPECT_EQ(headingOf(1, 1), 1);
  EXPECT_EQ(headingOf(0, -1), 6);
  EXPECT_EQ(headingOf(2, 0), -1);
  EXPECT_EQ(headingChange(0, 7), 1);
  EXPECT_EQ(headingChange(0, 4), 4);
  EXPECT_EQ(headingChange(6, 1), 3);
}

}  // namespace
}  // namespace fleet
