// Simulation benchmarks (issue 3): how much faster than real time a headless run goes.
//   ./build/bench/sim_bench --benchmark_counters_tabular=true
// `x_real_time` = simulated seconds / wall seconds.

#include <benchmark/benchmark.h>

#include <chrono>
#include <random>
#include <string>

#include "fleet/sim/simulation.hpp"
#include "fleet/world/movingai.hpp"
#include "fleet/world/world_loader.hpp"

namespace fleet {
namespace {

void runWorld(benchmark::State& state, const WorldSpec& world) {
  double simulated = 0.0;
  const auto began = std::chrono::steady_clock::now();
  for (auto _ : state) {
    Simulation sim(world);
    sim.setRecordTrace(false);
    sim.run();
    simulated += sim.time();
    benchmark::DoNotOptimize(sim.summary().makespan);
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  state.counters["x_real_time"] = simulated / wall;
  state.counters["sim_seconds"] = simulated / static_cast<double>(state.iterations());
}

void BM_SingleDynamic(benchmark::State& state) {
  static const WorldSpec world = loadWorld(FLEET_SOURCE_DIR "/worlds/single_dynamic.yaml");
  runWorld(state, world);
}

// worlds/warehouse.yaml: 16 robots among shelves, coordinated at t = 0 (issue 5: >= 50x)
void BM_Warehouse(benchmark::State& state) {
  static const WorldSpec world = loadWorld(FLEET_SOURCE_DIR "/worlds/warehouse.yaml");
  runWorld(state, world);
}

// 20 robots with seeded random starts and goals on random-64-64-20, coordinated at t = 0
WorldSpec twentyRobots() {
  const MovingAiMap map = loadMovingAiMap(FLEET_TEST_DATA_DIR "/movingai/random-64-64-20.map");
  WorldSpec w;
  w.name = "random-64-64-20 x20";
  w.blocked = map.blocked;
  w.elevation = Grid<double>(map.blocked.width(), map.blocked.height(), 0.0);
  w.sim.maxTime = 200.0;
  std::mt19937 rng(7);
  std::vector<Cell> used;
  auto freeCell = [&] {
    for (;;) {
      const Cell c{static_cast<int>(rng() % 64), static_cast<int>(rng() % 64)};
      if (w.blocked[c]) continue;
      bool taken = false;
      for (Cell u : used) taken = taken || u == c;
      if (taken) continue;
      used.push_back(c);
      return c;
    }
  };
  for (int i = 0; i < 20; ++i) {
    RobotSpec r;
    r.name = "r" + std::to_string(i);
    r.start = freeCell();
    r.goal = freeCell();
    w.robots.push_back(r);
  }
  return w;
}

void BM_TwentyRobotsRandom64(benchmark::State& state) {
  static const WorldSpec world = twentyRobots();
  runWorld(state, world);
}

BENCHMARK(BM_SingleDynamic)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TwentyRobotsRandom64)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Warehouse)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace fleet

BENCHMARK_MAIN();
