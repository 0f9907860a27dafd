// The move cost every coordination search adds up (move_cost.hpp): its terms, their weights,
// and the order they are added in.

#include "fleet/coordination/move_cost.hpp"
#include "support/coordination_weights.hpp"

#include <gtest/gtest.h>

namespace fleet {
namespace {

using testing::weights;

TEST(MoveCost, EachTermCarriesItsWeight) {
  const CoordinationSpec w = weights(5.0, 2.0, 3.0, 7.0);
  EXPECT_DOUBLE_EQ(moveCost(w, 0.5, {}), 0.0);
  EXPECT_DOUBLE_EQ(moveCost(w, 0.5, {true, 0.0, 0.0, 0.0}), 5.0);
  // two robots advancing 3 and 4 cells walk 5 cells in the diagram
  EXPECT_DOUBLE_EQ(moveCost(w, 0.5, {false, 25.0, 0.0, 0.0}), 2.0 * 5.0);
  EXPECT_DOUBLE_EQ(moveCost(w, 0.5, {false, 0.0, 2.0, 0.0}), 3.0 * 2.0 * 0.5);
  EXPECT_DOUBLE_EQ(moveCost(w, 0.5, {false, 0.0, 0.0, 1.5}), 7.0 * 1.5 * 0.5);
  EXPECT_DOUBLE_EQ(moveCost(w, 0.5, {true, 25.0, 2.0, 1.5}), 5.0 + 10.0 + 3.0 + 5.25);
}

TEST(MoveCost, AOneRobotAdvanceCostsExactlyItsWalkedDistance) {
  // the prioritised fallback's one-robot diagrams: sqrt(ds * ds) is ds again, bit for bit
  const CoordinationSpec w = weights(0.0, 1.0, 1.0, 0.0);
  for (const double ds : {0.1, 1.0 / 3.0, 0.7071067811865476, 1.4142135623730951, 123.456})
    EXPECT_EQ(moveCost(w, 0.1, {false, ds * ds, 0.0, 0.0}), ds);
}

TEST(MoveCost, TermsAreAddedObstacleDistanceIdleGiveway) {
  // 1e16 + 1 + 1 rounds differently from 1e16 + (1 + 1): the order is part of the contract
  const CoordinationSpec w = weights(1e16, 1.0, 1.0, 1.0);
  EXPECT_EQ(moveCost(w, 1.0, {true, 1.0, 1.0, 0.0}), (1e16 + 1.0) + 1.0);
  EXPECT_EQ(moveCost(w, 1.0, {true, 0.0, 1.0, 1.0}), ((1e16 + 0.0) + 1.0) + 1.0);
}

}  // namespace
}  // namespace fleet
