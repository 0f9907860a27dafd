// worlds/hills.yaml: its heightmap is the one scripts/make_hills_heightmap.py describes, and
// the slope weight decides whether Jay's plan goes round the hill or over it.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "fleet/planning/grid_planner.hpp"
#include "fleet/render/image.hpp"
#include "fleet/world/world_loader.hpp"

namespace fleet {
namespace {

WorldSpec hills() {
  WorldLoadOptions options;
  options.readHeightmap = readGrayPng;
  return loadWorld(FLEET_SOURCE_DIR "/worlds/hills.yaml", options);
}

GridPlan plan(const WorldSpec& w) {
  GridPlanner planner(GridGraph(w.blocked, w.elevation, w.cellSize, w.weights), w.robots[0].goal);
  return planner.plan(w.robots[0].start);
}

// the highest cell and its elevation
std::pair<Cell, double> peak(const WorldSpec& w) {
  std::pair<Cell, double> best{{0, 0}, -1e9};
  for (int y = 0; y < w.height(); ++y)
    for (int x = 0; x < w.width(); ++x)
      if (w.elevation.at(x, y) > best.second) best = {{x, y}, w.elevation.at(x, y)};
  return best;
}

TEST(HillsWorld, HeightmapHoldsOneHillOfFiveMetresAtTwentySixteen) {
  const WorldSpec w = hills();
  const auto [top, height] = peak(w);
  EXPECT_EQ(top, (Cell{20, 16}));  // the PNG's row 13 from the top: flipped to y = 16
  EXPECT_NEAR(height, 5.0, 1e-4);
  EXPECT_NEAR(w.elevation.at(0, 0), 0.0, 1e-4);
  EXPECT_DOUBLE_EQ(w.weights.maxSlope, 1.5);
}

TEST(HillsWorld, WithItsSlopeWeightThePathGoesRoundThePeak) {
  const WorldSpec w = hills();
  ASSERT_GT(w.weights.slope, 0.0);
  const GridPlan p = plan(w);
  ASSERT_EQ(p.status, PlanStatus::Found);
  double highest = 0;
  for (Cell c : p.path) {
    highest = std::max(highest, w.elevation[c]);
    // never within 6 cells of the peak
    EXPECT_GT(std::hypot(c.x - 20, c.y - 16), 6.0) << c.x << "," << c.y;
  }
  EXPECT_LT(highest, 0.5);  // stays on the hill's foot
  double length = 0;
  for (std::size_t i = 1; i < p.path.size(); ++i)
    length += std::hypot(p.path[i].x - p.path[i - 1].x, p.path[i].y - p.path[i - 1].y);
  EXPECT_GT(length, 38.0);  // the walk round is longer than the straight 35 cells
}

TEST(HillsWorld, WithoutSlopeCostThePathGoesStraightOverTheTop) {
  WorldSpec w = hills();
  w.weights.slope = 0.0;
  const GridPlan p = plan(w);
  ASSERT_EQ(p.status, PlanStatus::Found);
  EXPECT_DOUBLE_EQ(p.cost, 35.0);  // (2,15) -> (37,15), straight
  for (Cell c : p.path) EXPECT_EQ(c.y, 15);
  double highest = 0;
  for (Cell c : p.path) highest = std::max(highest, w.elevation[c]);
  EXPECT_GT(highest, 4.5);  // over the summit's shoulder (the peak is one row north)
}

TEST(HillsWorld, AGentlerMaxSlopeClosesTheHillEvenWithoutSlopeCost) {
  WorldSpec w = hills();
  w.weights.slope = 0.0;
  w.weights.maxSlope = 0.5;  // the flanks reach ~0.95: the middle of the hill is cut off
  const GridPlan p = plan(w);
  ASSERT_EQ(p.status, PlanStatus::Found);
  EXPECT_GT(p.cost, 35.0);
  for (std::size_t i = 1; i < p.path.size(); ++i) {
    const Cell a = p.path[i - 1];
    const Cell b = p.path[i];
    EXPECT_LE(std::abs(w.elevation[b] - w.elevation[a]) / std::hypot(b.x - a.x, b.y - a.y), 0.5);
  }
}

}  // namespace
}  // namespace fleet
