// The MovingAI benchmark's optimal lengths are an external oracle: with distance weight 1 and
// every other weight 0, D* must reproduce every row to 1e-6.

#include <gtest/gtest.h>

#include <string>

#include "fleet/planning/grid_planner.hpp"
#include "fleet/world/movingai.hpp"

namespace fleet {
namespace {

void checkScenarioFile(const std::string& mapName, const std::string& scenName,
                       std::size_t expectedRows) {
  const std::string dir = FLEET_TEST_DATA_DIR "/movingai/";
  const MovingAiMap map = loadMovingAiMap(dir + mapName);
  const auto queries = loadMovingAiScenarios(dir + scenName);
  ASSERT_EQ(queries.size(), expectedRows);
  const int height = map.blocked.height();
  for (std::size_t row = 0; row < queries.size(); ++row) {
    const MovingAiQuery& q = queries[row];
    GridPlanner planner(GridGraph(map.blocked, {}, 1.0, GridWeights{}),
                        fromMovingAi(q.goalX, q.goalY, height));
    const GridPlan plan = planner.plan(fromMovingAi(q.startX, q.startY, height));
    ASSERT_EQ(plan.status, PlanStatus::Found) << scenName << " row " << row;
    EXPECT_NEAR(plan.cost, q.optimalLength, 1e-6) << scenName << " row " << row;
    EXPECT_NEAR(pathCost(planner.graph(), plan.path), plan.cost, 1e-9);
  }
}

TEST(MovingAiOracle, Random32x32Density10AllRows) {
  checkScenarioFile("random-32-32-10.map", "random-32-32-10-random-1.scen", 461);
}

TEST(MovingAiOracle, Random32x32Density20AllRows) {
  checkScenarioFile("random-32-32-20.map", "random-32-32-20-random-1.scen", 409);
}

TEST(MovingAiOracle, BerlinCornerToCorner) {
  // the figure quoted in the foundation issue: (0,0) to (255,255) in .map coordinates
  const MovingAiMap map = loadMovingAiMap(FLEET_TEST_DATA_DIR "/movingai/Berlin_1_256.map");
  GridPlanner planner(GridGraph(map.blocked, {}, 1.0, GridWeights{}), fromMovingAi(255, 255, 256));
  const GridPlan plan = planner.plan(fromMovingAi(0, 0, 256));
  ASSERT_EQ(plan.status, PlanStatus::Found);
  EXPECT_NEAR(plan.cost, 406.9016, 1e-4);
}

}  // namespace
}  // namespace fleet
