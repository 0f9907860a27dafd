// Team planning at t = 0 on MovingAI MAPF instances (issue 12): the first N rows (from an
// offset) of random-32-32-10-random-1.scen as N robots on random-32-32-10; one iteration is
// the Simulation's construction (every robot plans, the team is split, proposals are
// planned in space-time and adopted). Counters: robots, and whether every group found a plan.
//   ./build/bench/team_bench --benchmark_filter=MapfPlanning
#include <benchmark/benchmark.h>

#include "fleet/sim/simulation.hpp"
#include "fleet/world/movingai_scenario.hpp"

namespace fleet {
namespace {

void MapfPlanning(benchmark::State& state) {
  const WorldSpec world =
      loadMovingAiScenarioWorld(FLEET_TEST_DATA_DIR "/movingai/random-32-32-10.map",
                                FLEET_TEST_DATA_DIR "/movingai/random-32-32-10-random-1.scen",
                                static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  bool planned = false;
  for (auto _ : state) {
    Simulation sim(world);
    planned = true;
    for (const GroupSummary& g : sim.summary().groups) planned = planned && g.found;
    benchmark::DoNotOptimize(planned);
  }
  state.counters["robots"] = static_cast<double>(world.robots.size());
  state.counters["planned"] = planned ? 1.0 : 0.0;
}
BENCHMARK(MapfPlanning)
    ->ArgsProduct({{50, 100, 200}, {0, 100}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace
}  // namespace fleet

BENCHMARK_MAIN();
