// Planning benchmarks (issue 2): D*'s initial plan and repair on MovingAI maps and a large
// random map, next to a plain flat-array Dijkstra doing the same unfocussed work.
//   ./build/bench/planning_bench --benchmark_counters_tabular=true
// The repair cases run a fixed 300 iterations: each needs an untimed initial plan first.

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <numbers>
#include <queue>
#include <random>
#include <string>

#include "fleet/planning/grid_planner.hpp"
#include "fleet/world/movingai.hpp"

namespace fleet {
namespace {

struct Query {
  Grid<std::uint8_t> blocked;
  Cell start;
  Cell goal;
};

Query movingAiQuery(const std::string& name, Cell start, Cell goal) {
  const MovingAiMap map = loadMovingAiMap(std::string(FLEET_TEST_DATA_DIR "/movingai/") + name);
  const int h = map.blocked.height();
  return {map.blocked, fromMovingAi(start.x, start.y, h), fromMovingAi(goal.x, goal.y, h)};
}

// the free cell nearest to `c` in scan order (for maps whose corners are walls)
Cell nearestFree(const Grid<std::uint8_t>& g, Cell c) {
  for (int r = 0;; ++r)
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx) {
        const Cell n{c.x + dx, c.y + dy};
        if (g.contains(n) && !g[n]) return n;
      }
}

const Query& berlin() {
  static const Query q = movingAiQuery("Berlin_1_256.map", {0, 0}, {255, 255});
  return q;
}

const Query& ost003d() {
  static const Query q = [] {
    Query r = movingAiQuery("ost003d.map", {0, 0}, {193, 193});
    r.start = nearestFree(r.blocked, r.start);
    r.goal = nearestFree(r.blocked, r.goal);
    return r;
  }();
  return q;
}

const Query& random1024() {
  static const Query q = [] {
    std::mt19937 rng(20261212);
    Grid<std::uint8_t> g(1024, 1024, 0);
    for (std::size_t i = 0; i < g.size(); ++i) g[i] = rng() % 5 == 0 ? 1 : 0;
    g.at(0, 0) = 0;
    g.at(1023, 1023) = 0;
    return Query{g, {0, 0}, {1023, 1023}};
  }();
  return q;
}

// expansions per query and nanoseconds per expansion (from the wall time of the whole loop)
void setCounters(benchmark::State& state, std::uint64_t expansions,
                 std::chrono::steady_clock::time_point began) {
  const double ns =
      std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - began).count();
  state.counters["expansions"] = static_cast<double>(expansions);
  state.counters["ns_per_expansion"] =
      ns / (static_cast<double>(state.iterations()) * static_cast<double>(expansions));
}

void initialPlan(benchmark::State& state, const Query& q) {
  const GridGraph graph(q.blocked, {}, 1.0, GridWeights{});
  std::uint64_t expansions = 0;
  const auto began = std::chrono::steady_clock::now();
  for (auto _ : state) {
    GridPlanner planner(graph, q.goal);
    const GridPlan plan = planner.plan(q.start);
    benchmark::DoNotOptimize(plan.cost);
    expansions = plan.expansions;
  }
  setCounters(state, expansions, began);
}

void BM_InitialPlan_Berlin(benchmark::State& s) {
  initialPlan(s, berlin());
}
void BM_InitialPlan_Ost003d(benchmark::State& s) {
  initialPlan(s, ost003d());
}
void BM_InitialPlan_Random1024(benchmark::State& s) {
  initialPlan(s, random1024());
}

// a 5x5 block centred `ahead` cells ahead of the robot, which stands `walked` cells along the
// initial path
struct RepairCase {
  std::vector<Cell> block;
  Cell robot;
  Grid<std::uint8_t> changed;
};

RepairCase repairCase(const Query& q, std::size_t walked, std::size_t ahead) {
  GridPlanner planner(GridGraph(q.blocked, {}, 1.0, GridWeights{}), q.goal);
  const GridPlan plan = planner.plan(q.start);
  RepairCase r{{}, plan.path.at(walked), q.blocked};
  const Cell centre = plan.path.at(walked + ahead);
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx) {
      const Cell c{centre.x + dx, centre.y + dy};
      if (q.blocked.contains(c) && !(c == r.robot)) {
        r.block.push_back(c);
        r.changed[c] = 1;
      }
    }
  return r;
}

