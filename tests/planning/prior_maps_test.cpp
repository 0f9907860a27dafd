// What every robot knows before sensing (src/planning/prior_maps.cpp): the prior map shared,
// one prior graph per footprint reach, inflated by that reach (Chebyshev, the grid's outside
// counting as blocked), carrying the world's terrain and weights, and copies that never
// change the prior.

#include "fleet/planning/prior_maps.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include "fleet/world/world_loader.hpp"

namespace fleet {
namespace {

// 9 x 7 with one obstacle cell (4, 3), a sloped row, a point robot and one two cells wide
// (reach 1)
WorldSpec priorMapsWorld() {
  return parseWorld(R"(name: prior
grid: {width: 9, height: 7, cell_size: 2.0}
obstacles: [{cells: [[4, 3]]}]
terrain:
  elevation:
    - [0, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 1, 2, 3, 4, 5, 6, 7, 8]
    - [0, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 0, 0, 0, 0, 0, 0, 0, 0]
weights: {distance: 1.0, slope: 3.0, obstacle: 0.5, obstacle_radius: 2, turn: 0.0}
robots:
  - {name: Dot, start: [0, 0], goal: [8, 6], size: 0.8}
  - {name: Wide, start: [1, 5], goal: [7, 2], size: 2.0}
)",
                    "prior.yaml");
}

// blocked for a robot of `reach`, computed independently: an obstacle or the outside of the
// grid within `reach` cells (Chebyshev)
bool blockedWithin(const WorldSpec& w, Cell c, int reach) {
  for (int dy = -reach; dy <= reach; ++dy)
    for (int dx = -reach; dx <= reach; ++dx) {
      const Cell n{c.x + dx, c.y + dy};
      if (!w.blocked.contains(n) || w.blocked[n] != 0) return true;
    }
  return false;
}

TEST(PriorMaps, TheMapIsTheWorldsAndSharedAndTheBeliefStartsEqualToIt) {
  const WorldSpec world = priorMapsWorld();
  const PriorMaps prior(world);
  ASSERT_NE(prior.blocked(), nullptr);
  ASSERT_EQ(prior.blocked()->width(), 9);
  ASSERT_EQ(prior.blocked()->height(), 7);
  for (int y = 0; y < 7; ++y)
    for (int x = 0; x < 9; ++x) {
      const Cell c{x, y};
      EXPECT_EQ((*prior.blocked())[c], world.blocked[c]);
    }
  BeliefMap belief = prior.belief();
  EXPECT_EQ(belief.differences(), 0u);
  const Cell obstacle{4, 3};
  const Cell beside{3, 3};
  EXPECT_EQ(belief[obstacle], 1);
  EXPECT_EQ(belief[beside], 0);
  belief.set(beside, 1);  // a robot's own belief changes; the prior does not
  EXPECT_EQ((*prior.blocked())[beside], 0);
  EXPECT_EQ(prior.belief().differences(), 0u);
}

TEST(PriorMaps, EachReachPlansOnTheMapInflatedByIt) {
  const WorldSpec world = priorMapsWorld();
  const PriorMaps prior(world);
  for (const int reach : {0, 1, 2}) {  // 0 and 1 the robots'; 2 built on demand
    const GridGraph g = prior.graph(reach);
    ASSERT_EQ(g.width(), 9);
    int blocked = 0;
    for (int y = 0; y < 7; ++y)
      for (int x = 0; x < 9; ++x) {
        EXPECT_EQ(g.isBlocked(Cell{x, y}), blockedWithin(world, Cell{x, y}, reach))
            << "reach " << reach << " cell " << x << "," << y;
        blocked += g.isBlocked(Cell{x, y}) ? 1 : 0;
      }
    // hand count: 1; the 3x3 round the obstacle plus the border ring (9+9+5+5); only the
    // 5x3 inside two cells of the border is free and all of it within 2 of (4, 3)
    EXPECT_EQ(blocked, reach == 0 ? 1 : reach == 1 ? 9 + 28 : 63) << reach;
  }
}

TEST(PriorMaps, GraphsCarryTheWorldsCellSizeTerrainAndWeights) {
  const WorldSpec world = priorMapsWorld();
  const PriorMaps prior(world);
  const GridGraph g = prior.graph(0);
  const GridGraph direct(world.blocked, world.elevation, world.cellSize, world.weights);
  EXPECT_EQ(g.weights().slope, 3.0);
  // every arc's cost as a graph built straight from the world computes it
  for (int y = 0; y < 7; ++y)
    for (int x = 0; x < 9; ++x) {
      const Cell c{x, y};
      if (g.isBlocked(c)) continue;
      std::vector<std::pair<GridGraph::State, double>> mine, theirs;
      g.forEachSuccessor(g.stateOf(c), [&](GridGraph::State s, double cost) {
        mine.push_back({s, cost});
      });
      direct.forEachSuccessor(direct.stateOf(c), [&](GridGraph::State s, double cost) {
        theirs.push_back({s, cost});
      });
      EXPECT_EQ(mine, theirs) << x << "," << y;
    }
  // the slope row costs more to climb than flat ground: the elevation is there
  const double flat = g.cost(g.stateOf(Cell{2, 3}), g.stateOf(Cell{3, 3}));
  const double climb = g.cost(g.stateOf(Cell{2, 1}), g.stateOf(Cell{3, 1}));
  EXPECT_GT(climb, flat);
}

TEST(PriorMaps, AChangedCopyLeavesThePriorGraphAsItWas) {
  const WorldSpec world = priorMapsWorld();
  const PriorMaps prior(world);
  GridGraph mine = prior.graph(1);
  const std::vector<Cell> cells = {Cell{2, 2}};
  mine.setBlocked(cells, true);
  EXPECT_TRUE(mine.isBlocked(Cell{2, 2}));
  EXPECT_FALSE(prior.graph(1).isBlocked(Cell{2, 2}));
  GridGraph unfolded = prior.graph(1);
  unfolded.setBlocked(std::vector<Cell>{Cell{3, 3}}, false);  // free a cell the inflation blocked
  EXPECT_TRUE(prior.graph(1).isBlocked(Cell{3, 3}));
}

}  // namespace
}  // namespace fleet
