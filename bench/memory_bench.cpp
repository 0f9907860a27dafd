// Memory per robot (issue 15): builds N agents on Berlin_1_256 with seeded random far-apart
// tasks, plans each one's initial path (and, with `combined`, its exact cost to go, as a
// coordination round does) and reports the resident memory they hold.
//   ./build/bench/memory_bench 1000 combined [deliver]
// Prints peak RSS (getrusage), RSS before and after the agents, and bytes per agent.
// Messages are broadcast but never delivered (no agent holds another's path), so the figure
// is each agent's own state: belief, planner graph, D* store, cost-to-go snapshot, paths.
// With `deliver`, one round of path messages is then delivered and what the agents' copies
// of the others' paths add is printed too.

#include <sys/resource.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "fleet/comms/message_bus.hpp"
#include "fleet/sim/agent.hpp"
#include "fleet/world/movingai.hpp"

namespace {

// resident set size now (bytes), from /proc/self/statm
long residentBytes() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * 4096;
}

long peakBytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss * 1024;
}

fleet::WorldSpec berlin(int robots, std::uint32_t seed) {
  using namespace fleet;
  const MovingAiMap map = loadMovingAiMap(FLEET_TEST_DATA_DIR "/movingai/Berlin_1_256.map");
  WorldSpec w;
  w.name = "Berlin_1_256 x" + std::to_string(robots);
  w.blocked = map.blocked;
  w.elevation = Grid<double>(map.blocked.width(), map.blocked.height(), 0.0);
  std::mt19937 rng(seed);
  std::vector<std::uint8_t> used(w.blocked.size(), 0);
  const auto freeCell = [&] {
    for (;;) {
      const Cell c{static_cast<int>(rng() % 256), static_cast<int>(rng() % 256)};
      if (w.blocked[c] || used[w.blocked.index(c)]) continue;
      used[w.blocked.index(c)] = 1;
      return c;
    }
  };
  for (int i = 0; i < robots; ++i) {
    RobotSpec r;
    r.name = "r" + std::to_string(i);
    r.start = freeCell();
    // far apart: at least 128 cells (Chebyshev) from the start
    for (;;) {
      r.goal = freeCell();
      if (std::max(std::abs(r.goal.x - r.start.x), std::abs(r.goal.y - r.start.y)) >= 128) break;
      used[w.blocked.index(r.goal)] = 0;
    }
    w.robots.push_back(r);
  }
  return w;
}

// bytes of a D* with store S after the query (and, for `exhaust`, after running OPEN dry as the
// cost to go for space-time planning does)
template <class S>
std::size_t storeBytes(const fleet::GridGraph& graph, fleet::Cell start, fleet::Cell goal,
                       bool exhaust) {
  using namespace fleet;
  DStar<GridGraph, S> dstar(graph, graph.stateCount());
  dstar.reset(graph.goalStates(goal));
  dstar.computePath(graph.stateOf(start));
  if (exhaust)
    while (dstar.minKey() >= 0 && dstar.minKey() < GridGraph::kInfinity) dstar.processState();
  return dstar.store().bytes();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace fleet;
  const int robots = argc > 1 ? std::atoi(argv[1]) : 100;
  const std::string strategy = argc > 2 ? argv[2] : "velocity";
  WorldSpec world = berlin(robots, 15);
  world.coordination.strategy = strategy == "combined" ? CoordinationSpec::Strategy::Combined
                                                       : CoordinationSpec::Strategy::VelocityOnly;
  const long before = residentBytes();
  // one prior map and graph for the team, as Simulation shares them
  const auto priors = std::make_shared<const PriorMaps>(world);
  std::vector<std::unique_ptr<RobotAgent>> agents;
  std::uint64_t expansions = 0;
  for (int i = 0; i < robots; ++i) {
    MessageBus bus(robots);  // dropped with what it holds: only the agent's own state stays
    agents.push_back(std::make_unique<RobotAgent>(i, world, priors));
    agents.back()->planInitial(0.0, bus);
    if (!agents.back()->robot().paths().empty())
      expansions += agents.back()->robot().paths().back().expansions;
    // a coordination round: the remaining path, with the cost to go for space-time planning
    agents.back()->broadcastRemainingPath(centreOf(world.robots[i].start), 0.0, bus);
  }
  const long after = residentBytes();
  // the D* engine alone, on the first 20 queries: store, OPEN heap, keys
  std::size_t engine = 0, store = 0, open = 0;
  const int sample = std::min(robots, 20);
  for (int i = 0; i < sample; ++i) {
    GridPlanner planner(priors->graph(0), world.robots[i].goal);
    planner.plan(world.robots[i].start);
    if (strategy == "combined") planner.costToGo();
    engine += planner.engine().bytes();
    store += planner.engine().store().bytes();
    open += planner.engine().openSize() * 24;
  }
  std::printf("robots %d strategy %s\n", robots, strategy.c_str());
  std::printf("rss before agents   %10.1f MB\n", static_cast<double>(before) / 1e6);
  std::printf("rss after agents    %10.1f MB\n", static_cast<double>(after) / 1e6);
  std::printf("peak rss            %10.1f MB\n", static_cast<double>(peakBytes()) / 1e6);
  std::printf("bytes per agent     %10.0f\n", static_cast<double>(after - before) / robots);
  std::printf("D* engine bytes      %10.0f (store %.0f, OPEN entries %.0f)\n",
              static_cast<double>(engine) / sample, static_cast<double>(store) / sample,
              static_cast<double>(open) / sample);
  // the same queries with each kind of store
  const bool exhaust = strategy == "combined";
  const GridGraph graph = priors->graph(0);
  std::size_t dense = 0, hash = 0, p4 = 0, p6 = 0, p8 = 0;
  for (int i = 0; i < sample; ++i) {
    const Cell start = world.robots[i].start, goal = world.robots[i].goal;
    dense += storeBytes<DenseStore<GridGraph::State>>(graph, start, goal, exhaust);
    hash += storeBytes<HashStore<GridGraph::State>>(graph, start, goal, exhaust);
    p4 += storeBytes<PagedStore<GridGraph::State, 4>>(graph, start, goal, exhaust);
    p6 += storeBytes<PagedStore<GridGraph::State, 6>>(graph, start, goal, exhaust);
    p8 += storeBytes<PagedStore<GridGraph::State, 8>>(graph, start, goal, exhaust);
  }
  const auto per = [&](std::size_t b) { return static_cast<double>(b) / sample; };
  std::printf("store bytes: dense %.0f, hash %.0f, paged 16 %.0f, paged 64 %.0f, paged 256 %.0f\n",
              per(dense), per(hash), per(p4), per(p6), per(p8));
  std::printf("expansions per plan %10.0f\n", static_cast<double>(expansions) / robots);
  if (argc > 3 && std::string(argv[3]) == "deliver") {
    // what the team's messages add: every agent keeps each other's latest path (a copy)
    MessageBus bus(robots);
    for (int i = 0; i < robots; ++i)
      agents[i]->broadcastRemainingPath(centreOf(world.robots[i].start), 0.0, bus);
    bus.flush();
    for (auto& agent : agents) agent->team().receive(bus);
    const long delivered = residentBytes();
    std::printf("rss with others' paths %7.1f MB (+%.0f bytes per agent)\n",
                static_cast<double>(delivered) / 1e6,
                static_cast<double>(delivered - after) / robots);
    std::printf("peak rss            %10.1f MB\n", static_cast<double>(peakBytes()) / 1e6);
  }
  return 0;
}
