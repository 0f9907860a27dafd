#include "fleet/core/vec2.hpp"

#include <gtest/gtest.h>

namespace fleet {
namespace {

TEST(Vec2, ACellsCentreIsItsCoordinates) {
  EXPECT_EQ(centreOf(Cell{3, 4}), Vec2(3.0, 4.0));
  EXPECT_EQ(centreOf(Cell{-2, 0}), Vec2(-2.0, 0.0));
}

TEST(Vec2, APositionIsInTheCellWhoseUnitSquareHoldsIt) {
  EXPECT_EQ(cellContaining(Vec2(3.0, 4.0)), (Cell{3, 4}));
  EXPECT_EQ(cellContaining(Vec2(3.49, 4.4)), (Cell{3, 4}));
  EXPECT_EQ(cellContaining(Vec2(2.51, 3.6)), (Cell{3, 4}));
  EXPECT_EQ(cellContaining(Vec2(-0.4, -0.6)), (Cell{0, -1}));  // floor, not truncation
}

TEST(Vec2, ABorderBelongsToTheCellAboveAndRight) {
  EXPECT_EQ(cellContaining(Vec2(2.5, 0.0)), (Cell{3, 0}));
  EXPECT_EQ(cellContaining(Vec2(0.0, -0.5)), (Cell{0, 0}));
  EXPECT_EQ(cellContaining(Vec2(-1.5, -1.5)), (Cell{-1, -1}));
}

}  // namespace
}  // namespace fleet
