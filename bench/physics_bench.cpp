// Physics, sensing and trace at scale (issue 15): what each costs on its own.
//   ./build/bench/physics_bench --benchmark_counters_tabular=true
// Maps: a random 2048x2048 map with 20% of its cells blocked (seeded, as
// scripts/make_random_map.py makes them) and tests/data/movingai/Berlin_1_256.map with 1000
// robots on seeded distinct free cells. Counters (CPU time of the benchmark's thread: the
// machine is shared): `cpu_us_per_sim_s` = microseconds per simulated second at the default
// 60 steps/s (physics) or 10 sensing passes/s (sensing); `cpu_ns_per_row` = nanoseconds per
// trace.csv row.

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <random>
#include <string>
#include <vector>

#include "fleet/physics/physics_probe.hpp"
#include "fleet/physics/physics_world.hpp"
#include "fleet/sensing/sensor.hpp"
#include "fleet/sim/run_outputs.hpp"
#include "fleet/world/movingai.hpp"

namespace fleet {
namespace {

constexpr double kDt = 1.0 / 60.0;

// this thread's CPU seconds (the machine is shared: wall time counts the others' work too)
double cpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

WorldSpec worldOn(const Grid<std::uint8_t>& blocked) {
  WorldSpec w;
  w.name = "bench";
  w.blocked = blocked;
  w.elevation = Grid<double>(blocked.width(), blocked.height(), 0.0);
  return w;
}

// side x side, each cell blocked with probability `fraction` (std::mt19937, seed 1)
Grid<std::uint8_t> randomMap(int side, double fraction) {
  Grid<std::uint8_t> blocked(side, side, 0);
  std::mt19937 rng(1);
  const auto limit = static_cast<std::uint32_t>(fraction * 4294967296.0);
  for (std::size_t i = 0; i < blocked.size(); ++i) blocked[i] = rng() < limit ? 1 : 0;
  return blocked;
}

// `count` distinct free cells of `blocked`, seeded
std::vector<Cell> freeCells(const Grid<std::uint8_t>& blocked, int count, unsigned seed) {
  std::mt19937 rng(seed);
  Grid<std::uint8_t> taken(blocked.width(), blocked.height(), 0);
  std::vector<Cell> cells;
  while (static_cast<int>(cells.size()) < count) {
    const Cell c{static_cast<int>(rng() % static_cast<unsigned>(blocked.width())),
                 static_cast<int>(rng() % static_cast<unsigned>(blocked.height()))};
    if (blocked[c] != 0 || taken[c] != 0) continue;
    taken[c] = 1;
    cells.push_back(c);
  }
  return cells;
}

void addRobots(WorldSpec& w, const std::vector<Cell>& starts) {
  for (const Cell c : starts) {
    RobotSpec r;
    r.name = "r" + std::to_string(w.robots.size());
    r.start = c;
    r.goal = c;
    w.robots.push_back(r);
  }
}

const Grid<std::uint8_t>& random2048() {
  static const Grid<std::uint8_t> map = randomMap(2048, 0.2);
  return map;
}

const Grid<std::uint8_t>& berlin() {
  static const Grid<std::uint8_t> map =
      loadMovingAiMap(FLEET_TEST_DATA_DIR "/movingai/Berlin_1_256.map").blocked;
  return map;
}

// Building the true world of the 2048x2048 map (merging 4M cells into blocks, indexing them).
void BM_BuildRandom2048(benchmark::State& state) {
  WorldSpec w = worldOn(random2048());
  addRobots(w, {Cell{1, 0}});
  std::size_t blocks = 0;
  for (auto _ : state) {
    PhysicsWorld world(w);
    blocks = world.obstacleBlocks().size();
    benchmark::DoNotOptimize(blocks);
  }
  state.counters["blocks"] = static_cast<double>(blocks);
}
BENCHMARK(BM_BuildRandom2048)->Unit(benchmark::kMillisecond)->Iterations(3);

// One robot crossing the 2048x2048 map diagonally (through free space it is steered around
// nothing: it pushes along the blocks it meets), one physics step per iteration.
void BM_StepOneRobotRandom2048(benchmark::State& state) {
  WorldSpec w = worldOn(random2048());
  addRobots(w, {Cell{1, 0}});
  PhysicsWorld world(w);
  std::size_t live = 0;
  const double began = cpuSeconds();
  for (auto _ : state) {
    world.setVelocity(0, Vec2(0.7, 0.7));
    world.step(kDt);
    live += world.liveObstacleBodies();
  }
  state.counters["cpu_us_per_sim_s"] =
      (cpuSeconds() - began) * 60e6 / static_cast<double>(state.iterations());
  state.counters["live_bodies"] =
      static_cast<double>(live) / static_cast<double>(state.iterations());
  state.counters["blocks"] = static_cast<double>(world.obstacleBlocks().size());
}
BENCHMARK(BM_StepOneRobotRandom2048)->Unit(benchmark::kMicrosecond);

// 1000 robots on Berlin_1_256, each driven at 1 cell/s in a seeded direction that turns
// slowly: they meet walls and each other (contacts counted), one physics step per iteration.
void BM_Step1000RobotsBerlin(benchmark::State& state) {
  WorldSpec w = worldOn(berlin());
  addRobots(w, freeCells(berlin(), 1000, 3));
  PhysicsWorld world(w);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(0.0, 6.283185307179586);
  std::vector<double> heading(w.robots.size());
  for (double& a : heading) a = angle(rng);
  std::uint64_t steps = 0;
  const double began = cpuSeconds();
  for (auto _ : state) {
    for (std::size_t i = 0; i < heading.size(); ++i) {
      const double a = heading[i] + 0.2 * static_cast<double>(steps) * kDt;
      world.setVelocity(static_cast<int>(i), Vec2(std::cos(a), std::sin(a)));
    }
    world.step(kDt);
    ++steps;
  }
  state.counters["cpu_us_per_sim_s"] =
      (cpuSeconds() - began) * 60e6 / static_cast<double>(state.iterations());
  state.counters["contacts"] =
      static_cast<double>(world.robotRobotContacts() + world.robotObstacleContacts());
  state.counters["live_bodies"] = static_cast<double>(world.liveObstacleBodies());
}
BENCHMARK(BM_Step1000RobotsBerlin)->Unit(benchmark::kMicrosecond);

// One sensing pass of 1000 robots on Berlin_1_256 (range 3, line of sight): every robot's
// belief is the prior map and the true world has hidden obstacles near some robots, so a
// pass is 1000 Box2D box queries plus a ray cast per cell whose belief is wrong.
// state.range(0) = 1: the beliefs are reset before each pass (every pass finds the hidden
// cells again and casts their rays); 0: they keep what they saw (steady state: no rays).
void BM_Sense1000RobotsBerlin(benchmark::State& state) {
  WorldSpec w = worldOn(berlin());
  const std::vector<Cell> starts = freeCells(berlin(), 1000, 3);
  addRobots(w, starts);
  // a hidden obstacle cell two cells east of every tenth robot (where that cell is free)
  ObstacleSpec hidden;
  for (std::size_t i = 0; i < starts.size(); i += 10) {
    const Cell c{starts[i].x + 2, starts[i].y};
    if (berlin().contains(c) && berlin()[c] == 0) hidden.cells.push_back(c);
  }
  w.hiddenObstacles.push_back(hidden);
  PhysicsWorld world(w);
  const PhysicsProbe probe(world);
  std::vector<Grid<std::uint8_t>> beliefs(starts.size(), berlin());
  const SensorSpec sensor;  // range 3, line of sight
  std::size_t found = 0;
  double paused = 0.0;
  const double began = cpuSeconds();
  for (auto _ : state) {
    if (state.range(0) == 1) {
      state.PauseTiming();
      const double pause = cpuSeconds();
      for (auto& b : beliefs) b = berlin();
      paused += cpuSeconds() - pause;
      state.ResumeTiming();
    }
    for (std::size_t i = 0; i < starts.size(); ++i)
      found += senseAndUpdate(sensor, centreOf(starts[i]), probe, beliefs[i]).nowBlocked.size();
  }
  state.counters["cpu_us_per_sim_s"] =
      (cpuSeconds() - began - paused) * 10e6 / static_cast<double>(state.iterations());
  state.counters["found_per_pass"] =
      static_cast<double>(found) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_Sense1000RobotsBerlin)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// trace.csv rows through the streaming writer (to a temporary file): 100 robots, rows as a
// run makes them (times k/60, positions and velocities with full-precision fractions).
void BM_TraceRow(benchmark::State& state) {
  const std::string path = "/tmp/fleet_physics_bench_trace_" + std::to_string(getpid()) + ".csv";
  std::vector<std::string> names;
  for (int i = 0; i < 100; ++i) names.push_back("robot" + std::to_string(i));
  TraceCsvWriter writer(path, names);
  std::uint64_t k = 0;
  const double began = cpuSeconds();
  for (auto _ : state) {
    const auto step = k / 100;
    TraceRow row;
    row.time = static_cast<double>(step + 1) / 60.0;
    row.robot = static_cast<int>(k % 100);
    row.position = Vec2(3.0 + 0.7071067811865476 * row.time, 200.0 - row.time / 3.0);
    row.velocity = Vec2(0.7071067811865476, -1.0 / 3.0);
    writer.row(row);
    ++k;
  }
  writer.close();
  std::remove(path.c_str());
  state.counters["cpu_ns_per_row"] =
      (cpuSeconds() - began) * 1e9 / static_cast<double>(state.iterations());
}
BENCHMARK(BM_TraceRow);

}  // namespace
}  // namespace fleet

BENCHMARK_MAIN();
