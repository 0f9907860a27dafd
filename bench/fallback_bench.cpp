// Grid fallback benchmark (issue 12, item 3): LaCAM + PIBT on synchronised cell steps.
//   ./build/bench/fallback_bench
// Random32_N: the MovingAI map random-32-32-10 with the first N usable rows of
// random-32-32-10-random-1.scen (rows reusing a start or goal are skipped); speed 1, size 0.8,
// margin 0.1. Counters: high-level nodes, steps until all are home, found (1/0).

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "fleet/coordination/grid_fallback.hpp"
#include "fleet/world/movingai.hpp"

namespace fleet {
namespace {

struct Instance {
  Grid<std::uint8_t> grid;
  std::vector<FallbackRobot> robots;
};

Instance movingAi(int count) {
  const std::string dir = std::string(FLEET_TEST_DATA_DIR) + "/movingai/";
  Instance inst{loadMovingAiMap(dir + "random-32-32-10.map").blocked, {}};
  const int h = inst.grid.height();
  std::vector<char> usedStart(inst.grid.size(), 0), usedGoal(inst.grid.size(), 0);
  for (const MovingAiQuery& q : loadMovingAiScenarios(dir + "random-32-32-10-random-1.scen")) {
    if (static_cast<int>(inst.robots.size()) == count) break;
    const Cell s = fromMovingAi(q.startX, q.startY, h);
    const Cell g = fromMovingAi(q.goalX, q.goalY, h);
    if (usedStart[inst.grid.index(s)] || usedGoal[inst.grid.index(g)]) continue;
    usedStart[inst.grid.index(s)] = usedGoal[inst.grid.index(g)] = 1;
    FallbackRobot r;
    r.robot = static_cast<int>(inst.robots.size());
    r.position = centreOf(s);
    r.start = s;
    r.goal = g;
    inst.robots.push_back(r);
  }
  return inst;
}

void BM_Random32(benchmark::State& state) {
  const Instance inst = movingAi(static_cast<int>(state.range(0)));
  FallbackPlan plan;
  for (auto _ : state) {
    plan = planGridFallback(inst.grid, inst.robots, 0.1, 0.0);
    benchmark::DoNotOptimize(plan.steps);
  }
  state.counters["nodes"] = static_cast<double>(plan.nodes);
  state.counters["steps"] = plan.steps;
  state.counters["found"] = plan.found ? 1 : 0;
}
BENCHMARK(BM_Random32)->Arg(100)->Arg(200)->Arg(300)->Arg(400)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace fleet

BENCHMARK_MAIN();
