// A robot's belief is the team's shared prior map plus the cells it sensed to differ (issue
// 15): memory grows with what it learnt, and one robot's discoveries never reach another's.

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "fleet/core/belief_map.hpp"
#include "fleet/sim/simulation.hpp"
#include "fleet/world/world_loader.hpp"

namespace fleet {
namespace {

// the cell (x, y) of a belief or grid (gtest's macros cannot take `m[Cell{x, y}]`)
template <class Map>
int at(const Map& m, int x, int y) {
  return m[Cell{x, y}];
}

TEST(BeliefOverlay, KeepsOnlyTheCellsThatDifferFromThePrior) {
  auto prior = std::make_shared<Grid<std::uint8_t>>(5, 4, 0);
  (*prior)[Cell{2, 2}] = 1;
  BeliefMap belief(prior);
  EXPECT_EQ(belief.width(), 5);
  EXPECT_EQ(belief.height(), 4);
  EXPECT_EQ(at(belief, 2, 2), 1);
  EXPECT_EQ(belief.differences(), 0u);
  belief.set({4, 3}, 1);  // seen blocked
  belief.set({2, 2}, 0);  // seen free
  belief.set({1, 1}, 0);  // as the prior has it: nothing to remember
  EXPECT_EQ(at(belief, 4, 3), 1);
  EXPECT_EQ(at(belief, 2, 2), 0);
  EXPECT_EQ(belief.differences(), 2u);
  EXPECT_EQ(belief.differingCells(), (std::vector<Cell>{{2, 2}, {4, 3}}));
  // the prior itself is untouched, and the dense view is prior + differences
  EXPECT_EQ(at(*prior, 2, 2), 1);
  EXPECT_EQ(at(*prior, 4, 3), 0);
  Grid<std::uint8_t> expected = *prior;
  expected[Cell{2, 2}] = 0;
  expected[Cell{4, 3}] = 1;
  EXPECT_EQ(belief.toGrid(), expected);
  // seeing a cell as the prior has it again forgets the difference
  belief.set({4, 3}, 0);
  EXPECT_EQ(belief.differences(), 1u);
  EXPECT_EQ(at(belief, 4, 3), 0);
}

// A senses the hidden obstacle on its way; B, far from it, never does
const std::string kTwoRobots = R"(
name: overlay
grid: {width: 14, height: 12}
hidden_obstacles:
  - {cells: [[7, 2]]}
robots:
  - {name: A, start: [1, 2], goal: [12, 2]}
  - {name: B, start: [1, 10], goal: [12, 10]}
)";

TEST(BeliefOverlay, AgentsShareOnePriorAndEachHoldsWhatItSensed) {
  const WorldSpec world = parseWorld(kTwoRobots, "overlay.yaml");
  Simulation sim(world, 1);
  EXPECT_EQ(sim.run().status, "ok");
  const BeliefMap& a = sim.agents()[0]->robot().belief();
  const BeliefMap& b = sim.agents()[1]->robot().belief();
  EXPECT_EQ(&a.prior(), &b.prior());  // one copy of the map for the team
  EXPECT_EQ(a.prior(), world.blocked);
  EXPECT_EQ(a.differingCells(), (std::vector<Cell>{{7, 2}}));
  EXPECT_EQ(at(a, 7, 2), 1);
  EXPECT_EQ(b.differences(), 0u);
  EXPECT_EQ(at(b, 7, 2), 0);
  EXPECT_EQ(at(a.prior(), 7, 2), 0);
  EXPECT_GE(sim.agents()[0]->robot().replans(), 1);
  EXPECT_EQ(sim.agents()[1]->robot().replans(), 0);
}

}  // namespace
}  // namespace fleet