void repair(benchmark::State& state, const Query& q) {
  const RepairCase rc = repairCase(q, 20, 6);
  const GridGraph graph(q.blocked, {}, 1.0, GridWeights{});
  std::uint64_t expansions = 0;
  double cost = 0;
  for (auto _ : state) {
    state.PauseTiming();
    auto planner = std::make_unique<GridPlanner>(graph, q.goal);
    planner->plan(q.start);
    state.ResumeTiming();
    planner->setBlocked(rc.block, true);
    const GridPlan plan = planner->plan(rc.robot);
    benchmark::DoNotOptimize(plan.cost);
    expansions = plan.expansions;
    cost = plan.cost;
    state.PauseTiming();
    planner.reset();
    state.ResumeTiming();
  }
  GridPlanner fresh(GridGraph(rc.changed, {}, 1.0, GridWeights{}), q.goal);
  const GridPlan scratch = fresh.plan(rc.robot);
  state.counters["expansions"] = static_cast<double>(expansions);
  state.counters["scratch_expansions"] = static_cast<double>(scratch.expansions);
  state.counters["same_cost"] = std::abs(cost - scratch.cost) < 1e-9 ? 1 : 0;
}

void scratchFromRobot(benchmark::State& state, const Query& q) {
  const RepairCase rc = repairCase(q, 20, 6);
  const GridGraph graph(rc.changed, {}, 1.0, GridWeights{});
  std::uint64_t expansions = 0;
  const auto began = std::chrono::steady_clock::now();
  for (auto _ : state) {
    GridPlanner planner(graph, q.goal);
    const GridPlan plan = planner.plan(rc.robot);
    benchmark::DoNotOptimize(plan.cost);
    expansions = plan.expansions;
  }
  setCounters(state, expansions, began);
}

void BM_Repair5x5_Berlin(benchmark::State& s) {
  repair(s, berlin());
}
void BM_Repair5x5_Ost003d(benchmark::State& s) {
  repair(s, ost003d());
}
void BM_ScratchAfterBlock_Berlin(benchmark::State& s) {
  scratchFromRobot(s, berlin());
}
void BM_ScratchAfterBlock_Ost003d(benchmark::State& s) {
  scratchFromRobot(s, ost003d());
}

// the baseline the issue quotes: binary-heap Dijkstra from goal to start on flat arrays
double plainDijkstra(const Query& q, std::uint64_t& expansions) {
  const int w = q.blocked.width();
  const int h = q.blocked.height();
  std::vector<double> dist(q.blocked.size(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  const auto goal = static_cast<std::uint32_t>(q.blocked.index(q.goal));
  const auto start = static_cast<std::uint32_t>(q.blocked.index(q.start));
  dist[goal] = 0;
  open.emplace(0.0, goal);
  expansions = 0;
  while (!open.empty()) {
    const auto [d, s] = open.top();
    open.pop();
    if (d > dist[s]) continue;
    ++expansions;
    if (s == start) return d;
    const int x = static_cast<int>(s % w);
    const int y = static_cast<int>(s / w);
    for (int k = 0; k < 8; ++k) {
      const int nx = x + kDirX[k];
      const int ny = y + kDirY[k];
      if (nx < 0 || ny < 0 || nx >= w || ny >= h || q.blocked.at(nx, ny)) continue;
      if ((k & 1) && (q.blocked.at(nx, y) || q.blocked.at(x, ny))) continue;
      const double nd = d + ((k & 1) ? std::numbers::sqrt2 : 1.0);
      const auto n = static_cast<std::uint32_t>(ny * w + nx);
      if (nd < dist[n]) {
        dist[n] = nd;
        open.emplace(nd, n);
      }
    }
  }
  return std::numeric_limits<double>::infinity();
}

void BM_PlainDijkstra_Berlin(benchmark::State& state) {
  std::uint64_t expansions = 0;
  const auto began = std::chrono::steady_clock::now();
  for (auto _ : state) benchmark::DoNotOptimize(plainDijkstra(berlin(), expansions));
  setCounters(state, expansions, began);
}

BENCHMARK(BM_InitialPlan_Berlin)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlainDijkstra_Berlin)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_InitialPlan_Ost003d)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_InitialPlan_Random1024)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Repair5x5_Berlin)->Unit(benchmark::kMillisecond)->Iterations(300);
BENCHMARK(BM_ScratchAfterBlock_Berlin)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Repair5x5_Ost003d)->Unit(benchmark::kMillisecond)->Iterations(300);
BENCHMARK(BM_ScratchAfterBlock_Ost003d)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace fleet

BENCHMARK_MAIN();
