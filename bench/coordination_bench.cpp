// Coordination benchmarks (issue 5).
//   ./build/bench/coordination_bench
// Star_N: N tracks of 30 cells through one centre at evenly spread angles (speed 1, one cell
// per step, weights distance 1, idle 1) — every pair conflicts at the centre; the exact
// N-dimensional diagram searched by Focussed D*. Lattice12: twelve robots crossing on a
// lattice, prioritised coordination. Warehouse: worlds/warehouse.yaml from loading to the end
// of the t = 0 coordination (16 robots plan their paths with D*, exchange them, and every
// agent coordinates the team) — the "planning and coordination together".

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "fleet/coordination/coordination_diagram.hpp"
#include "fleet/coordination/prioritised.hpp"
#include "fleet/sim/simulation.hpp"
#include "fleet/world/world_loader.hpp"

namespace fleet {
namespace {

std::vector<RobotTrack> star(int robots, int cells) {
  std::vector<RobotTrack> tracks;
  const double pi = std::acos(-1.0);
  for (int i = 0; i < robots; ++i) {
    const Vec2 dir(std::cos(pi * i / robots), std::sin(pi * i / robots));
    std::vector<Vec2> pts;
    for (int k = 0; k <= cells; ++k) pts.push_back(dir * (k - cells / 2.0));
    tracks.push_back(makeTrack(i, pts, 1.0, 0.8));
  }
  return tracks;
}

CoordinationSpec unitWeights() {
  CoordinationSpec w;
  w.distance = 1.0;
  w.idle = 1.0;
  return w;
}

void BM_Star(benchmark::State& state) {
  const std::vector<RobotTrack> tracks = star(static_cast<int>(state.range(0)), 30);
  std::uint64_t expansions = 0;
  for (auto _ : state) {
    const CoordinationDiagram diagram(tracks, unitWeights(), 1.0);
    const VelocityProfile p = planVelocityProfile(diagram);
    expansions = p.expansions;
    benchmark::DoNotOptimize(p.performanceIndex);
  }
  state.counters["expansions"] = static_cast<double>(expansions);
}

std::vector<Vec2> line(Vec2 a, Vec2 b) {
  std::vector<Vec2> pts;
  const int n = static_cast<int>(std::lround((b - a).cwiseAbs().maxCoeff()));
  for (int k = 0; k <= n; ++k) pts.push_back(a + (b - a) * (static_cast<double>(k) / n));
  return pts;
}

void BM_PrioritisedLattice12(benchmark::State& state) {
  std::vector<RobotTrack> tracks;
  for (int i = 0; i < 6; ++i)
    tracks.push_back(makeTrack(i, line(Vec2(-2, 4.0 * i), Vec2(22, 4.0 * i)), 1.0, 0.8));
  for (int i = 0; i < 6; ++i)
    tracks.push_back(makeTrack(6 + i, line(Vec2(4.0 * i, -2), Vec2(4.0 * i, 22)), 1.0, 0.8));
  for (auto _ : state) {
    const VelocityProfile p = planPrioritisedProfile(tracks, unitWeights(), 1.0);
    benchmark::DoNotOptimize(p.performanceIndex);
  }
}

void BM_WarehousePlanAndCoordinate(benchmark::State& state) {
  const WorldSpec world = loadWorld(FLEET_SOURCE_DIR "/worlds/warehouse.yaml");
  for (auto _ : state) {
    const Simulation sim(world);  // plans, senses and coordinates at t = 0
    benchmark::DoNotOptimize(sim.summary().performanceIndex);
  }
}

BENCHMARK(BM_Star)->Arg(2)->Arg(3)->Arg(4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PrioritisedLattice12)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WarehousePlanAndCoordinate)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace fleet

BENCHMARK_MAIN();
