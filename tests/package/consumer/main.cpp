// Plans one query with the installed fleet::planning: D* on a 5x5 grid round a wall.
// Prints the path and its cost; exit 1 if anything about the plan or the version is wrong.

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fleet/planning/grid_planner.hpp"
#include "fleet/version.hpp"

int main() {
  using namespace fleet;
  if (std::string(kVersion) != PACKAGE_VERSION) {
    std::printf("fleet/version.hpp says %s, the package %s\n", kVersion, PACKAGE_VERSION);
    return 1;
  }
  // a wall at x = 2 from y = 0 to 3: from (0, 0) to (4, 0) the path goes round it at y = 4
  Grid<std::uint8_t> blocked(5, 5, 0);
  for (int y = 0; y <= 3; ++y) blocked.at(2, y) = 1;
  GridPlanner planner(GridGraph(blocked, {}, 1.0, GridWeights{}), Cell{4, 0});
  const GridPlan plan = planner.plan(Cell{0, 0});
  if (plan.status != PlanStatus::Found || plan.path.empty()) {
    std::printf("no path found\n");
    return 1;
  }
  std::printf("fleet %s: path", kVersion);
  for (const Cell& c : plan.path) std::printf(" (%d,%d)", c.x, c.y);
  std::printf(", cost %.6f, %zu cells\n", plan.cost, plan.path.size());
  bool ok = plan.path.front() == Cell{0, 0} && plan.path.back() == Cell{4, 0};
  for (std::size_t i = 0; i < plan.path.size(); ++i) {
    const Cell c = plan.path[i];
    ok = ok && blocked.at(c.x, c.y) == 0;
    if (i > 0) {
      const Cell p = plan.path[i - 1];
      ok = ok && std::abs(c.x - p.x) <= 1 && std::abs(c.y - p.y) <= 1 && !(c == p);
    }
  }
  // the path crosses the wall's column at y = 4 and costs what its moves cost
  bool crossesAbove = false;
  for (const Cell& c : plan.path) crossesAbove = crossesAbove || (c.x == 2 && c.y == 4);
  ok = ok && crossesAbove && std::abs(plan.cost - pathCost(planner.graph(), plan.path)) < 1e-9;
  return ok ? 0 : 1;
}
